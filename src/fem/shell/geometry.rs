//! Element coordinate systems of CQUAD4 and CTRIA3, projection of warped quads to their
//! mean plane, material axes.

use nalgebra::{Matrix3, Vector2, Vector3};

use super::MaterialAxis;
use crate::fem::error::FemError;

/// A flat shell element's frame and its nodes in it.
#[derive(Debug, Clone, PartialEq)]
pub struct ShellFrame<const N: usize> {
    /// Rotation basic -> element (rows: unit x, y, z = normal).
    pub r: Matrix3<f64>,
    /// Origin of the element axes (basic).
    pub origin: Vector3<f64>,
    /// In-plane coordinates of the grids projected on the mean plane.
    pub xy: [Vector2<f64>; N],
    /// Signed distance of each grid from the mean plane along the normal (warping; 0 for
    /// a tria and for a flat quad).
    pub h: [f64; N],
    /// Angle (rad) from the element x axis to the material x axis, about the normal.
    pub theta_material: f64,
}

impl<const N: usize> ShellFrame<N> {
    /// Unit normal (element z) in basic.
    pub fn normal(&self) -> Vector3<f64> {
        self.r.row(2).transpose()
    }

    /// Angle (rad) from the element x axis to the projection of `d` (basic) on the element
    /// plane, e.g. a chordwise direction for directional strains: pass it as `theta` to
    /// [`to_material_axes`](crate::fem::strain::to_material_axes) and read row 0.
    pub fn in_plane_angle(&self, d: &Vector3<f64>) -> f64 {
        let l = self.r * d;
        l.y.atan2(l.x)
    }

    /// The same axes and material angle with other nodes `x` (basic): their projections on
    /// the element plane and distances from it (the midside nodes of CQUAD8/CTRIA6).
    pub fn with_nodes<const M: usize>(&self, x: &[Vector3<f64>; M]) -> ShellFrame<M> {
        let (ex, ey, n) = (
            self.r.row(0).transpose(),
            self.r.row(1).transpose(),
            self.normal(),
        );
        ShellFrame {
            r: self.r,
            origin: self.origin,
            xy: std::array::from_fn(|i| {
                let d = x[i] - self.origin;
                Vector2::new(d.dot(&ex), d.dot(&ey))
            }),
            h: std::array::from_fn(|i| (x[i] - self.origin).dot(&n)),
            theta_material: self.theta_material,
        }
    }
}

fn frame_from_axes<const N: usize>(
    x: &[Vector3<f64>; N],
    ex: Vector3<f64>,
    n: Vector3<f64>,
    origin: Vector3<f64>,
    axis: &MaterialAxis,
) -> Result<ShellFrame<N>, FemError> {
    let ey = n.cross(&ex);
    let r = Matrix3::from_rows(&[ex.transpose(), ey.transpose(), n.transpose()]);
    let mut h = [0.0; N];
    let mut xy = [Vector2::zeros(); N];
    for i in 0..N {
        let d = x[i] - origin;
        h[i] = d.dot(&n);
        xy[i] = Vector2::new(d.dot(&ex), d.dot(&ey));
    }
    let d12 = xy[1] - xy[0];
    let theta_material = match axis {
        // THETA is measured from the G1-G2 side (projected), as NASTRAN's CQUAD4 / CTRIA3.
        MaterialAxis::Theta(deg) => d12.y.atan2(d12.x) + deg.to_radians(),
        MaterialAxis::Vector(v) => {
            let vp = v - n * v.dot(&n);
            if vp.norm() <= 1e-8 * v.norm().max(f64::MIN_POSITIVE) {
                return Err(FemError::DegenerateGeometry(
                    "material x axis (MCID) is normal to the shell element".into(),
                ));
            }
            vp.dot(&ey).atan2(vp.dot(&ex))
        }
    };
    Ok(ShellFrame {
        r,
        origin,
        xy,
        h,
        theta_material,
    })
}

/// CQUAD4 frame: normal along `(G3-G1) x (G4-G2)`; x axis bisecting the angle between the
/// diagonal G1->G3 and the reversed diagonal G4->G2 (NASTRAN's bisector convention); the
/// origin at the mean of the four grids, which lie at `+-h` from the mean plane. A corner of
/// 180 degrees or more is not refused here ([`reflex_corner`] finds it): the CQUAD4 is formed
/// while its Jacobian is positive at the integration points.
pub fn quad_frame(x: &[Vector3<f64>; 4], axis: &MaterialAxis) -> Result<ShellFrame<4>, FemError> {
    let d13 = x[2] - x[0];
    let d24 = x[3] - x[1];
    let nn = d13.cross(&d24);
    let scale = d13.norm() * d24.norm();
    if !(nn.norm() > 1e-10 * scale && scale.is_finite()) {
        return Err(FemError::DegenerateGeometry(
            "CQUAD4 with parallel or zero diagonals".into(),
        ));
    }
    let n = nn.normalize();
    let ex = (d13 / d13.norm() - d24 / d24.norm()).normalize();
    let origin = (x[0] + x[1] + x[2] + x[3]) / 4.0;
    frame_from_axes(x, ex, n, origin, axis)
}

/// Refuse a quadrilateral frame with an interior angle of 180 degrees or more (the grids
/// projected on the mean plane), naming the element `what` (CQUAD8, say).
pub fn require_convex(f: &ShellFrame<4>, what: &str) -> Result<(), FemError> {
    match reflex_corner(&f.xy) {
        Some(i) => Err(FemError::DegenerateGeometry(format!(
            "{what} not convex (interior angle >= 180 deg at grid {})",
            i + 1
        ))),
        None => Ok(()),
    }
}

/// The first corner (0-based, G1..G4) of a counter-clockwise quadrilateral whose interior
/// angle is 180 degrees or more, if any.
pub fn reflex_corner(xy: &[Vector2<f64>; 4]) -> Option<usize> {
    (0..4).map(|i| (i + 1) % 4).find(|&c| {
        let a = xy[c] - xy[(c + 3) % 4];
        let b = xy[(c + 1) % 4] - xy[c];
        a.x * b.y - a.y * b.x <= 0.0
    })
}

/// CTRIA3 frame: x from G1 to G2, normal along `(G2-G1) x (G3-G1)`, origin at G1.
pub fn tria_frame(x: &[Vector3<f64>; 3], axis: &MaterialAxis) -> Result<ShellFrame<3>, FemError> {
    let d12 = x[1] - x[0];
    let d13 = x[2] - x[0];
    let nn = d12.cross(&d13);
    let scale = d12.norm() * d13.norm();
    if !(nn.norm() > 1e-10 * scale && scale.is_finite()) {
        return Err(FemError::DegenerateGeometry("CTRIA3 of zero area".into()));
    }
    frame_from_axes(x, d12.normalize(), nn.normalize(), x[0], axis)
}
