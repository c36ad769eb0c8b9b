//! Geometric checks of the quadrilateral elements that need their grids' locations: an
//! interior angle of 180 degrees or more (the grids projected on the element's mean plane,
//! normal along `(G3 - G1) x (G4 - G2)`).
//!
//! - CQUAD4 (and NASTRAN-95's CQUAD1/CQUAD2, read as it): a warning at the grid of that
//!   corner. MSC Nastran's GEOMCHECK tests the largest interior angle (Q4_IAMAX, 150 degrees
//!   by default) and only warns by default (FATAL on request); the element is formed from its
//!   2x2 Gauss points, where the Jacobian stays positive for a straight (180 degree) corner,
//!   as MYSTRAN forms it.
//!   A corner so re-entrant that the Jacobian is not positive at a Gauss point is refused when
//!   the element is formed. NASTRAN-95 refuses the straight corner (USER FATAL 2224, no normal
//!   at that corner in Q4NRMD).
//!
//! A CSHEAR with such a corner is refused when it is formed ([`crate::fem::plane`]), at the
//! field of that grid, as NASTRAN-95's USER FATAL 2027 (SHEARD): the edge shear flows of a
//! panel with a straight corner cannot be in equilibrium but along that side (the panel would
//! be a rod), and MSC's CSHEAR needs all angles below 180 degrees too.

use nalgebra::{Vector2, Vector3};

use super::{Element, Model};
use crate::deck::Deck;
use crate::diag::{Diagnostic, Diagnostics};
use crate::fem::shell::geometry::reflex_corner;

/// The grids of a quadrilateral projected on its mean plane (counter-clockwise about the
/// normal `(G3 - G1) x (G4 - G2)`), None when the diagonals are parallel or zero (refused
/// when the element is formed).
fn projected(x: &[Vector3<f64>; 4]) -> Option<[Vector2<f64>; 4]> {
    let (d13, d24) = (x[2] - x[0], x[3] - x[1]);
    let n = d13
        .cross(&d24)
        .try_normalize(1e-12 * d13.norm() * d24.norm())?;
    let ex = (x[1] - x[0] - n * (x[1] - x[0]).dot(&n)).try_normalize(f64::MIN_POSITIVE)?;
    let ey = n.cross(&ex);
    Some(std::array::from_fn(|i| {
        let d = x[i] - x[0];
        Vector2::new(d.dot(&ex), d.dot(&ey))
    }))
}

/// The interior angle (degrees, 0..360) at corner `c` of a counter-clockwise quadrilateral.
fn interior_angle(xy: &[Vector2<f64>; 4], c: usize) -> f64 {
    let a = xy[(c + 3) % 4] - xy[c];
    let b = xy[(c + 1) % 4] - xy[c];
    // Counter-clockwise from the next side to the previous one.
    let ang = (b.x * a.y - b.y * a.x).atan2(b.dot(&a)).to_degrees();
    if ang < 0.0 {
        ang + 360.0
    } else {
        ang
    }
}

pub fn check(m: &Model, deck: &Deck, diags: &mut Diagnostics) {
    for e in m.elements.values() {
        let (eid, grids, card) = match e {
            Element::Shell(s) if s.g.len() == 4 => {
                (s.eid, [s.g[0], s.g[1], s.g[2], s.g[3]], s.card)
            }
            _ => continue,
        };
        let Some(x) = grids
            .iter()
            .map(|g| m.grid_xyz.get(g).copied())
            .collect::<Option<Vec<_>>>()
        else {
            continue; // a missing grid is reported by the cross-reference check
        };
        let Some(xy) = projected(&[x[0], x[1], x[2], x[3]]) else {
            continue;
        };
        let Some(c) = reflex_corner(&xy) else {
            continue;
        };
        let raw = &deck.bulk[card];
        let angle = interior_angle(&xy, c);
        let what = format!(
            "{} {eid}: the interior angle at G{} (grid {}) is {angle:.1} degrees",
            raw.name,
            c + 1,
            grids[c]
        );
        let at = raw.field_span(4 + c);
        diags.push(
            Diagnostic::warning("model::element-geometry", format!("{what} (not convex): it is formed from its 2x2 Gauss points, as MYSTRAN forms it; that grid gets no drilling stiffness from it"))
                .label(at, "180 degrees or more here")
                .help("MSC's GEOMCHECK warns beyond Q4_IAMAX = 150 degrees; NASTRAN-95 refuses this element (USER FATAL 2224). Split it into two CTRIA3"),
        );
    }
}
