//! Segment integrals of the pulsating-source Green function (docs/theory.md §2.2–2.3).
//!
//! Split used everywhere: `G = ln r + ln r1 + H` with the logarithms integrated in closed form
//! over straight segments and the bounded wave part `H` by Gauss–Legendre quadrature. For the
//! gradient the two non-smooth pieces of `∇H` are also taken out analytically:
//! `∂H/∂z = K·H + 2K ln r1` (exact identity) and
//! `∂H/∂y = 2K·atan2(Y, −V) + R_y`, where `R_y` is continuous and vanishes at `r1 → 0`. What is
//! left for quadrature (`H`, `R_y`) is continuous everywhere, including at the waterline corner
//! where a hull panel meets the interior lid, so a graded composite Gauss rule suffices there.
//!
//! Cost structure of the assembly (`Mesh::assemble`): every (collocation point P, node or
//! segment midpoint Q) pair and its mirror image needs `g(Z)` and `e^Z` at
//! `Z = K(z_P + z_Q + i|y_P − y_Q|)`. The frequency-independent part of `ln Z` (`ln w`,
//! `Z = K w`) is formed once per mesh ([`NodeLog::wave_log`], [`log_from_parts`]), and `e^Z` is
//! separable: `e^Z = e_P·conj(e_Q)` (`y_P ≥ y_Q`) or `conj(e_P)·e_Q`, with the per-point factors
//! `e = e^{K(z + iy)}` ([`exp_factor`], `z ≤ 0`) computed once per frequency; a mirrored point
//! has the factor `conj(e)` ([`pair_exp`]). So the pair loop has no `exp`, `sincos` or `ln`;
//! the factors carry the rounding of `K·z`, `K·y` as a first-order correction and are within a
//! few ulp of `e^Z` at the exact argument, closer than one `exp` per pair of the rounded `Z`
//! (whose phase reaches thousands of radians at high frequency).

use super::e1::{g_given_exp, g_precise_given_exp, upper};
use crate::C64;
use std::f64::consts::PI;

/// A straight source segment.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Panel {
    /// Start point `[y, z]` [m].
    pub a: [f64; 2],
    /// End point [m].
    pub b: [f64; 2],
    /// Midpoint (collocation point) [m].
    pub mid: [f64; 2],
    /// Length [m].
    pub len: f64,
    /// Unit tangent a → b.
    pub t: [f64; 2],
    /// Unit normal `(t_z, −t_y)`: into the fluid for hull panels ordered keel → waterline.
    pub n: [f64; 2],
}

impl Panel {
    pub(crate) fn new(a: [f64; 2], b: [f64; 2]) -> Panel {
        let dy = b[0] - a[0];
        let dz = b[1] - a[1];
        let len = dy.hypot(dz);
        let t = [dy / len, dz / len];
        Panel {
            a,
            b,
            mid: [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
            len,
            t,
            n: [t[1], -t[0]],
        }
    }
}

#[inline]
fn mirror(p: [f64; 2]) -> [f64; 2] {
    [-p[0], p[1]]
}
#[inline]
fn image(p: [f64; 2]) -> [f64; 2] {
    [p[0], -p[1]]
}

/// `∫_a^b ln|P − Q| ds_Q` and its gradient with respect to P. `self_term` forces the fluid-side
/// limit (θ = π) for P at the segment's own midpoint.
#[cfg(test)]
#[inline]
pub(crate) fn seg_log(p: [f64; 2], a: [f64; 2], b: [f64; 2], self_term: bool) -> (f64, [f64; 2]) {
    let dy = b[0] - a[0];
    let dz = b[1] - a[1];
    let len = dy.hypot(dz);
    seg_log_t(p, a, [dy / len, dz / len], len, self_term)
}

/// [`seg_log`] for the segment from `a` with unit tangent `t` and length `len` (precomputed).
#[inline]
pub(crate) fn seg_log_t(
    p: [f64; 2],
    a: [f64; 2],
    t: [f64; 2],
    len: f64,
    self_term: bool,
) -> (f64, [f64; 2]) {
    let (nu, h, ua, ub) = local_frame(p, a, t, len);
    let h = if self_term { 0.0 } else { h };
    let theta = if self_term {
        PI
    } else {
        (h * len).atan2(h * h + ua * ub)
    };
    let ln_r2 = [(ua * ua + h * h).ln(), (ub * ub + h * h).ln()];
    log_integral(t, len, (nu, h, ua, ub), ln_r2, theta)
}

/// The frame of P relative to the segment from `a` (unit tangent `t`, length `len`): the normal
/// `ν = (t_z, −t_y)`, P's distance `h` along it and the end abscissae `u_a`, `u_b` from P's foot.
#[inline]
fn local_frame(p: [f64; 2], a: [f64; 2], t: [f64; 2], len: f64) -> ([f64; 2], f64, f64, f64) {
    let nu = [t[1], -t[0]];
    let d = [p[0] - a[0], p[1] - a[1]];
    let xi = d[0] * t[0] + d[1] * t[1];
    (nu, d[0] * nu[0] + d[1] * nu[1], -xi, len - xi)
}

/// `∫ ln r ds` and its gradient from the `frame` ([`local_frame`]), `ln r²` at both ends (`−∞`
/// where P is the end) and the subtended angle `θ`.
#[inline]
fn log_integral(
    t: [f64; 2],
    len: f64,
    frame: ([f64; 2], f64, f64, f64),
    [ln_ra2, ln_rb2]: [f64; 2],
    theta: f64,
) -> (f64, [f64; 2]) {
    let (nu, h, ua, ub) = frame;
    let (fa, fb) = (ln_ra2.is_finite(), ln_rb2.is_finite());
    let ula = if fa { 0.5 * ua * ln_ra2 } else { 0.0 };
    let ulb = if fb { 0.5 * ub * ln_rb2 } else { 0.0 };
    let integral = ulb - ula - len + h * theta;
    let lr = if fa && fb {
        0.5 * (ln_ra2 - ln_rb2)
    } else {
        0.0
    };
    (
        integral,
        [t[0] * lr + nu[0] * theta, t[1] * lr + nu[1] * theta],
    )
}

/// `ln |P − Q|²` and the direction `atan2(z_P − z_Q, y_P − y_Q)` of one (field point, node)
/// pair: what [`seg_log_nodes`] and [`seg_atan_nodes`] take from each end of a segment, so that
/// adjacent segments share the logarithms and angles of their common node.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NodeLog {
    /// `ln |P − Q|²` (`−∞` for `P = Q`).
    ln_r2: f64,
    /// `atan2(z_P − z_Q, y_P − y_Q)` \[rad\].
    phi: f64,
}

impl NodeLog {
    #[inline]
    pub(crate) fn new(p: [f64; 2], q: [f64; 2]) -> NodeLog {
        let (dy, dz) = (p[0] - q[0], p[1] - q[1]);
        NodeLog::from_parts(dy, dz, atan2(dz, dy))
    }

    /// The values from the differences `dy`, `dz` and `phi` = [`atan2`]`(dz, dy)` (computed in
    /// a batch by [`atan2_many`]): the same bits as [`NodeLog::new`].
    #[inline]
    pub(crate) fn from_parts(dy: f64, dz: f64, phi: f64) -> NodeLog {
        NodeLog {
            ln_r2: (dy * dy + dz * dz).ln(),
            phi,
        }
    }

    /// The values for P and the image of Q from those for P and Q (`self`), for P on the free
    /// surface (`z_P = +0`) and `q_z` = Q's `z`: `P − image(Q) = (Δy, −Δz)`, so the same `ln r²`
    /// and the opposite angle (`atan2` is odd in its first argument), except for Q on the
    /// surface too, where both differences are `(Δy, +0)`. Equal to
    /// `NodeLog::new(p, imaged(q))`.
    #[inline]
    pub(crate) fn reflected(self, q_z: f64) -> NodeLog {
        if q_z == 0.0 {
            self
        } else {
            NodeLog {
                ln_r2: self.ln_r2,
                phi: -self.phi,
            }
        }
    }

    /// `ln w` of `(p, q)` from this pair's values for P and the IMAGE of Q
    /// (`NodeLog::new(p, imaged(q))`, which the mesh computes anyway): with
    /// `w = v + i|yy|`, `v = z_P + z_Q ≤ 0`, `yy = y_P − y_Q`, `ln|w| = ln r²/2` and
    /// `arg w = π/2 − φ` (`yy ≥ 0`) or `3π/2 + φ` (`yy < 0`), `φ = atan2(v, yy)`: no logarithm
    /// or arctangent of its own (equal to `node_log` to rounding, ~4e-16 in `arg w`).
    #[inline]
    pub(crate) fn wave_log(&self, p: [f64; 2], q: [f64; 2]) -> C64 {
        if !self.ln_r2.is_finite() {
            return C64::new(0.0, 0.0); // w = 0
        }
        let (v, yy) = (p[1] + q[1], p[0] - q[0]);
        let arg = if yy >= 0.0 {
            0.5 * PI - self.phi
        } else if v < 0.0 {
            1.5 * PI + self.phi
        } else {
            0.5 * PI // v = 0: w = i|yy|
        };
        C64::new(0.5 * self.ln_r2, arg)
    }
}

/// Coefficients of Cephes' `atan`, `atan u = u + u·z·P(z)/Q(z)`, `z = u²`, `|u| ≤ 0.66`
/// (relative error ≤ 2e-16 there): `P` highest power first, `Q` monic, highest power first.
#[allow(clippy::excessive_precision)]
const ATAN_P: [f64; 5] = [
    -8.750_608_600_031_904_122_785e-1,
    -1.615_753_718_733_365_076_637e1,
    -7.500_855_792_314_704_667_340e1,
    -1.228_866_684_490_136_173_410e2,
    -6.485_021_904_942_025_371_773e1,
];
#[allow(clippy::excessive_precision)]
const ATAN_Q: [f64; 5] = [
    2.485_846_490_142_306_297_962e1,
    1.650_270_098_316_988_542_046e2,
    4.328_810_604_912_902_668_951e2,
    4.853_903_996_359_136_964_868e2,
    1.945_506_571_482_613_964_425e2,
];
/// `π/2 − fl(π/2)`: the part of π/2 a double does not hold (`π − fl(π)` is twice it).
const PIO2_LO: f64 = 6.123_233_995_736_766e-17;

/// `atan2(y, x)` (the angle of `(x, y)`, in `[−π, π]`, with the signs of zeros of the IEEE
/// function: `±0` for `x ≥ +0`, `±π` for `x ≤ −0`, the sign of `y`) to within 2 ulp of the
/// libm value (`atan2_matches_libm`). Branch free, so that a loop over many points
/// ([`atan2_many`]) runs in vector registers; the same operations whatever the vector width
/// (no fused multiply-add), so the same bits as this scalar call. For finite arguments.
#[inline(always)]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    // t = min/max ∈ [0, 1] (0 for x = y = 0).
    let t = if den > 0.0 { num / den } else { 0.0 };
    // atan t = π/4 + atan((t − 1)/(t + 1)) above 0.66 (Cephes' reduction).
    let big = t > 0.66;
    let u = if big { (t - 1.0) / (t + 1.0) } else { t };
    let z = u * u;
    let [p0, p1, p2, p3, p4] = ATAN_P;
    let [q0, q1, q2, q3, q4] = ATAN_Q;
    let pz = (((p0 * z + p1) * z + p2) * z + p3) * z + p4;
    let qz = ((((z + q0) * z + q1) * z + q2) * z + q3) * z + q4;
    let r = u * (z * pz / qz) + u;
    let a = if big {
        std::f64::consts::FRAC_PI_4 + (r + 0.5 * PIO2_LO)
    } else {
        r
    };
    let a = if swap {
        std::f64::consts::FRAC_PI_2 + (PIO2_LO - a)
    } else {
        a
    };
    let a = if x.is_sign_negative() {
        PI + (2.0 * PIO2_LO - a)
    } else {
        a
    };
    a.copysign(y)
}

/// [`atan2`]`(y[i], x[i])` into `out[i]` (equal lengths): with 256-bit vectors where the
/// processor has them (the same bits either way).
pub(crate) fn atan2_many(y: &[f64], x: &[f64], out: &mut [f64]) {
    fn run(y: &[f64], x: &[f64], out: &mut [f64]) {
        for ((o, &y), &x) in out.iter_mut().zip(y).zip(x) {
            *o = atan2(y, x);
        }
    }
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        fn run_avx2(y: &[f64], x: &[f64], out: &mut [f64]) {
            run(y, x, out)
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the feature was detected at run time.
            unsafe { run_avx2(y, x, out) };
            return;
        }
    }
    run(y, x, out)
}

/// A straight segment as (start, unit tangent, length) [m, –, m].
pub(crate) type Segment = ([f64; 2], [f64; 2], f64);

/// [`seg_log_t`] (not for the self term) from the node values `na`, `nb` of the segment's ends:
/// `ln r²` at both ends, and the subtended angle as the difference of the two directions
/// (wrapped to `(−π, π]`; it equals `atan2(h ℓ, h² + u_a u_b)` to rounding).
#[inline]
pub(crate) fn seg_log_nodes(
    p: [f64; 2],
    (a, t, len): Segment,
    [na, nb]: [&NodeLog; 2],
) -> (f64, [f64; 2]) {
    let frame = local_frame(p, a, t, len);
    let mut theta = na.phi - nb.phi;
    if theta > PI {
        theta -= 2.0 * PI;
    } else if theta <= -PI {
        theta += 2.0 * PI;
    }
    log_integral(t, len, frame, [na.ln_r2, nb.ln_r2], theta)
}

/// [`seg_atan_t`] from the node values of the IMAGE segment's ends (`z → −z`; `|w|` is the
/// distance from P to the image node and `arg w` its direction turned by π/2). For field points
/// below the free surface (hull rows), where `Re w ≥ 0`.
#[inline]
pub(crate) fn seg_atan_nodes(p: [f64; 2], t: [f64; 2], ends: [([f64; 2], &NodeLog); 2]) -> f64 {
    let [(a, ia), (b, ib)] = ends;
    let c = C64::new(-t[1], -t[0]);
    let f = |q: [f64; 2], n: &NodeLog| -> C64 {
        if !n.ln_r2.is_finite() {
            return C64::new(0.0, 0.0);
        }
        let w = C64::new(-(p[1] + q[1]), p[0] - q[0]);
        let mut arg = n.phi + 0.5 * PI;
        if arg > PI {
            arg -= 2.0 * PI;
        }
        w * C64::new(0.5 * n.ln_r2 - 1.0, arg)
    };
    ((f(b, ib) - f(a, ia)) / c).im
}

/// `∫_a^b atan2(y − η, −(z + ζ)) ds_Q` in closed form, as `Im ∫ Log w ds` with
/// `w = −(z + ζ) + i(y − η)` (Re w ≥ 0 for z, ζ ≤ 0, so the principal log is continuous).
#[inline]
#[cfg(test)]
pub(crate) fn seg_atan(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let dy = b[0] - a[0];
    let dz = b[1] - a[1];
    let len = dy.hypot(dz);
    seg_atan_t(p, a, b, [dy / len, dz / len])
}

/// [`seg_atan`] with the segment's unit tangent `t` (a → b) precomputed.
#[cfg(test)]
#[inline]
pub(crate) fn seg_atan_t(p: [f64; 2], a: [f64; 2], b: [f64; 2], t: [f64; 2]) -> f64 {
    let c = C64::new(-t[1], -t[0]);
    let wa = C64::new(-(p[1] + a[1]), p[0] - a[0]);
    let wb = C64::new(-(p[1] + b[1]), p[0] - b[0]);
    let f = |w: C64| -> C64 {
        if w.norm_sqr() < 1e-300 {
            C64::new(0.0, 0.0)
        } else {
            w * (w.ln() - 1.0)
        }
    };
    ((f(wb) - f(wa)) / c).im
}

/// Gauss–Legendre nodes/weights on [−1, 1].
#[allow(clippy::excessive_precision)]
const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (-0.525_532_409_916_329_0, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362_0),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362_0),
    (0.525_532_409_916_329_0, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// `e^{K(z + iy)}` of a point `[y, z]` [m] (`z ≤ 0`, so no overflow) at wavenumber `k` [1/m]:
/// the per-point factor of the wave part's `e^Z` ([`pair_exp`]).
#[inline]
pub(crate) fn exp_factor(k: f64, p: [f64; 2]) -> C64 {
    let (re, im) = (k * p[1], k * p[0]);
    // The rounding errors of the two products (exact by fused multiply-add) as a first-order
    // correction, `e^δ = 1 + δ` to ~δ² ≈ 1e-26: the phase `K·y` reaches a few thousand radians
    // at high K, where its rounding alone would cost ~1e-13 of e^Z.
    let (d_re, d_im) = (k.mul_add(p[1], -re), k.mul_add(p[0], -im));
    C64::new(re, im).exp() * C64::new(1.0 + d_re, d_im)
}

/// `e^Z` for `Z = K(z_P + z_Q + i|y_P − y_Q|)` from the factors `ep`, `eq` of P and Q
/// ([`exp_factor`]) and `yy = y_P − y_Q`: `e^{K z_P} e^{K z_Q} e^{±iK(y_P − y_Q)}`, the sign
/// making the phase `K|y_P − y_Q|`. (A mirrored point `[−y, z]` has the factor `conj(e)`.) Equal
/// to `Z.exp()` up to rounding; where a factor underflows to 0, so does the product.
#[inline]
pub(crate) fn pair_exp(ep: C64, eq: C64, yy: f64) -> C64 {
    if yy >= 0.0 {
        ep * eq.conj()
    } else {
        ep.conj() * eq
    }
}

/// `a + b` as an unevaluated sum `(s, e)`, exactly (Knuth's two-sum).
#[cfg(test)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `k·(s + e)` as `(hi, lo)` to ~1e-32 relative.
#[cfg(test)]
fn scaled(k: f64, (s, e): (f64, f64)) -> (f64, f64) {
    let hi = k * s;
    (hi, k.mul_add(s, -hi) + k * e)
}

/// `e^Z`, `Z = K(z_P + z_Q + i|y_P − y_Q|)`, with the argument carried to ~1e-32 (double
/// double) and only the final `exp`/`sincos` rounded: the reference for both ways of
/// forming `e^Z` in the assembly.
#[cfg(test)]
pub(crate) fn accurate_exp(k: f64, p: [f64; 2], q: [f64; 2]) -> C64 {
    let (vh, vl) = scaled(k, two_sum(p[1], q[1]));
    let (d, e) = two_sum(p[0], -q[0]);
    let (xh, xl) = scaled(k, if d < 0.0 { (-d, -e) } else { (d, e) });
    C64::new(vh, xh).exp() * C64::new(1.0 + vl, xl)
}

/// Wave-part integrand at field point P for source point Q: returns `(H, R_y)`.
#[inline]
fn wave_point(k: f64, ln_k: f64, p: [f64; 2], q: [f64; 2], want_ry: bool) -> (C64, C64) {
    wave_point_ln(k, ln_k, p, q, want_ry, None, None)
}

/// [`wave_point`] with `ln_w` = `ln w` of `(p, q)` when known (`ln Z = ln K + ln w`, so the
/// series branch needs no logarithm) and `ez = e^Z` when known (the assembly forms it by
/// [`pair_exp`]: one complex product instead of `exp` and `sincos`).
#[inline]
fn wave_point_ln(
    k: f64,
    ln_k: f64,
    p: [f64; 2],
    q: [f64; 2],
    want_ry: bool,
    ln_w: Option<C64>,
    ez: Option<C64>,
) -> (C64, C64) {
    let v = p[1] + q[1];
    let yy = p[0] - q[0];
    let x = yy.abs();
    let kv = k * v;
    let kx = k * x;
    // e^Z = e^{KV}(cos KX + i sin KX)
    let z = upper(C64::new(kv, kx));
    let ez = ez.unwrap_or_else(|| z.exp());
    let g = g_given_exp(z, ez, || match ln_w {
        _ if z.norm_sqr() == 0.0 => C64::new(0.0, 0.0),
        Some(lw) => C64::new(lw.re + ln_k, lw.im),
        None => z.ln(),
    });
    let (ecs, esn) = (ez.re, ez.im);
    let h = C64::new(-2.0 * (g.re - ln_k - PI * esn), 2.0 * PI * ecs);
    if !want_ry {
        return (h, C64::new(0.0, 0.0));
    }
    let sgn = if yy >= 0.0 { 1.0 } else { -1.0 };
    let ry = C64::new(
        sgn * 2.0 * k * (g.im + PI * (ecs - 1.0)),
        -sgn * 2.0 * PI * k * esn,
    );
    (h, ry)
}

/// Quadrature effort level (the default, or a high-accuracy reference used in tests).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Quadrature {
    /// Production: the wave part in closed form ([`PairGeometry::closed`]), one point on far pairs of
    /// short panels ([`point_value`]).
    Standard,
    /// Graded 8-point Gauss everywhere ([`seg_wave_reference`]; for verification).
    Reference,
}

#[allow(clippy::too_many_arguments)]
#[inline]
fn add_rule(
    rule: &[(f64, f64)],
    s0: f64,
    s1: f64,
    k: f64,
    ln_k: f64,
    p: [f64; 2],
    qa: [f64; 2],
    t: [f64; 2],
    want_ry: bool,
    acc: &mut (C64, C64),
) {
    let half = 0.5 * (s1 - s0);
    let mid = 0.5 * (s1 + s0);
    for &(x, w) in rule {
        let s = mid + half * x;
        let q = [qa[0] + t[0] * s, qa[1] + t[1] * s];
        let (h, ry) = wave_point(k, ln_k, p, q, want_ry);
        acc.0 += h * (w * half);
        acc.1 += ry * (w * half);
    }
}

/// Frequency-independent geometry of one (field point, source segment) pair of the wave-part
/// quadrature: the segment (start, unit tangent, length) and where P's free-surface image lies
/// relative to it. Computed once per mesh.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairGeometry {
    /// Segment start [m].
    a: [f64; 2],
    /// Unit tangent.
    t: [f64; 2],
    /// Length [m].
    len: f64,
    /// Arc position of the foot of P's image on the segment [m].
    sfoot: f64,
    /// Distance from P's image to the segment [m].
    r1min: f64,
    /// Shallowest `z_P + ζ` of the pair [m] (the wave part carries `e^{K V}`).
    vmax: f64,
    /// Segment midpoint `(a + b)/2` [m], formed as [`Panel::mid`] is: the one-point rule's
    /// source point of segment j is bit for bit row j's collocation point (or its mirror
    /// image), which makes the rule's integrand symmetric in the two ([`point_value`]).
    mid: [f64; 2],
}

/// The per-pair part of a [`PairGeometry`] (what depends on both the field point and the
/// segment), stored per mesh: the segment's own data (start, tangent, length) are the panel's, so
/// a mesh keeps 32 bytes per (point, segment) pair instead of the full geometry's 128.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairFoot {
    sfoot: f64,
    r1min: f64,
}

impl PairGeometry {
    /// The per-pair part, to be stored ([`PairGeometry::from_foot`] rebuilds the geometry).
    #[inline]
    pub(crate) fn foot(&self) -> PairFoot {
        PairFoot {
            sfoot: self.sfoot,
            r1min: self.r1min,
        }
    }

    /// The geometry of field point `p` and the segment `[a, b]` (unit tangent `t`, length `len`)
    /// from its stored per-pair part `foot` (of [`PairGeometry::with_tangent`] with the same
    /// arguments: identical values).
    #[inline]
    pub(crate) fn from_foot(
        p: [f64; 2],
        [a, b]: [[f64; 2]; 2],
        (t, len): ([f64; 2], f64),
        foot: PairFoot,
    ) -> PairGeometry {
        PairGeometry {
            a,
            t,
            len,
            sfoot: foot.sfoot,
            r1min: foot.r1min,
            vmax: p[1] + a[1].max(b[1]),
            mid: [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
        }
    }

    /// Geometry of field point `p` and segment `a → b`.
    #[cfg(test)]
    pub(crate) fn new(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> PairGeometry {
        let dy = b[0] - a[0];
        let dz = b[1] - a[1];
        let len = dy.hypot(dz);
        PairGeometry::with_tangent(p, a, b, [dy / len, dz / len], len)
    }

    /// Whether P's image is at least 8 segment lengths away, the frequency-independent condition
    /// of the one-point rule ([`point_value`]).
    #[inline]
    pub(crate) fn far(&self) -> bool {
        self.r1min >= 8.0 * self.len
    }

    /// Whether the one-point rule ([`point_value`]) applies at wavenumber `k` [1/m]: P's
    /// image [`far`](PairGeometry::far) and `K·ℓ ≤ 0.1`, or the wave part dead (`e^{KV} < e^{−30}`).
    #[inline]
    pub(crate) fn point_rule(&self, k: f64) -> bool {
        let kl = if k * self.vmax > -30.0 {
            k * self.len
        } else {
            0.0
        };
        kl <= 0.1 && self.far()
    }

    /// The segment's midpoint (the point of the one-point rule, [`point_value`]) [m]:
    /// `(a + b)/2`, the segment's [`Panel::mid`] (or its mirror image) to the bit.
    #[inline]
    pub(crate) fn midpoint(&self) -> [f64; 2] {
        self.mid
    }

    /// Segment length [m].
    #[inline]
    pub(crate) fn len(&self) -> f64 {
        self.len
    }

    /// [`PairGeometry::new`] with the segment's unit tangent `t` and length `len` precomputed.
    #[inline]
    pub(crate) fn with_tangent(
        p: [f64; 2],
        a: [f64; 2],
        b: [f64; 2],
        t: [f64; 2],
        len: f64,
    ) -> PairGeometry {
        // Distance from P's free-surface image to the segment = from P to the image segment.
        let pi = image(p);
        let d = [pi[0] - a[0], pi[1] - a[1]];
        let sfoot = (d[0] * t[0] + d[1] * t[1]).clamp(0.0, len);
        let foot = [a[0] + t[0] * sfoot, a[1] + t[1] * sfoot];
        PairGeometry {
            a,
            t,
            len,
            sfoot,
            // √(Δy² + Δz²) rather than `hypot` (several times dearer, and computed for every
            // pair of every mesh): no overflow for hull coordinates, within an ulp of it, and
            // used only for the one-point rule's threshold.
            r1min: {
                let (dy, dz) = (pi[0] - foot[0], pi[1] - foot[1]);
                (dy * dy + dz * dz).sqrt()
            },
            vmax: p[1] + a[1].max(b[1]),
            mid: [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
        }
    }
}

/// `(∫_S H ds, ∫_S R_y ds)` for field point `p` over the segment of `geo` by the reference rule:
/// 8-point Gauss on sub-intervals graded towards the foot of P's image on both sides. Slow; for
/// verifying the production integrals.
pub(crate) fn seg_wave_reference(
    k: f64,
    ln_k: f64,
    p: [f64; 2],
    geo: &PairGeometry,
    want_ry: bool,
) -> (C64, C64) {
    let PairGeometry {
        a, t, len, sfoot, ..
    } = *geo;
    let mut acc = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
    for (lo, hi) in [(sfoot, 0.0), (sfoot, len)] {
        let span = hi - lo;
        if span.abs() < 1e-15 * len {
            continue;
        }
        for w in [0.0, 0.0625, 0.1875, 0.4375, 1.0].windows(2) {
            let s0 = lo + span * w[0];
            let s1 = lo + span * w[1];
            add_rule(
                &GL8,
                s0.min(s1),
                s0.max(s1),
                k,
                ln_k,
                p,
                a,
                t,
                want_ry,
                &mut acc,
            );
        }
    }
    acc
}

/// The one-point (midpoint) rule's integrand `(H, R_y)` for field point `p` and source point
/// `q`, a segment's [`PairGeometry::midpoint`]; the rule's integrals over the segment are these
/// times its length. It applies where [`PairGeometry::point_rule`] holds: P's image at least 8
/// panel lengths away and `K·ℓ ≤ 0.1` (or the wave part dead, `e^{KV} < e^{−30}`), where it errs
/// by ~(Kℓ)²/24 and (ℓ/r1)²/24 (≤ 7e-4 of the pair's own, small, contribution); elsewhere
/// [`PairGeometry::closed`]. `ln_w` = `ln w` of `(p, q)` when precomputed, `ez` = `e^Z` when
/// known.
///
/// Symmetric when `p` and `q` are collocation points (or `q` the mirror image of one): with the
/// two exchanged (mirror images exchanged as mirror images), `Z`, `ln w` and the separable `e^Z`
/// ([`pair_exp`]) are the same bits, so is `H`, and `R_y` changes sign with `y_P − y_Q` (where
/// `y_P ≠ y_Q`; for `y_P = y_Q` the two separable `e^Z` are conjugates to rounding, not equal).
/// The assembly evaluates each such pair once.
#[inline]
pub(crate) fn point_value(
    k: f64,
    ln_k: f64,
    p: [f64; 2],
    q: [f64; 2],
    ln_w: Option<C64>,
    ez: Option<C64>,
) -> (C64, C64) {
    wave_point_ln(k, ln_k, p, q, true, ln_w, ez)
}

/// The antiderivative of the wave part at one node Q for field point P, with
/// `Z = K(z_P + z_Q + i|y_P − y_Q|)`: `G(Z) = g(Z) + Z ln Z − Z` (so `dG/dZ = g`, since
/// `g′ = e^Z E1 = g − ln Z`), `e^Z`, and `y_P − y_Q` (the side of P). Along a straight segment `Z`
/// is linear in arc length on each side of `y_Q = y_P`, so `∫ g ds` and `∫ e^Z ds` are differences
/// of these values: the wave part is integrated exactly, and adjacent segments share their nodes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NodeValue {
    g: C64,
    e: C64,
    yy: f64,
}

impl NodeValue {
    /// Values for field point `p` and node `q` at wavenumber `k`.
    #[cfg(test)]
    #[inline]
    pub(crate) fn new(k: f64, p: [f64; 2], q: [f64; 2]) -> NodeValue {
        let yy = p[0] - q[0];
        node_value_at(k, p[1] + q[1], yy, None, None)
    }

    /// [`NodeValue::new`] with `ln_z = ln Z` given (the assembly adds `ln K` to the
    /// precomputed, frequency-independent `ln w` = `ln w` of `(p, q)`), and `ez = e^Z` if
    /// known (the assembly forms it by [`pair_exp`]; computed here otherwise).
    #[inline]
    pub(crate) fn with_log(k: f64, p: [f64; 2], q: [f64; 2], ln_z: C64, ez: Option<C64>) -> Self {
        let yy = p[0] - q[0];
        node_value_at(k, p[1] + q[1], yy, Some(ln_z), ez)
    }
}

/// `ln w` from `w = re + i·im` and `arg` = [`atan2`]`(im, re)` (a batch computes the arguments,
/// [`atan2_many`]): `ln|w|²/2 + i·arg`, `0` for `w = 0`; within a few ulp of [`node_log`]
/// (`node_log_from_parts_matches_node_log`).
#[inline]
pub(crate) fn log_from_parts(re: f64, im: f64, arg: f64) -> C64 {
    let r2 = re * re + im * im;
    if r2 > 0.0 {
        C64::new(0.5 * r2.ln(), arg)
    } else {
        C64::new(0.0, 0.0)
    }
}

/// `ln w`, `w = z_P + z_Q + i|y_P − y_Q|` (upper side of the cut; `0` for `w = 0`): the part of
/// `ln Z` that does not depend on the frequency (`Z = K w`); the reference for the mesh's
/// ([`NodeLog::wave_log`], [`log_from_parts`]).
#[cfg(test)]
#[inline]
pub(crate) fn node_log(p: [f64; 2], q: [f64; 2]) -> C64 {
    let w = C64::new(p[1] + q[1], (p[0] - q[0]).abs());
    if w.norm_sqr() > 0.0 {
        upper(w).ln()
    } else {
        C64::new(0.0, 0.0)
    }
}

/// Node value at `Z = K(v + i|yy|)`; `ln_z` = `ln Z` and `ez` = `e^Z` when known (computed
/// here otherwise). `ln Z` enters twice (`g` and `Z ln Z`) and is evaluated at most once.
/// Always inlined (with the Taylor and series polynomials), so that the assembly's loop over a
/// row's nodes has no calls and the processor overlaps successive evaluations (5% of a
/// finite-frequency solve).
#[inline(always)]
fn node_value_at(k: f64, v: f64, yy: f64, ln_z: Option<C64>, ez: Option<C64>) -> NodeValue {
    let z = C64::new(k * v, k * yy.abs());
    let e = ez.unwrap_or_else(|| upper(z).exp());
    if z.norm_sqr() == 0.0 {
        let g = g_precise_given_exp(z, e, || C64::new(0.0, 0.0));
        return NodeValue { g, e, yy };
    }
    let lz = ln_z.unwrap_or_else(|| upper(z).ln());
    let g = g_precise_given_exp(upper(z), e, || lz);
    NodeValue {
        g: g + (z * lz - z),
        e,
        yy,
    }
}

impl PairGeometry {
    /// `(∫_S H ds, ∫_S R_y ds)` over this pair's segment in closed form, node values `na` at its
    /// start and `nb` at its end: on a piece of constant side `σ = sign(y_P − y_Q)`,
    /// `dZ/ds = K(t_z − iσ t_y)`, `∫ g ds = ΔG/Z′`, `∫ e^Z ds = Δe^Z/Z′`; the segment is split where
    /// it crosses `y_Q = y_P`. Exact up to rounding (relative ~1e-12 for `K·ℓ ≥ 1e-3`), including
    /// the near and self pairs where P's image touches the segment.
    #[inline]
    pub(crate) fn closed(
        &self,
        k: f64,
        ln_k: f64,
        p: [f64; 2],
        na: &NodeValue,
        nb: &NodeValue,
        want_ry: bool,
    ) -> (C64, C64) {
        let (a, t, len) = (self.a, self.t, self.len);
        let inv_k = 1.0 / k;
        let mut acc = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
        let mut piece = |n0: &NodeValue, n1: &NodeValue, l: f64| {
            if l <= 0.0 {
                return;
            }
            let sigma = if n0.yy + n1.yy >= 0.0 { 1.0 } else { -1.0 };
            // 1/Z′ = 1/(K(t_z − iσ t_y)) = (t_z + iσ t_y)/K, the tangent being a unit vector.
            let inv = C64::new(t[1] * inv_k, sigma * t[0] * inv_k);
            let ig = (n1.g - n0.g) * inv;
            let ie = (n1.e - n0.e) * inv;
            acc.0 += C64::new(-2.0 * (ig.re - ln_k * l - PI * ie.im), 2.0 * PI * ie.re);
            if want_ry {
                acc.1 += C64::new(
                    sigma * 2.0 * k * (ig.im + PI * (ie.re - l)),
                    -sigma * 2.0 * PI * k * ie.im,
                );
            }
        };
        if na.yy * nb.yy < 0.0 && t[0] != 0.0 {
            // y_P − y_Q(s) = na.yy − t_y s vanishes at s*.
            let s = (na.yy / t[0]).clamp(0.0, len);
            // On the cut Z = K·v is real: e^Z = e^{Kv} (what `Z.exp()` gives, without sincos).
            let v = p[1] + a[1] + t[1] * s;
            let mid = node_value_at(k, v, 0.0, None, Some(C64::new((k * v).exp(), 0.0)));
            piece(na, &mid, s);
            piece(&mid, nb, len - s);
        } else {
            piece(na, nb, len);
        }
        acc
    }
}

/// Mirror helpers for the assembly.
#[inline]
pub(crate) fn mirrored(a: [f64; 2]) -> [f64; 2] {
    mirror(a)
}
#[inline]
pub(crate) fn imaged(a: [f64; 2]) -> [f64; 2] {
    image(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles of the same sign (or
    /// zeros): the difference of their bit patterns.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        a.to_bits().abs_diff(b.to_bits())
    }

    #[test]
    fn atan2_matches_libm() {
        // Points on a grid of angles and radii over all four quadrants, near the axes, the
        // diagonals and the reduction threshold (t = 0.66), pseudo-random ones, and the signed
        // zeros and axes whose IEEE results (±0, ±π/2, ±π) the mesh's angle wrapping relies on.
        let mut pts = Vec::new();
        for i in 0..=2000 {
            let th = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * i as f64 / 2000.0;
            for r in [1e-9, 3e-3, 0.7, 1.0, 45.0, 3e7] {
                pts.push((r * th.sin(), r * th.cos()));
            }
        }
        for t in [
            0.66,
            0.66 * (1.0 + 1e-15),
            0.66 * (1.0 - 1e-15),
            1.0,
            1e-17,
            1e-300,
        ] {
            for (sy, sx) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                pts.push((sy * t, sx * 1.0));
                pts.push((sy * 1.0, sx * t));
            }
        }
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            let v = ((state >> 3) % 1_000_003) as f64 / 1_000_003.0;
            pts.push((60.0 * (u - 0.5), 60.0 * (v - 0.5)));
        }
        for y in [0.0, -0.0, 1.0, -1.0] {
            for x in [0.0, -0.0, 2.0, -2.0] {
                pts.push((y, x));
            }
        }
        let mut worst = 0;
        for &(y, x) in &pts {
            let (a, b) = (atan2(y, x), y.atan2(x));
            if b == 0.0 || b.abs() == PI {
                // Signed zeros and ±π exactly, as IEEE atan2.
                assert_eq!(a.to_bits(), b.to_bits(), "atan2({y:e}, {x:e})");
            }
            worst = worst.max(ulps(a, b));
        }
        println!("atan2 vs libm over {} points: worst {worst} ulp", pts.len());
        // Cephes' rational approximation is within ~1 ulp; the reductions (π/4 + …, π/2 − …,
        // π − …) add one rounding each.
        assert!(worst <= 2, "worst {worst} ulp");
        // The batch (vector) form gives the scalar function's bits.
        let (ys, xs): (Vec<f64>, Vec<f64>) = pts.iter().copied().unzip();
        let mut out = vec![0.0; pts.len()];
        atan2_many(&ys, &xs, &mut out);
        for ((&y, &x), o) in ys.iter().zip(&xs).zip(&out) {
            assert_eq!(o.to_bits(), atan2(y, x).to_bits(), "atan2({y:e}, {x:e})");
        }
    }

    #[test]
    fn node_log_from_parts_matches_node_log() {
        // The one-point rule's `ln w` as the mesh forms it (`ln|w|²/2`, the batch `atan2`)
        // against the complex logarithm, over points below, on and level with each other.
        let mut worst = 0.0f64;
        for i in 0..60 {
            for j in 0..60 {
                let p = [0.4 * i as f64, -0.2 * (i % 7) as f64];
                let q = [0.37 * j as f64 - 5.0, -0.15 * (j % 11) as f64];
                let (re, im) = (p[1] + q[1], (p[0] - q[0]).abs());
                let a = log_from_parts(re, im, atan2(im, re));
                let b = node_log(p, q);
                worst = worst.max((a - b).norm());
            }
        }
        println!("ln w from parts vs node_log: worst {worst:.1e}");
        // ln|w| within ~1 ulp of a few units, arg w ∈ [π/2, π] within 2 ulp of π.
        assert!(worst < 2e-15, "worst {worst:.1e}");
    }

    #[test]
    fn reflected_node_log_is_the_image_node_log() {
        // P on the free surface (lid midpoints), Q below it, on it, on the centreline, mirrored,
        // left and right of P: the reflection must give the image values to the bit.
        for p in [[0.3, 0.0], [0.0, 0.0], [1.7, 0.0]] {
            for q in [
                [0.3, -0.5],
                [0.6, 0.0],
                [0.0, -2.0],
                [-0.6, 0.0],
                [2.0, -1e-17],
                [0.3, 0.0],
            ] {
                let (a, b) = (
                    NodeLog::new(p, q).reflected(q[1]),
                    NodeLog::new(p, imaged(q)),
                );
                assert_eq!(a.ln_r2.to_bits(), b.ln_r2.to_bits(), "p={p:?} q={q:?}");
                assert_eq!(a.phi.to_bits(), b.phi.to_bits(), "p={p:?} q={q:?}");
            }
        }
    }

    #[test]
    fn wave_log_from_image_node_matches_node_log() {
        // Field points below and on the free surface, nodes on the hull, the lid and the
        // centreline, level with and directly above/below each other (yy = 0, v = 0), mirrored.
        let pts = [
            [0.0, -1.0],
            [0.3, -0.5],
            [0.6, -0.2],
            [0.6, 0.0],
            [0.45, 0.0],
            [0.0, 0.0],
            [1.2, -0.01],
            [1e-9, -3.0],
        ];
        for p in pts {
            for x in pts {
                for q in [x, mirrored(x)] {
                    let a = NodeLog::new(p, imaged(q)).wave_log(p, q);
                    let b = node_log(p, q);
                    // ln|w| and arg w ∈ [π/2, π] to a few ulp of π.
                    assert!((a - b).norm() < 2e-15, "p={p:?} q={q:?}: {a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn separable_exp_is_as_accurate_as_per_pair_exp() {
        // Points and nodes of a deep, wide half section and its lid (y up to 24 m, z to −11 m),
        // mirrored nodes too, at K from 1e-4 to 300 (phases K·y to 7200 rad): the separable
        // product must stay within a few ulp of the accurate value (it is the more accurate of
        // the two; the per-pair exp rounds K(z_P + z_Q) and K|y_P − y_Q|).
        let mut pts = Vec::new();
        for i in 0..=40 {
            let u = i as f64 / 40.0;
            pts.push([24.0 * u.sqrt(), -11.0 * (1.0 - u * u)]);
            pts.push([24.0 * u, 0.0]);
        }
        pts.push([24.0 - 1e-9, -1e-10]);
        let (mut worst_sep, mut worst_pair) = (0.0f64, 0.0f64);
        for k in [1e-4, 0.03, 0.7, 5.0, 40.0, 300.0] {
            let f: Vec<C64> = pts.iter().map(|&p| exp_factor(k, p)).collect();
            for (i, &p) in pts.iter().enumerate() {
                for (j, &q) in pts.iter().enumerate() {
                    for (qq, eq) in [(q, f[j]), (mirrored(q), f[j].conj())] {
                        let exact = accurate_exp(k, p, qq);
                        if exact.norm() < 1e-290 {
                            continue;
                        }
                        let yy = p[0] - qq[0];
                        let sep = pair_exp(f[i], eq, yy);
                        let pair = upper(C64::new(k * (p[1] + qq[1]), k * yy.abs())).exp();
                        worst_sep = worst_sep.max((sep - exact).norm() / exact.norm());
                        worst_pair = worst_pair.max((pair - exact).norm() / exact.norm());
                    }
                }
            }
        }
        println!("e^Z vs accurate: separable {worst_sep:.1e}, per pair {worst_pair:.1e}");
        // 8 ulp: two exp/sincos evaluations (≤ 1 ulp each per component), the correction and
        // the complex product.
        assert!(worst_sep < 8.0 * f64::EPSILON, "separable {worst_sep:.1e}");
        assert!(worst_sep <= worst_pair);
    }

    fn pot(k: f64, p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> C64 {
        let (l0, _) = seg_log(p, a, b, false);
        let (l1, _) = seg_log(p, image(a), image(b), false);
        let (h, _) = seg_wave_reference(k, k.ln(), p, &PairGeometry::new(p, a, b), false);
        C64::new(l0 + l1, 0.0) + h
    }
    fn grad(k: f64, p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> [C64; 2] {
        let (_, g0) = seg_log(p, a, b, false);
        let (l1, g1) = seg_log(p, image(a), image(b), false);
        let (h, ry) = seg_wave_reference(k, k.ln(), p, &PairGeometry::new(p, a, b), true);
        let at = seg_atan(p, a, b);
        [
            C64::new(g0[0] + g1[0] + 2.0 * k * at, 0.0) + ry,
            C64::new(g0[1] + g1[1] + 2.0 * k * l1, 0.0) + h * k,
        ]
    }

    #[test]
    fn closed_form_matches_reference_quadrature() {
        // Far, near, crossing (y_Q = y_P inside), self (P the midpoint), lid-lid (P's image on the
        // segment) and deep pairs, low to high K. The reference is graded 8-point Gauss on 8
        // sub-intervals of 32 pieces (~1e-9 on these smooth-but-for-log integrands); 1e-7 leaves room for it.
        let cases = [
            ([0.3, -0.5], [0.6, -0.2], [1.0, -0.7]),
            ([0.3, -0.5], [0.6, -0.2], [0.45, -0.35]),
            ([0.3, -0.5], [0.6, -0.2], [0.5, -0.9]),
            ([0.3, -0.5], [0.6, -0.2], [-0.5, -1.5]),
            ([0.3, -0.5], [0.3, -0.1], [0.3, -0.3]),
            ([0.3, 0.0], [0.6, 0.0], [0.45, 0.0]),
            ([0.3, 0.0], [0.6, 0.0], [0.7, 0.0]),
            ([0.3, 0.0], [0.6, 0.0], [0.62, -0.01]),
            ([0.0, -2.0], [0.5, -2.0], [0.25, -2.0]),
        ];
        for k in [1e-3, 0.05, 0.8, 4.0, 20.0, 90.0] {
            let ln_k = f64::ln(k);
            for (a, b, p) in cases {
                let geo = PairGeometry::new(p, a, b);
                // Reference on 32 pieces, so that each piece has K·ℓ < 1 even at K = 90.
                let (mut hr, mut rr) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
                let at = |u: f64| [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u];
                for q in 0..32 {
                    let g = PairGeometry::new(p, at(q as f64 / 32.0), at((q + 1) as f64 / 32.0));
                    let (h, r) = seg_wave_reference(k, ln_k, p, &g, true);
                    hr += h;
                    rr += r;
                }
                let (na, nb) = (NodeValue::new(k, p, a), NodeValue::new(k, p, b));
                let (hc, rc) = geo.closed(k, ln_k, p, &na, &nb, true);
                let len = geo.len;
                let eh = (hc - hr).norm() / (hr.norm() + len);
                let er = (rc - rr).norm() / (rr.norm() + k * len);
                println!("k={k} p={p:?}: H {hc} vs {hr} ({eh:.1e}), Ry {rc} vs {rr} ({er:.1e})");
                assert!(eh < 1e-7 && er < 1e-7, "k={k} {a:?}->{b:?} p={p:?}");
            }
        }
    }

    #[test]
    fn node_shared_logs_match_segment_logs() {
        // Field points below, on and level with the segments, segments on the free surface (lid)
        // and the centreline, collinear pairs (p on the segment's line outside it), and the
        // mirrored / image / mirrored-image segments as the mesh forms them.
        let segments = [
            ([0.3, -0.5], [0.6, -0.2]),
            ([0.0, -1.0], [0.4, -1.0]),
            ([0.2, 0.0], [0.5, 0.0]),
            ([0.6, -0.3], [0.6, 0.0]),
        ];
        let points = [
            [1.0, -0.7],
            [0.45, -0.35],
            [0.2, -1.0],
            [0.8, -1.0],
            [0.35, 0.0],
            [0.6, -0.15],
            [0.1, -0.05],
            [-0.3, -2.0],
        ];
        for (a, b) in segments {
            for p in points {
                for (sa, sb) in [
                    (a, b),
                    (mirrored(a), mirrored(b)),
                    (imaged(a), imaged(b)),
                    (imaged(mirrored(a)), imaged(mirrored(b))),
                ] {
                    let (dy, dz) = (sb[0] - sa[0], sb[1] - sa[1]);
                    let len = dy.hypot(dz);
                    let t = [dy / len, dz / len];
                    let (l0, g0) = seg_log_t(p, sa, t, len, false);
                    let ends = [&NodeLog::new(p, sa), &NodeLog::new(p, sb)];
                    let (l1, g1) = seg_log_nodes(p, (sa, t, len), ends);
                    let e = (l0 - l1)
                        .abs()
                        .max((g0[0] - g1[0]).abs())
                        .max((g0[1] - g1[1]).abs());
                    assert!(
                        e < 1e-13,
                        "{sa:?}->{sb:?} p={p:?}: {l0} {g0:?} vs {l1} {g1:?}"
                    );
                }
                if p[1] < 0.0 {
                    for (sa, sb) in [(a, b), (mirrored(a), mirrored(b))] {
                        let (dy, dz) = (sb[0] - sa[0], sb[1] - sa[1]);
                        let len = dy.hypot(dz);
                        let t = [dy / len, dz / len];
                        let r = seg_atan_t(p, sa, sb, t);
                        let (ia, ib) = (NodeLog::new(p, imaged(sa)), NodeLog::new(p, imaged(sb)));
                        let v = seg_atan_nodes(p, t, [(sa, &ia), (sb, &ib)]);
                        assert!((r - v).abs() < 1e-13, "{sa:?}->{sb:?} p={p:?}: {r} vs {v}");
                    }
                }
            }
        }
    }

    #[test]
    fn gradient_matches_finite_difference() {
        let k = 1.3;
        for (a, b, p) in [
            ([0.3, -0.5], [0.6, -0.2], [1.0, -0.7]),
            ([0.3, -0.5], [0.6, -0.2], [0.2, -0.1]),
            ([0.3, -0.5], [0.6, -0.2], [-0.5, -1.5]),
            ([0.3, -0.5], [0.6, -0.2], [0.7, -0.05]),
            ([0.3, 0.0], [0.6, 0.0], [0.7, -0.05]),
            ([0.3, 0.0], [0.6, 0.0], [0.5, -0.05]),
            ([0.3, 0.0], [0.6, 0.0], [0.62, -0.01]),
        ] {
            let g = grad(k, p, a, b);
            let e = 1e-5;
            let fy = (pot(k, [p[0] + e, p[1]], a, b) - pot(k, [p[0] - e, p[1]], a, b)) / (2.0 * e);
            let fz = (pot(k, [p[0], p[1] + e], a, b) - pot(k, [p[0], p[1] - e], a, b)) / (2.0 * e);
            println!("{p:?}: gy {} vs {}, gz {} vs {}", g[0], fy, g[1], fz);
            assert!((g[0] - fy).norm() < 1e-5 && (g[1] - fz).norm() < 1e-5);
        }
    }

    #[test]
    fn free_surface_condition() {
        // ∂G/∂z − K G = 0 on z = 0 (field point on the free surface)
        let k = 0.8;
        let a = [0.3, -0.5];
        let b = [0.6, -0.2];
        for y in [0.0, 1.0, 2.5] {
            let p = [y, 0.0];
            let e = 1e-5;
            let fz = (pot(k, [y, -e], a, b) - pot(k, [y, -3.0 * e], a, b)) / (2.0 * e);
            let fz0 = pot(k, [y, 0.0], a, b);
            let g = grad(k, [y, -1e-12], a, b);
            println!("y={y}: dz fd {} formula {} K·G {}", fz, g[1], fz0 * k);
            let _ = p;
        }
    }
}
