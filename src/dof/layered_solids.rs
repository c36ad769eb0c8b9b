//! PCOMPS layered solids -> the plies' layers of the element (see [`crate::cards::pcomps`]):
//! ply `i` fills the natural thickness coordinate from `-1 + 2 sum_{j<i} t_j / T` to
//! `-1 + 2 sum_{j<=i} t_j / T`, with its material's C rotated from the ply axes into basic.

use nalgebra::{Matrix3, Matrix6, Vector3};

use super::solids::error;
use super::DofError;
use crate::cards::csolid::CSolid;
use crate::cards::pcomps::PComps;
use crate::fem::solid::{self, SolidElement};
use crate::model::{Material, Model};

/// A ply's layer: `(zeta0, zeta1, C in basic)`.
pub type Layer = (f64, f64, Matrix6<f64>);

/// Rows: ply x, y, z in basic. Ply z is the thickness direction `n`; ply x the CORDM axis 1
/// projected on the ply plane and turned by `theta` about `n`.
fn ply_axes(axis1: &Vector3<f64>, n: &Vector3<f64>, theta_deg: f64) -> Option<Matrix3<f64>> {
    let x0 = axis1 - n * axis1.dot(n);
    if x0.norm() < 1e-6 * axis1.norm() {
        return None;
    }
    let x0 = x0.normalize();
    let y0 = n.cross(&x0);
    let (s, c) = theta_deg.to_radians().sin_cos();
    let x = x0 * c + y0 * s;
    let y = n.cross(&x);
    Some(Matrix3::from_rows(&[
        x.transpose(),
        y.transpose(),
        n.transpose(),
    ]))
}

/// The layers `(zeta0, zeta1, C in basic)` of element `s` with PCOMPS `p`, and the
/// thickness-averaged density; MAT1 plies at the material temperature `t` (MATT1).
pub fn layers(
    m: &Model,
    s: &CSolid,
    p: &PComps,
    el: &SolidElement,
    t: Option<f64>,
) -> Result<(Vec<Layer>, f64), DofError> {
    let total: f64 = p.plies.iter().map(|x| x.t).sum();
    let n = solid::thickness_direction(el).map_err(|e| error(s, e))?;
    let centre = el.centroid();
    let axis1 = match p.cordm {
        Some(cid) if cid != 0 => match m.systems.get(&cid) {
            Some(sys) => sys.basis_at(&centre).column(0).into_owned(),
            None => Vector3::x(), // reported by the cross-reference check
        },
        _ => Vector3::x(),
    };
    let mut out = Vec::new();
    let mut rho_t = 0.0;
    let mut z = -1.0;
    for ply in &p.plies {
        let dz = 2.0 * ply.t / total;
        let (c, rho) = match m.materials.get(&ply.mid) {
            Some(Material::Iso(x)) => {
                let x = &super::temperatures::mat1_at(m, x, t, s.eid)?;
                let iso = crate::fem::materials::Isotropic::from_mat1(x.e, x.g, x.nu, x.rho)
                    .map_err(|e| error(s, e))?;
                let c = solid::material::isotropic_mat1(&iso).map_err(|e| error(s, e))?;
                (c, x.rho)
            }
            Some(Material::Aniso3d(x)) => {
                if p.cordm.is_none() {
                    return Err(error(
                        s,
                        format!("PCOMPS {}: CORDM = -1 (the element system) with a MAT9 ply is not supported", p.pid),
                    ));
                }
                let r = ply_axes(&axis1, &n, ply.theta_deg).ok_or_else(|| {
                    error(
                        s,
                        format!("PCOMPS {}: the CORDM system's axis 1 is along the element's thickness direction; it gives no ply x axis", p.pid),
                    )
                })?;
                let c = solid::material::from_mat9(&x.g).map_err(|e| error(s, e))?;
                (solid::material::rotate(&c, &r), x.rho)
            }
            _ => {
                return Err(error(
                    s,
                    format!(
                        "PCOMPS {} ply material {} must be a MAT1 or MAT9",
                        p.pid, ply.mid
                    ),
                ))
            }
        };
        out.push((z, z + dz, c));
        rho_t += rho * ply.t;
        z += dz;
    }
    if let Some(last) = out.last_mut() {
        last.1 = 1.0;
    }
    Ok((out, rho_t / total))
}
