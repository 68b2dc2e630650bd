//! Dense LU solves (faer, sequential) and the reciprocal-condition estimate.

use crate::C64;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor as lu_factor, solve as lu_solve};
use faer::perm::PermRef;
use faer::traits::ComplexField;
use faer::{Conj, Mat, MatRef, Par};

/// LU-factor `a` in place (partial pivoting, sequential) and hand the factors, the row
/// permutation and a scratch stack large enough for one-column solves (plain and transposed) to
/// `then`.
fn with_lu<T: ComplexField, R>(
    a: &mut Mat<T>,
    then: impl FnOnce(MatRef<'_, T>, PermRef<'_, usize>, &mut MemStack) -> R,
) -> R {
    let n = a.nrows();
    let mut perm = vec![0usize; n];
    let mut perm_inv = vec![0usize; n];
    let req = lu_factor::lu_in_place_scratch::<usize, T>(n, n, Par::Seq, Default::default())
        .or(lu_solve::solve_in_place_scratch::<usize, T>(n, 1, Par::Seq))
        .or(lu_solve::solve_transpose_in_place_scratch::<usize, T>(
            n,
            1,
            Par::Seq,
        ));
    let mut buf = MemBuffer::new(req);
    let stack = MemStack::new(&mut buf);
    let (_, p) = lu_factor::lu_in_place(
        a.as_mut(),
        &mut perm,
        &mut perm_inv,
        Par::Seq,
        stack,
        Default::default(),
    );
    then(a.as_ref(), p, stack)
}

pub(super) fn lu_solve_real(a: &mut Mat<f64>, rhs: &mut Mat<f64>) {
    with_lu(a, |lu, p, stack| {
        lu_solve::solve_in_place(lu, lu, p, rhs.as_mut(), Par::Seq, stack)
    });
}

/// Solve in place; returns an estimate of σ_min/‖A‖_F by three steps of inverse iteration on
/// `(A^H A)^{-1}`.
pub(super) fn lu_solve_complex(a: &mut Mat<C64>, rhs: &mut Mat<C64>, frob: f64) -> f64 {
    with_lu(a, |lu, p, stack| {
        lu_solve::solve_in_place(lu, lu, p, rhs.as_mut(), Par::Seq, stack);
        smallest_singular_ratio(lu, p, stack, frob)
    })
}

/// σ_min/‖A‖_F from the LU factors of A by inverse iteration.
fn smallest_singular_ratio(
    a: MatRef<'_, C64>,
    p: PermRef<'_, usize>,
    stack: &mut MemStack,
    frob: f64,
) -> f64 {
    let n = a.nrows();
    // Inverse iteration for the smallest singular value.
    let mut v = Mat::<C64>::zeros(n, 1);
    for i in 0..n {
        // a fixed, non-special start vector
        v[(i, 0)] = C64::new(1.0 + 0.37 * (i as f64).sin(), 0.21 * (i as f64).cos());
    }
    let mut lambda = 0.0;
    for _ in 0..3 {
        let nv = v.norm_l2();
        if !(nv > 0.0 && nv.is_finite()) {
            return 0.0;
        }
        for i in 0..n {
            v[(i, 0)] /= nv;
        }
        lu_solve::solve_transpose_in_place_with_conj(
            a,
            a,
            p,
            Conj::Yes,
            v.as_mut(),
            Par::Seq,
            stack,
        );
        lu_solve::solve_in_place(a, a, p, v.as_mut(), Par::Seq, stack);
        lambda = v.norm_l2();
    }
    if !(lambda > 0.0 && lambda.is_finite()) || frob == 0.0 {
        return 0.0;
    }
    (1.0 / lambda.sqrt()) / frob
}
