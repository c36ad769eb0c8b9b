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
//!
//! The fit and the integration are linear in the station values: [`station_weights`] gives
//! the integral as a weighted sum of them, the weights independent of the reduced frequency.

use super::lanes::{select, splat, F4};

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

/// The stations' `eta / e` along a doublet line for `n = 3` (parabola) or `5` (quartic)
/// stations, in the order of [`station_weights`].
pub(crate) fn station_fractions(n: usize) -> &'static [f64] {
    match n {
        3 => &[-1.0, 0.0, 1.0],
        5 => &[-1.0, -0.5, 0.0, 0.5, 1.0],
        _ => unreachable!("three or five stations"),
    }
}

/// Weights `w_s` of the values at the stations (`eta = -e, 0, e` for `N = 3`, the
/// parabola of Rodden 1971 eqs. 28-30; `-e, -e/2, 0, e/2, e` for `N = 5`, the quartic of
/// Rodden 1998 eqs. 15-19) such that `sum_s w_s P(eta_s) = int_{-e}^{e} P(eta) / (...)` for
/// the polynomial `P` through those values, given the integrals `ints` in `t = eta - ybar`.
///
/// The moments `v_m = int eta^m / (...)` follow from `ints` by the binomial theorem
/// (`eta = t + ybar`); the weights are the fit's coefficient formulas transposed onto them.
/// They do not depend on the reduced frequency.
#[inline(always)]
pub(crate) fn station_weights<const N: usize>(ints: &[F4; 5], ybar: F4, e: f64) -> [F4; N] {
    let y = ybar;
    let y2 = y * y;
    let [i0, i1, i2, i3, i4] = *ints;
    let v0 = i0;
    let v1 = i1 + y * i0;
    let v2 = i2 + y * i1 * 2.0 + y2 * i0;
    let mut w = [F4::ZERO; N];
    match N {
        3 => {
            let a1 = v1 * (1.0 / (2.0 * e));
            let a2 = v2 * (1.0 / (2.0 * e * e));
            w[0] = a2 - a1;
            w[1] = v0 - a2 * 2.0;
            w[2] = a1 + a2;
        }
        5 => {
            let v3 = i3 + y * i2 * 3.0 + y2 * i1 * 3.0 + y2 * y * i0;
            let v4 = i4 + y * i3 * 4.0 + y2 * i2 * 6.0 + y2 * y * i1 * 4.0 + y2 * y2 * i0;
            let e2 = e * e;
            let a1 = v1 * (1.0 / (6.0 * e));
            let a2 = v2 * (-1.0 / (6.0 * e2));
            let a3 = v3 * (-2.0 / (3.0 * e2 * e));
            let a4 = v4 * (2.0 / (3.0 * e2 * e2));
            w[0] = a1 + a2 + a3 + a4;
            w[1] = a1 * -8.0 - a2 * 16.0 - a3 * 2.0 - a4 * 4.0;
            w[2] = v0 + a2 * 30.0 + a4 * 6.0;
            w[3] = a1 * 8.0 - a2 * 16.0 + a3 * 2.0 - a4 * 4.0;
            w[4] = a2 + a4 - a1 - a3;
        }
        _ => unreachable!("three or five stations"),
    }
    w
}
