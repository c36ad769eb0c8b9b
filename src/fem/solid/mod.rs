//! CHEXA, CPENTA and CTETRA solid elements with PSOLID (linear statics and mass).
//!
//! Isoparametric displacement elements in the **basic** system, 6 DOFs per grid
//! `[T1 T2 T3 R1 R2 R3]` in card order; the rotations get zero rows and columns (the
//! caller constrains or condenses them, as NASTRAN's AUTOSPC does). Grid orders follow
//! the MSC Quick Reference Guide (see [`SolidKind::midside_edges`] and [`shape`]).
//! Material: a 6x6 `C` in basic ([`material`]; MAT9 order `[xx yy zz xy yz zx]`,
//! engineering shear).
//!
//! Formulations (MSC's PSOLID default for the linear HEXA/PENTA is "reduced shear
//! integration with bubble functions"; elements chosen here to behave the same way in
//! bending, from the published literature):
//!
//! | element  | stiffness                                                                  |
//! |----------|----------------------------------------------------------------------------|
//! | HEXA8    | 2x2x2 Gauss + Wilson's 9 incompatible (bubble) modes with Taylor's correction (Wilson, Taylor, Doherty & Ghaboussi 1973; Taylor, Beresford & Wilson, IJNME 10, 1976), condensed statically; passes the patch test on distorted shapes, exact pure bending on rectangular bricks. `hexa_incompatible_modes = false`: plain trilinear brick. |
//! | HEXA20   | 3x3x3 Gauss (full; `hexa20_reduced = true`: 2x2x2, which has spurious modes on a single element) |
//! | PENTA6   | 3-point triangle x 2-point Gauss (full, no bubbles: stiffer in bending)     |
//! | PENTA15  | 7-point triangle (degree 5) x 3-point Gauss                                 |
//! | TETRA4   | constant strain, 1 point                                                    |
//! | TETRA10  | 4-point (degree 2: exact for straight edges)                                |
//!
//! Mass ([`solid_mass`]): coupled = consistent `int rho N_i N_j dV` (high-order rules:
//! 3^3 / 4^3 Gauss, 7-point x 3/4-point, 64-point collapsed tetra), exact rigid-body
//! mass and inertia of the element's volume. Lumped: for the 8/6/4-node elements the
//! row sums `int rho N_i dV` (all positive; total mass and centre of mass exact, equal shares
//! on a parallelepiped); for the 20/15/10-node elements HRZ lumping (Hinton, Rock &
//! Zienkiewicz, Earthquake Eng. Struct. Dyn. 4, 1976: the diagonal of the consistent mass
//! scaled to the total mass; never zero or negative). Translations only, no rotary inertia.
//!
//! Strain recovery ([`recovery`]): strain matrices in basic at the centre (direct
//! evaluation) and at the corner grids (least-squares extrapolation of the stiffness
//! integration points' strains with the corner (linear) shape functions; exact where the
//! strain is linear in the natural coordinates). The HEXA8's condensed internal modes are
//! recovered from the grid displacements, so the strains come from `u` alone.

pub mod material;
pub mod n95;
pub mod recovery;
pub mod shape;

pub(crate) mod kernel;
mod mass;

use nalgebra::{DMatrix, Matrix6, Vector3};

use crate::fem::error::FemError;

pub use mass::solid_mass;
pub use recovery::{mean_pressure, principal, solid_strain_matrices, von_mises, SolidStrains};

/// The solid element family, from the card name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolidFamily {
    /// CHEXA: 8 or 20 grids (NASTRAN-95's CIHEX3: 32).
    Hexa,
    /// CPENTA: 6 or 15 grids.
    Penta,
    /// CTETRA: 4 or 10 grids.
    Tetra,
}

/// Element kind: family and number of grids.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolidKind {
    Hexa8,
    Hexa20,
    /// NASTRAN-95's cubic serendipity hexahedron (CIHEX3): 8 corners, then two grids per
    /// edge at its thirds (see [`shape`]).
    Hexa32,
    Penta6,
    Penta15,
    Tetra4,
    Tetra10,
}

impl SolidKind {
    /// Every kind of MSC's CHEXA, CPENTA and CTETRA (without NASTRAN-95's 32-grid CIHEX3).
    pub const ALL: [SolidKind; 6] = [
        SolidKind::Hexa8,
        SolidKind::Hexa20,
        SolidKind::Penta6,
        SolidKind::Penta15,
        SolidKind::Tetra4,
        SolidKind::Tetra10,
    ];

    /// Number of grids.
    pub fn n_nodes(self) -> usize {
        match self {
            SolidKind::Hexa8 => 8,
            SolidKind::Hexa20 => 20,
            SolidKind::Hexa32 => 32,
            SolidKind::Penta6 => 6,
            SolidKind::Penta15 => 15,
            SolidKind::Tetra4 => 4,
            SolidKind::Tetra10 => 10,
        }
    }

    /// Number of corner grids (the first ones in card order).
    pub fn n_corners(self) -> usize {
        match self {
            SolidKind::Hexa8 | SolidKind::Hexa20 | SolidKind::Hexa32 => 8,
            SolidKind::Penta6 | SolidKind::Penta15 => 6,
            SolidKind::Tetra4 | SolidKind::Tetra10 => 4,
        }
    }

    /// The card name.
    pub fn card(self) -> &'static str {
        match self {
            SolidKind::Hexa8 | SolidKind::Hexa20 => "CHEXA",
            SolidKind::Hexa32 => "CIHEX3",
            SolidKind::Penta6 | SolidKind::Penta15 => "CPENTA",
            SolidKind::Tetra4 | SolidKind::Tetra10 => "CTETRA",
        }
    }

    /// Corner pairs (0-based) of the midside grids in card order (MSC QRG): CHEXA G9..G20
    /// on edges 1-2, 2-3, 3-4, 4-1, 1-5, 2-6, 3-7, 4-8, 5-6, 6-7, 7-8, 8-5; CPENTA G7..G15
    /// on 1-2, 2-3, 3-1, 1-4, 2-5, 3-6, 4-5, 5-6, 6-4; CTETRA G5..G10 on 1-2, 2-3, 3-1,
    /// 1-4, 2-4, 3-4. Empty for the linear elements and the HEXA32, whose edges carry two
    /// grids each ([`SolidKind::edges`]).
    pub fn midside_edges(self) -> &'static [(usize, usize)] {
        match self {
            SolidKind::Hexa20 => HEXA_EDGES,
            SolidKind::Penta15 => &[
                (0, 1),
                (1, 2),
                (2, 0),
                (0, 3),
                (1, 4),
                (2, 5),
                (3, 4),
                (4, 5),
                (5, 3),
            ],
            SolidKind::Tetra10 => &[(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)],
            _ => &[],
        }
    }

    /// The corner pairs of the edges that carry grids besides the corners: the midside ones,
    /// or the HEXA32's edges, whose grids G9..G32 come two per edge in this order (the one
    /// nearer the first corner first).
    pub fn edges(self) -> &'static [(usize, usize)] {
        match self {
            SolidKind::Hexa32 => HEXA_EDGES,
            _ => self.midside_edges(),
        }
    }

    /// Grids on each of [`SolidKind::edges`]: 1 (quadratic) or 2 (HEXA32), 0 when linear.
    pub fn grids_per_edge(self) -> usize {
        match self {
            SolidKind::Hexa32 => 2,
            _ if self.midside_edges().is_empty() => 0,
            _ => 1,
        }
    }

    /// Kind from the family and the number of grids given on the card.
    pub fn from_grids(family: SolidFamily, n: usize) -> Result<Self, FemError> {
        let (lin, quad, card) = match family {
            SolidFamily::Hexa => (SolidKind::Hexa8, SolidKind::Hexa20, "CHEXA"),
            SolidFamily::Penta => (SolidKind::Penta6, SolidKind::Penta15, "CPENTA"),
            SolidFamily::Tetra => (SolidKind::Tetra4, SolidKind::Tetra10, "CTETRA"),
        };
        if n == lin.n_nodes() {
            Ok(lin)
        } else if n == quad.n_nodes() {
            Ok(quad)
        } else if family == SolidFamily::Hexa && n == 32 {
            Ok(SolidKind::Hexa32)
        } else {
            Err(FemError::Unsupported(format!(
                "{card} with {n} grids: give either the {} corner grids only or all {} grids \
                 (partial sets of midside grids are not supported)",
                lin.n_nodes(),
                quad.n_nodes()
            )))
        }
    }
}

/// The twelve edges of the hexahedron (corner pairs, 0-based): 1-2, 2-3, 3-4, 4-1, 1-5, 2-6,
/// 3-7, 4-8, 5-6, 6-7, 7-8, 8-5.
const HEXA_EDGES: &[(usize, usize)] = &[
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 0),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
    (4, 5),
    (5, 6),
    (6, 7),
    (7, 4),
];

/// A solid element's grids in basic, card order.
#[derive(Debug, Clone, PartialEq)]
pub struct SolidElement {
    pub kind: SolidKind,
    /// Grid positions (basic), card order: corners first, then the midside grids.
    pub x: Vec<Vector3<f64>>,
}

impl SolidElement {
    /// An element of `family` whose kind follows from the number of grids.
    pub fn new(x: Vec<Vector3<f64>>, family: SolidFamily) -> Result<Self, FemError> {
        let el = Self {
            kind: SolidKind::from_grids(family, x.len())?,
            x,
        };
        el.check()?;
        Ok(el)
    }

    /// Grid count and finiteness.
    pub(crate) fn check(&self) -> Result<(), FemError> {
        if self.x.len() != self.kind.n_nodes() {
            return Err(FemError::DegenerateGeometry(format!(
                "{:?} needs {} grids, got {}",
                self.kind,
                self.kind.n_nodes(),
                self.x.len()
            )));
        }
        if !self.x.iter().all(|p| p.iter().all(|v| v.is_finite())) {
            return Err(FemError::DegenerateGeometry(format!(
                "{}: grid coordinates are not finite",
                self.kind.card()
            )));
        }
        Ok(())
    }

    /// Volume (integrated with the mass rule; errors if a Jacobian is not positive).
    pub fn volume(&self) -> Result<f64, FemError> {
        self.check()?;
        let mut v = 0.0;
        for (nat, w) in mass::mass_rule(self.kind) {
            v += kernel::point(self, &nat, "a volume integration point")?.det * w;
        }
        Ok(v)
    }

    /// Mean of the corner grids (the element centre location).
    pub fn centroid(&self) -> Vector3<f64> {
        let c = &self.x[..self.kind.n_corners().min(self.x.len())];
        c.iter().sum::<Vector3<f64>>() / (c.len().max(1) as f64)
    }
}

/// Options of the solid formulations (PSOLID ISOP/IN equivalents).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolidOptions {
    /// HEXA8: add the condensed incompatible modes (default `true`, the counterpart of MSC's
    /// default bubble functions); `false` = plain 2x2x2 trilinear brick (locks in bending).
    pub hexa_incompatible_modes: bool,
    /// HEXA20: 2x2x2 reduced integration instead of 3x3x3 (default `false`).
    pub hexa20_reduced: bool,
    /// Hexahedra: `n x n x n` Gauss points for the stiffness instead of the element's own
    /// rule (NASTRAN-95's PIHEX NIP; `None` = the default rule).
    pub hexa_gauss: Option<usize>,
}

impl Default for SolidOptions {
    fn default() -> Self {
        Self {
            hexa_incompatible_modes: true,
            hexa20_reduced: false,
            hexa_gauss: None,
        }
    }
}

/// Element stiffness in basic, `6 n x 6 n` (see the module doc for the formulations).
pub fn solid_stiffness(
    el: &SolidElement,
    c: &Matrix6<f64>,
    opts: &SolidOptions,
) -> Result<DMatrix<f64>, FemError> {
    let (k3, _) = kernel::stiffness3(el, c, opts)?;
    Ok(kernel::expand(&k3))
}

/// Stiffness of a layered element (NX's PCOMPS): layer `(zeta0, zeta1, C)` (C in basic)
/// fills the natural thickness coordinate from `zeta0` to `zeta1` (-1 = the face G1-G2-G3
/// (-G4), +1 the opposite face), each layer integrated with the element's own rule.
pub fn layered_solid_stiffness(
    el: &SolidElement,
    layers: &[(f64, f64, Matrix6<f64>)],
    opts: &SolidOptions,
) -> Result<DMatrix<f64>, FemError> {
    let (k3, _) = kernel::stiffness3_layered(el, layers, opts)?;
    Ok(kernel::expand(&k3))
}

/// The unit vector of the element's natural thickness direction (the third natural
/// coordinate) at its centre.
pub fn thickness_direction(el: &SolidElement) -> Result<Vector3<f64>, FemError> {
    let c = shape::centre(el.kind);
    let p = kernel::point(el, &c, "the centre")?;
    Ok(p.j.row(2).transpose().normalize())
}
