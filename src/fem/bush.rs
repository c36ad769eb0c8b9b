//! CBUSH: a generalized spring between two grids (or a grid and ground), with stiffnesses
//! K1..K6 along and about the element axes, at a spring point P rigidly attached to both
//! grids (MSC's S / OCID offset).
//!
//! With `r` the rotation basic -> element (rows: element axes) and the spring ends at P
//! moving with each grid as a rigid body, `u_P = O(P - x) u_grid`
//! ([`super::transform::rigid_offset`]), the
//! element's basic stiffness is `[N_A -N_B]^T k [N_A -N_B]`, `N = diag(r, r) O(P - x)`,
//! `k = diag(K1..K6)`. A grounded bush (no GB) keeps the GA half.

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3};

use super::error::FemError;
use super::transform::node_block;

/// 12x12 element matrix (2 grids x 6 DOFs).
pub type Matrix12 = SMatrix<f64, 12, 12>;

/// The bush stiffness in basic: grids at `xa`, `xb`, element axes `r` (rows), spring
/// point `p`, stiffnesses `k` = K1..K6.
pub fn bush_stiffness(
    xa: &Vector3<f64>,
    xb: &Vector3<f64>,
    r: &Matrix3<f64>,
    p: &Vector3<f64>,
    k: &[f64; 6],
) -> Result<Matrix12, FemError> {
    if k.iter().any(|v| !v.is_finite()) {
        return Err(FemError::InvalidSection(format!(
            "CBUSH stiffness {k:?} is not finite"
        )));
    }
    let kd = Matrix6::from_diagonal(&nalgebra::Vector6::from_column_slice(k));
    let b = spring_deflection(xa, xb, r, p);
    Ok(b.transpose() * kd * b)
}

/// The bush forces and moments in the element axes (MSC's CBUSH force output), from the
/// basic displacements of GA and GB (12; a grounded bush has GB's six zero):
/// `F = k (N_B u_B - N_A u_A)`, positive in tension (GB moving away along x).
pub fn bush_force(
    xa: &Vector3<f64>,
    xb: &Vector3<f64>,
    r: &Matrix3<f64>,
    p: &Vector3<f64>,
    k: &[f64; 6],
    u: &SMatrix<f64, 12, 1>,
) -> [f64; 6] {
    let d = spring_deflection(xa, xb, r, p) * u;
    std::array::from_fn(|i| -k[i] * d[i])
}

/// The spring's deflection at P in element axes from the basic grid displacements (6 x 12):
/// `N_A u_A - N_B u_B`, `N = diag(r, r) O(P - x)`.
fn spring_deflection(
    xa: &Vector3<f64>,
    xb: &Vector3<f64>,
    r: &Matrix3<f64>,
    p: &Vector3<f64>,
) -> SMatrix<f64, 6, 12> {
    let mut b = SMatrix::<f64, 6, 12>::zeros();
    b.fixed_view_mut::<6, 6>(0, 0)
        .copy_from(&node_block(r, &(p - xa)));
    b.fixed_view_mut::<6, 6>(0, 6)
        .copy_from(&(-node_block(r, &(p - xb))));
    b
}

#[cfg(test)]
mod tests {
    //! References: a spring along the line of two grids is a rod of stiffness K1 (axial)
    //! and K4 (torsion); an offset spring point makes the same element for any S when the
    //! spring acts along the line (no moment arm); a lateral spring K2 at mid-span between
    //! grids L apart couples rotations as a rigid lever: the A-side terms are those of a
    //! spring at distance L/2 (K2 (L/2)^2 on R3).
    use super::*;

    #[test]
    fn axial_spring_is_a_rod_and_lateral_offsets_act_as_levers() {
        let (xa, xb) = (Vector3::zeros(), Vector3::new(2.0, 0.0, 0.0));
        let r = Matrix3::identity();
        let k = [5.0, 0.0, 0.0, 7.0, 0.0, 0.0];
        for s in [0.0, 0.3, 0.5] {
            let p = xa + (xb - xa) * s;
            let m = bush_stiffness(&xa, &xb, &r, &p, &k).unwrap();
            assert!((m[(0, 0)] - 5.0).abs() < 1e-14 && (m[(0, 6)] + 5.0).abs() < 1e-14);
            assert!((m[(3, 3)] - 7.0).abs() < 1e-14 && (m[(3, 9)] + 7.0).abs() < 1e-14);
            assert!(m[(1, 1)].abs() < 1e-14 && m[(5, 5)].abs() < 1e-14);
        }
        let p = Vector3::new(1.0, 0.0, 0.0);
        let m = bush_stiffness(&xa, &xb, &r, &p, &[0.0, 3.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
        assert!((m[(1, 1)] - 3.0).abs() < 1e-14);
        assert!((m[(5, 5)] - 3.0 * 1.0 * 1.0).abs() < 1e-14, "{}", m[(5, 5)]);
        assert!((m[(1, 5)] - 3.0).abs() < 1e-14, "{}", m[(1, 5)]);
        // Rigid-body translations and rotations carry no force.
        for (i, j) in [(0, 6), (1, 7), (2, 8)] {
            let mut u = SMatrix::<f64, 12, 1>::zeros();
            u[i] = 1.0;
            u[j] = 1.0;
            assert!((m * u).norm() < 1e-14);
        }
    }

    /// A bush along x pulled at GB by `u_B = d` carries `K1 d` (tension positive); a
    /// rigid rotation of both grids about the spring point carries nothing, while GB
    /// alone rotating about z by `t` with the spring at mid-span (lever L/2) gives the
    /// lateral force `K2 (L/2) t` at P and the moment `K6 t`.
    #[test]
    fn forces_are_tension_positive_and_follow_the_lever() {
        let (xa, xb) = (Vector3::zeros(), Vector3::new(2.0, 0.0, 0.0));
        let r = Matrix3::identity();
        let k = [5.0, 3.0, 0.0, 0.0, 0.0, 7.0];
        let p = Vector3::new(1.0, 0.0, 0.0);
        let mut u = SMatrix::<f64, 12, 1>::zeros();
        u[6] = 0.1;
        let f = bush_force(&xa, &xb, &r, &p, &k, &u);
        assert!((f[0] - 0.5).abs() < 1e-14 && f[1].abs() < 1e-14, "{f:?}");
        let mut u = SMatrix::<f64, 12, 1>::zeros();
        u[11] = 0.2; // GB rotates about z; P sits 1.0 before GB
        let f = bush_force(&xa, &xb, &r, &p, &k, &u);
        // P moves by -0.2 in y with GB, so the spring is compressed laterally: K2 (-0.2).
        assert!((f[1] + 3.0 * 0.2).abs() < 1e-14, "{f:?}");
        assert!((f[5] - 7.0 * 0.2).abs() < 1e-14, "{f:?}");
    }
}
