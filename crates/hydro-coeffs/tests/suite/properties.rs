//! Property tests of the hull geometry on random hulls (a fixed-seed generator, so every run
//! checks the same cases and a failure is reproducible; the case is printed). Invariants that
//! hold exactly for any hull, whatever its form:
//! * the immersed volume never decreases when the draft increases;
//! * scaling every length by s scales volume by s³, waterplane area by s², its longitudinal
//!   inertia by s⁴, the heave stiffness by s² and the pitch stiffness by s⁴;
//! * a fore-aft symmetric hull (each station mirrored x → −x, LCG at midship) has no heave–pitch
//!   coupling at zero speed: A35, A53, B35, B53, C35 vanish; and mirroring an asymmetric hull flips
//!   the sign of the couplings and leaves the diagonal terms unchanged.

use hydro_coeffs::hull::{Hull, HullParts, MassProperties, Station};
use hydro_coeffs::section::SolverOptions;
use hydro_coeffs::strip::{StripModel, StripOptions};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        // xorshift64*, mapped to [0, 1)
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// One random station: keel on the centreline at a small rise, then points with z strictly
/// increasing up to the deck at 2T and random half-breadths (flare, tumblehome and bulbs allowed).
fn station(rng: &mut Rng, x: f64, draft: f64, beam: f64) -> Station {
    let n = 2 + (rng.next() * 6.0) as usize;
    let mut z = rng.range(0.0, 0.3) * draft;
    let mut points = vec![[0.0, z]];
    for i in 0..n {
        let top = i + 1 == n;
        z = if top {
            2.0 * draft
        } else {
            z + rng.range(0.05, 0.6) * draft
        }
        .max(z + 1e-3 * draft);
        points.push([rng.range(0.05, 0.5) * beam, z]);
    }
    Station { x, points }
}

fn random_hull(rng: &mut Rng, stations: usize) -> Hull {
    let lpp = rng.range(20.0, 300.0);
    let draft = rng.range(0.03, 0.1) * lpp;
    let beam = rng.range(0.1, 0.2) * lpp;
    let stations = (0..stations)
        .map(|i| {
            let x = -0.5 * lpp + lpp * i as f64 / (stations - 1) as f64;
            station(rng, x, draft, beam)
        })
        .collect();
    let parts = HullParts {
        name: "random".into(),
        lpp,
        draft,
        rho: 1025.0,
        g: 9.81,
        mass: MassProperties {
            mass: 1.0,
            lcg: rng.range(-0.05, 0.05) * lpp,
            vcg: draft,
            kyy: 0.25 * lpp,
        },
        speed: 0.0,
        stations,
    };
    Hull::new(parts, "random").expect("generated hull is valid")
}

#[test]
fn volume_is_monotone_in_draft() {
    let mut rng = Rng(0x5eed_0001);
    for case in 0..200 {
        let hull = random_hull(&mut rng, 5 + case % 9);
        let deck = 2.0 * hull.draft;
        let mut last: f64 = 0.0;
        for k in 0..=60 {
            let d = deck * 1.1 * k as f64 / 60.0;
            let v = hull.hydrostatics_at(d, 0.0).volume;
            // Exact property of the polygon areas; Simpson weights on these even grids are
            // positive, so the integral inherits it. 1e-12 relative allows round-off only.
            assert!(
                v >= last - 1e-12 * last.abs(),
                "case {case}: volume {v} at draft {d} below {last}"
            );
            last = v;
        }
    }
    println!("200 random hulls: volume non-decreasing over 61 drafts each");
}

#[test]
fn scaling_by_s_scales_volume_by_s_cubed() {
    let mut rng = Rng(0x5eed_0002);
    let mut worst: f64 = 0.0;
    for case in 0..100 {
        let hull = random_hull(&mut rng, 5 + case % 9);
        let s = rng.range(0.01, 50.0);
        let mut scaled = hull.clone().into_parts();
        scaled.lpp *= s;
        scaled.draft *= s;
        scaled.mass.lcg *= s;
        scaled.mass.vcg *= s;
        scaled.mass.kyy *= s;
        for st in &mut scaled.stations {
            st.x *= s;
            for p in &mut st.points {
                p[0] *= s;
                p[1] *= s;
            }
        }
        let scaled = Hull::new(scaled, "scaled").unwrap();
        let (a, b) = (hull.hydrostatics(), scaled.hydrostatics());
        for (name, x, y, power) in [
            ("volume", a.volume, b.volume, 3),
            ("awp", a.awp, b.awp, 2),
            ("i_long", a.i_long, b.i_long, 4),
            ("c33", a.c33, b.c33, 2),
            ("c55", a.c55, b.c55, 4),
            ("lcb", a.lcb, b.lcb, 1),
            ("kb", a.kb, b.kb, 1),
        ] {
            let want = x * s.powi(power);
            let err = (y - want).abs() / want.abs().max(1e-300);
            worst = worst.max(err);
            // Scaling is exact in real arithmetic; 1e-11 relative covers the round-off of the
            // shoelace and Simpson sums (≈ 10 ulp per operation over tens of terms).
            assert!(
                err < 1e-11 || (y - want).abs() < 1e-9 * s.powi(power) * hull.lpp.powi(power),
                "case {case}, s = {s}: {name} {y} vs s^{power}·{x} = {want} (rel. {err:e})"
            );
        }
    }
    println!("100 random hulls, s in [0.01, 50]: worst relative scaling error {worst:.2e}");
}

/// The hull mirrored fore-aft: x → −x, stations re-ordered, LCG mirrored.
fn mirrored(hull: &Hull) -> Hull {
    let mut m = hull.clone().into_parts();
    m.stations = hull
        .stations
        .iter()
        .rev()
        .map(|s| Station {
            x: -s.x,
            points: s.points.clone(),
        })
        .collect();
    m.mass.lcg = -hull.mass.lcg;
    Hull::new(m, "mirrored").unwrap()
}

/// A fore-aft symmetric hull: the stations aft of midship mirrored forward (odd count).
fn symmetric(rng: &mut Rng, half: usize) -> Hull {
    let mut hull = random_hull(rng, 2 * half + 1).into_parts();
    let n = hull.stations.len();
    for i in 0..half {
        let aft = hull.stations[i].points.clone();
        hull.stations[n - 1 - i].points = aft;
    }
    hull.mass.lcg = 0.0;
    Hull::new(hull, "symmetric").unwrap()
}

fn strip(hull: &Hull) -> StripModel {
    let options = StripOptions {
        solver: SolverOptions {
            segments: 16,
            ..SolverOptions::default()
        },
        ..StripOptions::default()
    };
    StripModel::new(hull, &options).expect("strip model")
}

#[test]
fn fore_aft_mirror_couplings_at_zero_speed() {
    let mut rng = Rng(0x5eed_0003);
    let mut worst_sym: f64 = 0.0;
    let mut worst_flip: f64 = 0.0;
    for case in 0..6 {
        // Symmetric hull: couplings vanish.
        let hull = symmetric(&mut rng, 2 + case % 3);
        let model = strip(&hull);
        let omega = rng.range(0.3, 1.5) * (hull.g / hull.lpp).sqrt() * 3.0;
        let (a, b) = model.coefficients(omega, 0.0).unwrap();
        let c = model.restoring();
        let scale = |m: nalgebra::Matrix2<f64>| (m[(0, 0)] * m[(1, 1)]).abs().sqrt();
        for (name, m) in [("A", a), ("B", b), ("C", c)] {
            let rel = m[(0, 1)].abs().max(m[(1, 0)].abs()) / scale(m);
            worst_sym = worst_sym.max(rel);
            // Exact zero by symmetry; 1e-12 of √(m33·m55) is round-off of the station sums.
            assert!(
                rel < 1e-12,
                "case {case}: {name}35/{name}53 = {m} (rel. {rel:e})"
            );
        }
        // Asymmetric hull and its mirror: couplings flip, diagonals stay. Odd station counts
        // only: with an even count the composite Simpson rule along x (`simpson_uneven`) treats
        // its leftover interval at one end, so the rule itself is not mirror-symmetric (on a
        // coarse random 6-station hull A33 of the mirror differed by 14%) — a property of the
        // quadrature, not of the hull.
        let hull = random_hull(&mut rng, 5 + 2 * (case % 3));
        let (m1, m2) = (strip(&hull), strip(&mirrored(&hull)));
        let (a1, b1) = m1.coefficients(omega, 0.0).unwrap();
        let (a2, b2) = m2.coefficients(omega, 0.0).unwrap();
        for (name, x, y) in [("A", a1, a2), ("B", b1, b2)] {
            let s = scale(x);
            for (i, j, sign) in [(0, 0, 1.0), (1, 1, 1.0), (0, 1, -1.0), (1, 0, -1.0)] {
                let rel = (y[(i, j)] - sign * x[(i, j)]).abs() / s;
                worst_flip = worst_flip.max(rel);
                // The mirrored hull has the same sections at mirrored x (same 2-D solves), so
                // only the order of the sums differs: 1e-12 relative.
                assert!(
                    rel < 1e-12,
                    "case {case}: {name}[{i}{j}] {} vs {}·{} (rel. {rel:e})",
                    y[(i, j)],
                    sign,
                    x[(i, j)]
                );
            }
        }
    }
    println!(
        "fore-aft symmetry at U = 0: worst |coupling|/√(diag product) {worst_sym:.2e}; \
         mirrored asymmetric hulls: worst deviation from the sign flip {worst_flip:.2e}"
    );
}
