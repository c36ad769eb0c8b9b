//! Unsteady aerodynamics: doublet-lattice and vortex-lattice, matrices only (no deck types).
//!
//! - [`geometry`]: [`BoxGeometry`] (corners, area, normal, collocation and load points) and
//!   the CAERO1 panel division [`caero1_boxes`].
//! - [`dlm`]: [`DlmGeometry`] (built once per Mach number) and the AIC `Q_jj(k)`; the
//!   one-call [`aic`]. Inside: `lattice` (receivers, doublet lines, VLM and the oscillatory
//!   increment), `kernel` and `integrate` (the kernel and its spanwise integral on the SIMD
//!   lanes of `lanes`), `mirror` (mirror-symmetric full models as two halves), `factor`
//!   (`Q_jj = -D_jj^{-1}` explicitly, or pressures by LU solves).
//! - [`spline`]: surface (infinite-plate) and beam splines from structural DOFs to box
//!   displacement and slope, [`surface_spline`], [`beam_spline`].
//!
//! Conventions (see `docs/aero.md`): aerodynamic frame `x` downstream, `z` up; time
//! dependence `e^{i omega t}`; reduced frequency `k = omega b / V` on a given reference
//! semichord `b`; `Delta Cp_j = Q_jj w_j / V` with `w_j / V` the relative flow through box
//! `j` from the negative side of its normal (positive angle of attack) and `Delta Cp`
//! positive for a force along the normal.

pub mod beam_spline;
pub mod dlm;
mod error;
mod factor;
pub mod geometry;
mod integrate;
mod kernel;
mod lanes;
mod lattice;
mod mirror;
mod pair;
pub mod spline;
mod vlm;

#[cfg(test)]
mod tests;

pub use beam_spline::{beam_spline, beam_spline_attached, BeamAttachment};
pub use dlm::{aic, DlmGeometry, DlmSettings, Kernel, Mirror, Symmetry};
pub use error::AeroError;
pub use factor::{aic_from_normalwash, pressures_from_normalwash};
pub use geometry::{boxes_from_corners, caero1_boxes, equal_divisions, BoxGeometry, Caero1Panel};
pub use spline::{check_surface_points, surface_spline, SplineMatrices};
