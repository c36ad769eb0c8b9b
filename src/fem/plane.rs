//! The flat frame of a three- or four-grid element that has translational DOFs only
//! (NASTRAN-95's membranes, the shear panel): the mean plane, the element x axis along the
//! projected G1-G2 side, the grids' in-plane coordinates, and the expansion of an in-plane
//! element matrix to the grids' six basic DOFs.

use nalgebra::{DMatrix, Matrix3, Vector2, Vector3};

use super::error::FemError;

/// Warping (largest distance of a grid from the mean plane over the square root of the
/// area) beyond which a membrane or shear panel is refused as non-planar.
pub const MAX_WARP: f64 = 0.1;

/// A flat element's frame and its grids in it.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneFrame<const N: usize> {
    /// Rotation basic -> element (rows: unit x, y, z = normal).
    pub r: Matrix3<f64>,
    /// Origin (the mean of the grids, basic).
    pub origin: Vector3<f64>,
    /// In-plane coordinates of the grids projected on the mean plane.
    pub xy: [Vector2<f64>; N],
    /// Signed distance of each grid from the mean plane (0 for a triangle).
    pub h: [f64; N],
    /// Area of the projected element.
    pub area: f64,
}

impl<const N: usize> PlaneFrame<N> {
    /// Unit normal in basic.
    pub fn normal(&self) -> Vector3<f64> {
        self.r.row(2).transpose()
    }
}

/// The frame of a triangle (N = 3) or a quadrilateral (N = 4, normal along
/// `(G3 - G1) x (G4 - G2)`): x along the projected G1-G2 side, y in the plane. Refuses
/// coincident grids, a zero area, a quadrilateral with an interior angle of 180 degrees or
/// more, and one warped beyond [`MAX_WARP`].
pub fn plane_frame<const N: usize>(x: &[Vector3<f64>; N]) -> Result<PlaneFrame<N>, FemError> {
    let nn = match N {
        3 => (x[1] - x[0]).cross(&(x[2] - x[0])),
        _ => (x[2] - x[0]).cross(&(x[3] - x[1])),
    };
    let scale: f64 = (0..N)
        .map(|i| (x[(i + 1) % N] - x[i]).norm())
        .fold(0.0, f64::max);
    if !(scale.is_finite() && nn.norm() > 1e-10 * scale * scale) {
        return Err(FemError::DegenerateGeometry(format!(
            "{N}-grid element with zero area (coincident or collinear grids)"
        )));
    }
    let n = nn.normalize();
    let origin = x.iter().sum::<Vector3<f64>>() / N as f64;
    let d12 = x[1] - x[0];
    let ex = d12 - n * d12.dot(&n);
    if ex.norm() <= 1e-10 * scale {
        return Err(FemError::DegenerateGeometry(
            "the G1-G2 side is normal to the element plane".into(),
        ));
    }
    let ex = ex.normalize();
    let ey = n.cross(&ex);
    let r = Matrix3::from_rows(&[ex.transpose(), ey.transpose(), n.transpose()]);
    let mut h = [0.0; N];
    let mut xy = [Vector2::zeros(); N];
    for i in 0..N {
        let d = x[i] - origin;
        h[i] = d.dot(&n);
        xy[i] = Vector2::new(d.dot(&ex), d.dot(&ey));
    }
    let area = polygon_area(&xy);
    for i in 0..N {
        let a = xy[(i + 1) % N] - xy[i];
        let b = xy[(i + 2) % N] - xy[(i + 1) % N];
        if a.x * b.y - a.y * b.x <= 1e-12 * scale * scale {
            return Err(FemError::ReflexCorner {
                corner: (i + 1) % N,
            });
        }
    }
    let warp = h.iter().fold(0.0f64, |w, hi| w.max(hi.abs())) / area.sqrt();
    if warp > MAX_WARP {
        return Err(FemError::DegenerateGeometry(format!(
            "the grids lie up to {:.3} sqrt(area) off the mean plane (non-planar; at most {MAX_WARP})",
            warp
        )));
    }
    Ok(PlaneFrame {
        r,
        origin,
        xy,
        h,
        area,
    })
}

/// Area of a counter-clockwise polygon.
pub fn polygon_area(xy: &[Vector2<f64>]) -> f64 {
    let n = xy.len();
    0.5 * (0..n)
        .map(|i| {
            let (a, b) = (xy[i], xy[(i + 1) % n]);
            a.x * b.y - a.y * b.x
        })
        .sum::<f64>()
}

/// The element's in-plane displacements `[u1 v1 u2 v2 ...]` (element axes) from the grids'
/// basic `[T1 T2 T3 R1 R2 R3]` (2n x 6n): the in-plane components of each grid translation
/// (for a warped element, the projection onto the mean plane: a rigid rotation about an
/// in-plane axis then moves the projected points by `h_i` times the angle, which a warped
/// element resists slightly, as NASTRAN-95's QDMEM1 does).
pub fn in_plane_transform<const N: usize>(f: &PlaneFrame<N>) -> DMatrix<f64> {
    let mut t = DMatrix::zeros(2 * N, 6 * N);
    for i in 0..N {
        for a in 0..2 {
            for c in 0..3 {
                t[(2 * i + a, 6 * i + c)] = f.r[(a, c)];
            }
        }
    }
    t
}

/// An in-plane matrix `k` over `[u1 v1 u2 v2 ...]` (element axes) as a `6n x 6n` matrix over
/// the grids' basic DOFs through the transformation `t` of [`in_plane_transform`].
pub fn expand_in_plane(k: &DMatrix<f64>, t: &DMatrix<f64>) -> DMatrix<f64> {
    t.transpose() * k * t
}

/// A translational mass `m` (n x n, the same in each direction) as a `6n x 6n` matrix over
/// the grids' basic DOFs.
pub fn expand_mass(m: &DMatrix<f64>) -> DMatrix<f64> {
    let n = m.nrows();
    let mut out = DMatrix::zeros(6 * n, 6 * n);
    for i in 0..n {
        for j in 0..n {
            for d in 0..3 {
                out[(6 * i + d, 6 * j + d)] = m[(i, j)];
            }
        }
    }
    out
}
