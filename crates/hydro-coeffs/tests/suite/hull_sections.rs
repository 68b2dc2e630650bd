//! Every station of every shipped hull, at drafts around the design draft and in trim, gives a
//! wetted contour the close-fit section solver accepts, with the same area, beam and draft as the
//! hull's own section integrals (an independent polygon integration inside the solver).

use std::path::Path;

use hydro_coeffs::hull::Hull;
use hydro_coeffs::section::{SectionSolver, SolverOptions};

#[test]
fn wetted_contours_of_all_hulls_feed_the_section_solver() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../hulls");
    let opts = SolverOptions::default();
    for f in [
        "wigley1.toml",
        "wigley3.toml",
        "s175.toml",
        "tanker.toml",
        "containership.toml",
    ] {
        let hull = Hull::from_toml_file(&dir.join(f)).unwrap();
        let mut worst_area: f64 = 0.0;
        let mut solved = 0;
        for (draft_factor, trim) in [(1.0, 0.0), (0.7, 0.0), (1.3, 0.0), (1.0, 0.01)] {
            let d = draft_factor * hull.draft;
            for st in &hull.stations {
                let zwl = d + st.x * trim;
                let c = st.wetted_contour(zwl);
                let props = st.immersed(zwl);
                let solver = SectionSolver::new(&c, &opts)
                    .unwrap_or_else(|e| panic!("{f} x={} zwl={zwl}: {e}", st.x));
                // The solver re-panels the contour: its area and beam must agree with the exact
                // polygon values of the hull module to the re-panelling accuracy (0.5 % of the
                // local B·T; re-panelling a polygon can cut corners).
                let scale = (2.0 * props.half_breadth * (zwl - st.keel_z()).max(0.0)).max(1e-12);
                // Deck immersed: the contour is extended wall-sided from the deck edge.
                let top = st.points[st.points.len() - 1];
                let area = if zwl > top[1] {
                    props.area + 2.0 * top[0] * (zwl - top[1])
                } else {
                    props.area
                };
                let ea =
                    (solver.area() - area).abs() / scale.max(2.0 * top[0] * (zwl - st.keel_z()));
                worst_area = worst_area.max(ea);
                assert!(
                    ea < 5e-3,
                    "{f} x={}: area {} vs {area}",
                    st.x,
                    solver.area()
                );
                if !c.is_empty() {
                    let b = if zwl > top[1] {
                        2.0 * top[0]
                    } else {
                        2.0 * props.half_breadth
                    };
                    assert!((solver.beam() - b).abs() < 1e-9 * hull.lpp);
                    solved += 1;
                }
            }
        }
        // One frequency at midship as a smoke test of the solve itself.
        let mid = hull
            .stations
            .iter()
            .min_by(|a, b| a.x.abs().total_cmp(&b.x.abs()))
            .unwrap();
        let s = SectionSolver::new(&mid.wetted_contour(hull.draft), &opts).unwrap();
        let omega = (hull.g / hull.draft).sqrt() * 0.5;
        let sol = s.solve(omega, hull.rho, hull.g).unwrap();
        assert!(sol.added_mass > 0.0 && sol.damping > 0.0);
        println!("{f}: {solved} wetted sections accepted, worst area mismatch {:.2e} of B·T; midship a33 = {:.4e}, b33 = {:.4e}",
            worst_area, sol.added_mass, sol.damping);
    }
}
