//! NASTRAN-95's harmonic solid rings of the axisymmetric model (AXIC): `CTRAPAX`, `CTRIAAX`
//! with `PTRAPAX`, `PTRIAAX`, and the ring pressure `PRESAX` (User's Manual, bulk data;
//! Theoretical Manual 5.11).
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | CTRAPAX | EID | PID | R1 | R2 | R3 | R4 | TH | |
//! | CTRIAAX | EID | PID | R1 | R2 | R3 | TH | | |
//! | PTRAPAX | PID | | MID | PHI1 | PHI2 | PHI3 | PHI4 | PHI5 |
//! | | PHI6 | ... | PHI13 | | | | | |
//! | | PHI14 | | | | | | | |
//! | PTRIAAX | PID | | MID | PHI1 | ... | PHI5 | | |
//! | PRESAX | SID | P | RID1 | RID2 | PHI1 | PHI2 | | |
//!
//! - `CTRAPAX`: a ring of trapezoidal cross-section on the RINGAX rings R1..R4,
//!   counterclockwise in the r-z plane from the lower inner corner, R1-R2 and R4-R3 parallel
//!   to r (the checks and the displacement field of `CTRAPRG`: bilinear in r and z); the
//!   ratio of the largest to the smallest radius must not exceed 10. `CTRIAAX`: a ring of
//!   triangular cross-section on R1..R3, counterclockwise (linear field). Each harmonic n of
//!   AXIC is formed on its own: u_r = U cos(n phi), u_phi = V sin(n phi), u_z = W cos(n phi)
//!   on the rings' harmonic-n components 1, 2, 3 (the rotations take nothing: constrain them,
//!   as NASTRAN-95 decks do with RINGAX PS = 456). As NASTRAN-95 does, the harmonic-0 matrix
//!   carries the integral over 2 pi (with V the torsion), the others over pi; a CTRIAAX whose
//!   radial extent is at most a tenth of its smallest radius has its stiffness integrated at
//!   the centroid, as N95's TRIAAX does. Mass: PARAM COUPMASS > 0 the consistent mass, else
//!   N95's lumped mass (rho times the mean corner radius times the cross-section area
//!   times the harmonic factor, shared equally by the corners' three translations).
//! - `TH`: material orientation angle (degrees) in the r-z plane.
//! - `PTRAPAX`, `PTRIAAX`: MID a `MAT1` (E, NU, G, RHO). PHIi (stress recovery azimuths) are
//!   read and have no effect: the rings' stresses and forces are not recovered (a warning
//!   when asked for). A CTRAPAX takes a PTRAPAX, a CTRIAAX a PTRIAAX.
//! - `PRESAX`: the pressure P on the conical surface between rings RID1 and RID2 over the
//!   azimuths PHI1..PHI2 (degrees, PHI1 != PHI2), applied as NASTRAN-95's PRESAX applies
//!   it: on harmonic n the generalized force P L (sin(n PHI2) - sin(n PHI1)) / n (P L (PHI2 -
//!   PHI1) for n = 0, PHI in radians), L the distance between the rings, times (cos psi,
//!   -sin psi) in (r, z) with sin psi = (r2 - r1) / L, cos psi = (z2 - z1) / L, shared
//!   r1 / 3 + r2 / 6 to RID1 and r1 / 6 + r2 / 3 to RID2.

use super::reader::CardReader;
use super::CardId;

/// CTRAPAX (four rings) or CTRIAAX (three).
#[derive(Clone, Debug, PartialEq)]
pub struct CRingax {
    pub eid: u32,
    pub pid: u32,
    pub rings: Vec<u32>,
    pub theta: f64,
    pub card: CardId,
}

impl CRingax {
    /// The property card a ring element takes.
    pub fn property_name(&self) -> &'static str {
        if self.rings.len() == 4 {
            "PTRAPAX"
        } else {
            "PTRIAAX"
        }
    }

    /// `corners` = 4 for CTRAPAX, 3 for CTRIAAX.
    pub fn parse(r: &mut CardReader, card: CardId, corners: usize) -> CRingax {
        let eid = r.id(2, "EID");
        let pid = r.id(3, "PID");
        let names = ["R1", "R2", "R3", "R4"];
        let rings: Vec<u32> = (0..corners).map(|i| r.id(4 + i, names[i])).collect();
        for i in 0..corners {
            if rings[..i].contains(&rings[i]) && rings[i] != 0 {
                r.error(
                    4 + i,
                    names[i],
                    format!("ring {} appears twice", rings[i]),
                    "repeated ring",
                );
            }
        }
        let theta = r.real_or(4 + corners, "TH", 0.0);
        r.no_more(5 + corners);
        CRingax {
            eid,
            pid,
            rings,
            theta,
            card,
        }
    }
}

/// PTRAPAX or PTRIAAX (the same fields).
#[derive(Clone, Debug, PartialEq)]
pub struct PRingax {
    pub pid: u32,
    pub mid: u32,
    /// `PTRAPAX` or `PTRIAAX`.
    pub name: &'static str,
    pub card: CardId,
}

impl PRingax {
    pub fn parse(r: &mut CardReader, card: CardId, name: &'static str) -> PRingax {
        let pid = r.id(2, "PID");
        r.no_more_until(3, 4);
        let mid = r.id(4, "MID");
        // PHI1..PHI14: stress recovery azimuths (no stresses are recovered).
        for pos in (5..=9).chain(12..=19).chain([22]) {
            r.opt_real(pos, "PHIi");
        }
        r.no_more(23);
        PRingax {
            pid,
            mid,
            name,
            card,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Presax {
    pub sid: u32,
    pub p: f64,
    pub rings: [u32; 2],
    pub phi_deg: [f64; 2],
    pub card: CardId,
}

impl Presax {
    pub fn parse(r: &mut CardReader, card: CardId) -> Presax {
        let sid = r.id(2, "SID");
        let p = r.real(3, "P");
        let rings = [r.id(4, "RID1"), r.id(5, "RID2")];
        let phi_deg = [r.real(6, "PHI1"), r.real(7, "PHI2")];
        r.no_more(8);
        if r.ok() && rings[0] == rings[1] {
            r.error(
                5,
                "RID2",
                "RID1 and RID2 are the same ring",
                "must differ from RID1",
            );
        }
        if r.ok() && phi_deg[0] == phi_deg[1] {
            r.error(
                7,
                "PHI2",
                "PHI1 and PHI2 are equal",
                "must differ from PHI1",
            );
        }
        Presax {
            sid,
            p,
            rings,
            phi_deg,
            card,
        }
    }

    /// The generalized (radial, axial) forces of harmonic `n` on RID1 and RID2, the rings at
    /// (r, z) `a` and `b`; `None` when the rings coincide.
    pub fn harmonic_forces(&self, n: u32, a: [f64; 2], b: [f64; 2]) -> Option<[[f64; 2]; 2]> {
        let l = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        if l == 0.0 || !l.is_finite() {
            return None;
        }
        let [p1, p2] = self.phi_deg.map(f64::to_radians);
        let angular = if n == 0 {
            p2 - p1
        } else {
            let x = f64::from(n);
            ((x * p2).sin() - (x * p1).sin()) / x
        };
        let pr = angular * self.p * l;
        let (sin_psi, cos_psi) = ((b[0] - a[0]) / l, (b[1] - a[1]) / l);
        let share = [a[0] / 3.0 + b[0] / 6.0, a[0] / 6.0 + b[0] / 3.0];
        Some(share.map(|s| [pr * cos_psi * s, -pr * sin_psi * s]))
    }
}
