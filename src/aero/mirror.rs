//! Mirror-symmetric full models: a full model whose boxes pair up as mirror images about
//! `y = 0` is solved as its symmetric and antisymmetric halves (the SYMXZ = +1 and -1 half
//! models), and the full matrices are put back together from them. Exact, not an
//! approximation: the normalwash matrix commutes with the mirror map, so it is block
//! diagonal in the symmetric / antisymmetric basis. Half the kernel evaluations and a
//! quarter of the inversion work (two `n/2` inverses instead of one `n`).
//!
//! With `sigma_i = 1` for a box of the modelled half and `s_i` (+1 if the partner's
//! normal is the mirror image of the box's, -1 if it is opposite) for its partner, and
//! `epsilon_i = +1` / `-1` likewise, an entry of the full matrix is
//! `X_ij = sigma_i sigma_j (X^s_hh' + epsilon_i epsilon_j X^a_hh') / 2`, `h, h'` the half
//! indices of `i, j`.

use faer::Mat;
use num_complex::Complex64 as c64;
use std::ops::{Add, Mul};

use super::geometry::BoxGeometry;

/// Boxes of a full model paired with their mirror images about `y = 0`.
#[derive(Debug, Clone)]
pub(crate) struct MirrorPairs {
    /// Box index of each box of the modelled half (collocation point at `y > 0`).
    half: Vec<usize>,
    /// For every box: its half index, `sigma` and `epsilon` (see the module docs).
    slot: Vec<(usize, f64, f64)>,
}

impl MirrorPairs {
    /// The pairing, if every box has a mirror partner (same chord, collocation point and
    /// quarter-chord line mirrored, within `1e-10` of the model's size) and none lies on the
    /// plane `y = 0`.
    pub(crate) fn find(boxes: &[BoxGeometry]) -> Option<MirrorPairs> {
        let size = boxes
            .iter()
            .flat_map(|b| b.corners.iter().flatten())
            .fold(0.0_f64, |m, c| m.max(c.abs()));
        let tol = 1e-10 * size;
        let n = boxes.len();
        if n == 0 || n % 2 == 1 || size == 0.0 {
            return None;
        }
        let (mut half, mut left): (Vec<usize>, Vec<usize>) =
            (0..n).partition(|&i| boxes[i].collocation[1] > 0.0);
        if half.len() != left.len() || boxes.iter().any(|b| b.collocation[1].abs() <= tol) {
            return None;
        }
        half.sort_unstable();
        left.sort_by(|&a, &b| boxes[a].collocation[0].total_cmp(&boxes[b].collocation[0]));
        let near = |p: [f64; 3], q: [f64; 3]| (0..3).all(|c| (p[c] - q[c]).abs() <= tol);
        let mut slot = vec![(usize::MAX, 0.0, 0.0); n];
        for (h, &i) in half.iter().enumerate() {
            let m = boxes[i].mirrored(1);
            let x = m.collocation[0];
            let from = left.partition_point(|&j| boxes[j].collocation[0] < x - tol);
            let partner = left[from..]
                .iter()
                .take_while(|&&j| boxes[j].collocation[0] <= x + tol)
                .copied()
                .find(|&j| {
                    let b = &boxes[j];
                    slot[j].0 == usize::MAX
                        && near(b.collocation, m.collocation)
                        && (b.chord - m.chord).abs() <= tol
                })?;
            let b = &boxes[partner];
            let (qi, qo) = (m.quarter_chord_inboard, m.quarter_chord_outboard);
            let sign = if near(b.quarter_chord_inboard, qi) && near(b.quarter_chord_outboard, qo) {
                1.0
            } else if near(b.quarter_chord_inboard, qo) && near(b.quarter_chord_outboard, qi) {
                // Defined the other way round: its normal is opposite to the mirrored one.
                -1.0
            } else {
                return None;
            };
            slot[i] = (h, 1.0, 1.0);
            slot[partner] = (h, sign, -1.0);
        }
        Some(MirrorPairs { half, slot })
    }

    /// The boxes of the modelled half (`y > 0`), in the order of the half matrices.
    pub(crate) fn half_boxes(&self, boxes: &[BoxGeometry]) -> Vec<BoxGeometry> {
        self.half.iter().map(|&i| boxes[i].clone()).collect()
    }

    /// Columns `w` of the full model as their symmetric and antisymmetric half parts,
    /// `w^s_h = sum sigma_j w_j` and `w^a_h = sum sigma_j epsilon_j w_j` over the pair `h`.
    pub(crate) fn fold(&self, w: &Mat<c64>) -> (Mat<c64>, Mat<c64>) {
        let m = w.ncols();
        let mut w_s = Mat::<c64>::zeros(self.half.len(), m);
        let mut w_a = Mat::<c64>::zeros(self.half.len(), m);
        for c in 0..m {
            for (j, &(h, s, e)) in self.slot.iter().enumerate() {
                w_s[(h, c)] += w[(j, c)] * s;
                w_a[(h, c)] += w[(j, c)] * (s * e);
            }
        }
        (w_s, w_a)
    }

    /// The full-model columns `x_i = sigma_i (y^s_h + epsilon_i y^a_h) / 2` from the half
    /// results of [`MirrorPairs::fold`]ed columns.
    pub(crate) fn unfold(&self, y_s: &Mat<c64>, y_a: &Mat<c64>) -> Mat<c64> {
        Mat::from_fn(self.slot.len(), y_s.ncols(), |i, c| {
            let (h, s, e) = self.slot[i];
            (y_s[(h, c)] + y_a[(h, c)] * e) * (0.5 * s)
        })
    }

    /// The full-model matrix from its symmetric and antisymmetric half matrices.
    pub(crate) fn assemble<T>(&self, symmetric: &Mat<T>, antisymmetric: &Mat<T>) -> Mat<T>
    where
        T: Copy + Add<Output = T> + Mul<f64, Output = T>,
    {
        let n = self.slot.len();
        Mat::from_fn(n, n, |i, j| {
            let (hi, si, ei) = self.slot[i];
            let (hj, sj, ej) = self.slot[j];
            (symmetric[(hi, hj)] + antisymmetric[(hi, hj)] * (ei * ej)) * (0.5 * si * sj)
        })
    }
}
