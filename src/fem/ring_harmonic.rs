//! NASTRAN-95's harmonic solid rings TRAPAX (trapezoidal cross-section) and TRIAAX
//! (triangular) of the axisymmetric model: one Fourier harmonic n of the circumferential
//! variation at a time (Theoretical Manual 5.11; routines TRAPAX, TRIAAX).
//!
//! The displacements of harmonic n are
//!
//! ```text
//! u_r = U(r, z) cos(n phi),  u_phi = V(r, z) sin(n phi),  u_z = W(r, z) cos(n phi)
//! ```
//!
//! with U, V, W the polynomials of the axisymmetric rings (`fem::ring`: a1 + a2 r + a3 z +
//! a4 r z on the trapezoid, a1 + a2 r + a3 z on the triangle, z from the lowest corner).
//! The strains are
//!
//! ```text
//! e_r = U_r,  e_phi = (U + n V) / r,  e_z = W_z,  g_rz = U_z + W_r        (times cos)
//! g_rphi = V_r - (V + n U) / r,  g_phiz = V_z - n W / r                    (times sin)
//! ```
//!
//! and the stresses those of the 3-D isotropic law, turned by TH in the r-z plane (G for
//! the three shears). The stiffness is `c Int B^T E B r dr dz` and the consistent mass
//! `c rho Int N^T N r dr dz` with c = pi for n > 0 and 2 pi for n = 0 (NASTRAN-95's
//! convention: the harmonic-0 DOFs carry the whole circumference, V then being the
//! torsion). The trapezoid is integrated with N95's 3 x 3 Gauss rule on the bilinear map of
//! the corners (RZINTS); the triangle exactly, except that (as N95's TRIAAX does) a
//! triangle whose radial extent is at most a tenth of its smallest radius has its
//! stiffness integrals taken at the centroid.

use nalgebra::DMatrix;

use super::ring::{elastic, prepare, terms, terms_dr_dz, Prepared, Ring};
use super::{FemError, MassFormulation};

/// The integration factor of harmonic `n` (see the module doc).
pub fn harmonic_factor(n: u32) -> f64 {
    if n == 0 {
        2.0 * std::f64::consts::PI
    } else {
        std::f64::consts::PI
    }
}

/// T^-1 (corner values -> polynomial coefficients of one component).
fn coefficients(p: &Prepared) -> Result<DMatrix<f64>, FemError> {
    let n = p.n;
    let mut t = DMatrix::zeros(n, n);
    for i in 0..n {
        let row = terms(n, p.r[i], p.z[i]);
        for k in 0..n {
            t[(i, k)] = row[k];
        }
    }
    t.try_inverse().ok_or_else(|| {
        FemError::DegenerateGeometry("the corners do not determine the displacement field".into())
    })
}

/// The map from the corner DOFs (u_r, u_phi, u_z per corner) to the coefficients (U, V, W).
fn to_coefficients(p: &Prepared) -> Result<DMatrix<f64>, FemError> {
    let n = p.n;
    let t_inv = coefficients(p)?;
    let mut g = DMatrix::zeros(3 * n, 3 * n);
    for c in 0..3 {
        for k in 0..n {
            for i in 0..n {
                g[(c * n + k, 3 * i + c)] = t_inv[(k, i)];
            }
        }
    }
    Ok(g)
}

/// The strains (e_r, e_phi, e_z, g_rz, g_rphi, g_phiz) of harmonic `h` from the
/// coefficients at (r, z).
fn b_matrix(n: usize, h: f64, r: f64, z: f64) -> DMatrix<f64> {
    let t = terms(n, r, z);
    let (dr, dz) = terms_dr_dz(n, r, z);
    let (u, v, w) = (0, n, 2 * n);
    let mut b = DMatrix::zeros(6, 3 * n);
    for k in 0..n {
        let over_r = t[k] / r;
        b[(0, u + k)] = dr[k];
        b[(1, u + k)] = over_r;
        b[(1, v + k)] = h * over_r;
        b[(2, w + k)] = dz[k];
        b[(3, u + k)] = dz[k];
        b[(3, w + k)] = dr[k];
        b[(4, u + k)] = -h * over_r;
        b[(4, v + k)] = dr[k] - over_r;
        b[(5, v + k)] = dz[k];
        b[(5, w + k)] = -h * over_r;
    }
    b
}

/// The integration points of the stiffness (see the module doc).
fn stiffness_points(p: &Prepared) -> Vec<(f64, f64, f64)> {
    if p.n != 3 {
        return p.points.clone();
    }
    let rmin = p.r.iter().copied().fold(f64::INFINITY, f64::min);
    let dr = (0..3)
        .map(|i| (p.r[i] - p.r[(i + 1) % 3]).abs())
        .fold(0.0, f64::max);
    if dr > rmin / 10.0 {
        return p.points.clone();
    }
    let area: f64 = p.points.iter().map(|q| q.2).sum();
    let rc = p.r.iter().sum::<f64>() / 3.0;
    let zc = p.z.iter().sum::<f64>() / 3.0;
    vec![(rc, zc, area)]
}

fn checked(ring: &Ring) -> Result<Prepared, FemError> {
    let p = prepare(ring)?;
    if p.r.iter().any(|&r| r <= 0.0) {
        return Err(FemError::DegenerateGeometry(
            "a harmonic ring cannot have a corner on the axis (r = 0)".into(),
        ));
    }
    Ok(p)
}

/// The stiffness of harmonic `n` on (u_r, u_phi, u_z) of each corner, card order.
pub fn harmonic_ring_stiffness(ring: &Ring, n: u32) -> Result<DMatrix<f64>, FemError> {
    let p = checked(ring)?;
    let e4 = elastic(ring)?;
    let mut e = DMatrix::zeros(6, 6);
    for i in 0..4 {
        for j in 0..4 {
            e[(i, j)] = e4[(i, j)];
        }
    }
    e[(4, 4)] = ring.mat.g;
    e[(5, 5)] = ring.mat.g;
    let h = f64::from(n);
    let mut k_a = DMatrix::zeros(3 * p.n, 3 * p.n);
    for (r, z, w) in stiffness_points(&p) {
        let b = b_matrix(p.n, h, r, z);
        k_a += b.transpose() * &e * b * (w * r);
    }
    k_a *= harmonic_factor(n);
    let g = to_coefficients(&p)?;
    Ok(g.transpose() * k_a * g)
}

/// The mass of harmonic `n` on (u_r, u_phi, u_z) of each corner: consistent, or N95's
/// lumped mass (rho times the mean corner radius times the area times the harmonic factor,
/// shared equally by the corners' translations).
pub fn harmonic_ring_mass(
    ring: &Ring,
    n: u32,
    form: MassFormulation,
) -> Result<DMatrix<f64>, FemError> {
    let p = checked(ring)?;
    let nc = p.n;
    let c = harmonic_factor(n) * ring.mat.rho;
    if form == MassFormulation::Lumped {
        let area: f64 = p.points.iter().map(|q| q.2).sum();
        let r_mean = p.r.iter().sum::<f64>() / nc as f64;
        let each = c * r_mean * area / nc as f64;
        return Ok(DMatrix::from_diagonal_element(3 * nc, 3 * nc, each));
    }
    let mut m_a = DMatrix::zeros(3 * nc, 3 * nc);
    for &(r, z, w) in &p.points {
        let t = terms(nc, r, z);
        for comp in 0..3 {
            for i in 0..nc {
                for j in 0..nc {
                    m_a[(comp * nc + i, comp * nc + j)] += t[i] * t[j] * w * r;
                }
            }
        }
    }
    m_a *= c;
    let g = to_coefficients(&p)?;
    Ok(g.transpose() * m_a * g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fem::ring::RingMaterial;
    use nalgebra::DVector;

    fn ring(r: &[f64], z: &[f64]) -> Ring {
        Ring {
            r: r.to_vec(),
            z: z.to_vec(),
            theta_deg: 30.0,
            mat: RingMaterial {
                e: 2.0e5,
                nu: 0.3,
                g: 2.0e5 / 2.6,
                rho: 7.8e-9,
                alpha: 0.0,
            },
        }
    }

    /// Harmonic 1 holds the rigid motions across the axis: a translation along x
    /// (U = c, V = -c, W = 0) and a rotation about y (U = t z, V = -t z, W = -t r); they
    /// strain nothing, so K takes no force from them.
    fn rigid_motions_are_free(el: &Ring) {
        let k = harmonic_ring_stiffness(el, 1).unwrap();
        let zmin = el.z.iter().copied().fold(f64::INFINITY, f64::min);
        let n = el.r.len();
        for motion in 0..2 {
            let mut u = DVector::zeros(3 * n);
            for i in 0..n {
                let (r, z) = (el.r[i], el.z[i] - zmin + 0.7);
                let (ur, uphi, uz) = if motion == 0 {
                    (1.0, -1.0, 0.0)
                } else {
                    (z, -z, -r)
                };
                u[3 * i] = ur;
                u[3 * i + 1] = uphi;
                u[3 * i + 2] = uz;
            }
            let f = &k * &u;
            assert!(f.amax() < 1e-9 * k.amax(), "motion {motion}: {f}");
        }
        // Harmonic 0: the axial translation is free, the radial one is not.
        let k0 = harmonic_ring_stiffness(el, 0).unwrap();
        let mut w = DVector::zeros(3 * n);
        let mut u = DVector::zeros(3 * n);
        for i in 0..n {
            w[3 * i + 2] = 1.0;
            u[3 * i] = 1.0;
        }
        assert!((&k0 * &w).amax() < 1e-9 * k0.amax());
        assert!((&k0 * &u).amax() > 1e-3 * k0.amax());
    }

    #[test]
    fn trapezoid_rigid_motions() {
        rigid_motions_are_free(&ring(&[2.0, 3.0, 2.8, 2.1], &[1.0, 1.0, 2.0, 2.0]));
    }

    #[test]
    fn triangle_rigid_motions() {
        // A wide triangle (exact integrals) and a thin one (N95's centroid rule).
        rigid_motions_are_free(&ring(&[2.0, 3.0, 2.4], &[1.0, 1.2, 2.0]));
        rigid_motions_are_free(&ring(&[20.0, 20.5, 20.2], &[1.0, 1.2, 2.0]));
    }

    /// The consistent mass of harmonic n carries the ring's mass rho pi Int r dA per
    /// component (2 pi for n = 0): the sum over a component's rows and columns.
    #[test]
    fn mass_totals() {
        let el = ring(&[2.0, 3.0, 3.0, 2.0], &[0.0, 0.0, 1.5, 1.5]);
        let exact = 7.8e-9 * 0.5 * (9.0 - 4.0) * 1.5;
        for (n, factor) in [(0, 2.0), (3, 1.0)] {
            let m = harmonic_ring_mass(&el, n, MassFormulation::Coupled).unwrap();
            let total: f64 = (0..4)
                .flat_map(|i| (0..4).map(move |j| (3 * i + 1, 3 * j + 1)))
                .map(|ij| m[ij])
                .sum();
            let want = factor * std::f64::consts::PI * exact;
            assert!((total / want - 1.0).abs() < 1e-12, "{total} {want}");
            let lumped = harmonic_ring_mass(&el, n, MassFormulation::Lumped).unwrap();
            assert!((lumped.trace() / (3.0 * want) - 1.0).abs() < 1e-12);
        }
    }
}
