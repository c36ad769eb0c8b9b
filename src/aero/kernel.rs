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

    /// The frequency-independent part of the series at `u1` (any real value), on four lanes.
    #[inline(always)]
    pub(crate) fn at(&self, u1: F4) -> SeriesPoint {
        let zero = F4::ZERO;
        let u = u1.abs();
        // a_n e^{-p_n u}, the exponentials by recurrence: Laschka p_n = n c (powers),
        // Desmarais p_n = 2^n b (squares).
        let mut ae = [zero; 12];
        let mut e = (-self.p[0] * u).exp();
        let q = e;
        let tiny = splat(1e-200);
        for n in 0..self.m {
            ae[n] = e * self.a[n];
            e = match self.approx {
                Approximation::Laschka => e * q,
                Approximation::Desmarais => e * e,
            };
            // Flush to zero before the recurrence reaches subnormal numbers (slow on x86);
            // the remaining terms are below 1e-200 relative.
            e = select(e.simd_lt(tiny), zero, e);
        }
        let s = (u * u + 1.0).sqrt();
        // 1 - u / sqrt(1 + u^2), without cancellation for large u.
        let f = (s * (s + u)).recip();
        let negative = u1.simd_lt(zero);
        SeriesPoint {
            u,
            ae,
            f,
            inv_s: f * (s + u),
            negative,
            any_negative: negative.any(),
        }
    }

    /// `(I1, I2, e^{-i k1 u1})` at the point `at` for `k1 = omega r1 / V`, on four lanes;
    /// `I2` only if `NONPLANAR` (zero otherwise).
    ///
    /// One pass over the exponential terms gives, at `u = |u1|`, the sums of Rodden 1971
    /// eqs. A.4 and A.8, `I0 = sum a_n e^{-p_n u} / (p_n + i k1)` and
    /// `J0 = sum a_n e^{-p_n u} [1 / (p_n + i k1)^2 + u / (p_n + i k1)]`, and the same sums at
    /// `u = 0` needed by the reflection for `u1 < 0`; then (eqs. A.1, A.6)
    /// `I1 = [1 - u/sqrt(1+u^2) - i k1 I0] e^{-i k1 u}` and
    /// `3 I2 = [(2 + i k1 u)(1 - u/sqrt(1+u^2)) - u/(1+u^2)^{3/2} - i k1 I0 + k1^2 J0] e^{-i k1 u}`.
    #[inline(always)]
    pub(crate) fn i1_i2<const NONPLANAR: bool>(&self, at: &SeriesPoint, k1: F4) -> (C4, C4, C4) {
        let u = at.u;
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
        for n in 0..self.m {
            let p = splat(self.p[n]);
            let w = inv[n] * at.ae[n];
            sa = w.mul_add(p, sa);
            sb += w;
            if NONPLANAR {
                let w2 = w * inv[n];
                sc = w2.mul_add(splat(self.pp[n]) - k2, sc);
                sd = w2.mul_add(p, sd);
            }
        }
        let f = at.f;
        let ik1 = C4::new(zero, k1);
        let eiku = C4::cis(-(k1 * u));
        let ik1_i0 = ik1 * C4::new(sa, -k1 * sb);
        let i1 = (-ik1_i0 + f) * eiku;
        let i2 = if NONPLANAR {
            let j0 = C4::new(sc + u * sa, -(2.0 * k1 * sd + u * k1 * sb));
            let inv_s = at.inv_s;
            (C4::new(splat(2.0), k1 * u) * f - u * (inv_s * inv_s * inv_s) - ik1_i0 + j0 * k2)
                * eiku
                * (1.0 / 3.0)
        } else {
            C4::ZERO
        };
        // Reflection for u1 < 0, with the real parts at u = 0:
        // I1(0) = 1 - k1^2 sum a/(p^2+k1^2), 3 I2(0) = 2 - k1^2 (...).
        if !at.any_negative {
            return (i1, i2, eiku);
        }
        let neg = at.negative;
        let (mut z1, mut z2) = (zero, zero);
        for n in 0..self.m {
            let ai = inv[n] * self.a[n];
            z1 += ai;
            if NONPLANAR {
                z2 = (ai * inv[n]).mul_add(splat(self.pp[n]) - k2, z2);
            }
        }
        let r1 = -(k2 * z1) + 1.0;
        let i2 = if NONPLANAR {
            let r2 = (-(k2 * z1) + k2 * z2 + 2.0) * (1.0 / 3.0);
            C4::select(neg, C4::new(r2 * 2.0 - i2.re, i2.im), i2)
        } else {
            i2
        };
        (
            C4::select(neg, C4::new(r1 * 2.0 - i1.re, i1.im), i1),
            i2,
            C4::select(neg, eiku.conj(), eiku),
        )
    }
}

/// The frequency-independent part of [`Series::i1_i2`] at one `u1` (four lanes).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SeriesPoint {
    /// `|u1|`.
    u: F4,
    /// `a_n e^{-p_n u}`.
    ae: [F4; 12],
    /// `1 - u / sqrt(1 + u^2)`.
    f: F4,
    /// `1 / sqrt(1 + u^2)`.
    inv_s: F4,
    /// Lanes with `u1 < 0` (reflected), and whether there are any.
    negative: F4,
    any_negative: bool,
}

/// The kernel at one point of a doublet line, its frequency-independent part prepared once
/// for all reduced frequencies: [`KernelStation::increment`] gives, in Landahl's sign,
/// `(K1 e^{-i k x0} - K10, K2 e^{-i k x0} - K20)` on four lanes.
///
/// `x0` is the streamwise distance from the doublet to the receiving point, `r1` the
/// distance in the `y-z` plane, `mach` in `[0, 1)`, `beta2 = 1 - mach^2`.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct KernelStation {
    r1: F4,
    series: SeriesPoint,
    /// `M r1 / (R sqrt(1 + u1^2))`, the factor of `e^{-i k1 u1}` in `K1`.
    c1: F4,
    /// The factors of `e^{-i k1 u1}` in `K2`: `mr (b r1^2/R^2 + (mr u1 + 2) / (1 + u1^2)) /
    /// sqrt(1 + u1^2)` (real) and `mr^2 / sqrt(1 + u1^2)` (times `i k1`), `mr = M r1 / R`.
    c2: F4,
    c2_ik1: F4,
    /// Steady parts `K10`, `K20`.
    k10: F4,
    k20: F4,
    downstream: F4,
    /// Lanes on the downstream (or upstream) extension of the doublet, and whether any.
    on_line: F4,
    any_on_line: bool,
}

impl KernelStation {
    #[inline(always)]
    pub(crate) fn new(series: &Series, x0: F4, r1: F4, mach: f64, beta2: f64) -> KernelStation {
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
        let point = series.at(u1);
        let inv_s = point.inv_s;
        let mr = r1 * mach * inv_rr;
        let b_r_r = r1s * beta2 * (inv_rr * inv_rr);
        // Steady parts K10 = -1 - x0/R and K20 = 2 + x0/R (2 + b r^2/R^2), upstream written
        // without cancellation: 1 + x0/R = b r^2 / (R (R - x0)), and
        // K20 = 2 (1 + x0/R) + x0 b r^2 / R^3.
        let x0_r = x0 * inv_rr;
        let one_plus = select(upstream, r1s * beta2 / (rr * (rr - x0)), x0_r + 1.0);
        let on_line = r1.simd_le(x0.abs().max(splat(1e-300)) * 1e-12);
        KernelStation {
            r1,
            series: point,
            c1: mr * inv_s,
            c2: mr * (b_r_r + (mr * u1 + 2.0) * (inv_s * inv_s)) * inv_s,
            c2_ik1: mr * mr * inv_s,
            k10: -one_plus,
            k20: select(
                upstream,
                one_plus * 2.0 + x0_r * b_r_r,
                x0_r * (b_r_r + 2.0) + 2.0,
            ),
            downstream,
            on_line,
            any_on_line: on_line.any(),
        }
    }

    /// The incremental kernel at the dimensional frequency `k = omega / V` (1/length), with
    /// `eikx = e^{-i k x0}` (the caller gets it cheaply by recurrence along the doublet
    /// line); the `K2` part only if `NONPLANAR` (zero otherwise).
    #[inline(always)]
    pub(crate) fn increment<const NONPLANAR: bool>(
        &self,
        series: &Series,
        k: f64,
        eikx: C4,
    ) -> (C4, C4) {
        let k1 = self.r1 * k;
        let (i1, i2, eiku) = series.i1_i2::<NONPLANAR>(&self.series, k1);
        let inc1 = (-i1 - eiku * self.c1) * eikx - self.k10;
        let inc2 = if NONPLANAR {
            (i2 * 3.0 + eiku * C4::new(self.c2, k1 * self.c2_ik1)) * eikx - self.k20
        } else {
            C4::ZERO
        };
        // On the downstream (or upstream) extension of the doublet: K1 -> -2 (0 upstream).
        if !self.any_on_line {
            return (inc1, inc2);
        }
        let downstream = self.downstream;
        let line1 = C4::select(downstream, eikx * splat(-2.0) + splat(2.0), C4::ZERO);
        let line2 = C4::select(downstream, eikx * splat(4.0) - splat(4.0), C4::ZERO);
        (
            C4::select(self.on_line, line1, inc1),
            C4::select(self.on_line, line2, inc2),
        )
    }
}
