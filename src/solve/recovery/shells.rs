//! CQUAD4 / CTRIA3 recovery at the element centre: PSHELL at the Z1 and Z2 fibres in the
//! material axes (stress `Q e` with `Q = A / T` of MID1), PCOMP at each ply's mid-plane in
//! the ply axes ([`crate::fem::strain`]). The transverse shear of a ply is the laminate's
//! average, `G_s g / T` (not an interlaminar distribution), in the ply axes. With a thermal
//! load the stresses are `Q (e - e_T)` (MID1's or the ply's expansion).
//!
//! Element forces (case control FORCE) per unit length, formed in the material axes,
//! `[N; M] = [A B; B D] ([e0; k] - [e0_T; k_T])` ([`crate::fem::strain::resultants`];
//! the thermal part of a PCOMP summed over its plies, `int Q_bar e_T (1, z) dz`), and the
//! transverse shear forces `Q = G_s g`, then printed in the **element** axes with NASTRAN's
//! moment sign `M = -int s z dz`.

use nalgebra::{DVector, Vector2, Vector3, Vector6};

use crate::cards::cshell::CShell;
use crate::dof::elements::ElementBuilder;
use crate::dof::thermal::ThermalStrain;
use crate::dof::DofError;
use crate::fem::materials::{shear_rotation, strain_rotation};
use crate::fem::strain::{pshell_fibre_stress, resultants, shell_strain_report};

/// A PSHELL element: the two output fibres.
#[derive(Debug, Clone, PartialEq)]
pub struct ShellResult {
    pub eid: u32,
    /// CTRIA3 (else CQUAD4).
    pub tria: bool,
    /// Fibre distances Z1, Z2.
    pub z: [f64; 2],
    /// `[e_xx, e_yy, g_xy]` at Z1 and Z2, material axes.
    pub strain: [[f64; 3]; 2],
    /// `[s_xx, s_yy, t_xy]` at Z1 and Z2, material axes.
    pub stress: [[f64; 3]; 2],
    pub forces: ShellForces,
}

/// A shell's element forces per unit length, element axes (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShellForces {
    /// Membrane forces `[FX, FY, FXY]`.
    pub membrane: [f64; 3],
    /// Bending moments `[MX, MY, MXY]`, NASTRAN's sign: `-int sigma z dz`.
    pub moment: [f64; 3],
    /// Transverse shear forces `[QX, QY]`.
    pub shear: [f64; 2],
    /// The section's thickness (a membrane force N and a moment M give the same fibre
    /// stress when N = 6 M / t).
    pub thickness: f64,
}

/// One ply of a PCOMP element, at its mid-plane, ply axes.
#[derive(Debug, Clone, PartialEq)]
pub struct PlyResult {
    /// Ply number, 1 = bottom.
    pub ply: usize,
    /// PCOMP SOUT of the ply.
    pub sout: bool,
    /// `[e_11, e_22, g_12]`.
    pub strain: [f64; 3],
    /// `[s_11, s_22, t_12]`.
    pub stress: [f64; 3],
    /// Transverse shear strains `[g_1z, g_2z]` (laminate average).
    pub shear_strain: [f64; 2],
    /// Transverse shear stresses `[t_1z, t_2z]` (laminate average).
    pub shear_stress: [f64; 2],
}

/// A PCOMP element: every ply.
#[derive(Debug, Clone, PartialEq)]
pub struct CompositeResult {
    pub eid: u32,
    pub tria: bool,
    pub plies: Vec<PlyResult>,
    pub forces: ShellForces,
}

pub enum Recovered {
    Homogeneous(ShellResult),
    Composite(CompositeResult),
}

fn row3(v: &Vector3<f64>) -> [f64; 3] {
    [v[0], v[1], v[2]]
}

/// Recover one shell from its basic grid displacements (6 per grid, card order).
pub fn recover(
    builder: &mut ElementBuilder,
    s: &CShell,
    u: &DVector<f64>,
    thermal: Option<&ThermalStrain>,
) -> Result<Recovered, DofError> {
    let (fibre_t, per_z, plies_t) = match thermal {
        Some(ThermalStrain::Shell {
            fibre,
            per_z,
            plies,
        }) => (*fibre, *per_z, plies.as_slice()),
        _ => (Vector3::zeros(), Vector3::zeros(), &[][..]),
    };
    let fem_err =
        |e: crate::fem::FemError| DofError::new(s.card, None, format!("element {}: {e}", s.eid));
    let el = builder.shell_element(s)?;
    let e = el.strain_matrix().map_err(fem_err)? * u;
    let e = Vector6::from_column_slice(e.as_slice());
    let theta = el.material_angle().map_err(fem_err)?;
    let sec = &el.section;
    let rep = shell_strain_report(sec, theta, &e);
    let tria = s.g.len() == 3;
    let g = el.shear_strain_matrix().map_err(fem_err)? * u;
    let g_mat = shear_rotation(theta) * Vector2::new(g[0], g[1]);
    let shear_force = sec.g_shear.map_or_else(Vector2::zeros, |gs| gs * g_mat);
    // The free thermal strains as resultants: uniform and per z (PSHELL), ply by ply (PCOMP).
    let mut thermal_nm = resultants(
        sec,
        &Vector6::new(
            fibre_t[0], fibre_t[1], fibre_t[2], per_z[0], per_z[1], per_z[2],
        ),
    );
    for (p, e_t) in sec.plies.iter().zip(plies_t) {
        let s_t = p.q_bar * strain_rotation(-p.theta) * e_t;
        let (zb, zt) = (p.z_bottom, p.z_top);
        for i in 0..3 {
            thermal_nm[i] += s_t[i] * (zt - zb);
            thermal_nm[i + 3] += s_t[i] * 0.5 * (zt * zt - zb * zb);
        }
    }
    let nm = resultants(sec, &rep.material) - thermal_nm;
    // NASTRAN's moment sign: M = -int sigma z dz (MSC's and NASTRAN-95's force tables:
    // the MX of NASTRAN-95's demo t01281a and the MY of MSC's static_solid_shell_bar.f06
    // are the opposite of int sigma z dz for the same fibre stresses).
    // Printed in the element axes, as MSC prints them by default (PARAM OMID NO; OMID YES
    // would ask for the material axes): resultants are stresses, turned from the material
    // axes by T(theta)^T.
    let t = strain_rotation(theta).transpose();
    let n_el = t * Vector3::new(nm[0], nm[1], nm[2]);
    let m_el = t * Vector3::new(nm[3], nm[4], nm[5]);
    let q_el = shear_rotation(theta).transpose() * shear_force;
    let forces = ShellForces {
        membrane: [n_el[0], n_el[1], n_el[2]],
        moment: [-m_el[0], -m_el[1], -m_el[2]],
        shear: [q_el[0], q_el[1]],
        thickness: sec.thickness,
    };
    if sec.plies.is_empty() {
        return Ok(Recovered::Homogeneous(ShellResult {
            eid: s.eid,
            tria,
            z: [sec.z1, sec.z2],
            strain: [row3(&rep.z1), row3(&rep.z2)],
            stress: [
                row3(&pshell_fibre_stress(
                    sec,
                    &(rep.z1 - fibre_t - per_z * sec.z1),
                )),
                row3(&pshell_fibre_stress(
                    sec,
                    &(rep.z2 - fibre_t - per_z * sec.z2),
                )),
            ],
            forces,
        }));
    }
    let tau_mat = sec
        .g_shear
        .map_or_else(Vector2::zeros, |gs| gs * g_mat / sec.thickness);
    let plies = rep
        .plies
        .iter()
        .zip(&sec.plies)
        .enumerate()
        .map(|(i, (r, p))| {
            let rot = shear_rotation(p.theta);
            let (gs, ts) = (rot * g_mat, rot * tau_mat);
            let stress = match plies_t.get(i) {
                Some(e_t) => r.stress - p.q_ply * e_t,
                None => r.stress,
            };
            PlyResult {
                ply: r.ply_id,
                sout: p.sout,
                strain: [r.strain[0], r.strain[1], r.strain[2]],
                stress: [stress[0], stress[1], stress[2]],
                shear_strain: [gs[0], gs[1]],
                shear_stress: [ts[0], ts[1]],
            }
        })
        .collect();
    Ok(Recovered::Composite(CompositeResult {
        eid: s.eid,
        tria,
        plies,
        forces,
    }))
}
