//! Typed errors of the element library.

use thiserror::Error;

/// An element, section or material could not be formed from its input.
///
/// The element library never panics on bad input; the model layer maps these errors back
/// to the card (EID, PID or MID) it was computing.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FemError {
    /// A material constant is missing, negative or inconsistent (e.g. MAT1 with E and G blank).
    #[error("invalid material: {0}")]
    InvalidMaterial(String),
    /// A section property is out of range (e.g. a non-positive thickness or area).
    #[error("invalid section: {0}")]
    InvalidSection(String),
    /// The element geometry is degenerate (coincident grids, zero area, orientation vector
    /// parallel to the bar axis, ...).
    #[error("degenerate element geometry: {0}")]
    DegenerateGeometry(String),
    /// A membrane or shear panel (translations only) with an interior angle of 180 degrees or
    /// more at `corner` (0-based, G1..G4): it cannot be formed (NASTRAN-95 USER FATAL 2027).
    #[error(
        "degenerate element geometry: interior angle at G{} is 180 degrees or more (NASTRAN-95 \
         refuses it too, USER FATAL 2027)",
        corner + 1
    )]
    ReflexCorner { corner: usize },
    /// Condensing the released (pinned) DOFs met a singular block: the releases form a
    /// mechanism. `dof` is the element DOF index (0..12, element coordinates, end A first).
    #[error("pin flags release a mechanism: singular released block at element DOF {dof}")]
    SingularRelease { dof: usize },
    /// An option the library does not implement (e.g. PCOMP LAM=SMEAR).
    #[error("unsupported: {0}")]
    Unsupported(String),
}
