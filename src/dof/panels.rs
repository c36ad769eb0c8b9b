//! Shear panels (CSHEAR with PSHEAR) and NASTRAN-95's membranes (CTRMEM, CQDMEM, CQDMEM1,
//! CQDMEM2 with PTRMEM, PQDMEM, PQDMEM1, PQDMEM2) -> the element library's inputs and
//! K_gg, M_gg terms. Both have stiffness on the grid translations only.

use nalgebra::Vector3;

use super::assemble::Triplets;
use super::elements::ElementBuilder;
use super::gset::GSet;
use super::DofError;
use crate::cards::cshear::CShear;
use crate::cards::membrane::{CMembrane, MembraneKind, PMembrane};
use crate::fem::materials::{Anisotropic2d, Isotropic, PlaneMaterial};
use crate::fem::membrane::{Membrane, MembraneFormulation};
use crate::fem::shear_panel::ShearPanel;
use crate::model::{Material, Model, Property};

/// The field of the grid at a corner the element library refuses (G1..G4 are fields 4..7 of
/// CSHEAR and of the membranes).
fn corner_field(e: &crate::fem::FemError) -> Option<usize> {
    match e {
        crate::fem::FemError::ReflexCorner { corner } => Some(4 + corner),
        _ => None,
    }
}

fn x(m: &Model, id: u32) -> Vector3<f64> {
    m.grid_xyz.get(&id).copied().unwrap_or_default()
}

/// A CSHEAR card as the element library's input.
pub fn shear_panel(m: &Model, s: &CShear) -> Result<ShearPanel, DofError> {
    let err = |msg: String| DofError::new(s.card, None, format!("element {}: {msg}", s.eid));
    let Some(Property::Shear(p)) = m.properties.get(&s.pid) else {
        return Err(DofError::new(
            s.card,
            Some(3),
            format!("element {}: property {} is not a PSHEAR", s.eid, s.pid),
        ));
    };
    let mat = match m.materials.get(&p.mid) {
        Some(Material::Iso(x)) => {
            Isotropic::from_mat1(x.e, x.g, x.nu, x.rho).map_err(|e| err(e.to_string()))?
        }
        _ => return Err(err(format!("material {} must be a MAT1", p.mid))),
    };
    Ok(ShearPanel {
        x: s.g.map(|g| x(m, g)),
        mat,
        t: p.t,
        nsm: p.nsm,
        f1: p.f1,
        f2: p.f2,
    })
}

/// A membrane card's property (PTRMEM, PQDMEM, PQDMEM1 or PQDMEM2).
pub fn membrane_property<'m>(m: &'m Model, e: &CMembrane) -> Result<&'m PMembrane, DofError> {
    m.membrane_properties
        .get(&e.kind)
        .and_then(|f| f.get(&e.pid))
        .ok_or_else(|| {
            DofError::new(
                e.card,
                Some(3),
                format!(
                    "element {}: property {} is not a {}",
                    e.eid,
                    e.pid,
                    e.kind.property_name()
                ),
            )
        })
}

/// A membrane card as the element library's input, a MAT1 at the element's material
/// temperature (MATT1).
pub fn membrane(b: &ElementBuilder, m: &Model, e: &CMembrane) -> Result<Membrane, DofError> {
    let err = |msg: String| DofError::new(e.card, None, format!("element {}: {msg}", e.eid));
    let p = membrane_property(m, e)?;
    let material = match m.materials.get(&p.mid) {
        Some(Material::Iso(_)) => {
            let x = b.mat1(p.mid, e.eid)?.expect("a MAT1");
            PlaneMaterial::Isotropic(
                Isotropic::from_mat1(x.e, x.g, x.nu, x.rho).map_err(|e| err(e.to_string()))?,
            )
        }
        Some(Material::Aniso(x)) => {
            let [g11, g12, g13, g22, g23, g33] = x.g;
            PlaneMaterial::Anisotropic(Anisotropic2d {
                g: nalgebra::Matrix3::new(g11, g12, g13, g12, g22, g23, g13, g23, g33),
                rho: x.rho,
            })
        }
        _ => return Err(err(format!("material {} must be a MAT1 or MAT2", p.mid))),
    };
    let formulation = match e.kind {
        MembraneKind::Trmem => MembraneFormulation::ConstantStrainTriangle,
        MembraneKind::Qdmem => MembraneFormulation::OverlappingTriangles,
        MembraneKind::Qdmem1 => MembraneFormulation::Isoparametric,
        MembraneKind::Qdmem2 => MembraneFormulation::CondensedTriangles,
        MembraneKind::Trim6 => MembraneFormulation::LinearStrainTriangle,
    };
    Ok(Membrane {
        formulation,
        x: e.g.iter().map(|&g| x(m, g)).collect(),
        material,
        theta_deg: e.theta,
        t: p.t,
        t_vertices: p.t_vertices,
        nsm: p.nsm,
    })
}

/// A CSHEAR's K_gg and M_gg terms.
pub fn assemble_shear(
    m: &Model,
    g: &GSet,
    s: &CShear,
    k: &mut Triplets,
    mm: &mut Triplets,
) -> Result<(), DofError> {
    let panel = shear_panel(m, s)?;
    let err = |e: crate::fem::FemError| {
        DofError::new(s.card, corner_field(&e), format!("element {}: {e}", s.eid))
    };
    let kel = crate::fem::shear_panel::shear_panel_stiffness(&panel).map_err(err)?;
    let mel = crate::fem::shear_panel::shear_panel_mass(&panel).map_err(err)?;
    k.add_grids(g, &s.g, &kel);
    mm.add_grids(g, &s.g, &mel);
    Ok(())
}

/// A membrane's K_gg and M_gg terms.
pub fn assemble_membrane(
    b: &ElementBuilder,
    m: &Model,
    g: &GSet,
    e: &CMembrane,
    k: &mut Triplets,
    mm: &mut Triplets,
) -> Result<(), DofError> {
    let el = membrane(b, m, e)?;
    let err = |x: crate::fem::FemError| {
        DofError::new(e.card, corner_field(&x), format!("element {}: {x}", e.eid))
    };
    let kel = crate::fem::membrane::membrane_stiffness(&el).map_err(err)?;
    let mel = crate::fem::membrane::membrane_mass(&el).map_err(err)?;
    k.add_grids(g, &e.g, &kel);
    mm.add_grids(g, &e.g, &mel);
    Ok(())
}
