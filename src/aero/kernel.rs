//! The oscillatory doublet kernel of the doublet-lattice method.
//!
//! Landahl's form of the subsonic kernel as given by Rodden, Giesing & Kalman (1971),
//! "New developments and applications of the subsonic doublet-lattice method for
//! non-planar configurations", AGARD-CP-80, eqs. 7-16, with the integrals
//!
//! `I1(u1, k1) = int_{u1}^inf e^{-i k1 u} / (1 + u^2)^{3/2} du`,
//! `I2(u1, k1) = int_{u1}^inf e^{-i k1 u} / (1 + u^2)^{5/2} du`,
//!
//! evaluated after integrating by parts with `1 - u / sqrt(1 + u^2)` replaced by a sum of
//! exponentials `sum a_n exp(-p_n u)` (u >= 0):
//! - Laschka (1963): 11 terms, `p_n = 0.372 n` (used with the parabolic DLM, Rodden 1971);
//! - Desmarais (1982, NASA TM-84520): 12 terms, `p_n = 2^n b`, `b = 0.009054814793`
//!   (used with the quartic DLM, Rodden, Taylor & McIntosh 1998, J. Aircraft 35(5)).
//!
//! For `u1 < 0` the symmetry of the integrands gives (Rodden 1971, eqs. A.5, A.9)
//! `I(u1) = 2 Re I(0) - Re I(-u1) + i Im I(-u1)`.
//!
//! Sign: the kernel here is Landahl's (negative downstream of a lifting element, steady
//! value `K10 = -1 - x0 / R`); the DLM module flips it to the physical normalwash sense.

use super::lanes::{select, splat, C4, F4};

/// Laschka's coefficients of `1 - u / sqrt(1 + u^2) ~ sum a_n e^{-0.372 n u}` (Rodden et al.
/// 1971 appendix; also Blair 1992, WL-TR-92-3028, p. 89).
const LASCHKA_A: [f64; 11] = [
    0.24186198, -2.7918027, 24.991079, -111.59196, 271.43549, -305.75288, -41.183630, 545.98537,
    -644.78155, 328.72755, -64.279511,
];
const LASCHKA_C: f64 = 0.372;

/// Desmarais' coefficients of `1 - u / sqrt(1 + u^2) ~ sum a_n e^{-2^n b u}` (Desmarais 1982;
/// Rodden, Taylor & McIntosh 1998, table 1).
const DESMARAIS_A: [f64; 12] = [
    0.000319759140,
    -0.000055461471,
    0.002726074362,
    0.005749551566,
    0.031455895072,
    0.106031126212,
    0.406838011567,
    0.798112357155,
    -0.417749229098,
    0.077480713894,
    -0.012677284771,
    0.001787032960,
];
const DESMARAIS_B: f64 = 0.009054814793;

/// Which exponential approximation of `1 - u / sqrt(1 + u^2)` to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Approximation {
    Laschka,
    Desmarais,
}

impl Approximation {
    /// Exponents `p_n` and coefficients `a_n`, written into fixed arrays (unused tail zero).
    fn terms(self) -> ([f64; 12], [f64; 12], usize) {
        let mut p = [0.0; 12];
        let mut a = [0.0; 12];
        match self {
            Approximation::Laschka => {
                for n in 0..11 {
                    p[n] = LASCHKA_C * (n + 1) as f64;
                    a[n] = LASCHKA_A[n];
                }
                (p, a, 11)
            }
            Approximation::Desmarais => {
                for n in 0..12 {
                    p[n] = DESMARAIS_B * 2f64.powi(n as i32 + 1);
                    a[n] = DESMARAIS_A[n];
                }
                (p, a, 12)
            }
        }
    }

    /// `sum a_n e^{-p_n u}` (the approximation itself), for tests.
    #[cfg(test)]
    pub(crate) fn approx(self, u: f64) -> f64 {
        let (p, a, m) = self.terms();
        (0..m).map(|n| a[n] * (-p[n] * u).exp()).sum()
    }
}

/// Precomputed exponents and coefficients of one approximation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Series {
    approx: Approximation,
    p: [f64; 12],
    /// `p_n^2`.
    pp: [f64; 12],
    a: [f64; 12],
    m: usize,
}

impl Series {
    pub(crate) fn new(approx: Approximation) -> Self {
        let (p, a, m) = approx.terms();
        let pp = p.map(|p| p * p);
        Series {
            approx,
            p,
            pp,
            a,
            m,
        }
    }

    /// `(I1, I2, e^{-i k1 u1}, 1 / sqrt(1 + u1^2))` for any real `u1`, on four lanes.
    ///
    /// One pass over the exponential terms gives, at `u = |u1|`, the sums of Rodden 1971
    /// eqs. A.4 and A.8, `I0 = sum a_n e^{-p_n u} / (p_n + i k1)` and
    /// `J0 = sum a_n e^{-p_n u} [1 / (p_n + i k1)^2 + u / (p_n + i k1)]`, and the same sums at
    /// `u = 0` needed by the reflection for `u1 < 0`; then (eqs. A.1, A.6)
    /// `I1 = [1 - u/sqrt(1+u^2) - i k1 I0] e^{-i k1 u}` and
    /// `3 I2 = [(2 + i k1 u)(1 - u/sqrt(1+u^2)) - u/(1+u^2)^{3/2} - i k1 I0 + k1^2 J0] e^{-i k1 u}`.
    #[inline(always)]
    pub(crate) fn i1_i2(&self, u1: F4, k1: F4) -> (C4, C4, C4, F4) {
        let u = u1.abs();
        let k2 = k1 * k1;
        let zero = F4::ZERO;
        // 1 / (p_n^2 + k1^2) of all terms with one division (Montgomery's batch inversion:
        // prefix products, one reciprocal, back substitution), the kernel's costliest step
        // otherwise.
        let v = self.pp.map(|pp| k2 + pp);
        let mut inv = [zero; 12];
        let mut prefix = v[0];
        inv[0] = prefix;
        for n in 1..self.m {
            prefix *= v[n];
            inv[n] = prefix;
        }
        let mut r = prefix.recip();
        for n in (1..self.m).rev() {
            inv[n] = r * inv[n - 1];
            r *= v[n];
        }
        inv[0] = r;
        let (mut sa, mut sb, mut sc, mut sd) = (zero, zero, zero, zero);
        // e_n = exp(-p_n u) by recurrence: Laschka p_n = n c (powers), Desmarais
        // p_n = 2^n b (squares).
        let mut e = (-self.p[0] * u).exp();
        let q = e;
        let tiny = splat(1e-200);
        for n in 0..self.m {
            let p = splat(self.p[n]);
            let inv = inv[n];
            let d = p.mul_add(p, -k2);
            let w = inv * self.a[n] * e;
            sa = w.mul_add(p, sa);
            sb += w;
            let w2 = w * inv;
            sc = w2.mul_add(d, sc);
            sd = w2.mul_add(p, sd);
            e = match self.approx {
                Approximation::Laschka => e * q,
                Approximation::Desmarais => e * e,
            };
            // Flush to zero before the recurrence reaches subnormal numbers (slow on x86);
            // the remaining terms are below 1e-200 relative.
            e = select(e.simd_lt(tiny), zero, e);
        }
        let i0 = C4::new(sa, -k1 * sb);
        let j0 = C4::new(sc + u * sa, -(2.0 * k1 * sd + u * k1 * sb));
        let s = (u * u + 1.0).sqrt();
        // 1 - u / sqrt(1 + u^2), without cancellation for large u.
        let f = (s * (s + u)).recip();
        let inv_s = f * (s + u);
        let ik1 = C4::new(zero, k1);
        let eiku = C4::cis(-(k1 * u));
        let i1 = (-(ik1 * i0) + f) * eiku;
        let i2 = (C4::new(splat(2.0), k1 * u) * f - u * (inv_s * inv_s * inv_s) - ik1 * i0
            + j0 * k2)
            * eiku
            * (1.0 / 3.0);
        // Reflection for u1 < 0, with the real parts at u = 0:
        // I1(0) = 1 - k1^2 sum a/(p^2+k1^2), 3 I2(0) = 2 - k1^2 (...).
        let neg = u1.simd_lt(zero);
        if !neg.any() {
            return (i1, i2, eiku, inv_s);
        }
        let (mut z1, mut z2) = (zero, zero);
        for n in 0..self.m {
            let p = splat(self.p[n]);
            let ai = inv[n] * self.a[n];
            z1 += ai;
            z2 = (ai * inv[n]).mul_add(p.mul_add(p, -k2), z2);
        }
        let r1 = -(k2 * z1) + 1.0;
        let r2 = (-(k2 * z1) + k2 * z2 + 2.0) * (1.0 / 3.0);
        (
            C4::select(neg, C4::new(r1 * 2.0 - i1.re, i1.im), i1),
            C4::select(neg, C4::new(r2 * 2.0 - i2.re, i2.im), i2),
            C4::select(neg, eiku.conj(), eiku),
            inv_s,
        )
    }
}

/// Incremental (oscillatory minus steady) kernel at one point of a doublet line, in
/// Landahl's sign: `(K1 e^{-i k x0} - K10, K2 e^{-i k x0} - K20)`, on four lanes.
///
/// `x0` is the streamwise distance from the doublet to the receiving point, `r1` the
/// distance in the `y-z` plane, `k` the dimensional frequency `omega / V` (1/length),
/// `mach` in `[0, 1)`, `beta2 = 1 - mach^2`, `eikx = e^{-i k x0}` (computed by the caller,
/// which gets it cheaply by recurrence along the doublet line).
#[inline(always)]
pub(crate) fn kernel_increment(
    series: &Series,
    x0: F4,
    r1: F4,
    k: f64,
    mach: f64,
    beta2: f64,
    eikx: C4,
) -> (C4, C4) {
    let zero = F4::ZERO;
    let downstream = x0.simd_gt(zero);
    let upstream = x0.simd_lt(zero);
    let r1s = r1 * r1;
    let rr = (x0 * x0 + r1s * beta2).sqrt();
    // 1 / r1 and 1 / R with one division.
    let q = (r1 * rr).recip();
    let (inv_r1, inv_rr) = (q * rr, q * r1);
    // u1 = (M R - x0) / (beta^2 r1); downstream written without cancellation:
    // M R - x0 = (M^2 R^2 - x0^2) / (M R + x0) = (M^2 beta^2 r1^2 - beta^2 x0^2) / ...
    let u1 = select(
        downstream,
        (r1s * (mach * mach) - x0 * x0) / (rr * mach + x0) * inv_r1,
        (rr * mach - x0) * inv_r1 * (1.0 / beta2),
    );
    let k1 = r1 * k;
    let (i1, i2, eiku, inv_s) = series.i1_i2(u1, k1);
    let inv_s2 = inv_s * inv_s;
    let mr = r1 * mach * inv_rr;
    let b_r_r = r1s * beta2 * (inv_rr * inv_rr);
    let k1_full = -i1 - eiku * (mr * inv_s);
    let k2_full = i2 * 3.0
        + C4::new(zero, k1) * eiku * (mr * mr * inv_s)
        + eiku * (mr * (b_r_r + (mr * u1 + 2.0) * inv_s2) * inv_s);
    // Steady parts K10 = -1 - x0/R and K20 = 2 + x0/R (2 + b r^2/R^2), upstream written
    // without cancellation: 1 + x0/R = b r^2 / (R (R - x0)), and
    // K20 = 2 (1 + x0/R) + x0 b r^2 / R^3.
    let x0_r = x0 * inv_rr;
    let one_plus = select(upstream, r1s * beta2 / (rr * (rr - x0)), x0_r + 1.0);
    let k10 = -one_plus;
    let k20 = select(
        upstream,
        one_plus * 2.0 + x0_r * b_r_r,
        x0_r * (b_r_r + 2.0) + 2.0,
    );
    let inc1 = k1_full * eikx - k10;
    let inc2 = k2_full * eikx - k20;
    // On the downstream (or upstream) extension of the doublet: K1 -> -2 (0 upstream).
    let on_line = r1.simd_le(x0.abs().max(splat(1e-300)) * 1e-12);
    if !on_line.any() {
        return (inc1, inc2);
    }
    let line1 = C4::select(downstream, eikx * splat(-2.0) + splat(2.0), C4::ZERO);
    let line2 = C4::select(downstream, eikx * splat(4.0) - splat(4.0), C4::ZERO);
    (
        C4::select(on_line, line1, inc1),
        C4::select(on_line, line2, inc2),
    )
}
