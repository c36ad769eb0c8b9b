//! CQUAD8 and CTRIA6: 8-node (serendipity) and 6-node (quadratic) isoparametric shells.
//!
//! The element is flat: its axes are those of the corners (the CQUAD4 bisector frame, or
//! the CTRIA3's G1-G2 frame), every node is projected on the corners' mean plane and tied
//! to its grid by the rigid offset of [`super::kernel::node_blocks`] (warping, ZOFFS), as
//! CQUAD4/CTRIA3. In the plane it is isoparametric on the projected nodes, so a midside
//! grid off the edge's midpoint curves the edge. A blank midside grid makes the edge
//! straight and linear: the element is formed with a node at the edge's midpoint whose
//! motion is the mean of the two corners' (MSC's Remark for CQUAD8/CTRIA6).
//!
//! Mindlin membrane and bending with the strains of [`super`] (the module doc):
//!
//! - membrane and bending on the full rule (3 x 3 Gauss points on the quad, the 3-point
//!   degree-2 rule on the tria, exact for the straight-sided tria);
//! - transverse shear on the reduced 2 x 2 rule of the quad (selective reduced
//!   integration, Hinton & Owen, *Finite Element Software for Plates and Shells*, 1984),
//!   which keeps the thin quad from locking; on the tria's 3 points with the CTRIA3's
//!   stabilization `G_s t^2 / (t^2 + alpha h^2)` ([`ShellOptions::tria_shear_alpha`]);
//! - the drilling rotation tied to the in-plane rotation `(v,x - u,y)/2` by the K6ROT
//!   penalty at the full rule's points, as the CQUAD4's corner tie.
//!
//! Mass: coupled (`sum w N_i N_j`, 3 x 3 Gauss / Radon's 7 points) or lumped by the
//! consistent mass's diagonal scaled to the element's mass (Hinton, Rock & Zienkiewicz
//! 1976; the serendipity row sums are negative at the corners); the straight edge's
//! midside mass goes half to each corner.

use nalgebra::{DMatrix, Matrix2, SMatrix, Vector2, Vector3};

use super::geometry::{quad_frame, require_convex, tria_frame, ShellFrame};
use super::kernel::{
    drill_row, element_section, mass_per_area_at, membrane_bending_rows, node_blocks,
    translational_mass, ElementSection,
};
use super::{MaterialAxis, ShellOptions};
use crate::fem::error::FemError;
use crate::fem::pressure::{face_forces, shape};
use crate::fem::quadrature::{gauss_legendre, triangle_rule};
use crate::fem::section::ShellSection;
use crate::fem::transform::block_diag;
use crate::fem::MassFormulation;

/// A CQUAD8 (4 corners) or CTRIA6 (3 corners) in basic.
#[derive(Debug, Clone, PartialEq)]
pub struct QuadraticShell {
    /// Corner positions G1..G4 (G1..G3).
    pub corners: Vec<Vector3<f64>>,
    /// Midside positions of edges 1-2, 2-3, ... (None: a straight edge).
    pub midside: Vec<Option<Vector3<f64>>>,
    pub material_axis: MaterialAxis,
    /// ZOFFS (as [`super::ShellElement::zoffs`]).
    pub zoffs: f64,
    /// Corner thickness ratios to the section's (as [`super::ShellElement::thickness`]).
    pub thickness: Vec<f64>,
}

impl QuadraticShell {
    /// An element of uniform thickness, THETA = 0, no offset.
    pub fn new(corners: Vec<Vector3<f64>>, midside: Vec<Option<Vector3<f64>>>) -> Self {
        let n = corners.len();
        Self {
            corners,
            midside,
            material_axis: MaterialAxis::Theta(0.0),
            zoffs: 0.0,
            thickness: vec![1.0; n],
        }
    }

    fn corner_count(&self) -> usize {
        self.corners.len()
    }

    /// The element's nodes: corners, then midsides (the edge's midpoint where blank).
    fn nodes(&self) -> Vec<Vector3<f64>> {
        let c = self.corner_count();
        let mut x = self.corners.clone();
        for (k, m) in self.midside.iter().enumerate() {
            x.push(m.unwrap_or_else(|| 0.5 * (self.corners[k] + self.corners[(k + 1) % c])));
        }
        x
    }

    /// The element's grids in card order (corners, then the midside grids given).
    pub fn grid_count(&self) -> usize {
        self.corner_count() + self.midside.iter().flatten().count()
    }

    /// `u_nodes = C u_grids` (basic, 6 DOFs each): a blank midside node moves as the mean
    /// of its edge's corners.
    fn condensation(&self) -> DMatrix<f64> {
        let c = self.corner_count();
        let mut m = DMatrix::zeros(12 * c, 6 * self.grid_count());
        let mut put = |node: usize, grid: usize, v: f64| {
            for d in 0..6 {
                m[(6 * node + d, 6 * grid + d)] = v;
            }
        };
        for i in 0..c {
            put(i, i, 1.0);
        }
        let mut next = c;
        for (k, mid) in self.midside.iter().enumerate() {
            if mid.is_some() {
                put(c + k, next, 1.0);
                next += 1;
            } else {
                put(c + k, k, 0.5);
                put(c + k, (k + 1) % c, 0.5);
            }
        }
        m
    }

    fn check(&self) -> Result<(), FemError> {
        let c = self.corner_count();
        if !(c == 3 || c == 4) || self.midside.len() != c || self.thickness.len() != c {
            return Err(FemError::DegenerateGeometry(format!(
                "a CQUAD8/CTRIA6 has 4 or 3 corners and as many edges, not {c}"
            )));
        }
        Ok(())
    }
}

/// Integration points `(r, s, weight)` of the full and reduced rules.
fn rule(corners: usize, points_per_direction: usize) -> Vec<(f64, f64, f64)> {
    if corners == 3 {
        return triangle_rule(if points_per_direction > 3 { 7 } else { 3 });
    }
    let g = gauss_legendre(points_per_direction);
    g.iter()
        .flat_map(|&(x, wx)| g.iter().map(move |&(e, we)| (x, e, wx * we)))
        .collect()
}

/// Shape functions and Cartesian derivatives at a point, the Jacobian determinant and the
/// corner (linear/bilinear) functions for the thickness.
struct Point<const N: usize> {
    n: [f64; N],
    dn: [Vector2<f64>; N],
    det: f64,
    corner: Vec<f64>,
}

fn point<const N: usize>(
    f: &ShellFrame<N>,
    corners: usize,
    r: f64,
    s: f64,
) -> Result<Point<N>, FemError> {
    let (nv, nr, ns) = shape(N, r, s);
    let mut j = Matrix2::zeros();
    for i in 0..N {
        j[(0, 0)] += nr[i] * f.xy[i].x;
        j[(0, 1)] += nr[i] * f.xy[i].y;
        j[(1, 0)] += ns[i] * f.xy[i].x;
        j[(1, 1)] += ns[i] * f.xy[i].y;
    }
    let det = j.determinant();
    let ji = j
        .try_inverse()
        .filter(|_| det > 0.0)
        .ok_or_else(|| {
            FemError::DegenerateGeometry(
                "CQUAD8/CTRIA6 with a non-positive Jacobian (midside grids too far from the edge midpoints, or corners out of order)".into(),
            )
        })?;
    Ok(Point {
        n: std::array::from_fn(|i| nv[i]),
        dn: std::array::from_fn(|i| ji * Vector2::new(nr[i], ns[i])),
        det,
        corner: shape(corners, r, s).0,
    })
}

fn thickness_at(el: &QuadraticShell, corner: &[f64]) -> f64 {
    corner.iter().zip(&el.thickness).map(|(n, r)| n * r).sum()
}

fn frame<const N: usize>(el: &QuadraticShell) -> Result<ShellFrame<N>, FemError> {
    el.check()?;
    let nodes: [Vector3<f64>; N] = {
        let v = el.nodes();
        std::array::from_fn(|i| v[i])
    };
    Ok(if el.corner_count() == 4 {
        let c = [el.corners[0], el.corners[1], el.corners[2], el.corners[3]];
        let f = quad_frame(&c, &el.material_axis)?;
        require_convex(&f, "CQUAD8")?;
        f.with_nodes(&nodes)
    } else {
        let c = [el.corners[0], el.corners[1], el.corners[2]];
        tria_frame(&c, &el.material_axis)?.with_nodes(&nodes)
    })
}

/// Transverse shear rows `[g_xz; g_yz] = [w,x + theta_y; w,y - theta_x]` (2 x D).
fn shear_rows<const N: usize, const D: usize>(p: &Point<N>) -> SMatrix<f64, 2, D> {
    let mut b = SMatrix::<f64, 2, D>::zeros();
    for i in 0..N {
        let c = 6 * i;
        b[(0, c + 2)] = p.dn[i].x;
        b[(0, c + 4)] = p.n[i];
        b[(1, c + 2)] = p.dn[i].y;
        b[(1, c + 3)] = -p.n[i];
    }
    b
}

fn local_stiffness<const N: usize, const D: usize>(
    el: &QuadraticShell,
    sec: &ShellSection,
    opts: &ShellOptions,
) -> Result<(SMatrix<f64, D, D>, ShellFrame<N>), FemError> {
    let f = frame::<N>(el)?;
    let c = el.corner_count();
    let full: Vec<(Point<N>, f64)> = rule(c, 3)
        .into_iter()
        .map(|(r, s, w)| point(&f, c, r, s).map(|p| (p, w)))
        .collect::<Result<_, _>>()?;
    let area: f64 = full.iter().map(|(p, w)| p.det * w).sum();
    let es = element_section(sec, f.theta_material, area, opts);
    let mut k = SMatrix::<f64, D, D>::zeros();
    for (p, w) in &full {
        let e = es.at(thickness_at(el, &p.corner));
        let b6 = membrane_bending_rows::<N, D>(&p.dn);
        k += b6.transpose() * e.c6 * b6 * (p.det * w);
        let bd = drill_row::<N, D>(&p.n, &p.dn);
        k += bd.transpose() * bd * (e.drill * p.det * w);
    }
    // The tria's shear stabilization (as CTRIA3's), h the longest corner-to-corner edge.
    let h = (0..c)
        .map(|i| (f.xy[(i + 1) % c] - f.xy[i]).norm())
        .fold(0.0, f64::max);
    let shear = |e: &ElementSection, t: f64| {
        if c == 4 {
            e.gs
        } else {
            let t2 = t * t;
            e.gs * (t2 / (t2 + opts.tria_shear_alpha * h * h))
        }
    };
    let reduced = if c == 4 { 2 } else { 3 };
    for (r, s, w) in rule(c, reduced) {
        let p = point(&f, c, r, s)?;
        let ratio = thickness_at(el, &p.corner);
        let gs = shear(&es.at(ratio), sec.thickness * ratio);
        let bs = shear_rows::<N, D>(&p);
        k += bs.transpose() * gs * bs * (p.det * w);
    }
    Ok((0.5 * (k + k.transpose()), f))
}

/// `T C`: the grids' basic DOFs to the element nodes' element-axes DOFs.
fn grids_to_nodes<const N: usize, const D: usize>(
    el: &QuadraticShell,
    f: &ShellFrame<N>,
) -> DMatrix<f64> {
    let t = block_diag::<D>(&node_blocks(f, el.zoffs));
    DMatrix::from_iterator(D, D, t.iter().copied()) * el.condensation()
}

fn symmetric_in_basic<const D: usize>(
    local: &SMatrix<f64, D, D>,
    tc: &DMatrix<f64>,
) -> DMatrix<f64> {
    let l = DMatrix::from_iterator(D, D, local.iter().copied());
    let b = tc.transpose() * l * tc;
    0.5 * (&b + b.transpose())
}

fn stiffness_n<const N: usize, const D: usize>(
    el: &QuadraticShell,
    sec: &ShellSection,
    opts: &ShellOptions,
) -> Result<DMatrix<f64>, FemError> {
    let (k, f) = local_stiffness::<N, D>(el, sec, opts)?;
    Ok(symmetric_in_basic(&k, &grids_to_nodes::<N, D>(el, &f)))
}

fn mass_n<const N: usize, const D: usize>(
    el: &QuadraticShell,
    sec: &ShellSection,
    form: MassFormulation,
) -> Result<DMatrix<f64>, FemError> {
    let f = frame::<N>(el)?;
    let c = el.corner_count();
    let pts: Vec<([f64; N], f64)> = rule(c, 4)
        .into_iter()
        .map(|(r, s, w)| {
            let p = point(&f, c, r, s)?;
            let scale = if sec.mass_per_area == 0.0 {
                1.0
            } else {
                mass_per_area_at(sec, thickness_at(el, &p.corner)) / sec.mass_per_area
            };
            Ok((p.n, p.det * w * scale))
        })
        .collect::<Result<_, FemError>>()?;
    let mut m = translational_mass::<N, D>(&pts, sec.mass_per_area, true);
    if form == MassFormulation::Lumped {
        let total: f64 = pts.iter().map(|(_, w)| w).sum::<f64>() * sec.mass_per_area;
        let diagonal: Vec<f64> = (0..N).map(|i| m[(6 * i, 6 * i)]).collect();
        let sum: f64 = diagonal.iter().sum();
        let mut lumped: Vec<f64> = diagonal
            .iter()
            .map(|d| if sum > 0.0 { total * d / sum } else { 0.0 })
            .collect();
        for (k, mid) in el.midside.iter().enumerate() {
            if mid.is_none() {
                let half = 0.5 * lumped[c + k];
                lumped[k] += half;
                lumped[(k + 1) % c] += half;
                lumped[c + k] = 0.0;
            }
        }
        m = SMatrix::<f64, D, D>::zeros();
        for (i, v) in lumped.iter().enumerate() {
            for d in 0..3 {
                m[(6 * i + d, 6 * i + d)] = *v;
            }
        }
    }
    Ok(symmetric_in_basic(&m, &grids_to_nodes::<N, D>(el, &f)))
}

/// Stiffness in basic, 6 DOFs per grid in card order (corners, then the midside grids
/// given).
pub fn quadratic_shell_stiffness(
    el: &QuadraticShell,
    sec: &ShellSection,
    opts: &ShellOptions,
) -> Result<DMatrix<f64>, FemError> {
    if el.corner_count() == 4 {
        stiffness_n::<8, 48>(el, sec, opts)
    } else {
        stiffness_n::<6, 36>(el, sec, opts)
    }
}

/// Mass in basic (translational; coupled, or lumped as the module doc says).
pub fn quadratic_shell_mass(
    el: &QuadraticShell,
    sec: &ShellSection,
    form: MassFormulation,
) -> Result<DMatrix<f64>, FemError> {
    if el.corner_count() == 4 {
        mass_n::<8, 48>(el, sec, form)
    } else {
        mass_n::<6, 36>(el, sec, form)
    }
}

/// Consistent grid forces (basic) of the corner pressures `p` (PLOAD4 P1..P4 / P1..P3,
/// interpolated by the corner functions) over the element's (curved) surface, along its
/// normal or `direction`; a straight edge's midside force goes half to each corner.
pub fn quadratic_shell_pressure(
    el: &QuadraticShell,
    p: &[f64],
    direction: Option<Vector3<f64>>,
) -> Result<Vec<Vector3<f64>>, FemError> {
    el.check()?;
    let c = el.corner_count();
    let f = face_forces(&el.nodes(), p, direction)?;
    let mut out: Vec<Vector3<f64>> = f[..c].to_vec();
    for (k, mid) in el.midside.iter().enumerate() {
        if mid.is_some() {
            out.push(f[c + k]);
        } else {
            out[k] += 0.5 * f[c + k];
            out[(k + 1) % c] += 0.5 * f[c + k];
        }
    }
    Ok(out)
}
