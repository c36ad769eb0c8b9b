//! `CQUAD4` and `CTRIA3`: shell elements.
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | CQUAD4 | EID | PID | G1 | G2 | G3 | G4 | THETA or MCID | ZOFFS |
//! | | | TFLAG | T1 | T2 | T3 | T4 | | |
//! | CTRIA3 | EID | PID | G1 | G2 | G3 | THETA or MCID | ZOFFS | |
//! | | | TFLAG | T1 | T2 | T3 | | | |
//!
//! - `PID`: a `PSHELL` or `PCOMP` (blank = EID).
//! - Field `THETA or MCID`: a real is the material angle in degrees from the element x
//!   axis; an integer is a coordinate system whose x axis, projected on the element,
//!   gives the material x axis. Blank = 0.0.
//! - `ZOFFS`: offset of the reference plane from the grid plane along the element normal.
//! - `Ti`: membrane thickness at grid Gi (>= 0, not all zero; blank = the PSHELL's T);
//!   `TFLAG` = 0 or blank:
//!   `Ti` are thicknesses, 1: ratios to the PSHELL's T. The thickness varies with the shape
//!   functions between the corners (stiffness and mass at each integration point: membrane and
//!   transverse shear as `t`, bending as `t^3`, 12I/T^3 and TS/T kept). With a PCOMP the
//!   corner thicknesses have no effect (a warning).
//! - CQUAD4 `G1..G4` in order around the element. An interior angle of 180 degrees or more
//!   (a grid on the line of its neighbours, a re-entrant corner) is a warning at that grid
//!   (MSC's GEOMCHECK only warns; MYSTRAN forms such elements): the element is formed while
//!   its Jacobian is positive at the 2x2 Gauss points, else it is refused.
//!
//! Example: `CQUAD4, 7, 1, 11, 12, 13, 14` with continuation `, , , 0.02, 0.01, 0.01, 0.02`
//! (tapered from 0.02 at G1, G4 to 0.01 at G2, G3).

use super::reader::CardReader;
use super::CardId;
use crate::deck::Value;

#[derive(Clone, Debug, PartialEq)]
pub enum MaterialAxis {
    /// Angle in degrees from the element x axis.
    Theta(f64),
    /// A coordinate system whose x axis gives the material direction.
    Mcid(u32),
}

#[derive(Clone, Debug, PartialEq)]
pub struct CShell {
    pub eid: u32,
    pub pid: u32,
    /// 3 or 4 grids.
    pub g: Vec<u32>,
    pub axis: MaterialAxis,
    pub zoffs: f64,
    /// Corner thicknesses T1..TN when given (blank = the property's T).
    pub t: Vec<Option<f64>>,
    /// TFLAG = 1: `t` are ratios to the PSHELL's T (else thicknesses).
    pub relative: bool,
    /// Read from one of NASTRAN-95's plates (CQUAD1 ... CTRBSC): no drilling stiffness, as
    /// theirs has none (their decks hold R3 by GRDSET or leave it to the singularity
    /// processing), so no PARAM K6ROT tie.
    pub without_drilling: bool,
    pub card: CardId,
}

impl CShell {
    pub fn parse(r: &mut CardReader, card: CardId, corners: usize) -> CShell {
        let eid = r.id(2, "EID");
        let pid = r.opt_id(3, "PID").unwrap_or(eid);
        let names = ["G1", "G2", "G3", "G4"];
        let g: Vec<u32> = (0..corners).map(|i| r.id(4 + i, names[i])).collect();
        for i in 0..corners {
            for j in 0..i {
                if g[i] == g[j] && g[i] != 0 {
                    r.error(
                        4 + i,
                        names[i],
                        format!("grid {} appears twice", g[i]),
                        "repeated grid",
                    );
                }
            }
        }
        let p = 4 + corners;
        let axis = material_axis(r, p);
        let zoffs = r.real_or(p + 1, "ZOFFS", 0.0);
        if corners == 3 {
            r.no_more(9);
        }
        let (t, relative) = corner_thicknesses(r, 14, 13, corners);
        r.no_more(14 + corners);
        CShell {
            eid,
            pid,
            g,
            axis,
            zoffs,
            t,
            relative,
            without_drilling: false,
            card,
        }
    }
}

/// The THETA or MCID field at `pos`: a real is an angle, an integer a coordinate system.
pub(super) fn material_axis(r: &mut CardReader, pos: usize) -> MaterialAxis {
    match r.int_or_real(pos, "THETA/MCID") {
        Value::Int(_) => MaterialAxis::Mcid(r.id_or_zero(pos, "MCID")),
        Value::Real(t) => MaterialAxis::Theta(t),
        _ => MaterialAxis::Theta(0.0),
    }
}

/// Corner thicknesses T1..TN from field `first` and TFLAG at `tflag_pos`: the values and
/// whether they are ratios to the property's T (TFLAG = 1).
pub(super) fn corner_thicknesses(
    r: &mut CardReader,
    first: usize,
    tflag_pos: usize,
    corners: usize,
) -> (Vec<Option<f64>>, bool) {
    let tflag = r.int_or(tflag_pos, "TFLAG", 0);
    if tflag != 0 && tflag != 1 {
        r.error(
            tflag_pos,
            "TFLAG",
            format!("TFLAG = {tflag}: must be 0 (thicknesses) or 1 (ratios to T)"),
            "must be blank, 0 or 1",
        );
    }
    let tnames = ["T1", "T2", "T3", "T4"];
    let t = (0..corners)
        .map(|i| r.opt_real(first + i, tnames[i]))
        .collect();
    (t, tflag == 1)
}
