//! Spanwise integration over a doublet line of a polynomial numerator against the
//! planar (`1 / r1^2`) and non-planar (`1 / r1^4`) singular denominators.
//!
//! The numerator is fitted by a polynomial in the spanwise coordinate `eta` of the
//! sending box's doublet line (`-e <= eta <= e`): a parabola through three points
//! (Rodden, Giesing & Kalman 1971) or a quartic through five points (Rodden, Taylor &
//! McIntosh 1998). With `t = eta - ybar` and `r1^2 = t^2 + zbar^2` the integrals
//! `J_j = int t^j / (t^2 + z^2)` and `G_j = int t^j / (t^2 + z^2)^2` follow from
//! `J_0`, `J_1`, `G_0`, `G_1` by the recursions `J_j = int t^{j-2} - z^2 J_{j-2}` and
//! `G_j = J_{j-2} - z^2 G_{j-2}`; this is the closed form of the cited papers written in
//! the shifted variable.
//!
//! Coplanar points (`|zbar| <= 0.001 e`, the NASTRAN threshold quoted by Rodden) take
//! Hadamard's finite part of `J_0` and no non-planar contribution. For nearly coplanar
//! points inside the strip, the parabolic method (Rodden 1971, eq. 32) also keeps the
//! finite part while `|2 e z / (y^2 + z^2 - e^2)| <= 0.3`; the quartic method (Rodden
//! 1998, eqs. 22-25) keeps the full value including the `pi / |z|` term.

use super::lanes::{select, splat, C4, F4};

/// Spanwise integrals of one (receiving point, doublet line) pair, on four lanes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LineIntegrals {
    /// `J_0 .. J_4` (planar denominator).
    pub j: [F4; 5],
    /// `G_0 .. G_4` (non-planar denominator); meaningless in the `coplanar` lanes, and not
    /// computed when all lanes are coplanar.
    pub g: [F4; 5],
    /// Mask of the lanes whose point is (numerically) in the plane of the doublet line.
    pub coplanar: F4,
}

/// Integrals for receiving points at `(ybar, zbar)` relative to the doublet-line centre,
/// half-span `e`; `keep_finite_part_near` selects the parabolic method's near-plane rule.
#[inline(always)]
pub(crate) fn line_integrals(
    ybar: F4,
    zbar: F4,
    e: f64,
    keep_finite_part_near: bool,
) -> LineIntegrals {
    let zero = F4::ZERO;
    let ta = -ybar - e;
    let tb = -ybar + e;
    let az = zbar.abs();
    let coplanar = az.simd_le(splat(1e-3 * e));
    let z2 = select(coplanar, zero, zbar * zbar);
    let dsq = ybar * ybar + z2 - e * e;
    let two_e_z = az * (2.0 * e);
    let mut j0 = two_e_z.atan2(dsq) / az;
    if keep_finite_part_near {
        let ratio = two_e_z / dsq;
        j0 = select(ratio.abs().simd_le(splat(0.3)), ratio.atan() / az, j0);
    }
    let j0 = select(coplanar, (2.0 * e) / dsq, j0);
    let qa = ta * ta + z2;
    let qb = tb * tb + z2;
    let j1 = (qb / qa).ln() * 0.5;
    let j2 = (tb - ta) - z2 * j0;
    let j3 = (tb * tb - ta * ta) * 0.5 - z2 * j1;
    let j4 = (tb * tb * tb - ta * ta * ta) * (1.0 / 3.0) - z2 * j2;
    let mut g = [zero; 5];
    if !coplanar.all() {
        g[0] = (tb / qb - ta / qa + j0) / (z2 * 2.0);
        g[1] = (qb.recip() - qa.recip()) * -0.5;
        g[2] = j0 - z2 * g[0];
        g[3] = j1 - z2 * g[1];
        g[4] = j2 - z2 * g[2];
    }
    LineIntegrals {
        j: [j0, j1, j2, j3, j4],
        g,
        coplanar,
    }
}

/// Coefficients `c_0 .. c_4` of `sum c_m eta^m` through values at `eta = -e, 0, e` (three
/// values: parabola, Rodden 1971 eqs. 28-30) or `-e, -e/2, 0, e/2, e` (five values:
/// quartic, Rodden 1998 eqs. 15-19).
#[inline(always)]
pub(crate) fn fit(values: &[C4], e: f64) -> [C4; 5] {
    let z = C4::ZERO;
    match values {
        [pm, p0, pp] => [
            *p0,
            (*pp - *pm) * (1.0 / (2.0 * e)),
            (*pm - *p0 * 2.0 + *pp) * (1.0 / (2.0 * e * e)),
            z,
            z,
        ],
        [pm, pmh, p0, pph, pp] => {
            let e2 = e * e;
            [
                *p0,
                (*pm - *pmh * 8.0 + *pph * 8.0 - *pp) * (1.0 / (6.0 * e)),
                (*pm - *pmh * 16.0 + *p0 * 30.0 - *pph * 16.0 + *pp) * (-1.0 / (6.0 * e2)),
                (*pm - *pmh * 2.0 + *pph * 2.0 - *pp) * (-2.0 / (3.0 * e2 * e)),
                (*pm - *pmh * 4.0 + *p0 * 6.0 - *pph * 4.0 + *pp) * (2.0 / (3.0 * e2 * e2)),
            ]
        }
        _ => unreachable!("three or five stations"),
    }
}

/// `int_{-e}^{e} sum c_m eta^m / (...)` given the integrals in `t = eta - ybar`: the
/// polynomial is re-expanded about `ybar` (binomial shift) and dotted with `ints`.
#[inline(always)]
pub(crate) fn integrate_shifted(c: &[C4; 5], ybar: F4, ints: &[F4; 5]) -> C4 {
    let y = ybar;
    let y2 = y * y;
    let q0 = c[0] + c[1] * y + c[2] * y2 + c[3] * (y2 * y) + c[4] * (y2 * y2);
    let q1 = c[1] + c[2] * (y * 2.0) + c[3] * (y2 * 3.0) + c[4] * (y2 * y * 4.0);
    let q2 = c[2] + c[3] * (y * 3.0) + c[4] * (y2 * 6.0);
    let q3 = c[3] + c[4] * (y * 4.0);
    let q4 = c[4];
    q0 * ints[0] + q1 * ints[1] + q2 * ints[2] + q3 * ints[3] + q4 * ints[4]
}
