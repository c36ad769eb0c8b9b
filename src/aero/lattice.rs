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
use super::integrate::{fit, integrate_shifted, line_integrals};
use super::kernel::{kernel_increment, Approximation, Series};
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

    /// `(D^s, D^a)` of a split lattice.
    pub(super) fn symmetric_antisymmetric(
        &self,
        k: f64,
    ) -> Result<(Mat<c64>, Mat<c64>), AeroError> {
        let mut d = self.normalwash_parts(k)?;
        let d_a = d.pop().expect("two parts");
        Ok((d.pop().expect("two parts"), d_a))
    }

    /// [`DlmGeometry::normalwash`] of these boxes (not split).
    pub(super) fn normalwash(&self, k: f64) -> Result<Mat<c64>, AeroError> {
        Ok(self.normalwash_parts(k)?.remove(0))
    }

    /// The normalwash matrices `D_0 + D_1` and, when split, `D_0 - D_1`.
    fn normalwash_parts(&self, k: f64) -> Result<Vec<Mat<c64>>, AeroError> {
        if !(k.is_finite() && k >= 0.0) {
            return Err(AeroError::InvalidReducedFrequency { k });
        }
        let n = self.n;
        let k_dim = k / self.settings.reference_semichord;
        let beta2 = 1.0 - self.mach * self.mach;
        let kernel = self.settings.kernel;
        let series = Series::new(match kernel {
            Kernel::Parabolic => Approximation::Laschka,
            Kernel::Quartic => Approximation::Desmarais,
        });
        // Phase factor e^{i k (e/2) tan(sweep)} of each doublet line: e^{-i k x0} at the
        // spanwise stations follows from its value at the centre by powers of it.
        let rot: Vec<c64> = self
            .senders
            .iter()
            .map(|s| c64::from_polar(1.0, k_dim * 0.5 * s.e * s.tan_sweep))
            .collect();
        let parts = self.parts;
        // Column j of each part.
        let column = |j: usize, cols: &mut [ColMut<'_, c64>]| {
            let vlm = &self.d_vlm[j * parts * n..(j + 1) * parts * n];
            let range = j * self.images..(j + 1) * self.images;
            let sends = &self.senders[range.clone()];
            let rots = &rot[range];
            for (chunk, r) in self.receiver_lanes.iter().enumerate() {
                let i0 = 4 * chunk;
                let mut v = [C4::ZERO; 2];
                if k_dim > 0.0 {
                    for (s, &rot) in sends.iter().zip(rots) {
                        v[s.part] +=
                            pair_increment(r, s, rot, k_dim, self.mach, beta2, kernel, &series)
                                * s.factor;
                    }
                }
                for (p, col) in cols.iter_mut().enumerate() {
                    let v = (v[0] + v[1] * PART_SIGN[p]).to_array();
                    for (l, v) in v.iter().enumerate().take(n - i0) {
                        col[i0 + l] = c64::new(vlm[p * n + i0 + l], 0.0) + v;
                    }
                }
            }
        };
        let mut d: Vec<Mat<c64>> = (0..parts).map(|_| Mat::zeros(n, n)).collect();
        match d.as_mut_slice() {
            [one] => one
                .par_col_iter_mut()
                .enumerate()
                .for_each(|(j, c)| column(j, &mut [c])),
            [sym, anti] => sym
                .par_col_iter_mut()
                .zip(anti.par_col_iter_mut())
                .enumerate()
                .for_each(|(j, (s, a))| column(j, &mut [s, a])),
            _ => unreachable!("one or two parts"),
        }
        Ok(d)
    }
}

/// Oscillatory increment `D_rs - D_rs^VLM` of four receiving points and one doublet line,
/// `k_dim = omega / V`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pair_increment(
    r: &ReceiverLanes,
    s: &Sender,
    rot: c64,
    k_dim: f64,
    mach: f64,
    beta2: f64,
    kernel: Kernel,
    series: &Series,
) -> C4 {
    let dx = r.x - s.mid[0];
    let dy = r.y - s.mid[1];
    let dz = r.z - s.mid[2];
    let ybar = dy * s.cos_g + dz * s.sin_g;
    let zbar = dz * s.cos_g - dy * s.sin_g;
    let e = s.e;
    let args = (r, s, rot, k_dim, mach, beta2, kernel, series);
    let on_edge =
        zbar.abs().simd_le(splat(1e-3 * e)) & (ybar.abs() - e).abs().simd_le(splat(1e-9 * e));
    if !on_edge.any() {
        return pair_increment_at(args, dx, ybar, zbar);
    }
    // A coplanar receiving point on the trailing edge line of the doublet line (the
    // 1 / (y - eta)^2 finite part is infinite there): mean of the two sides, where the
    // 1 / (y - e) parts cancel, like the vortex lattice's cut-off on a trailing vortex.
    let d = select(on_edge, splat(1e-6 * e), F4::ZERO);
    let plus = pair_increment_at(args, dx, ybar + d, zbar);
    let minus = pair_increment_at(args, dx, ybar - d, zbar);
    C4::select(on_edge, (plus + minus) * 0.5, plus)
}

type PairArgs<'a> = (
    &'a ReceiverLanes,
    &'a Sender,
    c64,
    f64,
    f64,
    f64,
    Kernel,
    &'a Series,
);

/// [`pair_increment`] at given local coordinates of the receiving points.
#[inline(always)]
fn pair_increment_at(args: PairArgs<'_>, dx: F4, ybar: F4, zbar: F4) -> C4 {
    let (r, s, rot, k_dim, mach, beta2, kernel, series) = args;
    // Receiving normal relative to the sending one.
    let cos_rel = r.cos_g * s.cos_g + r.sin_g * s.sin_g;
    let sin_rel = r.sin_g * s.cos_g - r.cos_g * s.sin_g;
    let e = s.e;
    let etas3 = [-e, 0.0, e];
    let etas5 = [-e, -0.5 * e, 0.0, 0.5 * e, e];
    // e^{-i k x0} at the stations: x0 = dx - eta tan(sweep).
    let base = C4::cis(dx * -k_dim);
    let rot2 = rot * rot;
    let phase3 = [base * rot2.conj(), base, base * rot2];
    let phase5 = [
        base * rot2.conj(),
        base * rot.conj(),
        base,
        base * rot,
        base * rot2,
    ];
    let (etas, phases): (&[f64], &[C4]) = match kernel {
        Kernel::Parabolic => (&etas3, &phase3),
        Kernel::Quartic => (&etas5, &phase5),
    };
    let mut p1 = [C4::ZERO; 5];
    let mut p2 = [C4::ZERO; 5];
    for (m, &eta) in etas.iter().enumerate() {
        let x0 = dx - eta * s.tan_sweep;
        let t = ybar - eta;
        let r1 = (t * t + zbar * zbar).sqrt();
        let (k1, k2) = kernel_increment(series, x0, r1, k_dim, mach, beta2, phases[m]);
        p1[m] = -(k1 * cos_rel);
        p2[m] = -(k2 * (zbar * (zbar * cos_rel - t * sin_rel)));
    }
    let ne = etas.len();
    let ints = line_integrals(ybar, zbar, e, kernel == Kernel::Parabolic);
    let c1 = fit(&p1[..ne], e);
    let mut sum = integrate_shifted(&c1, ybar, &ints.j);
    if !ints.coplanar.all() {
        let c2 = fit(&p2[..ne], e);
        let planar = integrate_shifted(&c2, ybar, &ints.g);
        sum += C4::select(ints.coplanar, C4::ZERO, planar);
    }
    sum * (s.chord / (8.0 * PI))
}
