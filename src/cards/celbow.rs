//! `CELBOW`, `PELBOW`: NASTRAN-95's curved beam (pipe elbow), a circular arc of radius R and
//! angle BETA between two grids.
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | CELBOW | EID | PID | GA | GB | X1 | X2 | X3 | 1 |
//! | PELBOW | PID | MID | A | I1 | I2 | J | NSM | |
//! | | r1 | TH1 | r2 | TH2 | r3 | TH3 | r4 | TH4 |
//! | | K1 | K2 | C | KX | KY | KZ | R | BETA |
//!
//! - `CELBOW`: `X1, X2, X3` the vector v from GA towards the centre of curvature, in GA's
//!   displacement system. The element axes (at end A, for both ends) are NASTRAN-95's: y
//!   along v, z = (GB - GA) x v, x = y x z (the tangent at A). Field 9 must be 1 (or blank).
//! - `PELBOW`: `MID` a `MAT1`; `A` (> 0) area; `I1` the moment of inertia for bending in
//!   plane 1 (the plane of the arc), `I2` out of it, `J` the torsion constant; `NSM` mass per
//!   length. `R` (> 0) and `BETA` (degrees, 0 < BETA < 180) are the arc's radius and angle:
//!   the element takes its length R BETA from them, not from the grids. `KX, KY, KZ`
//!   (blank or below 1e-8: 1) divide J, I2 and I1 (flexibility factors); `K1, K2` are the
//!   shear area factors as NASTRAN-95 reads them (blank or below 1e-8: 1; above 1: 1/K),
//!   giving the shear flexibilities R / (2 K1 G A) in the plane and R / (K2 G A) out of it
//!   per radian, as KELBOW forms them. `ri, THi` and `C` (stress recovery) are read and have
//!   no effect: the elbow's forces and stresses are not recovered (a warning when asked).
//! - The stiffness is the inverse of NASTRAN-95's closed-form flexibility of the arc
//!   clamped at A (axial, shear, torsion and bending), with the rigid-body equilibrium of the
//!   arc for end A. The mass is NASTRAN-95's: half of (rho A + NSM) R BETA lumped on the
//!   translations of each end. As NASTRAN-95 (message 4015), the elbow takes no thermal load
//!   (a warning when a temperature load meets an elbow).

use super::reader::CardReader;
use super::CardId;

#[derive(Clone, Debug, PartialEq)]
pub struct CElbow {
    pub eid: u32,
    pub pid: u32,
    pub ga: u32,
    pub gb: u32,
    pub v: [f64; 3],
    pub card: CardId,
}

impl CElbow {
    pub fn parse(r: &mut CardReader, card: CardId) -> CElbow {
        let eid = r.id(2, "EID");
        let pid = r.id(3, "PID");
        let ga = r.id(4, "GA");
        let gb = r.id(5, "GB");
        let v = [
            r.real(6, "X1"),
            r.real_or(7, "X2", 0.0),
            r.real_or(8, "X3", 0.0),
        ];
        let flag = r.int_or(9, "1", 1);
        if flag != 1 {
            r.error(
                9,
                "1",
                format!("field 9 = {flag}"),
                "must be 1 (the vector form)",
            );
        }
        r.no_more(10);
        if r.ok() && ga == gb {
            r.error(
                5,
                "GB",
                "GA and GB are the same grid",
                "must differ from GA",
            );
        }
        if r.ok() && v.iter().all(|x| *x == 0.0) {
            r.error(
                6,
                "X1",
                "the vector v is zero",
                "v points from GA to the centre",
            );
        }
        CElbow {
            eid,
            pid,
            ga,
            gb,
            v,
            card,
        }
    }
}

/// The section and arc of a PELBOW (factors as the card gives them; see the module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct PElbow {
    pub pid: u32,
    pub mid: u32,
    pub a: f64,
    pub i1: f64,
    pub i2: f64,
    pub j: f64,
    pub nsm: f64,
    pub k1: f64,
    pub k2: f64,
    pub kx: f64,
    pub ky: f64,
    pub kz: f64,
    pub radius: f64,
    pub beta_deg: f64,
    pub card: CardId,
}

impl PElbow {
    pub fn parse(r: &mut CardReader, card: CardId) -> PElbow {
        let pid = r.id(2, "PID");
        let mid = r.id(3, "MID");
        let a = r.real(4, "A");
        if r.ok() && a <= 0.0 {
            r.error(4, "A", format!("A = {a}"), "must be > 0.0");
        }
        let i1 = r.real_or(5, "I1", 0.0);
        let i2 = r.real_or(6, "I2", 0.0);
        let j = r.real_or(7, "J", 0.0);
        let nsm = r.real_or(8, "NSM", 0.0);
        r.no_more_until(9, 12);
        // r1, TH1 .. r4, TH4 and C: stress recovery (not recovered).
        for pos in 12..=19 {
            r.opt_real(pos, "ri, THi");
        }
        let k1 = r.real_or(22, "K1", 1.0);
        let k2 = r.real_or(23, "K2", 1.0);
        r.opt_real(24, "C");
        let kx = r.real_or(25, "KX", 1.0);
        let ky = r.real_or(26, "KY", 1.0);
        let kz = r.real_or(27, "KZ", 1.0);
        let radius = r.real(28, "R");
        if r.ok() && radius <= 0.0 {
            r.error(28, "R", format!("R = {radius}"), "must be > 0.0");
        }
        let beta_deg = r.real(29, "BETA");
        if r.ok() && !(beta_deg > 0.0 && beta_deg < 180.0) {
            r.error(
                29,
                "BETA",
                format!("BETA = {beta_deg}"),
                "must be between 0 and 180 degrees",
            );
        }
        for (pos, name, x) in [(5, "I1", i1), (6, "I2", i2), (7, "J", j)] {
            if r.ok() && x <= 0.0 {
                r.error(pos, name, format!("{name} = {x}"), "must be > 0.0");
            }
        }
        r.no_more(30);
        PElbow {
            pid,
            mid,
            a,
            i1,
            i2,
            j,
            nsm,
            k1,
            k2,
            kx,
            ky,
            kz,
            radius,
            beta_deg,
            card,
        }
    }
}
