//! From the normalwash matrix `D_jj` to pressures: the AIC `Q_jj = -D_jj^{-1}` explicitly,
//! or `Delta Cp = -D_jj^{-1} w` for given normalwash columns by LU solves (NASTRAN's DECOMP
//! and FBS of AJJ), a third of the work of the explicit inverse.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::linalg::matmul::triangular::{matmul, BlockStructure};
use faer::linalg::triangular_inverse::{invert_unit_lower_triangular, invert_upper_triangular};
use faer::perm::PermRef;
use faer::{Accum, Mat, MatMut, Par};
use num_complex::Complex64 as c64;

use super::AeroError;

/// `D_jj = P^T L U`, LU with partial pivoting in place (faer), `L` unit lower and `U` upper
/// sharing `lu`, the storage of `D_jj`.
struct Factored<'a> {
    lu: MatMut<'a, c64>,
    fwd: Vec<usize>,
    bwd: Vec<usize>,
}

impl<'a> Factored<'a> {
    /// A non-finite pivot, or one below `1e-13` of the largest (coincident boxes give exactly
    /// dependent rows only in exact arithmetic), is [`AeroError::SingularNormalwash`].
    fn new(mut d: MatMut<'a, c64>, par: Par) -> Result<Factored<'a>, AeroError> {
        let n = d.nrows();
        let mut fwd = vec![0usize; n];
        let mut bwd = vec![0usize; n];
        let mut mem = MemBuffer::new(factor::lu_in_place_scratch::<usize, c64>(
            n,
            n,
            par,
            Default::default(),
        ));
        factor::lu_in_place(
            d.as_mut(),
            &mut fwd,
            &mut bwd,
            par,
            MemStack::new(&mut mem),
            Default::default(),
        );
        let largest = (0..n).map(|i| d[(i, i)].norm()).fold(0.0, f64::max);
        for i in 0..n {
            let u = d[(i, i)];
            if !(u.re.is_finite() && u.im.is_finite()) || u.norm() <= 1e-13 * largest {
                return Err(AeroError::SingularNormalwash { index: i });
            }
        }
        Ok(Factored { lu: d, fwd, bwd })
    }

    fn perm(&self) -> PermRef<'_, usize> {
        PermRef::new_checked(&self.fwd, &self.bwd, self.fwd.len())
    }

    /// `-D^{-1}`: faer's `lu::partial_pivoting::inverse` (triangular inverses and their
    /// product: with the LU `n^3` complex multiply-adds, against `4/3 n^3` for solving
    /// against `I`),
    /// with the factored matrix's own storage reused for the product (the result the only
    /// further n x n matrix).
    fn negative_inverse(self, par: Par) -> Result<Mat<c64>, AeroError> {
        let n = self.lu.nrows();
        let mut x = Mat::<c64>::zeros(n, n);
        invert_unit_lower_triangular(x.as_mut(), self.lu.as_ref(), par);
        invert_upper_triangular(x.as_mut(), self.lu.as_ref(), par);
        let Factored { mut lu, fwd, bwd } = self;
        matmul(
            lu.as_mut(),
            BlockStructure::Rectangular,
            Accum::Replace,
            x.as_ref(),
            BlockStructure::TriangularUpper,
            x.as_ref(),
            BlockStructure::UnitTriangularLower,
            c64::new(-1.0, 0.0),
            par,
        );
        let perm = PermRef::new_checked(&fwd, &bwd, n);
        faer::perm::permute_cols(x.as_mut(), lu.as_ref(), perm.inverse());
        finite(x)
    }

    /// `-D^{-1} w`.
    fn solve_negative(&self, w: &Mat<c64>, par: Par) -> Result<Mat<c64>, AeroError> {
        let n = self.lu.nrows();
        let mut x = -w;
        let mut mem = MemBuffer::new(solve::solve_in_place_scratch::<usize, c64>(
            n,
            w.ncols(),
            par,
        ));
        solve::solve_in_place(
            self.lu.as_ref(),
            self.lu.as_ref(),
            self.perm(),
            x.as_mut(),
            par,
            MemStack::new(&mut mem),
        );
        finite(x)
    }
}

/// `x`, or [`AeroError::SingularNormalwash`] at its first non-finite row.
fn finite(x: Mat<c64>) -> Result<Mat<c64>, AeroError> {
    for j in 0..x.ncols() {
        for i in 0..x.nrows() {
            let v = x[(i, j)];
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(AeroError::SingularNormalwash { index: i });
            }
        }
    }
    Ok(x)
}

/// AIC from a normalwash matrix: `Q_jj = -D_jj^{-1}` (n x n). A singular `D_jj` (see
/// [`AeroError::SingularNormalwash`]) or a non-finite result is an error.
pub fn aic_from_normalwash(mut d: Mat<c64>) -> Result<Mat<c64>, AeroError> {
    aic_with(d.as_mut(), faer::get_global_parallelism())
}

/// [`aic_from_normalwash`] on `par` threads, overwriting `d`.
pub(super) fn aic_with(d: MatMut<'_, c64>, par: Par) -> Result<Mat<c64>, AeroError> {
    Factored::new(d, par)?.negative_inverse(par)
}

/// Pressures `Delta Cp = Q_jj w = -D_jj^{-1} w` for the normalwash columns `w` (n x m), by
/// LU solves.
pub fn pressures_from_normalwash(mut d: Mat<c64>, w: &Mat<c64>) -> Result<Mat<c64>, AeroError> {
    pressures_with(d.as_mut(), w, faer::get_global_parallelism())
}

/// [`pressures_from_normalwash`] on `par` threads, overwriting `d`.
pub(super) fn pressures_with(
    d: MatMut<'_, c64>,
    w: &Mat<c64>,
    par: Par,
) -> Result<Mat<c64>, AeroError> {
    Factored::new(d, par)?.solve_negative(w, par)
}
