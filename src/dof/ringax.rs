//! NASTRAN-95's harmonic solid rings CTRAPAX, CTRIAAX -> K_gg and M_gg terms: for each
//! harmonic n of AXIC the matrices of `fem::ring_harmonic` on the rings' harmonic-n points,
//! whose components 1, 2, 3 are the ring's u_r, u_phi, u_z.

use nalgebra::DMatrix;

use super::assemble::Triplets;
use super::elements::ElementBuilder;
use super::gset::GSet;
use super::DofError;
use crate::cards::axisym::harmonic_point;
use crate::cards::ringax::CRingax;
use crate::fem::materials::Isotropic;
use crate::fem::ring::{Ring, RingMaterial};
use crate::fem::ring_harmonic::{harmonic_ring_mass, harmonic_ring_stiffness};
use crate::model::{Model, Property};

/// The element library's ring of a CTRAPAX / CTRIAAX.
fn ring(b: &ElementBuilder, m: &Model, e: &CRingax) -> Result<Ring, DofError> {
    let Some(Property::RingAx(p)) = m.properties.get(&e.pid) else {
        return Err(DofError::new(
            e.card,
            Some(3),
            format!("element {}: no {} {}", e.eid, e.property_name(), e.pid),
        ));
    };
    let Some(mat) = b.mat1(p.mid, e.eid)? else {
        return Err(DofError::new(
            p.card,
            Some(4),
            format!("{} {}: material {} must be a MAT1", p.name, p.pid, p.mid),
        ));
    };
    let iso = Isotropic::from_mat1(mat.e, mat.g, mat.nu, mat.rho)
        .map_err(|x| DofError::new(p.card, Some(4), format!("{} {}: {x}", p.name, p.pid)))?;
    let mut r = Vec::with_capacity(e.rings.len());
    let mut z = Vec::with_capacity(e.rings.len());
    for (i, id) in e.rings.iter().enumerate() {
        let Some(ring) = m.axisym.rings.get(id) else {
            return Err(DofError::new(
                e.card,
                Some(4 + i),
                format!("element {}: no RINGAX {id}", e.eid),
            ));
        };
        r.push(ring.r);
        z.push(ring.z);
    }
    Ok(Ring {
        r,
        z,
        theta_deg: e.theta,
        mat: RingMaterial::of(&iso, mat.a),
    })
}

/// Spread a (u_r, u_phi, u_z)-per-corner matrix to the six components of each point.
fn to_points(k: &DMatrix<f64>, corners: usize) -> DMatrix<f64> {
    let map = |i: usize| 6 * (i / 3) + i % 3;
    let mut out = DMatrix::zeros(6 * corners, 6 * corners);
    for i in 0..3 * corners {
        for j in 0..3 * corners {
            out[(map(i), map(j))] = k[(i, j)];
        }
    }
    out
}

/// A CTRAPAX / CTRIAAX's K_gg and M_gg terms over every harmonic of the model.
pub fn assemble(
    b: &ElementBuilder,
    m: &Model,
    g: &GSet,
    e: &CRingax,
    k: &mut Triplets,
    mm: &mut Triplets,
) -> Result<(), DofError> {
    let el = ring(b, m, e)?;
    let corners = e.rings.len();
    let form = b.mass_formulation();
    for n in m.axisym.harmonics() {
        let err = |x| DofError::new(e.card, None, format!("element {} harmonic {n}: {x}", e.eid));
        let kel = harmonic_ring_stiffness(&el, n).map_err(err)?;
        let mel = harmonic_ring_mass(&el, n, form).map_err(err)?;
        let points: Vec<u32> = e.rings.iter().map(|&r| harmonic_point(r, n)).collect();
        k.add_grids(g, &points, &to_points(&kel, corners));
        mm.add_grids(g, &points, &to_points(&mel, corners));
    }
    Ok(())
}
