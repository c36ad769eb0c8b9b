//! One (four receiving points, doublet line) pair of the doublet lattice: its
//! frequency-independent part prepared once, then its oscillatory increment
//! `D_rs - D_rs^VLM` at each reduced frequency of a batch.
//!
//! `D_rs - D_rs^VLM = sum_m w1_m (K1 e^{-i k x0} - K10)_m + w2_m (K2 e^{-i k x0} - K20)_m`
//! over the `N` spanwise stations `m` of the doublet line (the formulas in
//! [`super::dlm`]): the weights `w` hold the numerators' `-T1`, `-T2`, the spanwise
//! integration ([`super::integrate::station_weights`]), `c_s / 8 pi` and the image factor.
//!
//! The kernel at a station depends only on the receiving point and the station's position.
//! Spanwise neighbours share the station at their common end, so along a chain of them
//! (see `Lattice::chains`) each pair takes the increments at that end from the previous
//! pair instead of evaluating the kernel there.

use num_complex::Complex64 as c64;
use std::f64::consts::PI;

use super::integrate::{line_integrals, station_fractions, station_weights};
use super::kernel::{KernelStation, Series};
use super::lanes::{select, splat, C4, F4};
use super::lattice::{ReceiverLanes, Sender};

/// An end of a doublet line: its first station (`eta = -e`, the inboard quarter-chord
/// point) or its last (`eta = e`); the index of its increments in [`Pair::increment`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum End {
    Inboard = 0,
    Outboard = 1,
}

impl End {
    pub(super) fn opposite(self) -> End {
        match self {
            End::Inboard => End::Outboard,
            End::Outboard => End::Inboard,
        }
    }

    fn station<const N: usize>(self) -> usize {
        match self {
            End::Inboard => 0,
            End::Outboard => N - 1,
        }
    }
}

/// The increments `(K1 e^{-i k x0} - K10, K2 e^{-i k x0} - K20)` at one station.
pub(super) type StationIncrement = (C4, C4);

/// The frequency-independent part of one pair: the kernel at the `N` stations and their
/// weights. A coplanar receiving point on the trailing edge line of the doublet line (the
/// `1 / (y - eta)^2` finite part is infinite there) takes the mean of the two sides, where
/// the `1 / (y - e)` parts cancel, like the vortex lattice's cut-off on a trailing vortex;
/// such a pair shares no station.
pub(super) struct Pair<const N: usize> {
    /// One side, or two.
    sides: [PairSide<N>; 2],
    count: usize,
}

impl<const N: usize> Pair<N> {
    pub(super) fn empty() -> Self {
        Pair {
            sides: [PairSide::empty(), PairSide::empty()],
            count: 0,
        }
    }

    /// Prepares the pair of the receivers `r` and the doublet line `s` in place. `reuse`:
    /// the end whose increments the previous pair of the chain passes on, and whether they
    /// include `K2`; the station there is not prepared when they can be used.
    #[inline(always)]
    pub(super) fn prepare(
        &mut self,
        r: &ReceiverLanes,
        s: &Sender,
        mach: f64,
        beta2: f64,
        series: &Series,
        reuse: Option<(End, bool)>,
    ) {
        let dx = r.x - s.mid[0];
        let dy = r.y - s.mid[1];
        let dz = r.z - s.mid[2];
        let ybar = dy * s.cos_g + dz * s.sin_g;
        let zbar = dz * s.cos_g - dy * s.sin_g;
        let e = s.e;
        let on_edge =
            zbar.abs().simd_le(splat(1e-3 * e)) & (ybar.abs() - e).abs().simd_le(splat(1e-9 * e));
        let args = (r, s, dx, zbar, mach, beta2, series);
        if !on_edge.any() {
            self.sides[0].prepare(args, ybar, 1.0, reuse);
            self.count = 1;
            return;
        }
        // In the other lanes both sides are the same point, and their mean its value.
        let d = select(on_edge, splat(1e-6 * e), F4::ZERO);
        self.sides[0].prepare(args, ybar + d, 0.5, None);
        self.sides[1].prepare(args, ybar - d, 0.5, None);
        self.count = 2;
    }

    /// Whether the increments at the ends ([`Pair::increment`]) can pass to the next pair,
    /// and whether they include `K2`: `Some(nonplanar)` for a one-sided pair.
    pub(super) fn passes_on(&self) -> Option<bool> {
        (self.count == 1).then_some(self.sides[0].nonplanar)
    }

    /// The increment `D_rs - D_rs^VLM` at `k = omega / V`, with `rot` the sender's phase
    /// factor and `carried` the previous pair's increments at the reused end (if any), and
    /// the increments at the ends (indexed by [`End`]).
    #[inline(always)]
    pub(super) fn increment(
        &self,
        series: &Series,
        k: f64,
        rot: c64,
        carried: StationIncrement,
    ) -> (C4, [StationIncrement; 2]) {
        let (mut sum, ends) = self.sides[0].increment(series, k, rot, carried);
        if self.count == 2 {
            sum += self.sides[1].increment(series, k, rot, carried).0;
        }
        (sum, ends)
    }
}

/// What [`PairSide::prepare`] takes besides the spanwise coordinate: the receivers, the
/// doublet line, `dx`, `zbar`, the Mach number, `beta^2` and the series.
type SideArgs<'a> = (&'a ReceiverLanes, &'a Sender, F4, F4, f64, f64, &'a Series);

/// [`Pair`] at one point: the kernel at the stations and the weights of its `K1` and `K2`
/// increments.
struct PairSide<const N: usize> {
    stations: [KernelStation; N],
    w1: [F4; N],
    w2: [F4; N],
    /// Whether any lane is off the plane of the doublet line (the `K2` term is zero in all
    /// lanes otherwise).
    nonplanar: bool,
    /// The station whose increments come from the previous pair.
    reused: Option<usize>,
    dx: F4,
}

impl<const N: usize> PairSide<N> {
    fn empty() -> Self {
        PairSide {
            stations: [KernelStation::default(); N],
            w1: [F4::ZERO; N],
            w2: [F4::ZERO; N],
            nonplanar: false,
            reused: None,
            dx: F4::ZERO,
        }
    }

    /// Prepares the side at the spanwise coordinate `ybar` of the receivers, its weights
    /// scaled by `scale`, in place (`reuse` as in [`Pair::prepare`]).
    #[inline(always)]
    fn prepare(&mut self, args: SideArgs<'_>, ybar: F4, scale: f64, reuse: Option<(End, bool)>) {
        let (r, s, dx, zbar, mach, beta2, series) = args;
        // Receiving normal relative to the sending one.
        let cos_rel = r.cos_g * s.cos_g + r.sin_g * s.sin_g;
        let sin_rel = r.sin_g * s.cos_g - r.cos_g * s.sin_g;
        let e = s.e;
        let fractions = station_fractions(N);
        let ints = line_integrals(ybar, zbar, e, N == 3);
        self.nonplanar = !ints.coplanar.all();
        // Increments without K2 serve only a pair that needs none.
        self.reused = reuse
            .filter(|&(_, with_k2)| with_k2 || !self.nonplanar)
            .map(|(end, _)| end.station::<N>());
        self.dx = dx;
        let wj = station_weights::<N>(&ints.j, ybar, e);
        let wg = if self.nonplanar {
            station_weights::<N>(&ints.g, ybar, e)
        } else {
            [F4::ZERO; N]
        };
        let c = s.chord / (8.0 * PI) * s.factor * scale;
        for m in 0..N {
            let eta = fractions[m] * e;
            let t = ybar - eta;
            self.w1[m] = -(wj[m] * cos_rel) * c;
            if self.nonplanar {
                let t2 = zbar * (zbar * cos_rel - t * sin_rel);
                self.w2[m] = select(ints.coplanar, F4::ZERO, -(wg[m] * t2) * c);
            }
            if self.reused != Some(m) {
                let r1 = (t * t + zbar * zbar).sqrt();
                self.stations[m] =
                    KernelStation::new(series, dx - eta * s.tan_sweep, r1, mach, beta2);
            }
        }
    }

    #[inline(always)]
    fn increment(
        &self,
        series: &Series,
        k: f64,
        rot: c64,
        carried: StationIncrement,
    ) -> (C4, [StationIncrement; 2]) {
        if self.nonplanar {
            self.sum::<true>(series, k, rot, carried)
        } else {
            self.sum::<false>(series, k, rot, carried)
        }
    }

    /// The weighted sum over the stations, the phase `e^{-i k x0}` at the stations
    /// (`x0 = dx - eta tan(sweep)`) by powers of `rot`; and the increments at the ends.
    #[inline(always)]
    fn sum<const NONPLANAR: bool>(
        &self,
        series: &Series,
        k: f64,
        rot: c64,
        carried: StationIncrement,
    ) -> (C4, [StationIncrement; 2]) {
        let step = if N == 5 { rot } else { rot * rot };
        let mut phase = C4::cis(self.dx * -k) * (rot * rot).conj();
        let mut sum = C4::ZERO;
        let mut ends = [carried; 2];
        for m in 0..N {
            let inc = if self.reused == Some(m) {
                carried
            } else {
                self.stations[m].increment::<NONPLANAR>(series, k, phase)
            };
            sum += inc.0 * self.w1[m];
            if NONPLANAR {
                sum += inc.1 * self.w2[m];
            }
            if m == 0 {
                ends[0] = inc;
            } else if m == N - 1 {
                ends[1] = inc;
            }
            phase = phase * step;
        }
        (sum, ends)
    }
}
