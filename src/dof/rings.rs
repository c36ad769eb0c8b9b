//! NASTRAN-95's axisymmetric rings (CTRAPRG, CTRIARG) -> the element library's inputs and
//! K_gg, M_gg terms: the 2 x 2 (radial x, axial z) blocks of each grid go to T1 and T3 in
//! basic, then to the grids' displacement systems.

use nalgebra::{DMatrix, DVector};

use super::assemble::Triplets;
use super::elements::ElementBuilder;
use super::gset::GSet;
use super::DofError;
use crate::cards::ring::CRing;
use crate::fem::materials::Isotropic;
use crate::fem::ring::{Ring, RingMaterial};
use crate::model::Model;

fn fem_err(e: &CRing) -> impl Fn(crate::fem::FemError) -> DofError + '_ {
    move |x| DofError::new(e.card, None, format!("element {}: {x}", e.eid))
}

/// A ring card as the element library's input (grids must lie in the basic x-z plane).
pub fn ring(b: &ElementBuilder, m: &Model, e: &CRing) -> Result<Ring, DofError> {
    let Some(mat) = b.mat1(e.mid, e.eid)? else {
        return Err(DofError::new(
            e.card,
            Some(e.mid_pos),
            format!("element {}: material {} must be a MAT1", e.eid, e.mid),
        ));
    };
    let iso = Isotropic::from_mat1(mat.e, mat.g, mat.nu, mat.rho).map_err(fem_err(e))?;
    let mut r = Vec::with_capacity(e.g.len());
    let mut z = Vec::with_capacity(e.g.len());
    for (i, id) in e.g.iter().enumerate() {
        let x = m.grid_xyz.get(id).copied().unwrap_or_default();
        let size = x.norm().max(1e-300);
        if x.y.abs() > 1e-9 * size {
            return Err(DofError::new(
                e.card,
                Some(3 + i),
                format!(
                    "element {}: grid {id} has y = {} in basic: ring grids lie in the x-z plane",
                    e.eid, x.y
                ),
            ));
        }
        r.push(x.x);
        z.push(x.z);
    }
    Ok(Ring {
        r,
        z,
        theta_deg: e.theta,
        mat: RingMaterial::of(&iso, mat.a),
    })
}

/// Spread a (u, w)-per-grid matrix to six basic DOFs per grid (T1, T3).
pub fn to_basic(k: &DMatrix<f64>, n: usize) -> DMatrix<f64> {
    let map = |i: usize| 6 * (i / 2) + if i % 2 == 0 { 0 } else { 2 };
    let mut out = DMatrix::zeros(6 * n, 6 * n);
    for i in 0..2 * n {
        for j in 0..2 * n {
            out[(map(i), map(j))] = k[(i, j)];
        }
    }
    out
}

/// The same for a vector.
pub fn vector_to_basic(f: &DVector<f64>, n: usize) -> DVector<f64> {
    let mut out = DVector::zeros(6 * n);
    for i in 0..2 * n {
        out[6 * (i / 2) + if i % 2 == 0 { 0 } else { 2 }] = f[i];
    }
    out
}

/// A ring's K_gg and M_gg terms (consistent mass, as NASTRAN-95 forms it).
pub fn assemble(
    b: &ElementBuilder,
    m: &Model,
    g: &GSet,
    e: &CRing,
    k: &mut Triplets,
    mm: &mut Triplets,
) -> Result<(), DofError> {
    let el = ring(b, m, e)?;
    let n = e.g.len();
    let kel = crate::fem::ring::ring_stiffness(&el).map_err(fem_err(e))?;
    let mel = crate::fem::ring::ring_mass(&el).map_err(fem_err(e))?;
    k.add_grids(g, &e.g, &to_basic(&kel, n));
    mm.add_grids(g, &e.g, &to_basic(&mel, n));
    Ok(())
}
