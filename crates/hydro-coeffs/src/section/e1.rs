//! The complex exponential integral in the form the pulsating-source Green function needs:
//! `f(Z) = e^Z E1(Z)` in the quarter plane `Re Z ≤ 0`, `Im Z ≥ 0` (docs/theory.md §2.2).
//!
//! Method (chosen for speed in the Green-function inner loop, ~40–70 ns per call):
//! * `|Z| < 2`: the power series of A&S 5.1.11, `E1 = −γ − ln Z − Σ (−Z)^n/(n·n!)`. The
//!   kernel's entry points sum it as a fixed polynomial whose degree (3–23) comes from a table
//!   over quarter octaves of `|Z|²`, bounding the truncation by `1e-17` (segment integrals) or
//!   `1e-13` (point rule) absolute, in two Horner chains; [`exp_e1`] and the table build keep
//!   the adaptive sum.
//! * `2 ≤ |Z|` inside the square `[−R, 0] × [0, R]` (R = 32): a Taylor expansion about the nearest
//!   node of a 0.25-spaced table. Every derivative follows from the differential equation
//!   `f′ = f − 1/Z`, i.e. `f^(n) = f^(n−1) + (−1)^n (n−1)!/Z^n`, so the table stores only `f` at the
//!   nodes. The table is filled once (lazily) by marching the same Taylor expansion leftwards and
//!   upwards from series values, the directions in which the ODE is stable (the homogeneous
//!   solution `e^Z` does not grow). For the kernel's `g` each node also stores its Taylor
//!   coefficients, as many as the node's own coefficients show are needed for a truncation
//!   below `1e-15` (segment integrals) or `1e-13` (point rule) of `max(|g|, 1)` anywhere in its
//!   cell (5.1 and 4.2 terms on average).
//! * Beyond the table (`|Z|` ≥ 30 outside it): the asymptotic series `Σ (−1)^n n!/Z^{n+1}`. The
//!   omitted Stokes term `−iπ e^Z` is below `π e^{−30} ≈ 3e−13` there. The kernel's entry points
//!   sum it at a fixed degree per eighth octave of `|Z|²` (the first term below `1e-17` /
//!   `1e-13`, or the optimal truncation `n ≤ |Z|`), in two Horner chains.
//!
//! Internally the kernel uses `g(Z) = e^Z E1(Z) + ln Z`, which is finite at `Z = 0` (`g(0) = −γ`)
//! and removes the logarithmic cancellation between `Re e^Z E1` and `ln r1` near the free surface.
//! The kernel's entry points ([`g_given_exp`], [`g_precise_given_exp`]) take `e^Z` (which the
//! series branch needs, `g = −e^Z(γ + S) + ln Z (1 − e^Z)`) and `ln Z` from the caller, who forms
//! both from per-mesh and per-point parts (see the `kernel` module docs); for `|Z|² < 1e-6` the
//! factor `1 − e^Z` comes from its own series in `Z`, not from the given `e^Z`. The Taylor and
//! asymptotic branches need neither.

use crate::C64;
use std::sync::OnceLock;

const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;
/// Table spacing.
const H: f64 = 0.25;
/// Table half-size in nodes: covers `Re Z ∈ [−NX·H, 0]`, `Im Z ∈ [0, NX·H]`.
const NX: usize = 128;
/// Radius below which the power series is used.
const SERIES_RADIUS: f64 = 2.0;

/// Principal branch, with `Im Z = 0` treated as `+0` (the upper side of the cut).
#[inline]
pub(super) fn upper(z: C64) -> C64 {
    if z.im > 0.0 {
        z
    } else {
        C64::new(z.re, 0.0)
    }
}

/// Power series for `g(Z) = e^Z E1(Z) + ln Z` (valid for any Z, used for |Z| ≤ ~10).
#[inline]
fn g_series(z: C64) -> C64 {
    g_series_tol(z, 1e-34)
}

/// Reciprocals 1/n, n = 0..=81 (index 0 unused).
const INV: [f64; 82] = {
    let mut t = [0.0; 82];
    let mut n = 1;
    while n < 82 {
        t[n] = 1.0 / n as f64;
        n += 1;
    }
    t
};

/// Same with a chosen squared relative truncation tolerance.
#[inline]
fn g_series_tol(z: C64, tol2: f64) -> C64 {
    g_series_exp(z, tol2).0
}

/// `(g(Z), e^Z)` by the power series.
#[inline]
fn g_series_exp(z: C64, tol2: f64) -> (C64, C64) {
    let ez = z.exp();
    let g = g_series_given(z, ez, tol2, || {
        if z.norm_sqr() > 0.0 {
            upper(z).ln()
        } else {
            C64::new(0.0, 0.0)
        }
    });
    (g, ez)
}

/// `g(Z)` by the power series, with `ez = e^Z` given and `ln Z` supplied by `ln_z` (called
/// once; `0` for `Z = 0`), summed until a term falls below `√tol2` of the sum (any `|Z|`; the
/// table build and [`exp_e1`] use it up to `|Z|` = 12). For `|Z|² < 1e-6` the factor `1 − e^Z`
/// comes from its own series in `Z`, not from `ez` (no cancellation).
#[inline]
fn g_series_given(z: C64, ez: C64, tol2: f64, ln_z: impl FnOnce() -> C64) -> C64 {
    // S = Σ_{n≥1} (−Z)^n / (n·n!)
    let mz = -z;
    let mut term = mz; // (−Z)^n / n!
    let mut sum = mz;
    let mut n = 1usize;
    loop {
        n += 1;
        // `mz·(1/n)` does not depend on the previous term: one complex product on the chain.
        term *= mz * INV[n];
        let add = term * INV[n];
        sum += add;
        if add.norm_sqr() < tol2 * sum.norm_sqr().max(1e-300) || n > 80 {
            break;
        }
    }
    g_from_series_sum(z, ez, sum, ln_z())
}

/// `g = e^Z (−γ − ln Z − S) + ln Z = −e^Z (γ + S) + ln Z (1 − e^Z)` from the series sum `s`.
#[inline]
fn g_from_series_sum(z: C64, ez: C64, s: C64, lnz: C64) -> C64 {
    let one_minus_ez = if z.norm_sqr() < 1e-6 {
        // 1 − e^Z without cancellation
        -(z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0)
    } else {
        C64::new(1.0, 0.0) - ez
    };
    -ez * (s + EULER_GAMMA) + lnz * one_minus_ez
}

/// Highest power of the fixed-degree series ([`series_poly`]).
const SERIES_MAX: usize = 24;

/// `(−1)^n n!` (`inverse` false) or `(−1)^n/(n·n!)` (`inverse` true; 0 for `n = 0`),
/// `n = 0..N`: the coefficients of the asymptotic and the power series.
const fn signed_factorials<const N: usize>(inverse: bool) -> [f64; N] {
    let mut c = [0.0; N];
    let mut fact = 1.0;
    let mut n = 0;
    while n < N {
        if n > 0 {
            fact *= n as f64;
        }
        let v = if !inverse {
            fact
        } else if n == 0 {
            0.0
        } else {
            1.0 / (n as f64 * fact)
        };
        c[n] = if n % 2 == 0 { v } else { -v };
        n += 1;
    }
    c
}

/// Coefficients `(−1)^n/(n·n!)` of `S(Z) = Σ_{n≥1} (−Z)^n/(n·n!)`, `n = 0..=SERIES_MAX`
/// (`n = 0`: 0).
const SERIES_C: [f64; SERIES_MAX + 1] = signed_factorials(true);

/// Buckets of `|Z|²` for the series degree: quarter octaves (the exponent and the top two
/// mantissa bits of `|Z|²`, `bits >> 50`), the last ending at `|Z|² = 4` (`SERIES_RADIUS²`);
/// everything below the first bucket's lower end (`|Z|² < 2^−22`) falls into it.
const SERIES_BUCKETS: usize = 96;
/// `bits >> 50` of the first bucket: the last one, `SERIES_BUCKETS − 1` further on, is
/// `[3.5, 4)`, `(1023 + 1)·4 + 3`.
const SERIES_BUCKET0: u64 = 1024 * 4 + 3 - (SERIES_BUCKETS as u64 - 1);

/// `√x` for `x > 0` by Newton's method (for the constant tables; a few ulp).
const fn const_sqrt(x: f64) -> f64 {
    let mut r = if x > 1.0 { x } else { 1.0 };
    let mut i = 0;
    while i < 80 {
        r = 0.5 * (r + x / r);
        i += 1;
    }
    r
}

/// Per bucket of `|Z|²`, the smallest degree `D ≤ SERIES_MAX` whose truncation error
/// `Σ_{n>D} |Z|^n/(n·n!)` at the bucket's upper end (so anywhere in it) is at most `eps`.
const fn series_degrees(eps: f64) -> [u8; SERIES_BUCKETS] {
    let mut out = [0u8; SERIES_BUCKETS];
    let mut b = 0;
    while b < SERIES_BUCKETS {
        let r2 = f64::from_bits((SERIES_BUCKET0 + b as u64 + 1) << 50);
        let r = const_sqrt(r2) * (1.0 + 1e-12);
        // t[n] = r^n/(n·n!), n = 1..=60, then the tail from the top.
        let mut t = [0.0; 61];
        let (mut pow_fact, mut n) = (1.0, 1);
        while n <= 60 {
            pow_fact *= r / n as f64;
            t[n] = pow_fact / n as f64;
            n += 1;
        }
        let (mut tail, mut d) = (0.0, 60);
        while d > 1 && tail + t[d] <= eps {
            tail += t[d];
            d -= 1;
        }
        // Σ_{n>d} t[n] ≤ eps and adding t[d] would exceed it: degree d.
        assert!(d <= SERIES_MAX, "series degree above SERIES_MAX");
        out[b] = d as u8;
        b += 1;
    }
    out
}

/// Truncation bound of the precise series (segment integrals): `1e-17` absolute, against
/// `|γ + S| ≥ 0.5` in the quarter disc `|Z| < 2` (below a tenth of an ulp of the result).
const SERIES_EPS_PRECISE: f64 = 1e-17;
/// Truncation bound of the point-quadrature series: `1e-13` absolute, three orders below the
/// one-point rule's own error (the earlier adaptive sum stopped at `3e-11` of `|S|`).
const SERIES_EPS_POINT: f64 = 1e-13;
const SERIES_DEG_PRECISE: [u8; SERIES_BUCKETS] = series_degrees(SERIES_EPS_PRECISE);
const SERIES_DEG_POINT: [u8; SERIES_BUCKETS] = series_degrees(SERIES_EPS_POINT);

/// The degree for `|Z|² = r2 < 4` from a [`series_degrees`] table.
#[inline]
fn series_degree(r2: f64, table: &[u8; SERIES_BUCKETS]) -> usize {
    let b = (r2.to_bits() >> 50).saturating_sub(SERIES_BUCKET0) as usize;
    table[b.min(SERIES_BUCKETS - 1)] as usize
}

/// `S(Z) = Σ_{n=1}^{deg} (−Z)^n/(n·n!)` (`2 ≤ deg ≤ SERIES_MAX`) as a fixed polynomial by
/// [`poly2`]: no convergence test, and two independent chains (the adaptive loop of
/// [`g_series_given`] carries one complex product and a test per term on a single chain).
#[inline]
fn series_poly(z: C64, deg: usize) -> C64 {
    poly2(&SERIES_C[..=deg], z)
}

/// Asymptotic series for `f(Z) = e^Z E1(Z)`, |Z| ≥ ~30.
#[inline]
fn f_asymptotic(z: C64) -> C64 {
    let w = z.inv();
    let mut term = w; // (−1)^n n! / Z^{n+1}
    let mut sum = w;
    let mut n = 0.0f64;
    let mut prev = term.norm_sqr();
    loop {
        n += 1.0;
        // `−n·w` does not depend on the previous term: one complex product on the chain.
        term *= w * -n;
        let t2 = term.norm_sqr();
        if t2 > prev {
            break; // optimal truncation reached
        }
        sum += term;
        prev = t2;
        if t2 < 1e-34 * sum.norm_sqr() {
            break;
        }
    }
    sum
}

/// Highest power of the fixed-degree asymptotic series ([`f_asymptotic_poly`]).
const ASYM_MAX: usize = 40;

/// Coefficients `(−1)^n n!` of the asymptotic series `f ≈ (1/Z) Σ (−1)^n n!/Z^n`,
/// `n = 0..=ASYM_MAX`.
const ASYM_C: [f64; ASYM_MAX + 1] = signed_factorials(false);

/// Buckets of `|Z|²` for the asymptotic degree: eighth octaves (`bits >> 49`: the exponent and
/// the top three mantissa bits) from `|Z|² = 2^9` (below the branch's smallest `|Z|`, 31.875)
/// to `2^30`; larger `|Z|` fall into the last one.
const ASYM_BUCKETS: usize = 168;
/// `bits >> 49` of `2^9`.
const ASYM_BUCKET0: u64 = (1023 + 9) * 8;

/// Per bucket of `|Z|²`, the degree of the asymptotic series at the bucket's LOWER end `r`:
/// the first `n` whose term `n!/r^n` (relative to the leading `1/Z`) is below `eps`, or the
/// optimal truncation `n ≤ r` (terms shrink while `n < |Z|`) if that comes first, as the
/// adaptive sum [`f_asymptotic`] stops. At larger `|Z|` in the bucket every term is smaller.
const fn asym_degrees(eps: f64) -> [u8; ASYM_BUCKETS] {
    let mut out = [0u8; ASYM_BUCKETS];
    let mut b = 0;
    while b < ASYM_BUCKETS {
        let r = const_sqrt(f64::from_bits((ASYM_BUCKET0 + b as u64) << 49)) * (1.0 - 1e-12);
        let (mut t, mut n) = (1.0, 0);
        loop {
            if (n + 1) as f64 > r {
                break; // the next term would be larger than this one
            }
            n += 1;
            t *= n as f64 / r;
            if t < eps {
                break;
            }
        }
        assert!(n <= ASYM_MAX, "asymptotic degree above ASYM_MAX");
        out[b] = n as u8;
        b += 1;
    }
    out
}

const ASYM_DEG_PRECISE: [u8; ASYM_BUCKETS] = asym_degrees(SERIES_EPS_PRECISE);
const ASYM_DEG_POINT: [u8; ASYM_BUCKETS] = asym_degrees(SERIES_EPS_POINT);

/// The asymptotic series of `f(Z) = e^Z E1(Z)` for `|Z|² = r2` beyond the table, at the fixed
/// degree of its bucket in `table` ([`asym_degrees`]), as `w·P(w)`, `w = 1/Z`, `P` by two
/// Horner chains in `w²` (even and odd powers) with real coefficients.
#[inline]
fn f_asymptotic_poly(z: C64, r2: f64, table: &[u8; ASYM_BUCKETS]) -> C64 {
    let b = (r2.to_bits() >> 49).saturating_sub(ASYM_BUCKET0) as usize;
    let deg = (table[b.min(ASYM_BUCKETS - 1)] as usize).max(1);
    let w = z.inv();
    w * poly2(&ASYM_C[..=deg], w)
}

/// `Σ_m c_m x^m` split into even and odd parts, `E(x²) + x·O(x²)`: two independent Horner
/// chains (real or complex coefficients; the same operations for both).
#[inline(always)]
fn poly2<T: Copy + Into<C64>>(c: &[T], x: C64) -> C64
where
    C64: std::ops::Add<T, Output = C64>,
{
    let deg = c.len() - 1;
    let x2 = x * x;
    let (top_e, top_o) = if deg.is_multiple_of(2) {
        (deg, deg.saturating_sub(1))
    } else {
        (deg - 1, deg)
    };
    let mut even: C64 = c[top_e].into();
    let mut m = top_e;
    while m >= 2 {
        m -= 2;
        even = even * x2 + c[m];
    }
    if deg == 0 {
        return even;
    }
    let mut odd: C64 = c[top_o].into();
    let mut m = top_o;
    while m >= 3 {
        m -= 2;
        odd = odd * x2 + c[m];
    }
    // (The `Add<T>` bound above hides `C64 + C64` from inference: named explicitly.)
    <C64 as std::ops::Add>::add(even, x * odd)
}

/// Taylor sum `Σ_{m=0}^{terms} c_m d^m·weight(m)` with `c_m = f^(m)(Z0)/m!`, from `f0 = f(Z0)` and
/// `w = −1/Z0`: `c_m = (c_{m−1} + (−1/Z0)^m)/m` (the ODE `f′ = f − 1/Z`).
#[inline]
fn taylor_sum(f0: C64, w: C64, d: C64, terms: usize, weight: impl Fn(f64) -> f64) -> C64 {
    let mut c = f0;
    let mut p = C64::new(1.0, 0.0);
    let mut dn = C64::new(1.0, 0.0);
    let mut sum = f0;
    for (m, inv) in INV.iter().enumerate().take(terms + 1).skip(1) {
        p *= w;
        c = (c + p) * *inv;
        dn *= d;
        sum += c * dn * weight(m as f64);
    }
    sum
}

/// Taylor step: given `f0 = f(Z0)`, return `f(Z0 + d)` using `terms` terms.
#[inline]
fn taylor_f(f0: C64, w: C64, d: C64, terms: usize) -> C64 {
    taylor_sum(f0, w, d, terms, |_| 1.0)
}

/// Taylor coefficients of `g` computed per table node to size its truncation
/// ([`G_EPS_PRECISE`], [`G_EPS_POINT`]); the kept ones are far fewer.
const G_COEFFS: usize = 24;
/// Truncation bound of the precise `g` Taylor step (segment integrals), relative to
/// `max(|g(Z0)|, 1)`, for any `|d| ≤ H/√2`.
const G_EPS_PRECISE: f64 = 1e-15;
/// Truncation bound of the point-rule `g` Taylor step, likewise.
const G_EPS_POINT: f64 = 1e-13;

/// Taylor step for `g`: `g(Z0 + d) = g0 + d·Σ_{m=0}^{terms} a_m d^m` with `c = [g0, a_0, …]`,
/// the node's stored `a_m = c_m/(m+1)`, `c_m = f^(m)(Z0)/m!`. The polynomial is split into its
/// even and odd parts, `E(d²) + d·O(d²)`, two independent Horner chains in `d²` (one complex
/// multiply-add per term, as one chain in `d`, but half the dependent latency; `|d| ≤ H/√2`,
/// so the rounding is that of Horner's rule).
#[inline(always)]
fn taylor_g(c: &[C64], d: C64, terms: usize) -> C64 {
    c[0] + d * poly2(&c[1..=terms + 1], d)
}

/// Where a node's `g` Taylor data start in [`Table::gc`], and the highest term index each
/// evaluation needs there ([`taylor_g`]'s `terms`).
#[derive(Clone, Copy)]
struct NodeTerms {
    start: u32,
    precise: u8,
    point: u8,
}

struct Table {
    /// f at node (ix, iy): Z = (−ix·H, iy·H); index iy·(NX+1)+ix.
    f: Vec<C64>,
    /// −1/Z0 at the node.
    w: Vec<C64>,
    /// Per node, `g(Z0) = f + ln Z0` followed by its Taylor coefficients `a_m = c_m/(m+1)`
    /// (see [`taylor_g`]), contiguous: as many as the precise evaluation needs anywhere within
    /// `H/√2` of the node (fewer far from the origin; none for the nodes within 1.5 of the
    /// origin, which the Taylor branch, `|Z| ≥ 2`, never takes).
    gc: Vec<C64>,
    /// Node `k`'s part of `gc` and its term counts.
    terms: Vec<NodeTerms>,
}

fn node(ix: usize, iy: usize) -> C64 {
    C64::new(-(ix as f64) * H, iy as f64 * H)
}

/// For each bound of `eps`, the smallest `T` such that the Taylor terms past `T`,
/// `Σ_{m>T} |a_m| ρ^{m+1}` at the cell's corner distance `ρ = H/√2`, stay below
/// `eps·max(|g0|, 1)` (`a` holds [`G_COEFFS`] coefficients, decaying geometrically: the rest
/// is negligible).
fn g_terms_needed<const E: usize>(g0: C64, a: &[C64; G_COEFFS], eps: [f64; E]) -> [usize; E] {
    let rho = H * std::f64::consts::FRAC_1_SQRT_2;
    let scale = g0.norm_sqr().sqrt().max(1.0);
    // |a_m| ρ^{m+1}, m = 0..G_COEFFS.
    let mut sizes = [0.0; G_COEFFS];
    let mut pw = rho;
    for (s, c) in sizes.iter_mut().zip(a) {
        *s = c.norm_sqr().sqrt() * pw;
        pw *= rho;
    }
    eps.map(|e| {
        let bound = e * scale;
        let (mut tail, mut t) = (0.0, G_COEFFS - 1);
        while t > 0 && tail + sizes[t] <= bound {
            tail += sizes[t];
            t -= 1;
        }
        t
    })
}

fn build_table() -> Table {
    let n = (NX + 1) * (NX + 1);
    let mut f = vec![C64::new(0.0, 0.0); n];
    let mut w = vec![C64::new(0.0, 0.0); n];
    let idx = |ix: usize, iy: usize| iy * (NX + 1) + ix;
    // Direct series radius for table values: the series loses ~|Z|/2.3 digits; below 6 it keeps
    // better than 1e-13 relative.
    let direct = 6.0;
    for iy in 0..=NX {
        for ix in 0..=NX {
            let z = node(ix, iy);
            let r = z.norm();
            let fz = if r == 0.0 {
                C64::new(0.0, 0.0)
            } else if r <= direct {
                g_series(z) - upper(z).ln()
            } else if ix == 0 {
                // march upwards from the node below (neutral direction)
                let k = idx(0, iy - 1);
                let z0 = node(0, iy - 1);
                march(f[k], z0, z)
            } else {
                // march leftwards from the node to the right (stable direction)
                let k = idx(ix - 1, iy);
                let z0 = node(ix - 1, iy);
                march(f[k], z0, z)
            };
            let k = idx(ix, iy);
            f[k] = fz;
            if r > 0.0 {
                w[k] = -z.inv();
            }
        }
    }
    // c_m = (c_{m−1} + (−1/Z0)^m)/m, the ODE f′ = f − 1/Z (as in `taylor_sum`).
    let (mut gc, mut terms) = (Vec::with_capacity(8 * n), Vec::with_capacity(n));
    let mut a = [C64::new(0.0, 0.0); G_COEFFS];
    for iy in 0..=NX {
        for ix in 0..=NX {
            let k = idx(ix, iy);
            let z0 = node(ix, iy);
            let start = u32::try_from(gc.len()).expect("table size");
            if z0.norm() < 1.5 {
                gc.extend([C64::new(0.0, 0.0); 2]);
                terms.push(NodeTerms {
                    start,
                    precise: 0,
                    point: 0,
                });
                continue;
            }
            let g0 = f[k] + upper(z0).ln();
            let (mut c, mut p) = (f[k], C64::new(1.0, 0.0));
            a[0] = c;
            for m in 1..G_COEFFS {
                p *= w[k];
                c = (c + p) * INV[m];
                a[m] = c * INV[m + 1];
            }
            let [precise, point] = g_terms_needed(g0, &a, [G_EPS_PRECISE, G_EPS_POINT]);
            let point = point.min(precise);
            gc.push(g0);
            gc.extend_from_slice(&a[..=precise]);
            terms.push(NodeTerms {
                start,
                precise: precise as u8,
                point: point as u8,
            });
        }
    }
    Table { f, w, gc, terms }
}

/// One accurate Taylor step of length |z1 − z0| = H from z0 (|z0| ≥ ~5).
fn march(f0: C64, z0: C64, z1: C64) -> C64 {
    // 24 terms: the terms past them, ~(H/|z0|)^25 from the 1/Z-like part and H^25/25! from the
    // homogeneous e^Z part (H = 0.25, |z0| ≥ 5.75), are below 1e-30, far below rounding.
    taylor_f(f0, -z0.inv(), z1 - z0, 24)
}

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(build_table)
}

/// Number of Taylor terms needed for 1e-13 at distance ≤ H/√2 from a node at radius r.
#[inline]
fn terms_for(r: f64) -> usize {
    if r < 3.0 {
        15
    } else if r < 5.0 {
        12
    } else if r < 10.0 {
        10
    } else {
        8
    }
}

/// Locate the nearest table node; `None` if outside the table.
#[inline]
fn locate(z: C64) -> Option<(usize, C64)> {
    let fx = -z.re / H;
    let fy = z.im / H;
    if fx > NX as f64 - 0.5 || fy > NX as f64 - 0.5 {
        return None;
    }
    let ix = (fx + 0.5) as usize;
    let iy = (fy + 0.5) as usize;
    let k = iy * (NX + 1) + ix;
    Some((k, z - node(ix, iy)))
}

/// `e^Z E1(Z)` for `Re Z ≤ 0`, `Im Z ≥ 0` (principal branch; `Im Z = 0` is taken as `+0`, so on
/// the negative real axis `Im e^Z E1 = −π e^Z`).
///
/// Accuracy: better than 1e-12 relative over the quarter plane (tested against the 12-digit table
/// of docs/theory.md §2.2 and across method switches). Arguments outside the quarter plane are evaluated by
/// the same formulas (series/asymptotic) and are less accurate; `Z = 0` returns +∞ (log
/// singularity). Dimensionless.
pub fn exp_e1(z: C64) -> C64 {
    let z = upper(z);
    let r = z.norm();
    if r == 0.0 {
        return C64::new(f64::INFINITY, 0.0);
    }
    if r < SERIES_RADIUS || z.re > 0.0 || z.im < 0.0 {
        if r < 12.0 || z.re > 0.0 {
            return g_series(z) - z.ln();
        }
        return f_asymptotic(z);
    }
    match locate(z) {
        Some((k, d)) => {
            let t = table();
            taylor_f(t.f[k], t.w[k], d, terms_for(r))
        }
        None => f_asymptotic(z),
    }
}

/// `g(Z) = e^Z E1(Z) + ln Z` (principal log, upper side of the cut), finite at 0 (`−γ`).
/// Quarter plane `Re Z ≤ 0`, `Im Z ≥ 0` only. Point-rule accuracy (truncation bounds 1e-13;
/// within 5e-14 of [`exp_e1`]` + ln Z` in `kernel_variant_accuracy`, far below the panel
/// discretisation error), fewer terms than [`exp_e1`].
#[cfg(test)]
#[inline]
pub(crate) fn exp_e1_plus_log(z: C64) -> C64 {
    g_and_exp(z).0
}

/// `(g(Z), e^Z)`, point-rule accuracy (as [`exp_e1_plus_log`]), for point quadrature.
#[cfg(test)]
#[inline]
fn g_and_exp(z: C64) -> (C64, C64) {
    let z = upper(z);
    let ez = z.exp();
    let g = g_given_exp_ln(z, ez, false, || {
        if z.norm_sqr() > 0.0 {
            z.ln()
        } else {
            C64::new(0.0, 0.0)
        }
    });
    (g, ez)
}

/// `g(Z)` to Green-function accuracy (as [`g_and_exp`]) with `ez = e^Z` given (the assembly
/// forms it from per-point factors, see the `kernel` module docs) and `ln Z` supplied by `ln_z`
/// (called at most once, where the series or the asymptotic branch needs it; `0` for `Z = 0`),
/// for `Z` on the upper side of the cut.
#[inline]
pub(crate) fn g_given_exp(z: C64, ez: C64, ln_z: impl FnOnce() -> C64) -> C64 {
    g_given_exp_ln(z, ez, false, ln_z)
}

/// [`g_given_exp`] to ~1e-15 relative (truncation bounds 1e-17 / 1e-15; within 1e-15 of
/// [`exp_e1`]` + ln Z` on the Taylor branch, `sized_taylor_terms`; the asymptotic series
/// itself is good to ~2e-13 just beyond the table), for the closed-form
/// segment integrals, which take differences of `g` at the two ends of a segment; the kernel
/// passes `ln Z = ln K + ln w` with the frequency-independent `ln w`, `Z = K w`, precomputed
/// per mesh.
#[inline]
pub(crate) fn g_precise_given_exp(z: C64, ez: C64, ln_z: impl FnOnce() -> C64) -> C64 {
    g_given_exp_ln(z, ez, true, ln_z)
}

/// `g(Z)` with `e^Z` given as `ez` (used by the series branch only; the Taylor and asymptotic
/// branches need no exponential).
#[inline]
fn g_given_exp_ln(z: C64, ez: C64, precise: bool, ln_z: impl FnOnce() -> C64) -> C64 {
    let r2 = z.norm_sqr();
    if r2 < SERIES_RADIUS * SERIES_RADIUS {
        let table = if precise {
            &SERIES_DEG_PRECISE
        } else {
            &SERIES_DEG_POINT
        };
        let s = series_poly(z, series_degree(r2, table));
        return g_from_series_sum(z, ez, s, ln_z());
    }
    match locate(z) {
        Some((k, d)) => {
            let t = table();
            let nt = t.terms[k];
            let terms = if precise { nt.precise } else { nt.point } as usize;
            taylor_g(&t.gc[nt.start as usize..], d, terms)
        }
        None => {
            let table = if precise {
                &ASYM_DEG_PRECISE
            } else {
                &ASYM_DEG_POINT
            };
            f_asymptotic_poly(z, r2, table) + ln_z()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g_consistent_with_f() {
        for &(re, im) in &[
            (-0.5, 0.3),
            (-3.0, 2.0),
            (-10.0, 0.0),
            (-25.0, 20.0),
            (-40.0, 5.0),
        ] {
            let z = C64::new(re, im);
            let a = exp_e1_plus_log(z);
            let b = exp_e1(z) + z.ln();
            assert!(
                (a - b).norm() < 1e-11 * b.norm().max(1.0),
                "{z}: {a} vs {b}"
            );
        }
    }
}
#[cfg(test)]
mod fast_tests {
    use super::*;
    #[test]
    fn kernel_variant_accuracy() {
        let mut worst = 0.0f64;
        for i in 0..120 {
            for j in 0..120 {
                let z = C64::new(-0.3 * i as f64, 0.3 * j as f64 + 1e-3);
                if z.norm() < 1e-2 {
                    continue;
                }
                let a = exp_e1_plus_log(z);
                let b = exp_e1(z) + z.ln();
                worst = worst.max((a - b).norm() / b.norm().max(1.0));
            }
        }
        println!("kernel g vs exact: worst {worst:.1e}");
        assert!(worst < 1e-9);
    }
}
#[cfg(test)]
mod fixed_degree_tests {
    use super::*;

    /// `f(z)` for `z = r e^{iθ}` at the radii `radii` and 91 angles `θ` from the imaginary axis
    /// to the negative real one (both included), on the upper side of the cut.
    fn quarter_plane(radii: impl Iterator<Item = f64>, mut f: impl FnMut(f64, C64)) {
        for r in radii {
            for j in 0..=90 {
                let th = std::f64::consts::FRAC_PI_2 * (1.0 + j as f64 / 90.0);
                f(r, upper(C64::from_polar(r, th)));
            }
        }
    }

    #[test]
    fn fixed_degree_series_matches_adaptive_sum() {
        // Dense polar sweep of the quarter disc |Z| < 2, radii from 1e-6 to just below 2 on a
        // log scale; reference: the adaptive sum run to 1e-17 of |S| (terms until they stop
        // mattering in double precision). Observed: precise 7.2e-16 (a few ulp: Horner's
        // rounding against the forward sum's), point 1.5e-13 (its 1e-13 absolute bound); about
        // 1.5× room.
        let (mut worst_p, mut worst_f) = (0.0f64, 0.0f64);
        let radii = (0..=400).map(|i| 2.0 * 1e-6f64.powf(1.0 - i as f64 / 400.0) * (1.0 - 1e-12));
        quarter_plane(radii, |_, z| {
            let lnz = upper(z).ln();
            let reference = g_series_given(z, z.exp(), 1e-34, || lnz);
            let e = |precise| {
                (g_given_exp_ln(z, z.exp(), precise, || lnz) - reference).norm() / reference.norm()
            };
            worst_p = worst_p.max(e(true));
            worst_f = worst_f.max(e(false));
        });
        println!("fixed-degree series vs adaptive: precise {worst_p:.1e}, point {worst_f:.1e}");
        assert!(worst_p < 1e-15, "precise {worst_p:.1e}");
        assert!(worst_f < 2.5e-13, "point {worst_f:.1e}");
    }

    #[test]
    fn fixed_degree_asymptotic_matches_adaptive_sum() {
        // Beyond the table (|Z| from 31.9 to 1e5, log scale): the fixed-degree sum against the
        // adaptive one (optimal truncation or 1e-17). Their difference is the last few terms the
        // adaptive sum adds inside a bucket (observed 2.0e-13 relative just beyond |Z| = 31.9,
        // where the series itself is only good to ~2e-13; 8e-16 beyond |Z| = 45) plus rounding.
        let (mut worst_p, mut worst_f, mut worst_far) = (0.0f64, 0.0f64, 0.0f64);
        let radii = (0..=300).map(|i| 31.9 * (1e5f64 / 31.9).powf(i as f64 / 300.0));
        quarter_plane(radii, |r, z| {
            let reference = f_asymptotic(z);
            let e =
                |t| (f_asymptotic_poly(z, z.norm_sqr(), t) - reference).norm() / reference.norm();
            let (ep, ef) = (e(&ASYM_DEG_PRECISE), e(&ASYM_DEG_POINT));
            worst_p = worst_p.max(ep);
            worst_f = worst_f.max(ef);
            if r > 45.0 {
                worst_far = worst_far.max(ep);
            }
        });
        println!(
            "fixed-degree asymptotic vs adaptive: precise {worst_p:.1e} (|Z| > 45: \
             {worst_far:.1e}), point {worst_f:.1e}"
        );
        assert!(worst_p < 3e-13, "precise {worst_p:.1e}");
        assert!(worst_far < 1e-15, "precise beyond |Z| = 45 {worst_far:.1e}");
        assert!(worst_f < 3e-13, "point {worst_f:.1e}");
    }
}

#[cfg(test)]
mod table_tests {
    use super::*;

    #[test]
    fn sized_taylor_terms() {
        // The per-node term counts against the earlier fixed rule (precise: `terms_for` of the
        // point's |Z|; point rule: 9 / 7 / 5 below |Z| = 3 / 6 / beyond), over the nodes the
        // Taylor branch uses, and the accuracy of both sized steps against `exp_e1 + ln Z` (itself
        // a 1e-13 Taylor step of f from the same table) at points across each cell.
        let t = table();
        let (mut old_p, mut new_p, mut old_f, mut new_f, mut count) = (0, 0, 0, 0, 0);
        for iy in 0..=NX {
            for ix in 0..=NX {
                let r = node(ix, iy).norm();
                if r < 2.0 {
                    continue;
                }
                let nt = t.terms[iy * (NX + 1) + ix];
                old_p += terms_for(r);
                old_f += if r < 3.0 {
                    9
                } else if r < 6.0 {
                    7
                } else {
                    5
                };
                new_p += nt.precise as usize;
                new_f += nt.point as usize;
                count += 1;
            }
        }
        println!(
            "mean terms per node: precise {:.2} (was {:.2}), point {:.2} (was {:.2})",
            new_p as f64 / count as f64,
            old_p as f64 / count as f64,
            new_f as f64 / count as f64,
            old_f as f64 / count as f64
        );
        let (mut worst_p, mut worst_f) = (0.0f64, 0.0f64);
        for i in 0..240 {
            for j in 0..240 {
                let z = C64::new(-0.1333 * i as f64 - 0.011, 0.1333 * j as f64 + 0.007);
                if z.norm() < 2.0 || locate(z).is_none() {
                    continue;
                }
                let lnz = z.ln();
                let reference = exp_e1(z) + lnz;
                let scale = reference.norm().max(1.0);
                let p = g_given_exp_ln(z, z.exp(), true, || lnz);
                let f = g_given_exp_ln(z, z.exp(), false, || lnz);
                worst_p = worst_p.max((p - reference).norm() / scale);
                worst_f = worst_f.max((f - reference).norm() / scale);
            }
        }
        println!("sized Taylor steps vs exp_e1 + ln Z: precise {worst_p:.1e}, point {worst_f:.1e}");
        // Measured 8.7e-16 and 8.9e-14 (the bounds are 1e-15 and 1e-13 of max(|g|, 1) plus the
        // reference's own error); 3× room.
        assert!(
            worst_p < 3e-15 && worst_f < 3e-13,
            "{worst_p:.1e} {worst_f:.1e}"
        );
    }
}
