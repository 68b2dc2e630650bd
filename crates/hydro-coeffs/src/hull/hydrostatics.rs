//! Hydrostatics from the offsets at any draft and trim (docs/theory.md §3 "Restoring coefficients").
//!
//! Per station, the immersed area, its vertical moment and the waterline breadth are exact for the
//! polygon of the offsets clipped at the local waterline ([`Station::immersed`]). Along the hull the
//! station values are integrated with composite Simpson's rule on the (possibly uneven) station
//! spacing ([`simpson_uneven`]) over the station span (first to last station).
//!
//! Trim θ is in radians, positive **bow down**; the local waterline height above the baseline is
//! `z_wl(x) = draft_mid + x·θ` with x from midship. All longitudinal positions are metres from
//! midship, positive forward. C35 and C55 are taken about the reference origin O on the waterline
//! above the LCG (`hull.mass.lcg`).

use super::{Hull, HullError, Station};

/// Immersed properties of one full (two-sided) section below a waterline.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct SectionProperties {
    /// Immersed area of the full section \[m²\].
    pub area: f64,
    /// First moment of the immersed area about the baseline, ∫ z dA \[m³\] (z above baseline).
    pub moment_z: f64,
    /// Waterline half-breadth \[m\] (zero when dry or when the waterline is above the deck).
    pub half_breadth: f64,
}

/// Hydrostatic particulars of a hull floating at a given draft and trim (SI units).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Hydrostatics {
    /// Length between perpendiculars \[m\] (from the hull file).
    pub lpp: f64,
    /// Maximum waterline beam over the stations, 2·max y_wl \[m\].
    pub beam: f64,
    /// Draft at midship above the baseline \[m\].
    pub draft: f64,
    /// Trim \[rad\], positive bow down.
    pub trim: f64,
    /// Displaced volume ∇ \[m³\].
    pub volume: f64,
    /// Displacement ρ∇ \[kg\].
    pub displacement: f64,
    /// Block coefficient ∇/(Lpp·B·T) [-].
    pub cb: f64,
    /// Midship section coefficient A_M/(B_M·T) [-], section area and beam interpolated at x = 0.
    pub cm: f64,
    /// Waterplane coefficient A_wp/(Lpp·B) [-].
    pub cwp: f64,
    /// Prismatic coefficient ∇/(A_M·Lpp) [-].
    pub cp: f64,
    /// Longitudinal centre of buoyancy [m from midship, + forward].
    pub lcb: f64,
    /// Vertical centre of buoyancy KB [m above baseline].
    pub kb: f64,
    /// Waterplane area A_wp = ∫ b dx \[m²\].
    pub awp: f64,
    /// Longitudinal centre of flotation [m from midship, + forward].
    pub lcf: f64,
    /// Longitudinal second moment of the waterplane about the LCF, ∫ (x − LCF)² b dx \[m⁴\].
    pub i_long: f64,
    /// Longitudinal metacentric radius BM_L = I_long/∇ \[m\].
    pub bml: f64,
    /// Longitudinal metacentric height GM_L = KB + BM_L − KG \[m\].
    pub gml: f64,
    /// Heave restoring C33 = ρ g A_wp [N/m].
    pub c33: f64,
    /// Heave–pitch restoring C35 = C53 = −ρ g ∫ (x − x_O) b dx \[N\] (about O above the LCG).
    pub c35: f64,
    /// Pitch restoring about O: C55 = ρ g ∫ (x − x_O)² b dx + ρ g ∇ (z_B − z_G) [N·m/rad],
    /// with z_B − z_G = KB − KG.
    pub c55: f64,
    /// x of the reference origin O (the LCG) used for C35, C55 [m from midship].
    pub origin_x: f64,
}

/// Result of [`Hull::equilibrium`]: the free-floating draft and trim for the hull's mass and LCG.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Equilibrium {
    /// Draft at midship [m above baseline].
    pub draft: f64,
    /// Trim \[rad\], positive bow down.
    pub trim: f64,
    /// Newton iterations used.
    pub iterations: usize,
    /// Hydrostatics at the equilibrium.
    pub hydrostatics: Hydrostatics,
}

/// Composite Simpson's rule on an uneven grid `x` (strictly ascending) for samples `f`.
///
/// Pairs of intervals use the exact integral of the interpolating parabola; with an odd number of
/// intervals the last one is integrated with the parabola through the last three points. Exact for
/// quadratics (for cubics too where a pair has equal intervals). Two points: trapezoid. Fewer: 0.
/// Equal to `Σ simpson_weights(x)[i]·f[i]` up to round-off.
pub fn simpson_uneven(x: &[f64], f: &[f64]) -> f64 {
    let n = x.len().min(f.len());
    if n < 2 {
        return 0.0;
    }
    if n == 2 {
        return 0.5 * (x[1] - x[0]) * (f[0] + f[1]);
    }
    let intervals = n - 1;
    let mut sum = 0.0;
    let mut i = 0;
    while i + 2 < n {
        let h0 = x[i + 1] - x[i];
        let h1 = x[i + 2] - x[i + 1];
        let hs = h0 + h1;
        sum += hs / 6.0
            * ((2.0 - h1 / h0) * f[i]
                + hs * hs / (h0 * h1) * f[i + 1]
                + (2.0 - h0 / h1) * f[i + 2]);
        i += 2;
    }
    if intervals % 2 == 1 {
        let h0 = x[n - 2] - x[n - 3];
        let h1 = x[n - 1] - x[n - 2];
        sum += f[n - 1] * (2.0 * h1 * h1 + 3.0 * h0 * h1) / (6.0 * (h0 + h1))
            + f[n - 2] * (h1 * h1 + 3.0 * h0 * h1) / (6.0 * h0)
            - f[n - 3] * h1 * h1 * h1 / (6.0 * h0 * (h0 + h1));
    }
    sum
}

/// Weights `w_i` of [`simpson_uneven`] for the grid `x`, so that `∫ f dx ≈ Σ w_i f(x_i)` \[m\].
/// Empty for fewer than two nodes. Useful to integrate many quantities on the same stations.
pub fn simpson_weights(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return Vec::new();
    }
    let mut e = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        e[i] = 1.0;
        w[i] = simpson_uneven(x, &e);
        e[i] = 0.0;
    }
    w
}

/// Linear interpolation of station values `f` at position `x0` (clamped to the span).
fn interp(x: &[f64], f: &[f64], x0: f64) -> f64 {
    let n = x.len();
    if x0 <= x[0] {
        return f[0];
    }
    if x0 >= x[n - 1] {
        return f[n - 1];
    }
    let j = x.partition_point(|&v| v <= x0);
    let (xa, xb) = (x[j - 1], x[j]);
    let t = (x0 - xa) / (xb - xa);
    f[j - 1] + t * (f[j] - f[j - 1])
}

fn ratio(num: f64, den: f64) -> f64 {
    if den > 0.0 && num.is_finite() {
        num / den
    } else {
        0.0
    }
}

impl Hull {
    /// Hydrostatics at the design draft, even keel.
    pub fn hydrostatics(&self) -> Hydrostatics {
        self.hydrostatics_at(self.draft, 0.0)
    }

    /// Hydrostatics at midship draft `draft_mid` [m above baseline] and trim `trim` [rad, positive
    /// bow down]; the local waterline is `z_wl(x) = draft_mid + x·trim`.
    ///
    /// Ratios whose denominator vanishes (no immersed volume, no waterplane) are reported as 0.
    /// Non-finite inputs give non-finite fields; use [`Hull::checked_hydrostatics_at`] for
    /// untrusted input.
    pub fn hydrostatics_at(&self, draft_mid: f64, trim: f64) -> Hydrostatics {
        let n = self.stations.len();
        let xs: Vec<f64> = self.stations.iter().map(|s| s.x).collect();
        let props: Vec<_> = self
            .stations
            .iter()
            .map(|s: &Station| s.immersed(draft_mid + s.x * trim))
            .collect();
        let area: Vec<f64> = props.iter().map(|p| p.area).collect();
        let breadth: Vec<f64> = props.iter().map(|p| 2.0 * p.half_breadth).collect();
        let col = |f: &dyn Fn(usize) -> f64| -> Vec<f64> { (0..n).map(f).collect() };
        let volume = simpson_uneven(&xs, &area);
        let mx = simpson_uneven(&xs, &col(&|i| xs[i] * area[i]));
        let mz = simpson_uneven(&xs, &col(&|i| props[i].moment_z));
        let awp = simpson_uneven(&xs, &breadth);
        let m1 = simpson_uneven(&xs, &col(&|i| xs[i] * breadth[i]));
        let m2 = simpson_uneven(&xs, &col(&|i| xs[i] * xs[i] * breadth[i]));
        let xo = self.mass.lcg;
        let lcb = ratio(mx, volume);
        let kb = ratio(mz, volume);
        let lcf = ratio(m1, awp);
        let i_long = m2 - awp * lcf * lcf;
        let m_wp_o = m1 - xo * awp;
        let i_wp_o = m2 - 2.0 * xo * m1 + xo * xo * awp;
        let beam = breadth.iter().cloned().fold(0.0, f64::max);
        let area_mid = interp(&xs, &area, 0.0);
        let beam_mid = interp(&xs, &breadth, 0.0);
        let rg = self.rho * self.g;
        let kg = self.mass.vcg;
        Hydrostatics {
            lpp: self.lpp,
            beam,
            draft: draft_mid,
            trim,
            volume,
            displacement: self.rho * volume,
            cb: ratio(volume, self.lpp * beam * draft_mid),
            cm: ratio(area_mid, beam_mid * draft_mid),
            cwp: ratio(awp, self.lpp * beam),
            cp: ratio(volume, area_mid * self.lpp),
            lcb,
            kb,
            awp,
            lcf,
            i_long,
            bml: ratio(i_long, volume),
            gml: if volume > 0.0 {
                kb + i_long / volume - kg
            } else {
                0.0
            },
            c33: rg * awp,
            c35: -rg * m_wp_o,
            c55: rg * i_wp_o
                + if volume > 0.0 {
                    rg * volume * (kb - kg)
                } else {
                    0.0
                },
            origin_x: xo,
        }
    }

    /// [`Hull::hydrostatics_at`] with non-finite `draft_mid` or `trim` rejected as a typed error.
    pub fn checked_hydrostatics_at(
        &self,
        draft_mid: f64,
        trim: f64,
    ) -> Result<Hydrostatics, HullError> {
        for (field, value) in [("draft_mid", draft_mid), ("trim", trim)] {
            if !value.is_finite() {
                return Err(HullError::InvalidValue {
                    file: self.name.clone(),
                    field: field.into(),
                    value,
                    reason: "must be a finite number".into(),
                });
            }
        }
        Ok(self.hydrostatics_at(draft_mid, trim))
    }

    /// Free-floating equilibrium for the hull's mass and centre of gravity: the midship draft and
    /// trim where ρ∇ = m and the buoyancy acts on the vertical through G (small-angle form
    /// `LCB − LCG + (KB − KG)·θ = 0`, ship axes). Newton iteration from the design draft with a
    /// Jacobian built from the waterplane (dV/dT = A_wp, dV/dθ = M_wp about midship) and finite
    /// differences of the moment.
    pub fn equilibrium(&self) -> Result<Equilibrium, HullError> {
        self.equilibrium_from(self.draft, 0.0)
    }

    /// [`Hull::equilibrium`] started from midship draft `draft_mid` \[m\] and trim `trim` \[rad\].
    pub fn equilibrium_from(&self, draft_mid: f64, trim: f64) -> Result<Equilibrium, HullError> {
        let target_v = self.mass.mass / self.rho;
        let (lcg, kg) = (self.mass.lcg, self.mass.vcg);
        let residual = |h: &Hydrostatics| {
            (
                h.volume - target_v,
                h.volume * (h.lcb - lcg + (h.kb - kg) * h.trim),
            )
        };
        let deck = self
            .stations
            .iter()
            .map(|s| s.deck_z())
            .fold(f64::NEG_INFINITY, f64::max);
        let v_max = self.hydrostatics_at(deck, 0.0).volume;
        if target_v > v_max {
            return Err(HullError::NoEquilibrium {
                name: self.name.clone(),
                reason: format!(
                    "mass {} kg exceeds the displacement {} kg with the whole hull immersed",
                    self.mass.mass,
                    self.rho * v_max
                ),
            });
        }
        let (mut d, mut t) = (draft_mid, trim);
        let scale_v = target_v.max(f64::MIN_POSITIVE);
        for it in 0..50 {
            let h = self.hydrostatics_at(d, t);
            let (r1, r2) = residual(&h);
            if !(r1.is_finite() && r2.is_finite()) {
                break;
            }
            if r1.abs() <= 1e-10 * scale_v && r2.abs() <= 1e-10 * scale_v * self.lpp {
                return Ok(Equilibrium {
                    draft: d,
                    trim: t,
                    iterations: it,
                    hydrostatics: h,
                });
            }
            let dd = 1e-6 * self.draft;
            let dt = 1e-6 * self.draft / self.lpp;
            let hd = self.hydrostatics_at(d + dd, t);
            let ht = self.hydrostatics_at(d, t + dt);
            let (a1, a2) = residual(&hd);
            let (b1, b2) = residual(&ht);
            let j11 = (a1 - r1) / dd;
            let j21 = (a2 - r2) / dd;
            let j12 = (b1 - r1) / dt;
            let j22 = (b2 - r2) / dt;
            let det = j11 * j22 - j12 * j21;
            if !det.is_finite() || det == 0.0 {
                break;
            }
            let mut sd = -(j22 * r1 - j12 * r2) / det;
            let mut st = -(-j21 * r1 + j11 * r2) / det;
            // Limit steps to keep the waterline on the hull.
            let lim_d = 0.2 * self.draft;
            let lim_t = 0.2 * self.draft / self.lpp;
            let f = (sd.abs() / lim_d).max(st.abs() / lim_t).max(1.0);
            sd /= f;
            st /= f;
            d += sd;
            t += st;
        }
        Err(HullError::NoEquilibrium {
            name: self.name.clone(),
            reason: format!("last draft {d} m, trim {t} rad"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simpson_uneven_is_exact_for_quadratics_on_uneven_grids() {
        // ∫_{-1}^{2} (3x² − 2x + 1) dx = [x³ − x² + x] = (8 − 4 + 2) − (−1 − 1 − 1) = 9.
        let f = |x: f64| 3.0 * x * x - 2.0 * x + 1.0;
        for xs in [
            vec![-1.0, -0.3, 0.1, 0.9, 2.0],      // even number of intervals
            vec![-1.0, -0.7, 0.2, 0.5, 1.1, 2.0], // odd: last-interval correction
            vec![-1.0, 0.5, 2.0],
        ] {
            let fs: Vec<f64> = xs.iter().map(|&x| f(x)).collect();
            let v = simpson_uneven(&xs, &fs);
            let w: f64 = simpson_weights(&xs)
                .iter()
                .zip(&fs)
                .map(|(a, b)| a * b)
                .sum();
            // Exact rule: only round-off (1e-13).
            assert!((v - 9.0).abs() < 1e-13, "{xs:?}: {v}");
            assert!((w - 9.0).abs() < 1e-13, "{xs:?}: {w}");
        }
        // Cubic on equal pairs: ∫_0^2 x³ dx = 4.
        let xs = [0.0, 0.5, 1.0, 1.5, 2.0];
        let fs: Vec<f64> = xs.iter().map(|x| x * x * x).collect();
        assert!((simpson_uneven(&xs, &fs) - 4.0).abs() < 1e-14);
    }
}
