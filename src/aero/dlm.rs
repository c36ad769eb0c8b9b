//! Doublet-lattice AIC: the steady vortex lattice plus the oscillatory increment of the
//! doublet-lattice method (Albano & Rodden 1969; Rodden, Giesing & Kalman 1971 for the
//! parabolic kernel approximation; Rodden, Taylor & McIntosh 1998 for the quartic).
//!
//! For every receiving point `r` and sending box `s` the normalwash factor is
//! `D_rs = D_rs^VLM + (c_s / 8 pi) int_{-e}^{e} [P1 / r1^2 + P2 / r1^4] d eta` where
//! `P1 = -(K1 e^{-i omega x0 / V} - K10) T1`, `P2 = -(K2 e^{-i omega x0 / V} - K20) T2`,
//! `T1 = cos(gamma_r - gamma_s)`,
//! `T2 = zbar (zbar cos(gamma_r - gamma_s) - (ybar - eta) sin(gamma_r - gamma_s))`.
//! The minus sign turns Landahl's kernel into the physical sense of [`super::vlm`]: `D` maps
//! `Delta Cp` (positive along the box normal) to the *induced* normalwash `w / V` (along the
//! receiving normal). The boundary condition `D Delta Cp + w_j / V = 0`, with `w_j / V` the
//! relative flow through the surface from its negative side (positive angle of attack),
//! gives `AIC = -D^{-1}`.

use faer::{Mat, MatMut, Par};
use num_complex::Complex64 as c64;
use rayon::prelude::*;

use super::factor::{aic_with, pressures_with};
use super::geometry::BoxGeometry;
use super::lattice::Lattice;
use super::mirror::MirrorPairs;
use super::AeroError;

/// Spanwise approximation of the doublet-line numerator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Kernel {
    /// Parabola through 3 points with Laschka's integral approximation (Rodden 1971,
    /// NASTRAN's classic DLM).
    Parabolic,
    /// Quartic through 5 points with Desmarais' integral approximation (Rodden, Taylor &
    /// McIntosh 1998; accurate for boxes of larger span-to-chord ratio and higher k).
    #[default]
    Quartic,
}

/// Image option about one plane of symmetry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mirror {
    /// No image.
    #[default]
    None,
    /// Mirror image with the same Delta Cp (referred to the mirrored normal): the motion is
    /// the geometric mirror image of the modelled half.
    Symmetric,
    /// Mirror image with opposite Delta Cp.
    Antisymmetric,
}

impl Mirror {
    pub(super) fn factor(self) -> Option<f64> {
        match self {
            Mirror::None => None,
            Mirror::Symmetric => Some(1.0),
            Mirror::Antisymmetric => Some(-1.0),
        }
    }
}

/// Symmetry of the modelled half (or quarter).
///
/// `xz` is the plane `y = 0` (NASTRAN's SYMXZ: +1 symmetric, -1 antisymmetric). `xy` is the
/// plane `z = 0`; a wing above the ground plane `z = 0` is `xy: Mirror::Symmetric` here
/// (the image is the geometric mirror). NASTRAN's AERO SYMXY is keyed the other way round
/// (-1 = symmetry, the ground-effect case), so SYMXY = -1 maps to `Symmetric`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Symmetry {
    pub xz: Mirror,
    pub xy: Mirror,
}

impl Symmetry {
    /// No symmetry (a full model).
    pub const NONE: Symmetry = Symmetry {
        xz: Mirror::None,
        xy: Mirror::None,
    };

    /// Symmetry about `y = 0` only.
    pub fn xz(mirror: Mirror) -> Symmetry {
        Symmetry {
            xz: mirror,
            xy: Mirror::None,
        }
    }
}

/// Settings of the doublet-lattice computation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DlmSettings {
    pub kernel: Kernel,
    pub symmetry: Symmetry,
    /// Reference semichord `b` of the reduced frequency `k = omega b / V` (NASTRAN
    /// `REFC / 2`), in the length unit of the corners.
    pub reference_semichord: f64,
}

impl Default for DlmSettings {
    fn default() -> Self {
        DlmSettings {
            kernel: Kernel::Quartic,
            symmetry: Symmetry::NONE,
            reference_semichord: 1.0,
        }
    }
}

/// Doublet-lattice geometry at one Mach number, independent of the reduced frequency.
/// Build once per Mach, then call [`DlmGeometry::aic`] or [`DlmGeometry::aic_many`] for each
/// reduced frequency.
///
/// A full model (no XZ symmetry) whose boxes are mirror images in pairs about `y = 0` is
/// solved as its symmetric and antisymmetric halves and put back together (exact; half the
/// kernel work, a quarter of the inversion work); [`DlmGeometry::without_mirror_split`]
/// solves it whole.
#[derive(Debug, Clone)]
pub struct DlmGeometry {
    mach: f64,
    n: usize,
    split: Split,
}

#[derive(Debug, Clone)]
enum Split {
    /// One lattice of all the boxes.
    Whole(Lattice),
    /// A mirror-symmetric full model as its symmetric and antisymmetric halves: the half
    /// model with its XZ images kept apart (`parts = 2`).
    Mirror { pairs: MirrorPairs, halves: Lattice },
}

pub(super) fn check_mach(mach: f64) -> Result<(), AeroError> {
    if mach.is_finite() && (0.0..1.0).contains(&mach) {
        Ok(())
    } else {
        Err(AeroError::InvalidMach { mach })
    }
}

impl DlmGeometry {
    /// Prepares the lattice of `boxes` at Mach `mach` (`0 <= mach < 1`, else
    /// [`AeroError::InvalidMach`]; the DLM is customarily used up to about 0.95, and is
    /// compared with panelaero here up to 0.8).
    pub fn new(
        boxes: &[BoxGeometry],
        mach: f64,
        settings: &DlmSettings,
    ) -> Result<DlmGeometry, AeroError> {
        if settings.symmetry.xz == Mirror::None {
            if let Some(pairs) = MirrorPairs::find(boxes) {
                let half = pairs.half_boxes(boxes);
                let with = |xz| DlmSettings {
                    symmetry: Symmetry {
                        xz,
                        ..settings.symmetry
                    },
                    ..*settings
                };
                return Ok(DlmGeometry {
                    mach,
                    n: boxes.len(),
                    split: Split::Mirror {
                        pairs,
                        halves: Lattice::new(&half, mach, &with(Mirror::Symmetric), true)?,
                    },
                });
            }
        }
        DlmGeometry::without_mirror_split(boxes, mach, settings)
    }

    /// [`DlmGeometry::new`], solving a mirror-symmetric full model whole (the reference
    /// for the split, and the general case's cost in the benchmark).
    pub fn without_mirror_split(
        boxes: &[BoxGeometry],
        mach: f64,
        settings: &DlmSettings,
    ) -> Result<DlmGeometry, AeroError> {
        Ok(DlmGeometry {
            mach,
            n: boxes.len(),
            split: Split::Whole(Lattice::new(boxes, mach, settings, false)?),
        })
    }

    /// Number of boxes (the order of the AIC).
    pub fn n_boxes(&self) -> usize {
        self.n
    }

    /// The Mach number this geometry was prepared for.
    pub fn mach(&self) -> f64 {
        self.mach
    }

    /// Whether the model is solved as its symmetric and antisymmetric halves.
    pub fn is_mirror_split(&self) -> bool {
        matches!(self.split, Split::Mirror { .. })
    }

    /// The steady vortex-lattice normalwash matrix `D_jj^VLM` (n x n, real).
    pub fn steady_normalwash(&self) -> Mat<f64> {
        match &self.split {
            Split::Whole(l) => l.steady_normalwash(0),
            Split::Mirror { pairs, halves } => {
                pairs.assemble(&halves.steady_normalwash(0), &halves.steady_normalwash(1))
            }
        }
    }

    /// Normalwash matrix `D_jj(k)`: `w_j / V` induced at the collocation points (along their
    /// normals) by `Delta Cp` on the boxes, at reduced frequency `k = omega b / V`
    /// (time dependence `e^{i omega t}`). At `k = 0` it is the vortex lattice exactly.
    pub fn normalwash(&self, k: f64) -> Result<Mat<c64>, AeroError> {
        let solve = |_: usize, _: usize, d: MatMut<'_, c64>, _: Par| Ok(d.to_owned());
        Ok(self
            .solve_each(&[k], solve, |_, d| self.assembled(d))?
            .remove(0))
    }

    /// Aerodynamic influence coefficients `Q_jj(k) = -D_jj(k)^{-1}` (n x n, complex):
    /// `Delta Cp_j = Q_jj w_j / V`, with `w_j / V` positive for flow through the box from the
    /// negative side of its normal (positive angle of attack) and `Delta Cp` positive for a
    /// force along the normal. `k = omega b / V`, time dependence `e^{i omega t}`.
    pub fn aic(&self, k: f64) -> Result<Mat<c64>, AeroError> {
        Ok(self.aic_many(&[k])?.remove(0))
    }

    /// [`DlmGeometry::aic`] at several reduced frequencies, the kernel's
    /// frequency-independent work shared between them.
    pub fn aic_many(&self, ks: &[f64]) -> Result<Vec<Mat<c64>>, AeroError> {
        let solve = |_: usize, _: usize, d: MatMut<'_, c64>, par: Par| aic_with(d, par);
        self.solve_each(ks, solve, |_, q| self.assembled(q))
    }

    /// Pressures `Delta Cp = Q_jj(k) w` for the normalwash columns `w` (n x m, the
    /// conventions of [`DlmGeometry::aic`]) by LU solves, without forming `Q_jj`: a third of
    /// the work when `m` is small (the modes of a generalized force matrix).
    pub fn pressures(&self, k: f64, w: &Mat<c64>) -> Result<Mat<c64>, AeroError> {
        Ok(self
            .pressures_many(&[k], std::slice::from_ref(w))?
            .remove(0))
    }

    /// [`DlmGeometry::pressures`] at several reduced frequencies, `w[i]` the normalwash
    /// columns at `ks[i]`, the kernel's frequency-independent work shared between them.
    ///
    /// # Panics
    /// If `ks` and `w` differ in length.
    pub fn pressures_many(&self, ks: &[f64], w: &[Mat<c64>]) -> Result<Vec<Mat<c64>>, AeroError> {
        assert_eq!(
            ks.len(),
            w.len(),
            "one normalwash matrix per reduced frequency"
        );
        // The symmetric and antisymmetric halves of the normalwash of a mirror-split model.
        let folded: Vec<[Mat<c64>; 2]> = match &self.split {
            Split::Whole(_) => Vec::new(),
            Split::Mirror { pairs, .. } => w
                .iter()
                .map(|w| {
                    let (w_s, w_a) = pairs.fold(w);
                    [w_s, w_a]
                })
                .collect(),
        };
        let solve = |i: usize, p: usize, d: MatMut<'_, c64>, par: Par| {
            let w = match &self.split {
                Split::Whole(_) => &w[i],
                Split::Mirror { .. } => &folded[i][p],
            };
            pressures_with(d, w, par)
        };
        self.solve_each(ks, solve, |_, cp| {
            Ok(match &self.split {
                Split::Whole(_) => cp.into_iter().next().expect("one part"),
                Split::Mirror { pairs, .. } => pairs.unfold(&cp[0], &cp[1]),
            })
        })
    }

    /// `combine(i, [solve(i, p, D_p, par)])` for every `ks[i]`, in order, with `D_p` the
    /// normalwash matrices of the parts: `[D]` of a whole model, `[D^s, D^a]` of a
    /// mirror-split one.
    ///
    /// The normalwash matrices are made in batches of reduced frequencies (as many as fit
    /// the lattice's memory budget), each batch sharing the kernel's frequency-independent
    /// work, in the same storage for every batch (`solve` may overwrite it). The (k, part)
    /// solves of a batch run side by side, each on one thread: faster than one
    /// multi-threaded factorization after the other, for the price of their workspaces at
    /// once.
    fn solve_each<R: Send, T>(
        &self,
        ks: &[f64],
        solve: impl Fn(usize, usize, MatMut<'_, c64>, Par) -> Result<R, AeroError> + Sync,
        combine: impl Fn(usize, Vec<R>) -> Result<T, AeroError>,
    ) -> Result<Vec<T>, AeroError> {
        let lattice = match &self.split {
            Split::Whole(l) => l,
            Split::Mirror { halves, .. } => halves,
        };
        let batches = ks.len().div_ceil(lattice.batch_len());
        let mut out = Vec::with_capacity(ks.len());
        let mut storage = lattice.normalwash_storage(ks.len().div_ceil(batches.max(1)));
        for b in 0..batches {
            let (lo, hi) = (b * ks.len() / batches, (b + 1) * ks.len() / batches);
            let d = &mut storage[..hi - lo];
            lattice.normalwash_parts(&ks[lo..hi], d)?;
            let jobs: Vec<(usize, usize, MatMut<'_, c64>)> = d
                .iter_mut()
                .enumerate()
                .flat_map(|(i, parts)| {
                    parts
                        .iter_mut()
                        .enumerate()
                        .map(move |(p, d)| (lo + i, p, d.as_mut()))
                })
                .collect();
            let parts = jobs.len() / (hi - lo);
            let solved: Vec<Result<R, AeroError>> = if jobs.len() > 1 {
                jobs.into_par_iter()
                    .map(|(i, p, d)| solve(i, p, d, Par::Seq))
                    .collect()
            } else {
                let par = faer::get_global_parallelism();
                jobs.into_iter()
                    .map(|(i, p, d)| solve(i, p, d, par))
                    .collect()
            };
            let mut solved = solved.into_iter();
            for i in lo..hi {
                let parts = solved.by_ref().take(parts).collect::<Result<Vec<R>, _>>()?;
                out.push(combine(i, parts)?);
            }
        }
        Ok(out)
    }

    /// The solutions of the parts put together: the one part of a whole model, or the
    /// symmetric and antisymmetric halves of a mirror-split one.
    fn assembled(&self, mut parts: Vec<Mat<c64>>) -> Result<Mat<c64>, AeroError> {
        Ok(match &self.split {
            Split::Whole(_) => parts.remove(0),
            Split::Mirror { pairs, .. } => pairs.assemble(&parts[0], &parts[1]),
        })
    }
}

/// AIC `Q_jj` of boxes given by their corners (`n x 4 x 3`, each inboard-LE, inboard-TE,
/// outboard-TE, outboard-LE) at Mach `mach`, reduced frequency `k = omega b / V` on the
/// reference semichord `reference_semichord = b`: `Delta Cp = Q_jj w / V` (see
/// [`DlmGeometry::aic`] for the sign conventions).
pub fn aic(
    corners: &[[[f64; 3]; 4]],
    mach: f64,
    k: f64,
    reference_semichord: f64,
    kernel: Kernel,
    symmetry: Symmetry,
) -> Result<Mat<c64>, AeroError> {
    check_mach(mach)?;
    let boxes = super::geometry::boxes_from_corners(corners)?;
    let settings = DlmSettings {
        kernel,
        symmetry,
        reference_semichord,
    };
    DlmGeometry::new(&boxes, mach, &settings)?.aic(k)
}
