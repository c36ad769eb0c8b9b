//! Solid elements (CHEXA, CPENTA, CTETRA with PSOLID; NASTRAN-95's CHEXA1, CHEXA2 and
//! CIHEX1/2/3 with PIHEX) -> the element library's inputs and K_gg, M_gg terms; the face of
//! a solid that a PLOAD4 loads, the PLOAD3 forces on a CIHEX face.
//!
//! The material matrix C is that of the MAT1 (isotropic, any CORDM) or of the MAT9 (MAT6)
//! in the PSOLID's CORDM (PIHEX's CID) system, rotated into basic. CORDM = -1 (the element
//! system) is accepted for MAT1 only, where it changes nothing. A CHEXA1/CHEXA2 names its
//! MAT1 itself.

use nalgebra::{DVector, Matrix6, Vector3, Vector6};

use super::assemble::Triplets;
use super::gset::GSet;
use super::DofError;
use crate::cards::csolid::{CSolid, SolidCard, SolidForm};
use crate::fem::solid::{self, n95, SolidElement, SolidFamily, SolidKind, SolidOptions};
use crate::fem::MassFormulation;
use crate::model::{Material, Model, Property};

fn family(kind: SolidCard) -> SolidFamily {
    match kind {
        SolidCard::Hexa => SolidFamily::Hexa,
        SolidCard::Penta => SolidFamily::Penta,
        SolidCard::Tetra => SolidFamily::Tetra,
    }
}

pub(crate) fn error(s: &CSolid, e: impl std::fmt::Display) -> DofError {
    DofError::new(s.card, None, format!("element {}: {e}", s.eid))
}

/// The element's grids in basic.
pub fn solid_element(m: &Model, s: &CSolid) -> Result<SolidElement, DofError> {
    let x =
        s.g.iter()
            .map(|(g, _)| m.grid_xyz.get(g).copied().unwrap_or_default())
            .collect();
    SolidElement::new(x, family(s.kind)).map_err(|e| error(s, e))
}

/// The element's material (MID) and the system its matrix is given in (`None`: the element
/// system): PSOLID MID and CORDM, PIHEX MID and CID, a CHEXA1/CHEXA2's own MAT1.
pub fn material_ref(m: &Model, s: &CSolid) -> Result<(u32, Option<u32>), DofError> {
    match (s.form, m.solid_properties.get(&s.pid)) {
        (SolidForm::Psolid, Some(Property::Solid(p))) => Ok((p.mid, p.cordm)),
        (SolidForm::Ihex, Some(Property::Ihex(p))) => Ok((p.mid, Some(p.cid))),
        (SolidForm::Tetrahedra { .. }, _) => Ok((s.pid, Some(0))),
        (SolidForm::Psolid, Some(Property::CompositeSolid(_))) => Err(error(
            s,
            format!(
                "property {} is a PCOMPS: its plies have their own materials",
                s.pid
            ),
        )),
        (SolidForm::Psolid, _) => Err(error(s, format!("property {} is not a PSOLID", s.pid))),
        (SolidForm::Ihex, _) => Err(error(s, format!("property {} is not a PIHEX", s.pid))),
    }
}

/// The formulation options of the element: a CIHEX is the plain isoparametric brick on its
/// PIHEX's NIP^3 Gauss points (NASTRAN-95), an MSC solid the defaults.
pub fn options(m: &Model, s: &CSolid) -> SolidOptions {
    match (s.form, m.solid_properties.get(&s.pid)) {
        (SolidForm::Ihex, Some(Property::Ihex(p))) => SolidOptions {
            hexa_incompatible_modes: false,
            hexa_gauss: p.nip,
            ..Default::default()
        },
        _ => SolidOptions::default(),
    }
}

/// C in basic and the density of the element's material, a MAT1 evaluated at the
/// material temperature `t` (MATT1).
pub fn material(
    m: &Model,
    s: &CSolid,
    at: &Vector3<f64>,
    t: Option<f64>,
) -> Result<(Matrix6<f64>, f64), DofError> {
    let (mid, cordm) = material_ref(m, s)?;
    match m.materials.get(&mid) {
        Some(Material::Iso(x)) => {
            let x = &super::temperatures::mat1_at(m, x, t, s.eid)?;
            let iso = crate::fem::materials::Isotropic::from_mat1(x.e, x.g, x.nu, x.rho)
                .map_err(|e| error(s, e))?;
            Ok((
                solid::material::isotropic_mat1(&iso).map_err(|e| error(s, e))?,
                x.rho,
            ))
        }
        Some(Material::Aniso3d(x)) => {
            let c = solid::material::from_mat9(&x.g).map_err(|e| error(s, e))?;
            let cid = cordm.ok_or_else(|| {
                error(
                    s,
                    "CORDM = -1 (the element system) with a MAT9 is not supported",
                )
            })?;
            let c = match m.systems.get(&cid) {
                // Rows of r: the material axes in basic.
                Some(sys) if cid != 0 => solid::material::rotate(&c, &sys.basis_at(at).transpose()),
                _ => c,
            };
            Ok((c, x.rho))
        }
        _ => Err(error(
            s,
            format!("material {mid} must be a MAT1 or MAT9 (MAT6)"),
        )),
    }
}

/// The rotation of the PSOLID's material system at `at` (rows: material axes in basic;
/// identity for basic, the element system or a missing system).
pub fn material_axes(m: &Model, s: &CSolid, at: &Vector3<f64>) -> nalgebra::Matrix3<f64> {
    let cid = material_ref(m, s)
        .ok()
        .and_then(|(_, cordm)| cordm)
        .unwrap_or(0);
    match m.systems.get(&cid) {
        Some(sys) if cid != 0 => sys.basis_at(at).transpose(),
        _ => nalgebra::Matrix3::identity(),
    }
}

/// Add one solid element's stiffness and mass, its MAT1 at material temperature `t`.
pub fn assemble(
    m: &Model,
    g: &GSet,
    mass: MassFormulation,
    s: &CSolid,
    t: Option<f64>,
    k: &mut Triplets,
    mm: &mut Triplets,
) -> Result<(), DofError> {
    let el = solid_element(m, s)?;
    if let Some(Property::CompositeSolid(p)) = m.solid_properties.get(&s.pid) {
        let (layers, rho) = super::layered_solids::layers(m, s, p, &el, t)?;
        let kel = solid::layered_solid_stiffness(&el, &layers, &options(m, s));
        let kel = kel.map_err(|e| error(s, e))?;
        let mel = solid::solid_mass(&el, rho, mass).map_err(|e| error(s, e))?;
        let grids = s.grids();
        k.add_grids(g, &grids, &kel);
        mm.add_grids(g, &grids, &mel);
        return Ok(());
    }
    let (c, rho) = material(m, s, &el.centroid(), t)?;
    let (kel, mel) = match s.form {
        SolidForm::Tetrahedra { overlapping } => (
            n95::tetra_hexa_stiffness(&el.x, &c, overlapping),
            n95::tetra_hexa_mass(&el.x, rho, mass, overlapping),
        ),
        _ => (
            solid::solid_stiffness(&el, &c, &options(m, s)),
            solid::solid_mass(&el, rho, mass),
        ),
    };
    let kel = kel.map_err(|e| error(s, e))?;
    let mel = mel.map_err(|e| error(s, e))?;
    let grids = s.grids();
    k.add_grids(g, &grids, &kel);
    mm.add_grids(g, &grids, &mel);
    Ok(())
}

/// The element's thermal load (basic, 6 per grid) for C in basic, the expansion `alpha` in
/// basic and the grid temperature rises `dt` (card order).
pub fn thermal_load(
    m: &Model,
    s: &CSolid,
    el: &SolidElement,
    c: &Matrix6<f64>,
    alpha: &Vector6<f64>,
    dt: &[f64],
) -> Result<DVector<f64>, DofError> {
    match s.form {
        SolidForm::Tetrahedra { overlapping } => {
            n95::tetra_hexa_thermal_load(&el.x, c, alpha, dt, overlapping)
        }
        _ => crate::fem::thermal::solid_thermal_load(el, c, alpha, dt, &options(m, s)),
    }
    .map_err(|e| error(s, e))
}

/// PLOAD3: the grid forces (basic) of pressure `p` (positive outward) on the face of CIHEX
/// `s` whose diagonally opposite corners are `g1` and `g2`.
pub fn pload3_forces(
    m: &Model,
    s: &CSolid,
    g1: u32,
    g2: u32,
    p: f64,
) -> Result<Vec<(u32, Vector3<f64>)>, String> {
    if s.form != SolidForm::Ihex {
        return Err(format!(
            "element {} is not a CIHEX1, CIHEX2 or CIHEX3: PLOAD3 loads those only",
            s.eid
        ));
    }
    let ids = s.grids();
    let corner = |g: u32| {
        ids.iter()
            .take(8)
            .position(|&x| x == g)
            .ok_or(format!("grid {g} is not a corner of element {}", s.eid))
    };
    let (a, b) = (corner(g1)?, corner(g2)?);
    let face = n95::hexa_face(a, b).ok_or(format!(
        "grids {g1} and {g2} are not diagonally opposite corners of a face of element {}",
        s.eid
    ))?;
    let el = solid_element(m, s).map_err(|e| e.message)?;
    let f = n95::ihex_face_load(&el, face, p).map_err(|e| e.to_string())?;
    Ok(ids.into_iter().zip(f).collect())
}

/// Corner cycles (0-based) of the element's faces.
fn faces(kind: SolidCard) -> &'static [&'static [usize]] {
    match kind {
        SolidCard::Hexa => &[
            &[0, 1, 2, 3],
            &[4, 5, 6, 7],
            &[0, 1, 5, 4],
            &[1, 2, 6, 5],
            &[2, 3, 7, 6],
            &[3, 0, 4, 7],
        ],
        SolidCard::Penta => &[
            &[0, 1, 2],
            &[3, 4, 5],
            &[0, 1, 4, 3],
            &[1, 2, 5, 4],
            &[2, 0, 3, 5],
        ],
        SolidCard::Tetra => &[&[0, 1, 2], &[0, 1, 3], &[1, 2, 3], &[0, 2, 3]],
    }
}

/// The grids of the face a PLOAD4 with `g1` and `g34` (G3, or G4 for a CTETRA) loads:
/// corners starting at G1, in the order whose right-hand normal points into the element
/// (positive pressure acts inward), then the midside grids of the edges in that order.
pub fn pressure_face(
    m: &Model,
    s: &CSolid,
    g1: Option<u32>,
    g34: Option<u32>,
) -> Result<Vec<u32>, String> {
    if s.form != SolidForm::Psolid {
        return Err(format!(
            "PLOAD4 loads the faces of CHEXA, CPENTA and CTETRA; element {} is a NASTRAN-95 solid (PLOAD3 loads a CIHEX)",
            s.eid
        ));
    }
    let ids = s.grids();
    let corner = |g: u32| ids.iter().take(s.kind.counts().0).position(|&x| x == g);
    let name = match s.kind {
        SolidCard::Hexa => "CHEXA",
        SolidCard::Penta => "CPENTA",
        SolidCard::Tetra => "CTETRA",
    };
    let Some(a) = g1.and_then(corner) else {
        return Err(format!("G1 must be a corner grid of {name} {}", s.eid));
    };
    let b = g34
        .map(|g| corner(g).ok_or(format!("grid {g} is not a corner of {name} {}", s.eid)))
        .transpose()?;
    let face: Vec<usize> = match (s.kind, b) {
        (SolidCard::Tetra, Some(opposite)) if opposite != a => {
            (0..4).filter(|&i| i != opposite).collect()
        }
        (SolidCard::Tetra, _) => {
            return Err("a CTETRA face needs G4, the corner not on the face (and not G1)".into())
        }
        (SolidCard::Penta, None) => {
            if a < 3 {
                vec![0, 1, 2]
            } else {
                vec![3, 4, 5]
            }
        }
        (_, Some(b)) => faces(s.kind)
            .iter()
            .find(|f| {
                f.len() == 4
                    && f.iter()
                        .position(|&i| i == a)
                        .is_some_and(|p| f[(p + 2) % 4] == b)
            })
            .map(|f| f.to_vec())
            .ok_or_else(|| {
                format!(
                    "G1 and G3 are not diagonally opposite corners of a face of {name} {}",
                    s.eid
                )
            })?,
        (SolidCard::Hexa, None) => {
            return Err("a CHEXA face needs G3, the corner diagonally opposite G1".into())
        }
    };
    // Start at G1 and orient inward.
    let x = |i: usize| m.grid_xyz.get(&ids[i]).copied().unwrap_or_default();
    let p = face.iter().position(|&i| i == a).unwrap_or(0);
    let mut cycle: Vec<usize> = (0..face.len())
        .map(|k| face[(p + k) % face.len()])
        .collect();
    let n = match cycle.len() {
        3 => (x(cycle[1]) - x(cycle[0])).cross(&(x(cycle[2]) - x(cycle[0]))),
        _ => (x(cycle[2]) - x(cycle[0])).cross(&(x(cycle[3]) - x(cycle[1]))),
    };
    let corners = s.kind.counts().0;
    let centre = (0..corners).map(x).sum::<Vector3<f64>>() / corners as f64;
    let face_centre = cycle.iter().map(|&i| x(i)).sum::<Vector3<f64>>() / cycle.len() as f64;
    if n.dot(&(face_centre - centre)) > 0.0 {
        cycle[1..].reverse();
    }
    let mut out: Vec<u32> = cycle.iter().map(|&i| ids[i]).collect();
    if ids.len() > corners {
        let kind = SolidKind::from_grids(family(s.kind), ids.len()).map_err(|e| e.to_string())?;
        for k in 0..cycle.len() {
            let (i, j) = (cycle[k], cycle[(k + 1) % cycle.len()]);
            let mid = kind
                .midside_edges()
                .iter()
                .position(|&(p, q)| (p, q) == (i, j) || (p, q) == (j, i))
                .ok_or("a face edge has no midside grid")?;
            out.push(ids[corners + mid]);
        }
    }
    Ok(out)
}
