//! Four receiving points at a time: the doublet-lattice kernel runs on SIMD lanes
//! (`wide::f64x4`, whose `exp`, `sin_cos`, `ln` and `atan2` are vectorised and within an ulp
//! of `std`'s), with complex numbers as a pair of lanes. Branches of the scalar formulas are
//! evaluated on every lane and chosen by mask ([`select`], [`C4::select`]); a lane not
//! chosen may hold `inf` or `NaN`, which the bitwise select drops.

use num_complex::Complex64 as c64;
use std::ops::{Add, AddAssign, Mul, Neg, Sub};
pub(crate) use wide::f64x4 as F4;

/// `if mask { a } else { b }`, lane by lane (`mask` from a comparison).
#[inline(always)]
pub(crate) fn select(mask: F4, a: F4, b: F4) -> F4 {
    mask.bitselect(a, b)
}

/// `x` in every lane.
#[inline(always)]
pub(crate) fn splat(x: f64) -> F4 {
    F4::splat(x)
}

/// Four complex numbers: real parts and imaginary parts.
#[derive(Debug, Clone, Copy)]
pub(crate) struct C4 {
    pub re: F4,
    pub im: F4,
}

impl C4 {
    pub(crate) const ZERO: C4 = C4 {
        re: F4::ZERO,
        im: F4::ZERO,
    };

    #[inline(always)]
    pub(crate) fn new(re: F4, im: F4) -> C4 {
        C4 { re, im }
    }

    /// `z` in every lane.
    #[inline(always)]
    pub(crate) fn splat(z: c64) -> C4 {
        C4::new(splat(z.re), splat(z.im))
    }

    /// `e^{i theta}`.
    #[inline(always)]
    pub(crate) fn cis(theta: F4) -> C4 {
        let (s, c) = theta.sin_cos();
        C4::new(c, s)
    }

    #[inline(always)]
    pub(crate) fn conj(self) -> C4 {
        C4::new(self.re, -self.im)
    }

    /// `if mask { a } else { b }`, lane by lane.
    #[inline(always)]
    pub(crate) fn select(mask: F4, a: C4, b: C4) -> C4 {
        C4::new(select(mask, a.re, b.re), select(mask, a.im, b.im))
    }

    /// The four lanes as complex numbers.
    #[inline(always)]
    pub(crate) fn to_array(self) -> [c64; 4] {
        let (re, im) = (self.re.to_array(), self.im.to_array());
        [0, 1, 2, 3].map(|l| c64::new(re[l], im[l]))
    }

    /// Lane `l` as a complex number.
    #[cfg(test)]
    pub(crate) fn lane(self, l: usize) -> c64 {
        self.to_array()[l]
    }
}

impl Add for C4 {
    type Output = C4;
    #[inline(always)]
    fn add(self, o: C4) -> C4 {
        C4::new(self.re + o.re, self.im + o.im)
    }
}

impl AddAssign for C4 {
    #[inline(always)]
    fn add_assign(&mut self, o: C4) {
        *self = *self + o;
    }
}

impl Sub for C4 {
    type Output = C4;
    #[inline(always)]
    fn sub(self, o: C4) -> C4 {
        C4::new(self.re - o.re, self.im - o.im)
    }
}

impl Neg for C4 {
    type Output = C4;
    #[inline(always)]
    fn neg(self) -> C4 {
        C4::new(-self.re, -self.im)
    }
}

impl Mul for C4 {
    type Output = C4;
    #[inline(always)]
    fn mul(self, o: C4) -> C4 {
        C4::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

impl Mul<c64> for C4 {
    type Output = C4;
    #[inline(always)]
    fn mul(self, o: c64) -> C4 {
        self * C4::splat(o)
    }
}

impl Mul<F4> for C4 {
    type Output = C4;
    #[inline(always)]
    fn mul(self, o: F4) -> C4 {
        C4::new(self.re * o, self.im * o)
    }
}

impl Mul<f64> for C4 {
    type Output = C4;
    #[inline(always)]
    fn mul(self, o: f64) -> C4 {
        self * splat(o)
    }
}

impl Add<F4> for C4 {
    type Output = C4;
    #[inline(always)]
    fn add(self, o: F4) -> C4 {
        C4::new(self.re + o, self.im)
    }
}

impl Sub<F4> for C4 {
    type Output = C4;
    #[inline(always)]
    fn sub(self, o: F4) -> C4 {
        C4::new(self.re - o, self.im)
    }
}
