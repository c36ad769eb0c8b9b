//! NASTRAN-95's curved beam ELBOW (CELBOW, PELBOW; routines KELBOW, MELBOW): a circular arc
//! of radius R and angle beta between grids A and B.
//!
//! In the element axes at A (x the tangent, y towards the centre of curvature, z normal to
//! the arc's plane) end B lies at (R sin beta, R (1 - cos beta), 0). The flexibility F of
//! the arc clamped at A under end-B loads (Fx, Fy, Fz, Mx, My, Mz) is NASTRAN-95's closed
//! form, the complementary energy of axial force (EA), shear (the factors K1, K2 as N95
//! applies them), torsion (G J / KX) and bending (E I2 / KY out of the plane, E I1 / KZ in
//! it) integrated over the arc. K_BB = F^-1; the end-A forces balance end B's through the
//! arc, f_A = H f_B with H = -I plus the moment arms of B about A, so K_AB = H K_BB and
//! K_AA = H K_BB H^T. The element axes of end A serve both ends, as in N95.

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3};

use super::FemError;

/// The arc and section (factors already as NASTRAN-95 uses them: see [`Elbow::new`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elbow {
    pub e: f64,
    pub g: f64,
    pub a: f64,
    /// I1 / KZ (in-plane bending), I2 / KY (out-of-plane), J / KX.
    pub i1: f64,
    pub i2: f64,
    pub j: f64,
    /// Shear factors after N95's rule (blank or tiny: 1; above 1: 1/K).
    pub k1: f64,
    pub k2: f64,
    pub radius: f64,
    pub beta: f64,
}

impl Elbow {
    /// The arc from the PELBOW values as the card gives them (BETA in degrees).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        e: f64,
        g: f64,
        a: f64,
        [i1, i2, j]: [f64; 3],
        [kx, ky, kz]: [f64; 3],
        [k1, k2]: [f64; 2],
        radius: f64,
        beta_deg: f64,
    ) -> Elbow {
        let flex = |k: f64| if k < 1e-8 { 1.0 } else { k };
        let shear = |k: f64| {
            let k = flex(k);
            if k > 1.0 {
                1.0 / k
            } else {
                k
            }
        };
        Elbow {
            e,
            g,
            a,
            i1: i1 / flex(kz),
            i2: i2 / flex(ky),
            j: j / flex(kx),
            k1: shear(k1),
            k2: shear(k2),
            radius,
            beta: beta_deg.to_radians(),
        }
    }
}

/// The flexibility of end B, end A clamped, in the element axes.
// The terms are N95's (KELBOW), grouped by the strain energy they come from.
pub fn elbow_flexibility(el: &Elbow) -> Matrix6<f64> {
    let (r, t) = (el.radius, el.beta);
    let ra = r / (el.a * el.e);
    let rv1 = r / (2.0 * el.k1 * el.g * el.a);
    let rv2 = el.k1 / el.k2 * rv1;
    let rt = r / (2.0 * el.g * el.j);
    let rb0 = r / (2.0 * el.e * el.i2);
    let rb1 = r / (el.e * el.i1);
    let r2 = r * r;
    let (st, ct) = t.sin_cos();
    let (s2t, c2t) = (2.0 * t).sin_cos();
    let mut f = Matrix6::zeros();
    // Axial force.
    f[(0, 0)] += 0.25 * ra * (2.0 * t + s2t);
    f[(1, 1)] += 0.25 * ra * (2.0 * t - s2t);
    f[(0, 1)] += 0.5 * ra * st * st;
    // Shear.
    f[(0, 0)] += 0.5 * rv1 * (2.0 * t - s2t);
    f[(1, 1)] += 0.5 * rv1 * (2.0 * t + s2t);
    f[(2, 2)] += 2.0 * rv2 * t;
    f[(0, 1)] -= rv1 * st * st;
    // Torsion.
    f[(2, 2)] += 0.5 * rt * r2 * (6.0 * t + s2t - 8.0 * st);
    f[(3, 3)] += 0.5 * rt * (2.0 * t + s2t);
    f[(4, 4)] += 0.5 * rt * (2.0 * t - s2t);
    f[(2, 3)] += rt * r * (st - t * ct);
    f[(2, 4)] += rt * r * (2.0 - 2.0 * ct - t * st);
    f[(3, 4)] += 0.5 * rt * (1.0 - c2t);
    // Bending in the plane (I1) and out of it (I2).
    f[(0, 0)] += 0.25 * rb1 * r2 * (2.0 * t * (2.0 + c2t) - 3.0 * s2t);
    f[(1, 1)] += 0.25 * rb1 * r2 * (2.0 * t * (2.0 - c2t) + 3.0 * s2t - 8.0 * st);
    f[(2, 2)] += 0.5 * rb0 * r2 * (2.0 * t - s2t);
    f[(3, 3)] += 0.5 * rb0 * (2.0 * t - s2t);
    f[(4, 4)] += 0.5 * rb0 * (2.0 * t + s2t);
    f[(5, 5)] += rb1 * t;
    f[(0, 1)] += 0.25 * rb1 * r2 * (1.0 + 3.0 * c2t + 2.0 * t * s2t - 4.0 * ct);
    f[(0, 5)] -= rb1 * r * (st - t * ct);
    f[(1, 5)] += rb1 * r * (t * st + ct - 1.0);
    f[(2, 3)] += rb0 * r * (st - t * ct);
    f[(2, 4)] -= rb0 * r * t * st;
    f[(3, 4)] -= 0.5 * rb0 * (1.0 - c2t);
    for i in 0..6 {
        for k in 0..i {
            f[(i, k)] = f[(k, i)];
        }
    }
    f
}

/// The element axes (rows x, y, z in basic) from A, B and v (basic).
pub fn elbow_axes(
    xa: Vector3<f64>,
    xb: Vector3<f64>,
    v: Vector3<f64>,
) -> Result<Matrix3<f64>, FemError> {
    let bad = |m: &str| FemError::DegenerateGeometry(m.into());
    let y = v
        .try_normalize(0.0)
        .ok_or_else(|| bad("the vector v is zero"))?;
    let chord = (xb - xa)
        .try_normalize(0.0)
        .ok_or_else(|| bad("GA and GB are at the same place"))?;
    let z = chord
        .cross(&y)
        .try_normalize(0.0)
        .ok_or_else(|| bad("v is parallel to GA-GB: it must point to the centre of curvature"))?;
    let x = y.cross(&z).normalize();
    Ok(Matrix3::from_rows(&[
        x.transpose(),
        y.transpose(),
        z.transpose(),
    ]))
}

/// The 12 x 12 stiffness in basic on (A: T1..R3, B: T1..R3).
pub fn elbow_stiffness(el: &Elbow, axes: &Matrix3<f64>) -> Result<SMatrix<f64, 12, 12>, FemError> {
    let values = [el.e, el.g, el.a, el.i1, el.i2, el.j, el.radius];
    if values.iter().any(|x| !x.is_finite() || *x <= 0.0) {
        return Err(FemError::InvalidMaterial(format!(
            "an elbow needs E, G, A, I1, I2, J and R > 0 (E = {}, G = {}, A = {}, I1 = {}, \
             I2 = {}, J = {}, R = {})",
            el.e, el.g, el.a, el.i1, el.i2, el.j, el.radius
        )));
    }
    let kbb = elbow_flexibility(el)
        .try_inverse()
        .ok_or_else(|| FemError::DegenerateGeometry("the elbow flexibility is singular".into()))?;
    let (r, t) = (el.radius, el.beta);
    let mut h = -Matrix6::identity();
    h[(3, 2)] = -r * (1.0 - t.cos());
    h[(4, 2)] = r * t.sin();
    h[(5, 0)] = -h[(3, 2)];
    h[(5, 1)] = -h[(4, 2)];
    let kab = h * kbb;
    let kaa = kab * h.transpose();
    let mut k = SMatrix::<f64, 12, 12>::zeros();
    k.fixed_view_mut::<6, 6>(0, 0).copy_from(&kaa);
    k.fixed_view_mut::<6, 6>(0, 6).copy_from(&kab);
    k.fixed_view_mut::<6, 6>(6, 0).copy_from(&kab.transpose());
    k.fixed_view_mut::<6, 6>(6, 6).copy_from(&kbb);
    let mut tr = SMatrix::<f64, 12, 12>::zeros();
    for b in 0..4 {
        tr.fixed_view_mut::<3, 3>(3 * b, 3 * b).copy_from(axes);
    }
    Ok(tr.transpose() * k * tr)
}

/// The lumped mass per end, (rho A + NSM) R beta / 2.
pub fn elbow_end_mass(el: &Elbow, rho: f64, nsm: f64) -> f64 {
    0.5 * el.radius * el.beta * (rho * el.a + nsm)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quarter-circle cantilever (A clamped) with an end load P normal to its plane:
    /// Castigliano, bending and torsion, delta = P R^3 (pi / (4 E I) + (3 pi / 4 - 2) / (G J))
    /// (Roark's Formulas for Stress and Strain, curved beams loaded normal to their plane).
    #[test]
    fn quarter_circle_out_of_plane_tip_load() {
        let (e, g, r) = (3.0e7, 1.2e7, 20.0);
        let (i, j) = (2.0, 4.0);
        // Huge shear area factors: no shear flexibility.
        let mut el = Elbow::new(e, g, 1.0, [i, i, j], [1.0; 3], [1.0; 2], r, 90.0);
        el.k1 = 1e12;
        el.k2 = 1e12;
        let f = elbow_flexibility(&el);
        let pi = std::f64::consts::PI;
        let expected = r.powi(3) * (pi / (4.0 * e * i) + (0.75 * pi - 2.0) / (g * j));
        assert!((f[(2, 2)] / expected - 1.0).abs() < 1e-12, "{}", f[(2, 2)]);
    }

    /// The same arc in its plane (bending only; M(theta) from the end load at B): a load
    /// along the tangent at A (x) bends it by M = P R cos(theta), delta_x = P R^3 (pi / 4)
    /// / (E I); along the radius (y) by M = P R (1 - sin(theta)), delta_y = P R^3 (3 pi / 4
    /// - 2) / (E I); an end moment M_z turns end B by M R (pi / 2) / (E I).
    #[test]
    fn quarter_circle_in_plane() {
        let (e, r, i) = (1.0e7, 10.0, 3.0);
        let mut el = Elbow::new(e, 4.0e6, 1e12, [i, i, i], [1.0; 3], [1.0; 2], r, 90.0);
        el.k1 = 1e12;
        el.k2 = 1e12;
        let f = elbow_flexibility(&el);
        let pi = std::f64::consts::PI;
        let dx = r.powi(3) * (0.25 * pi) / (e * i);
        assert!((f[(0, 0)] / dx - 1.0).abs() < 1e-9, "{} {dx}", f[(0, 0)]);
        let dy = r.powi(3) * (0.75 * pi - 2.0) / (e * i);
        assert!((f[(1, 1)] / dy - 1.0).abs() < 1e-9, "{} {dy}", f[(1, 1)]);
        assert!((f[(5, 5)] / (r * pi / 2.0 / (e * i)) - 1.0).abs() < 1e-12);
    }

    /// Rigid-body motions of the element take no force.
    #[test]
    fn rigid_body_motions_are_free() {
        let el = Elbow::new(
            1e7,
            4e6,
            2.0,
            [1.0, 1.5, 2.0],
            [1.0; 3],
            [2.0; 2],
            15.0,
            90.0,
        );
        let xa = Vector3::new(0.0, 105.0, 0.0);
        let xb = Vector3::new(-15.0, 120.0, 0.0);
        let axes = elbow_axes(xa, xb, Vector3::new(-15.0, 0.0, 0.0)).unwrap();
        let k = elbow_stiffness(&el, &axes).unwrap();
        let mut u = SMatrix::<f64, 12, 1>::zeros();
        // Rotation about basic z through the origin plus a translation.
        let w = Vector3::new(0.0, 0.0, 1e-3);
        for (b, x) in [xa, xb].iter().enumerate() {
            let d = w.cross(x) + Vector3::new(0.1, -0.2, 0.3);
            for c in 0..3 {
                u[6 * b + c] = d[c];
                u[6 * b + 3 + c] = w[c];
            }
        }
        let f = k * u;
        assert!(f.amax() < 1e-9 * k.amax(), "{}", f.amax());
    }
}
