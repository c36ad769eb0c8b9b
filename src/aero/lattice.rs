//! One doublet lattice: the receiving points in groups of four (the SIMD lanes of
//! [`super::lanes`]), the sending doublet lines with their symmetry images, their chains of
//! spanwise neighbours, the steady vortex-lattice matrix, and the normalwash matrices at a
//! batch of reduced frequencies: every (receiver, doublet line) pair prepared once
//! ([`super::pair`]) and its oscillatory increment added at each k (the formulas in
//! [`super::dlm`]). [`super::dlm::DlmGeometry`] holds one lattice, or the half lattice of a
//! mirror-split model.

use faer::{ColMut, Mat};
use num_complex::Complex64 as c64;
use rayon::prelude::*;
use std::collections::HashMap;

use super::dlm::{check_mach, DlmSettings, Kernel};
use super::geometry::BoxGeometry;
use super::kernel::{Approximation, Series};
use super::lanes::{C4, F4};
use super::pair::{End, Pair};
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
pub(super) struct ReceiverLanes {
    pub(super) x: F4,
    pub(super) y: F4,
    pub(super) z: F4,
    pub(super) cos_g: F4,
    pub(super) sin_g: F4,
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
pub(super) struct Sender {
    pub(super) factor: f64,
    /// Which part of a split lattice the sender adds to (0: the box itself and its XY
    /// image; 1: its XZ images).
    part: usize,
    pub(super) mid: [f64; 3],
    /// Half-span of the doublet line.
    pub(super) e: f64,
    pub(super) tan_sweep: f64,
    pub(super) cos_g: f64,
    pub(super) sin_g: f64,
    pub(super) chord: f64,
    /// The end of this doublet line at which the previous one of its chain (the same image
    /// of the previous box) ends, if any.
    shared_end: Option<End>,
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
            shared_end: None,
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
    /// The boxes in chains of spanwise neighbours ([`chains`]).
    chains: Vec<Vec<usize>>,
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
        let box_lines: Vec<_> = lines.iter().step_by(images).copied().collect();
        let chains = chains(&box_lines);
        for chain in &chains {
            for w in chain.windows(2) {
                for m in 0..images {
                    let (a0, o0) = lines[w[0] * images + m];
                    let (a1, o1) = lines[w[1] * images + m];
                    senders[w[1] * images + m].shared_end = if bits(&a1) == bits(&o0) {
                        Some(End::Inboard)
                    } else if bits(&o1) == bits(&a0) {
                        Some(End::Outboard)
                    } else {
                        None
                    };
                }
            }
        }
        Ok(Lattice {
            mach,
            settings: *settings,
            n,
            receiver_lanes,
            senders,
            images,
            parts,
            d_vlm,
            chains,
        })
    }

    /// The lattice with every box its own chain (no station shared), for tests.
    #[cfg(test)]
    pub(super) fn without_chains(&self) -> Lattice {
        let mut l = self.clone();
        l.chains = (0..self.n).map(|j| vec![j]).collect();
        l.senders.iter_mut().for_each(|s| s.shared_end = None);
        l
    }

    /// How many of the boxes are not the first of their chain, for tests.
    #[cfg(test)]
    pub(super) fn linked_boxes(&self) -> usize {
        self.chains.iter().map(|c| c.len() - 1).sum()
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

    /// Storage for the normalwash matrices of `k` reduced frequencies, each its `parts`.
    pub(super) fn normalwash_storage(&self, k: usize) -> Vec<Vec<Mat<c64>>> {
        let n = self.n;
        (0..k)
            .map(|_| (0..self.parts).map(|_| Mat::zeros(n, n)).collect())
            .collect()
    }

    /// The normalwash matrices at each reduced frequency of `ks` (at most [`MAX_BATCH`]),
    /// written into `d` ([`Lattice::normalwash_storage`] of `ks.len()`):
    /// `D_0 + D_1` and, when split, `D_0 - D_1`. The frequency-independent part of every
    /// (receiver, doublet line) pair is computed once for all of `ks`.
    pub(super) fn normalwash_parts(
        &self,
        ks: &[f64],
        d: &mut [Vec<Mat<c64>>],
    ) -> Result<(), AeroError> {
        assert!(
            ks.len() <= MAX_BATCH && d.len() == ks.len(),
            "at most MAX_BATCH reduced frequencies, and storage for each"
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
        // Column j of every matrix, k-major then part, gathered by chain.
        let mut columns: Vec<Vec<ColMut<'_, c64>>> = (0..n).map(|_| Vec::new()).collect();
        for m in d.iter_mut().flatten() {
            for (j, c) in m.col_iter_mut().enumerate() {
                columns[j].push(c);
            }
        }
        let mut columns: Vec<Option<Vec<ColMut<'_, c64>>>> =
            columns.into_iter().map(Some).collect();
        let tasks: Vec<Vec<(usize, Vec<ColMut<'_, c64>>)>> = self
            .chains
            .iter()
            .map(|chain| {
                chain
                    .iter()
                    .map(|&j| (j, columns[j].take().expect("every box in one chain")))
                    .collect()
            })
            .collect();
        tasks
            .into_par_iter()
            .for_each(|mut task| match self.settings.kernel {
                Kernel::Parabolic => self.chain::<3>(&mut task, &freq),
                Kernel::Quartic => self.chain::<5>(&mut task, &freq),
            });
        Ok(())
    }

    /// The columns of one chain of boxes in each normalwash matrix (`task`: box and its
    /// columns, k-major then part), with `N` stations per doublet line.
    fn chain<const N: usize>(
        &self,
        task: &mut [(usize, Vec<ColMut<'_, c64>>)],
        freq: &Frequencies,
    ) {
        let (n, parts, images) = (self.n, self.parts, self.images);
        let oscillating = freq.k_dims.iter().any(|&k| k > 0.0);
        let beta2 = 1.0 - self.mach * self.mach;
        let mut pair = Pair::<N>::empty();
        let mut acc = vec![[[C4::ZERO; 2]; MAX_BATCH]; task.len()];
        let mut carry = [(C4::ZERO, C4::ZERO); MAX_BATCH];
        for (chunk, r) in self.receiver_lanes.iter().enumerate() {
            let i0 = 4 * chunk;
            acc.fill([[C4::ZERO; 2]; MAX_BATCH]);
            for m in (0..images).filter(|_| oscillating) {
                // Whether `carry` holds the increments the next pair reuses, with K2.
                let mut carried: Option<bool> = None;
                for c in 0..task.len() {
                    let index = task[c].0 * images + m;
                    let s = &self.senders[index];
                    pair.prepare(
                        r,
                        s,
                        self.mach,
                        beta2,
                        &freq.series,
                        s.shared_end.zip(carried),
                    );
                    let pass = task
                        .get(c + 1)
                        .and_then(|(j, _)| self.senders[j * images + m].shared_end)
                        .map(End::opposite);
                    for (b, &k) in freq.k_dims.iter().enumerate() {
                        if k > 0.0 {
                            let (inc, ends) =
                                pair.increment(&freq.series, k, freq.rot[b][index], carry[b]);
                            acc[c][b][s.part] += inc;
                            if let Some(end) = pass {
                                carry[b] = ends[end as usize];
                            }
                        }
                    }
                    carried = pass.and(pair.passes_on());
                }
            }
            for ((j, cols), v) in task.iter_mut().zip(&acc) {
                let vlm = &self.d_vlm[*j * parts * n..(*j + 1) * parts * n];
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
}

/// A point bit for bit: doublet-line ends are the same point only when computed alike.
fn bits(p: &[f64; 3]) -> [u64; 3] {
    p.map(f64::to_bits)
}

/// The longest chain of [`chains`]: the chains are the units of parallel work.
const MAX_CHAIN: usize = 16;

/// The boxes (given by their doublet lines' inboard and outboard ends) in chains of at most
/// [`MAX_CHAIN`], each box's doublet line starting where the previous one ends (the spanwise
/// neighbours of a strip), every box in one chain. The kernel at the common end of two
/// neighbours is evaluated once ([`super::pair`]).
fn chains(lines: &[([f64; 3], [f64; 3])]) -> Vec<Vec<usize>> {
    let n = lines.len();
    let mut starting_at = HashMap::new();
    for (j, (a, _)) in lines.iter().enumerate() {
        starting_at.entry(bits(a)).or_insert(j);
    }
    let mut next = vec![None; n];
    let mut has_previous = vec![false; n];
    for (j, (_, o)) in lines.iter().enumerate() {
        if let Some(&after) = starting_at.get(&bits(o)) {
            if after != j && !has_previous[after] {
                next[j] = Some(after);
                has_previous[after] = true;
            }
        }
    }
    let mut visited = vec![false; n];
    let mut out = Vec::new();
    // Chains start at boxes without a predecessor; then whatever is left (rings).
    let starts = (0..n).filter(|&j| !has_previous[j]).chain(0..n);
    for start in starts {
        let mut run = Vec::new();
        let mut at = Some(start);
        while let Some(j) = at.filter(|&j| !visited[j]) {
            visited[j] = true;
            run.push(j);
            at = next[j];
        }
        out.extend(run.chunks(MAX_CHAIN).map(<[usize]>::to_vec));
    }
    out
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
