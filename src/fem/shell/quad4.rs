//! CQUAD4: 4-node flat shell, bilinear isoparametric membrane enriched by Wilson's
//! incompatible modes (QM6 with Taylor's patch-test correction, condensed at element level;
//! see [`ShellOptions::quad_incompatible_modes`]) with drilling penalty and
//! MITC4 plate bending (Dvorkin & Bathe, *Eng. Comput.* 1, 1984: transverse shear strains
//! tied to the covariant values at the edge midpoints), 2x2 Gauss integration.

use nalgebra::{Matrix2, SMatrix, Vector2};

use super::geometry::{quad_frame, ShellFrame};
use super::kernel::{
    drill_row, element_section, mass_per_area_at, membrane_bending_rows, node_blocks,
    translational_mass,
};
use super::{Quad4, ShellOptions};
use crate::fem::error::FemError;
use crate::fem::quadrature::{bilinear_jacobian, bilinear_shape};
use crate::fem::section::ShellSection;
use crate::fem::transform::block_diag;
use crate::fem::MassFormulation;

/// 24x24 element matrix (4 grids x 6 DOFs).
pub type Matrix24 = SMatrix<f64, 24, 24>;

struct Point {
    n: [f64; 4],
    dn_xy: [Vector2<f64>; 4],
    j: Matrix2<f64>,
    det: f64,
}

fn point(xy: &[Vector2<f64>; 4], xi: f64, eta: f64) -> Result<Point, FemError> {
    let (n, dn) = bilinear_shape(xi, eta);
    let j = bilinear_jacobian(xy, &dn);
    let det = j.determinant();
    let ji = j.try_inverse().filter(|_| det > 0.0).ok_or_else(|| {
        FemError::DegenerateGeometry(format!(
            "CQUAD4 with a non-positive Jacobian at (xi, eta) = ({xi:.3}, {eta:.3}) (a concave \
             or twisted quadrilateral)"
        ))
    })?;
    let dn_xy = std::array::from_fn(|i| ji * dn[i]);
    Ok(Point { n, dn_xy, j, det })
}

/// Covariant transverse shear along xi (`dir = 0`) or eta (`dir = 1`) at (xi, eta):
/// `w,dir + x,dir theta_y - y,dir theta_x` (1 x 24).
fn covariant_shear(xy: &[Vector2<f64>; 4], xi: f64, eta: f64, dir: usize) -> SMatrix<f64, 1, 24> {
    let (n, dn) = bilinear_shape(xi, eta);
    let j = bilinear_jacobian(xy, &dn);
    let (xd, yd) = (j[(dir, 0)], j[(dir, 1)]);
    let mut r = SMatrix::<f64, 1, 24>::zeros();
    for i in 0..4 {
        r[6 * i + 2] = dn[i][dir];
        r[6 * i + 3] = -yd * n[i];
        r[6 * i + 4] = xd * n[i];
    }
    r
}

/// MITC4 assumed Cartesian transverse shear rows `[g_xz; g_yz]` (2 x 24) at a point.
fn mitc4_shear(
    xy: &[Vector2<f64>; 4],
    p: &Point,
    xi: f64,
    eta: f64,
) -> Result<SMatrix<f64, 2, 24>, FemError> {
    let a = covariant_shear(xy, 0.0, 1.0, 0);
    let c = covariant_shear(xy, 0.0, -1.0, 0);
    let b = covariant_shear(xy, -1.0, 0.0, 1);
    let d = covariant_shear(xy, 1.0, 0.0, 1);
    let mut nat = SMatrix::<f64, 2, 24>::zeros();
    nat.row_mut(0)
        .copy_from(&(a * (0.5 * (1.0 + eta)) + c * (0.5 * (1.0 - eta))));
    nat.row_mut(1)
        .copy_from(&(d * (0.5 * (1.0 + xi)) + b * (0.5 * (1.0 - xi))));
    let ji =
        p.j.try_inverse()
            .ok_or_else(|| FemError::DegenerateGeometry("CQUAD4 Jacobian".into()))?;
    Ok(ji * nat)
}

/// The corners in natural coordinates, G1..G4.
const CORNERS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

fn gauss() -> [(f64, f64, f64); 4] {
    let g = 1.0 / 3f64.sqrt();
    [(-g, -g, 1.0), (g, -g, 1.0), (g, g, 1.0), (-g, g, 1.0)]
}

fn area(xy: &[Vector2<f64>; 4]) -> f64 {
    let d13 = xy[2] - xy[0];
    let d24 = xy[3] - xy[1];
    0.5 * (d13.x * d24.y - d13.y * d24.x)
}

/// Element-axes stiffness (24x24) at the reference-plane nodes, and the frame.
/// Incompatible membrane modes `u += a1 P1 + a2 P2`, `v += a3 P1 + a4 P2`,
/// `P1 = 1 - xi^2`, `P2 = 1 - eta^2` (Wilson's QM6), with Taylor's correction (derivatives
/// through the centre Jacobian, scaled by `det J0 / det J`) so that the patch test is passed.
/// Rows: the three membrane strains (of the 6-row generalized strain vector); columns
/// `a1..a4`. The modes do not enter the drilling tie, which is made at the corners from the
/// grids' displacements alone.
fn incompatible_rows(
    j0_inv: &Matrix2<f64>,
    det0: f64,
    p: &Point,
    xi: f64,
    eta: f64,
) -> SMatrix<f64, 6, 4> {
    let s = det0 / p.det;
    let d1 = j0_inv * Vector2::new(-2.0 * xi, 0.0) * s;
    let d2 = j0_inv * Vector2::new(0.0, -2.0 * eta) * s;
    let mut g = SMatrix::<f64, 6, 4>::zeros();
    g[(0, 0)] = d1.x;
    g[(0, 1)] = d2.x;
    g[(1, 2)] = d1.y;
    g[(1, 3)] = d2.y;
    g[(2, 0)] = d1.y;
    g[(2, 1)] = d2.y;
    g[(2, 2)] = d1.x;
    g[(2, 3)] = d2.x;
    g
}

/// Element-axes stiffness (24x24) at the reference-plane nodes, and the frame.
pub(crate) fn local_stiffness(
    el: &Quad4,
    sec: &ShellSection,
    opts: &ShellOptions,
) -> Result<(Matrix24, ShellFrame<4>), FemError> {
    let f = quad_frame(&el.x, &el.material_axis)?;
    let es = element_section(sec, f.theta_material, area(&f.xy), opts);
    let p0 = point(&f.xy, 0.0, 0.0)?;
    let j0_inv =
        p0.j.try_inverse()
            .ok_or_else(|| FemError::DegenerateGeometry("CQUAD4 Jacobian".into()))?;
    let mut k = Matrix24::zeros();
    let mut k_au = SMatrix::<f64, 4, 24>::zeros();
    let mut k_aa = SMatrix::<f64, 4, 4>::zeros();
    for (xi, eta, w) in gauss() {
        let p = point(&f.xy, xi, eta)?;
        let dv = p.det * w;
        let b6 = membrane_bending_rows::<4, 24>(&p.dn_xy);
        let bs = mitc4_shear(&f.xy, &p, xi, eta)?;
        let e = es.at(el.thickness_at(&p.n));
        k += (b6.transpose() * e.c6 * b6 + bs.transpose() * e.gs * bs) * dv;
        if opts.quad_incompatible_modes {
            let g = incompatible_rows(&j0_inv, p0.det, &p, xi, eta);
            k_au += g.transpose() * e.c6 * b6 * dv;
            k_aa += g.transpose() * e.c6 * g * dv;
        }
    }
    // The drilling tie theta_z - (v,x - u,y)/2 at the four corners (trapezoidal rule, weight
    // det J), as MSC Nastran's K6ROT: each grid's drilling rotation then follows the bilinear
    // in-plane rotation at that corner (plate.bdf's normal rotations match MSC's to 7 digits).
    // A corner of 180 degrees or more has det J <= 0 there: its weight is nothing, so it is
    // left out (the grid's drilling rotation gets no stiffness from this element).
    for (xi, eta) in CORNERS {
        let Ok(p) = point(&f.xy, xi, eta) else {
            continue;
        };
        let r = drill_row::<4, 24>(&p.n, &p.dn_xy);
        k += r.transpose() * r * (es.drill * p.det);
    }
    if opts.quad_incompatible_modes && es.c6[(0, 0)] > 0.0 && es.c6[(1, 1)] > 0.0 {
        // Condense the internal modes: K - K_ua K_aa^-1 K_au (K_aa is SPD when A is).
        if let Some(ch) = k_aa.cholesky() {
            k -= k_au.transpose() * ch.solve(&k_au);
        }
    }
    Ok((0.5 * (k + k.transpose()), f))
}

/// Basic-grid to element-node transformation (24x24) including warping links and ZOFFS.
pub fn quad4_transformation(el: &Quad4) -> Result<Matrix24, FemError> {
    let f = quad_frame(&el.x, &el.material_axis)?;
    Ok(block_diag::<24>(&node_blocks(&f, el.zoffs)))
}

/// CQUAD4 stiffness in basic coordinates, 6 DOFs per grid G1..G4.
pub fn quad4_stiffness(
    el: &Quad4,
    sec: &ShellSection,
    opts: &ShellOptions,
) -> Result<Matrix24, FemError> {
    let (k, f) = local_stiffness(el, sec, opts)?;
    let t = block_diag::<24>(&node_blocks(&f, el.zoffs));
    let kb = t.transpose() * k * t;
    Ok(0.5 * (kb + kb.transpose()))
}

/// CQUAD4 mass in basic coordinates: translational mass per area `sec.mass_per_area`
/// (includes NSM) at the reference plane, coupled (`int m N_i N_j dA`) or lumped
/// (`int m N_i dA` at grid i); no rotary inertia.
pub fn quad4_mass(
    el: &Quad4,
    sec: &ShellSection,
    form: MassFormulation,
) -> Result<Matrix24, FemError> {
    let f = quad_frame(&el.x, &el.material_axis)?;
    let mut pts = Vec::with_capacity(4);
    for (xi, eta, w) in gauss() {
        let p = point(&f.xy, xi, eta)?;
        let scale = if el.uniform() || sec.mass_per_area == 0.0 {
            1.0
        } else {
            mass_per_area_at(sec, el.thickness_at(&p.n)) / sec.mass_per_area
        };
        pts.push((p.n, p.det * w * scale));
    }
    let m = translational_mass::<4, 24>(&pts, sec.mass_per_area, form == MassFormulation::Coupled);
    let t = block_diag::<24>(&node_blocks(&f, el.zoffs));
    let mb = t.transpose() * m * t;
    Ok(0.5 * (mb + mb.transpose()))
}

/// Generalized strains at the element centre in **element** axes,
/// `[e_xx, e_yy, g_xy, k_xx, k_yy, k_xy] = EU u` (6 x 24) from the basic grid displacements
/// (strains of the offset reference plane). See [`crate::fem::strain`] for material axes,
/// fibres and plies; the element's material angle is [`quad4_material_angle`].
pub fn quad4_strain_matrix(el: &Quad4) -> Result<SMatrix<f64, 6, 24>, FemError> {
    let f = quad_frame(&el.x, &el.material_axis)?;
    let p = point(&f.xy, 0.0, 0.0)?;
    let b6 = membrane_bending_rows::<4, 24>(&p.dn_xy);
    Ok(b6 * block_diag::<24>(&node_blocks(&f, el.zoffs)))
}

/// Transverse shear strains `[g_xz, g_yz]` at the centre, element axes (2 x 24), MITC4.
pub fn quad4_shear_strain_matrix(el: &Quad4) -> Result<SMatrix<f64, 2, 24>, FemError> {
    let f = quad_frame(&el.x, &el.material_axis)?;
    let p = point(&f.xy, 0.0, 0.0)?;
    Ok(mitc4_shear(&f.xy, &p, 0.0, 0.0)? * block_diag::<24>(&node_blocks(&f, el.zoffs)))
}

/// Angle (rad) from the element x axis to the material x axis.
pub fn quad4_material_angle(el: &Quad4) -> Result<f64, FemError> {
    Ok(quad_frame(&el.x, &el.material_axis)?.theta_material)
}

/// Projected area of the element.
pub fn quad4_area(el: &Quad4) -> Result<f64, FemError> {
    Ok(area(&quad_frame(&el.x, &el.material_axis)?.xy))
}
