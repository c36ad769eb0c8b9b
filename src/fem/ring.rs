//! NASTRAN-95's axisymmetric solid ring elements: TRAPRG (trapezoidal cross-section) and
//! TRIARG (triangular), rings about the basic z axis whose grids lie in the x-z plane
//! (x = r). Each grid has the radial (x, T1) and axial (z, T3) displacement.
//!
//! The formulation is NASTRAN-95's (Theoretical Manual 5.11, routines KTRAPR / KTRIRG,
//! MTRAPR, TTRAPR): displacements are polynomials of the global r and z (z measured from
//! the element's lowest grid),
//!
//! ```text
//! TRAPRG: u = a1 + a2 r + a3 z + a4 r z,  w = a5 + a6 r + a7 z + a8 r z
//! TRIARG: u = a1 + a2 r + a3 z,           w = a4 + a5 r + a6 z
//! ```
//!
//! strains (e_r, e_theta, e_z, g_rz) = (du/dr, u/r, dw/dz, du/dz + dw/dr), stresses by the
//! 3-D isotropic law (E, nu, and G for g_rz) turned by the material angle TH in the r-z
//! plane, and the matrices `2 pi Int B^T E B r dr dz` (stiffness), `2 pi rho Int N^T N r dr
//! dz` (consistent mass) and `2 pi Int B^T E alpha dT r dr dz` (thermal load, dT the
//! bilinear / linear interpolant of the grid temperatures). The integrals of r^p z^q over
//! the trapezoid are NASTRAN-95's 3 x 3 Gauss rule on the bilinear map of the four corners
//! (RZINTD, also for p = -1: N95 refuses an element whose outer to inner radius ratio
//! exceeds 10); over the triangle they are exact (a 16 x 16 collapsed Gauss rule, exact for
//! the polynomial terms and converged to round-off for 1/r). A core element (TRAPRG with G1
//! and G4 on the axis, TRIARG with two grids there) keeps u = 0 on the axis: a1 = a3 = 0
//! and the radial DOFs of its axis grids take no stiffness.

use nalgebra::{DMatrix, DVector, Matrix4, Vector4};

use super::FemError;

/// Isotropic ring material (MAT1): E, nu, G (for g_rz), density, expansion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RingMaterial {
    pub e: f64,
    pub nu: f64,
    pub g: f64,
    pub rho: f64,
    pub alpha: f64,
}

impl RingMaterial {
    /// The ring material of a MAT1 (its isotropic constants) and expansion coefficient.
    pub fn of(iso: &super::materials::Isotropic, alpha: f64) -> RingMaterial {
        RingMaterial {
            e: iso.e,
            nu: iso.nu,
            g: iso.g,
            rho: iso.rho,
            alpha,
        }
    }
}

/// A ring: corner radii and heights in card order (3 or 4 corners) and TH (degrees).
#[derive(Clone, Debug, PartialEq)]
pub struct Ring {
    pub r: Vec<f64>,
    pub z: Vec<f64>,
    pub theta_deg: f64,
    pub mat: RingMaterial,
}

/// The prepared element: polynomial terms, Gauss points, the map a = Gamma^-1 q.
pub(super) struct Prepared {
    pub(super) n: usize,
    /// (r, z - zmin, weight including |J|).
    pub(super) points: Vec<(f64, f64, f64)>,
    /// The corners' r (nearly vertical sides made vertical) and z - zmin.
    pub(super) r: Vec<f64>,
    pub(super) z: Vec<f64>,
    /// Gamma^-1 (2n x 2n), core-modified.
    g_inv: DMatrix<f64>,
    /// Gamma^-1 before the core modification (temperature interpolation).
    g_inv_full: DMatrix<f64>,
    zmin: f64,
}

/// The monomials of one displacement component at (r, z).
pub(super) fn terms(n: usize, r: f64, z: f64) -> Vec<f64> {
    if n == 4 {
        vec![1.0, r, z, r * z]
    } else {
        vec![1.0, r, z]
    }
}

/// d/dr and d/dz of [`terms`].
pub(super) fn terms_dr_dz(n: usize, r: f64, z: f64) -> (Vec<f64>, Vec<f64>) {
    if n == 4 {
        (vec![0.0, 1.0, 0.0, z], vec![0.0, 0.0, 1.0, r])
    } else {
        (vec![0.0, 1.0, 0.0], vec![0.0, 0.0, 1.0])
    }
}

fn geometry_error(msg: impl Into<String>) -> FemError {
    FemError::DegenerateGeometry(msg.into())
}

pub(super) fn prepare(ring: &Ring) -> Result<Prepared, FemError> {
    let n = ring.r.len();
    if !(n == 3 || n == 4) || ring.z.len() != n {
        return Err(geometry_error("a ring element has 3 or 4 grids"));
    }
    let mut r = ring.r.clone();
    if r.iter().chain(&ring.z).any(|x| !x.is_finite()) {
        return Err(geometry_error("grid coordinates are not finite"));
    }
    if let Some(i) = r.iter().position(|&x| x < 0.0) {
        return Err(geometry_error(format!(
            "grid G{} has a negative radius (x = {}): ring grids lie at x >= 0",
            i + 1,
            r[i]
        )));
    }
    let zmin = ring.z.iter().copied().fold(f64::INFINITY, f64::min);
    let z: Vec<f64> = ring.z.iter().map(|x| x - zmin).collect();
    let rmin = r.iter().copied().fold(f64::INFINITY, f64::min);
    let rmax = r.iter().copied().fold(0.0, f64::max);
    let on_axis: Vec<usize> = (0..n).filter(|&i| r[i] == 0.0).collect();
    let points = if n == 4 {
        if r[0] >= r[1] || r[3] >= r[2] || z[3] <= z[0] {
            return Err(geometry_error(
                "G1 G2 G3 G4 must run counterclockwise from the lower inner corner (r1 < r2, \
                 r4 < r3, z4 > z1)",
            ));
        }
        if (z[0] - z[1]).abs() > 1e-3 || (z[2] - z[3]).abs() > 1e-3 {
            return Err(geometry_error(
                "the edges G1-G2 and G3-G4 must be parallel to the x axis",
            ));
        }
        if rmin > 0.0 && rmax / rmin > 10.0 {
            return Err(geometry_error(format!(
                "the ratio of the largest to the smallest radius is {:.4} > 10: NASTRAN-95's \
                 integration of the ring is not accurate",
                rmax / rmin
            )));
        }
        // N95: nearly vertical sides are made vertical.
        for (a, b) in [(0, 3), (1, 2)] {
            let mean = 0.5 * (r[a] + r[b]);
            if mean != 0.0 && ((r[a] - r[b]) / mean).abs() <= 0.5e-2 {
                r[a] = mean;
                r[b] = mean;
            }
        }
        if !(on_axis.is_empty() || on_axis == [0, 3]) {
            return Err(geometry_error(
                "a trapezoidal ring touches the axis with G1 and G4 together or not at all",
            ));
        }
        quad_points(&r, &z)
    } else {
        let area = 0.5 * ((r[1] - r[0]) * (z[2] - z[0]) - (r[2] - r[0]) * (z[1] - z[0]));
        if area <= 0.0 {
            return Err(geometry_error(
                "G1 G2 G3 must run counterclockwise with a positive area",
            ));
        }
        if !(on_axis.is_empty() || on_axis.len() == 2) {
            return Err(geometry_error(
                "a triangular ring touches the axis with one edge or not at all",
            ));
        }
        tri_points(&r, &z, area)
    };
    let nt = n; // terms per component
    let mut gamma = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        let t = terms(n, r[i], z[i]);
        for k in 0..nt {
            gamma[(2 * i, k)] = t[k];
            gamma[(2 * i + 1, nt + k)] = t[k];
        }
    }
    let g_inv_full = gamma
        .try_inverse()
        .ok_or_else(|| geometry_error("the corners do not determine the displacement field"))?;
    let mut g_inv = g_inv_full.clone();
    if !on_axis.is_empty() {
        // u = 0 on the axis: no constant and no z term in u; the axis grids' radial DOFs
        // carry nothing.
        for j in 0..2 * n {
            g_inv[(0, j)] = 0.0;
            g_inv[(2, j)] = 0.0;
        }
        for &i in &on_axis {
            for row in 0..2 * n {
                g_inv[(row, 2 * i)] = 0.0;
            }
        }
    }
    Ok(Prepared {
        n,
        points,
        r,
        z,
        g_inv,
        g_inv_full,
        zmin,
    })
}

/// NASTRAN-95's 3 x 3 Gauss rule on the bilinear map of the four corners.
fn quad_points(r: &[f64], z: &[f64]) -> Vec<(f64, f64, f64)> {
    let a = (0.6f64).sqrt();
    let pts = [(-a, 5.0 / 9.0), (0.0, 8.0 / 9.0), (a, 5.0 / 9.0)];
    let mut out = Vec::with_capacity(9);
    for &(xi, wi) in &pts {
        for &(eta, wj) in &pts {
            let n = [
                0.25 * (1.0 - xi) * (1.0 - eta),
                0.25 * (1.0 + xi) * (1.0 - eta),
                0.25 * (1.0 + xi) * (1.0 + eta),
                0.25 * (1.0 - xi) * (1.0 + eta),
            ];
            let rr: f64 = (0..4).map(|k| n[k] * r[k]).sum();
            let zz: f64 = (0..4).map(|k| n[k] * z[k]).sum();
            let dr_dxi = 0.25 * ((1.0 - eta) * (r[1] - r[0]) + (1.0 + eta) * (r[2] - r[3]));
            let dz_dxi = 0.25 * ((1.0 - eta) * (z[1] - z[0]) + (1.0 + eta) * (z[2] - z[3]));
            let dr_deta = 0.25 * ((1.0 - xi) * (r[3] - r[0]) + (1.0 + xi) * (r[2] - r[1]));
            let dz_deta = 0.25 * ((1.0 - xi) * (z[3] - z[0]) + (1.0 + xi) * (z[2] - z[1]));
            let det = (dr_dxi * dz_deta - dz_dxi * dr_deta).abs();
            out.push((rr, zz, wi * wj * det));
        }
    }
    out
}

/// A 16 x 16 collapsed (Duffy) Gauss rule on the triangle.
fn tri_points(r: &[f64], z: &[f64], area: f64) -> Vec<(f64, f64, f64)> {
    let (x, w) = gauss_legendre_n(16);
    let mut out = Vec::with_capacity(256);
    for (i, &s) in x.iter().enumerate() {
        let u = 0.5 * (s + 1.0);
        for (j, &t) in x.iter().enumerate() {
            let v = 0.5 * (t + 1.0) * (1.0 - u);
            let l = [1.0 - u - v, u, v];
            let rr: f64 = (0..3).map(|k| l[k] * r[k]).sum();
            let zz: f64 = (0..3).map(|k| l[k] * z[k]).sum();
            // dA = 2 area du dv, dv = (1 - u) dt / 2, du = ds / 2.
            let weight = w[i] * w[j] * 0.25 * (1.0 - u) * 2.0 * area;
            out.push((rr, zz, weight));
        }
    }
    out
}

/// Gauss-Legendre points and weights on [-1, 1] of any order (Newton on P_n).
pub(crate) fn gauss_legendre_n(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut t = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, t);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * t * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (t * p1 - p0) / (t * t - 1.0);
            let dx = p1 / dp;
            t -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        x[i] = t;
        w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
    (x, w)
}

/// The 4 x 4 elastic matrix in (e_r, e_theta, e_z, g_rz), turned by TH.
pub(super) fn elastic(ring: &Ring) -> Result<Matrix4<f64>, FemError> {
    let RingMaterial { e, nu, g, .. } = ring.mat;
    let den = (1.0 + nu) * (1.0 - 2.0 * nu);
    if e.is_nan() || e <= 0.0 || g.is_nan() || g <= 0.0 || den.is_nan() || den <= 0.0 {
        return Err(FemError::InvalidMaterial(format!(
            "a ring needs E > 0, G > 0 and -1 < nu < 0.5 (E = {e}, G = {g}, nu = {nu})"
        )));
    }
    let d = e / den;
    let (a, b) = (d * (1.0 - nu), d * nu);
    let ee = Matrix4::new(
        a, b, b, 0.0, //
        b, a, b, 0.0, //
        b, b, a, 0.0, //
        0.0, 0.0, 0.0, g,
    );
    let th = ring.theta_deg.to_radians();
    let (s, c) = th.sin_cos();
    let t = Matrix4::new(
        c * c,
        0.0,
        s * s,
        s * c,
        0.0,
        1.0,
        0.0,
        0.0,
        s * s,
        0.0,
        c * c,
        -s * c,
        -2.0 * s * c,
        0.0,
        2.0 * s * c,
        c * c - s * s,
    );
    Ok(t.transpose() * ee * t)
}

/// Strains (e_r, e_theta, e_z, g_rz) from the coefficients a at (r, z).
fn b_matrix(n: usize, r: f64, z: f64) -> DMatrix<f64> {
    let t = terms(n, r, z);
    let (dr, dz) = terms_dr_dz(n, r, z);
    let mut b = DMatrix::zeros(4, 2 * n);
    for k in 0..n {
        b[(0, k)] = dr[k];
        b[(1, k)] = t[k] / r;
        b[(2, n + k)] = dz[k];
        b[(3, k)] = dz[k];
        b[(3, n + k)] = dr[k];
    }
    b
}

fn to_grids(p: &Prepared, k_a: &DMatrix<f64>) -> DMatrix<f64> {
    p.g_inv.transpose() * k_a * &p.g_inv
}

/// The stiffness on (u1, w1, u2, w2, ...), card order.
pub fn ring_stiffness(ring: &Ring) -> Result<DMatrix<f64>, FemError> {
    let p = prepare(ring)?;
    let e = elastic(ring)?;
    let e = DMatrix::from_iterator(4, 4, e.iter().copied());
    let mut k_a = DMatrix::zeros(2 * p.n, 2 * p.n);
    for &(r, z, w) in &p.points {
        let b = b_matrix(p.n, r, z);
        k_a += b.transpose() * &e * b * (w * r);
    }
    k_a *= 2.0 * std::f64::consts::PI;
    Ok(to_grids(&p, &k_a))
}

/// The consistent mass on (u1, w1, u2, w2, ...) (NASTRAN-95's MTRAPR / MTRIRG).
pub fn ring_mass(ring: &Ring) -> Result<DMatrix<f64>, FemError> {
    let p = prepare(ring)?;
    let n = p.n;
    let mut m_a = DMatrix::zeros(2 * n, 2 * n);
    for &(r, z, w) in &p.points {
        let t = terms(n, r, z);
        for i in 0..n {
            for j in 0..n {
                let v = t[i] * t[j] * w * r;
                m_a[(i, j)] += v;
                m_a[(n + i, n + j)] += v;
            }
        }
    }
    m_a *= 2.0 * std::f64::consts::PI * ring.mat.rho;
    Ok(to_grids(&p, &m_a))
}

/// The thermal load on (u1, w1, ...) of grid temperature rises `dt` (card order).
pub fn ring_thermal_load(ring: &Ring, dt: &[f64]) -> Result<DVector<f64>, FemError> {
    let p = prepare(ring)?;
    let n = p.n;
    if dt.len() != n {
        return Err(FemError::Unsupported(
            "one temperature per ring grid".into(),
        ));
    }
    let e = elastic(ring)?;
    let a = ring.mat.alpha;
    let sigma_per_dt = e * Vector4::new(a, a, a, 0.0);
    // Temperature field coefficients from the u rows of the unmodified Gamma^-1.
    let coef: Vec<f64> = (0..n)
        .map(|k| (0..n).map(|i| p.g_inv_full[(k, 2 * i)] * dt[i]).sum())
        .collect();
    let mut f_a = DVector::zeros(2 * n);
    for &(r, z, w) in &p.points {
        let t = terms(n, r, z);
        let temp: f64 = (0..n).map(|k| coef[k] * t[k]).sum();
        let b = b_matrix(n, r, z);
        let s = DVector::from_column_slice(sigma_per_dt.as_slice()) * temp;
        f_a += b.transpose() * s * (w * r);
    }
    f_a *= 2.0 * std::f64::consts::PI;
    let _ = p.zmin;
    Ok(p.g_inv.transpose() * f_a)
}
