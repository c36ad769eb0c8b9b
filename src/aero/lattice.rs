//! One doublet lattice: the receiving points in groups of four (the SIMD lanes of
//! [`super::lanes`]), the sending doublet lines with their symmetry images, the steady
//! vortex-lattice matrix, and the oscillatory increment of every (receiver, doublet line)
//! pair at a reduced frequency (the formulas in [`super::dlm`]). [`super::dlm::DlmGeometry`]
//! holds one lattice, or the half lattice of a mirror-split model.

use faer::{ColMut, Mat};
use num_complex::Complex64 as c64;
use rayon::prelude::*;
use std::f64::consts::PI;

use super::dlm::{check_mach, DlmSettings, Kernel};
use super::geometry::BoxGeometry;
use super::integrate::{line_integrals, station_weights};
use super::kernel::{Approximation, KernelStation, Series};
use super::lanes::{select, splat, C4, F4};
use super::vlm::horseshoe_normalwash;
use super::AeroError;

/// Receiving point: collocation point and dihedral of its box.
#[derive(Debug, Clone, Copy)]
struct Receiver {
    p: [f64; 3],
    cos_g: f64,
    sin_g: f64,
}

/// Four receiving points (the lanes of the kernel evaluation).
#[derive(Debug, Clone, Copy)]
struct ReceiverLanes {
    x: F4,
    y: F4,
    z: F4,
    cos_g: F4,
    sin_g: F4,
}

impl ReceiverLanes {
    /// Receivers `i0 .. i0 + 4`; past the end, the last receiver again (its lanes are
    /// computed and dropped).
    fn gather(receivers: &[Receiver], i0: usize) -> ReceiverLanes {
        let r = |l: usize| &receivers[(i0 + l).min(receivers.len() - 1)];
        let lanes = |f: &dyn Fn(&Receiver) -> f64| F4::from([f(r(0)), f(r(1)), f(r(2)), f(r(3))]);
        ReceiverLanes {
            x: lanes(&|r| r.p[0]),
            y: lanes(&|r| r.p[1]),
            z: lanes(&|r| r.p[2]),
            cos_g: lanes(&|r| r.cos_g),
            sin_g: lanes(&|r| r.sin_g),
        }
    }
}

/// Sending doublet line: a box or one of its images, in the column of that box.
#[derive(Debug, Clone, Copy)]
struct Sender {
    factor: f64,
    /// Which part of a split lattice the sender adds to (0: the box itself and its XY
    /// image; 1: its XZ images).
    part: usize,
    mid: [f64; 3],
    e: f64,
    tan_sweep: f64,
    cos_g: f64,
    sin_g: f64,
    chord: f64,
}

impl Sender {
    fn from_box(b: &BoxGeometry, factor: f64) -> (Sender, [f64; 3], [f64; 3]) {
        let a = b.quarter_chord_inboard;
        let o = b.quarter_chord_outboard;
        let d = [o[0] - a[0], o[1] - a[1], o[2] - a[2]];
        let two_e = (d[1] * d[1] + d[2] * d[2]).sqrt();
        let s = Sender {
            factor,
            part: 0,
            mid: [
                0.5 * (a[0] + o[0]),
                0.5 * (a[1] + o[1]),
                0.5 * (a[2] + o[2]),
            ],
            e: 0.5 * two_e,
            tan_sweep: d[0] / two_e,
            cos_g: d[1] / two_e,
            sin_g: d[2] / two_e,
            chord: b.chord,
        };
        (s, a, o)
    }
}

/// Sign of the XZ images' normalwash `D_1` in each part of a lattice.
const PART_SIGN: [f64; 2] = [1.0, -1.0];

/// The receiving points, the sending doublet lines with their symmetry images, and the
/// steady vortex-lattice normalwash matrix of one set of boxes.
#[derive(Debug, Clone)]
pub(super) struct Lattice {
    mach: f64,
    settings: DlmSettings,
    n: usize,
    /// The receivers in groups of four.
    receiver_lanes: Vec<ReceiverLanes>,
    /// `images` senders per box, box-major.
    senders: Vec<Sender>,
    images: usize,
    /// 1, or 2 for the halves of a mirror-split model: with `D_0` the normalwash of the
    /// boxes and `D_1` that of their XZ images, the parts are `D^s = D_0 + D_1` and
    /// `D^a = D_0 - D_1` ([`PART_SIGN`]).
    parts: usize,
    /// Steady normalwash factors `D_jj^VLM` (images included), a column of `n` per box
    /// and part, box-major.
    d_vlm: Vec<f64>,
}

impl Lattice {
    /// The lattice of `boxes`; `split`: keep the XZ images apart (`parts = 2`, the
    /// settings' `xz` must be `Symmetric`).
    pub(super) fn new(
        boxes: &[BoxGeometry],
        mach: f64,
        settings: &DlmSettings,
        split: bool,
    ) -> Result<Lattice, AeroError> {
        check_mach(mach)?;
        let b = settings.reference_semichord;
        if !(b.is_finite() && b > 0.0) {
            return Err(AeroError::InvalidSemichord { b });
        }
        if boxes.is_empty() {
            return Err(AeroError::NoBoxes);
        }
        let n = boxes.len();
        let receivers: Vec<Receiver> = boxes
            .iter()
            .map(|bx| {
                let (s, _, _) = Sender::from_box(bx, 1.0);
                Receiver {
                    p: bx.collocation,
                    cos_g: s.cos_g,
                    sin_g: s.sin_g,
                }
            })
            .collect();
        let sym = settings.symmetry;
        let mut image_list: Vec<(Option<usize>, Option<usize>, f64)> = vec![(None, None, 1.0)];
        if let Some(f) = sym.xz.factor() {
            image_list.push((Some(1), None, f));
        }
        if let Some(f) = sym.xy.factor() {
            image_list.push((Some(2), None, f));
            if let Some(g) = sym.xz.factor() {
                image_list.push((Some(1), Some(2), f * g));
            }
        }
        let images = image_list.len();
        let mut senders = Vec::with_capacity(n * images);
        let mut lines = Vec::with_capacity(n * images);
        for bx in boxes {
            for &(m1, m2, f) in &image_list {
                let mut img = bx.clone();
                if let Some(ax) = m1 {
                    img = img.mirrored(ax);
                }
                if let Some(ax) = m2 {
                    img = img.mirrored(ax);
                }
                let (mut s, a, o) = Sender::from_box(&img, f);
                s.part = usize::from(split && m1 == Some(1));
                senders.push(s);
                lines.push((a, o));
            }
        }
        let beta = (1.0 - mach * mach).sqrt();
        let parts = if split { 2 } else { 1 };
        let mut d_vlm = vec![0.0; parts * n * n];
        d_vlm
            .par_chunks_mut(parts * n)
            .enumerate()
            .for_each(|(j, cols)| {
                for (i, r) in receivers.iter().enumerate() {
                    let mut v = [0.0; 2];
                    for m in 0..images {
                        let s = &senders[j * images + m];
                        let (a, o) = lines[j * images + m];
                        v[s.part] += s.factor
                            * horseshoe_normalwash(r.p, (-r.sin_g, r.cos_g), a, o, s.chord, beta);
                    }
                    for (p, col) in cols.chunks_mut(n).enumerate() {
                        col[i] = v[0] + PART_SIGN[p] * v[1];
                    }
                }
            });
        let receiver_lanes = (0..n)
            .step_by(4)
            .map(|i0| ReceiverLanes::gather(&receivers, i0))
            .collect();
        Ok(Lattice {
            mach,
            settings: *settings,
            n,
            receiver_lanes,
            senders,
            images,
            parts,
            d_vlm,
        })
    }

    /// The steady normalwash matrix of `part` (see [`Lattice::normalwash_parts`]).
    pub(super) fn steady_normalwash(&self, part: usize) -> Mat<f64> {
        let n = self.n;
        Mat::from_fn(n, n, |i, j| self.d_vlm[(j * self.parts + part) * n + i])
    }

    /// How many reduced frequencies [`Lattice::normalwash_parts`] takes at once: as many as
    /// fit their matrices in [`BATCH_BYTES`], at most [`MAX_BATCH`].
    pub(super) fn batch_len(&self) -> usize {
        let bytes = self.parts * self.n * self.n * std::mem::size_of::<c64>();
        (BATCH_BYTES / bytes.max(1)).clamp(1, MAX_BATCH)
    }

    /// The normalwash matrices at each reduced frequency of `ks` (at most [`MAX_BATCH`]):
    /// `D_0 + D_1` and, when split, `D_0 - D_1`. The frequency-independent part of every
    /// (receiver, doublet line) pair is computed once for all of `ks`.
    pub(super) fn normalwash_parts(&self, ks: &[f64]) -> Result<Vec<Vec<Mat<c64>>>, AeroError> {
        assert!(
            ks.len() <= MAX_BATCH,
            "at most MAX_BATCH reduced frequencies"
        );
        if let Some(&k) = ks.iter().find(|k| !(k.is_finite() && **k >= 0.0)) {
            return Err(AeroError::InvalidReducedFrequency { k });
        }
        let k_dims: Vec<f64> = ks
            .iter()
            .map(|k| k / self.settings.reference_semichord)
            .collect();
        // Phase factor e^{i k (e/2) tan(sweep)} of each doublet line at each k: e^{-i k x0}
        // at the spanwise stations follows from its value at the centre by powers of it.
        let rot: Vec<Vec<c64>> = k_dims
            .iter()
            .map(|&k| {
                self.senders
                    .iter()
                    .map(|s| c64::from_polar(1.0, k * 0.5 * s.e * s.tan_sweep))
                    .collect()
            })
            .collect();
        let freq = Frequencies {
            k_dims: &k_dims,
            rot: &rot,
            series: Series::new(match self.settings.kernel {
                Kernel::Parabolic => Approximation::Laschka,
                Kernel::Quartic => Approximation::Desmarais,
            }),
        };
        let n = self.n;
        let mut d: Vec<Vec<Mat<c64>>> = ks
            .iter()
            .map(|_| (0..self.parts).map(|_| Mat::zeros(n, n)).collect())
            .collect();
        // Column j of every matrix, k-major then part.
        let mut columns: Vec<Vec<ColMut<'_, c64>>> = (0..n).map(|_| Vec::new()).collect();
        for m in d.iter_mut().flatten() {
            for (j, c) in m.col_iter_mut().enumerate() {
                columns[j].push(c);
            }
        }
        columns
            .into_par_iter()
            .enumerate()
            .for_each(|(j, mut cols)| match self.settings.kernel {
                Kernel::Parabolic => self.column::<3>(j, &mut cols, &freq),
                Kernel::Quartic => self.column::<5>(j, &mut cols, &freq),
            });
        Ok(d)
    }

    /// Column `j` of each normalwash matrix (`cols`, k-major then part), with `N` stations
    /// per doublet line.
    fn column<const N: usize>(&self, j: usize, cols: &mut [ColMut<'_, c64>], freq: &Frequencies) {
        let (n, parts) = (self.n, self.parts);
        let vlm = &self.d_vlm[j * parts * n..(j + 1) * parts * n];
        let first = j * self.images;
        let sends = &self.senders[first..first + self.images];
        let oscillating = freq.k_dims.iter().any(|&k| k > 0.0);
        let beta2 = 1.0 - self.mach * self.mach;
        let mut pair = Pair::<N>::empty();
        for (chunk, r) in self.receiver_lanes.iter().enumerate() {
            let i0 = 4 * chunk;
            let mut v = [[C4::ZERO; 2]; MAX_BATCH];
            if oscillating {
                for (m, s) in sends.iter().enumerate() {
                    pair.prepare(r, s, self.mach, beta2, &freq.series);
                    for (b, &k) in freq.k_dims.iter().enumerate() {
                        if k > 0.0 {
                            v[b][s.part] += pair.increment(&freq.series, k, freq.rot[b][first + m]);
                        }
                    }
                }
            }
            for (c, col) in cols.iter_mut().enumerate() {
                let (b, p) = (c / parts, c % parts);
                let v = (v[b][0] + v[b][1] * PART_SIGN[p]).to_array();
                for (l, v) in v.iter().enumerate().take(n - i0) {
                    col[i0 + l] = c64::new(vlm[p * n + i0 + l], 0.0) + v;
                }
            }
        }
    }
}

/// The most reduced frequencies of one [`Lattice::normalwash_parts`] call.
pub(super) const MAX_BATCH: usize = 8;

/// Memory for the normalwash matrices of one batch of reduced frequencies.
const BATCH_BYTES: usize = 160 << 20;

/// The reduced frequencies of one batch and what depends on them alone.
struct Frequencies<'a> {
    /// `k / b = omega / V`.
    k_dims: &'a [f64],
    /// `e^{i k (e/2) tan(sweep)}` per k and sender.
    rot: &'a [Vec<c64>],
    series: Series,
}

/// The frequency-independent part of one (four receiving points, doublet line) pair: the
/// kernel at the `N` stations and their integration weights. A coplanar receiving point
/// on the trailing edge line of the doublet line (the `1 / (y - eta)^2` finite part is
/// infinite there) takes the mean of the two sides, where the `1 / (y - e)` parts cancel,
/// like the vortex lattice's cut-off on a trailing vortex.
struct Pair<const N: usize> {
    /// One side, or two.
    sides: [PairSide<N>; 2],
    count: usize,
}

impl<const N: usize> Pair<N> {
    fn empty() -> Self {
        Pair {
            sides: [PairSide::empty(), PairSide::empty()],
            count: 0,
        }
    }

    /// Prepares the pair of the receivers `r` and the doublet line `s`, in place.
    #[inline(always)]
    fn prepare(&mut self, r: &ReceiverLanes, s: &Sender, mach: f64, beta2: f64, series: &Series) {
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
            self.sides[0].prepare(args, ybar, 1.0);
            self.count = 1;
            return;
        }
        // In the other lanes both sides are the same point, and their mean its value.
        let d = select(on_edge, splat(1e-6 * e), F4::ZERO);
        self.sides[0].prepare(args, ybar + d, 0.5);
        self.sides[1].prepare(args, ybar - d, 0.5);
        self.count = 2;
    }

    /// The oscillatory increment `D_rs - D_rs^VLM` at `k = omega / V`, with `rot` the
    /// sender's phase factor.
    #[inline(always)]
    fn increment(&self, series: &Series, k: f64, rot: c64) -> C4 {
        let mut sum = self.sides[0].increment(series, k, rot);
        if self.count == 2 {
            sum += self.sides[1].increment(series, k, rot);
        }
        sum
    }
}

/// What [`PairSide::prepare`] takes besides the spanwise coordinate: the receivers, the
/// doublet line, `dx`, `zbar`, the Mach number, `beta^2` and the series.
type SideArgs<'a> = (&'a ReceiverLanes, &'a Sender, F4, F4, f64, f64, &'a Series);

/// [`Pair`] at one point: the kernel at the stations, and the weights of its `K1` and `K2`
/// increments (the numerators' `-T1`, `-T2`, the integration weights, `c_s / 8 pi` and the
/// image factor) whose sum is the pair's increment.
struct PairSide<const N: usize> {
    stations: [KernelStation; N],
    w1: [F4; N],
    w2: [F4; N],
    /// Whether any lane is off the plane of the doublet line (the `K2` term is zero in all
    /// lanes otherwise).
    nonplanar: bool,
    dx: F4,
}

impl<const N: usize> PairSide<N> {
    fn empty() -> Self {
        PairSide {
            stations: [KernelStation::default(); N],
            w1: [F4::ZERO; N],
            w2: [F4::ZERO; N],
            nonplanar: false,
            dx: F4::ZERO,
        }
    }

    /// Prepares the side at the spanwise coordinate `ybar` of the receivers, its weights
    /// scaled by `scale`, in place.
    #[inline(always)]
    fn prepare(&mut self, args: SideArgs<'_>, ybar: F4, scale: f64) {
        let (r, s, dx, zbar, mach, beta2, series) = args;
        // Receiving normal relative to the sending one.
        let cos_rel = r.cos_g * s.cos_g + r.sin_g * s.sin_g;
        let sin_rel = r.sin_g * s.cos_g - r.cos_g * s.sin_g;
        let e = s.e;
        let fractions: &[f64] = if N == 5 {
            &[-1.0, -0.5, 0.0, 0.5, 1.0]
        } else {
            &[-1.0, 0.0, 1.0]
        };
        let ints = line_integrals(ybar, zbar, e, N == 3);
        self.nonplanar = !ints.coplanar.all();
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
            let r1 = (t * t + zbar * zbar).sqrt();
            self.stations[m] = KernelStation::new(series, dx - eta * s.tan_sweep, r1, mach, beta2);
        }
    }

    #[inline(always)]
    fn increment(&self, series: &Series, k: f64, rot: c64) -> C4 {
        if self.nonplanar {
            self.sum::<true>(series, k, rot)
        } else {
            self.sum::<false>(series, k, rot)
        }
    }

    /// `sum_m w1_m (K1 e^{-i k x0} - K10)_m + w2_m (K2 e^{-i k x0} - K20)_m`, the phase
    /// `e^{-i k x0}` at the stations (`x0 = dx - eta tan(sweep)`) by powers of `rot`.
    #[inline(always)]
    fn sum<const NONPLANAR: bool>(&self, series: &Series, k: f64, rot: c64) -> C4 {
        let step = if N == 5 { rot } else { rot * rot };
        let mut phase = C4::cis(self.dx * -k) * (rot * rot).conj();
        let mut sum = C4::ZERO;
        for m in 0..N {
            let (inc1, inc2) = self.stations[m].increment::<NONPLANAR>(series, k, phase);
            sum += inc1 * self.w1[m];
            if NONPLANAR {
                sum += inc2 * self.w2[m];
            }
            phase = phase * step;
        }
        sum
    }
}
