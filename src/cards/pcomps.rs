//! `PCOMPS` (NX, MSC): the layered composite property of the solid elements CHEXA and
//! CPENTA.
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | PCOMPS | PID | CORDM | PSDIR | SB | NB | TREF | GE | |
//! | | GPLYID1 | MID1 | T1 | THETA1 | FT1 | IFT1 | SOUT1 | (9) |
//! | | GPLYID2 | MID2 | T2 | THETA2 | FT2 | IFT2 | SOUT2 | (9) |
//!
//! - One ply per continuation, ply 1 at the bottom. The plies are stacked through the
//!   element's thickness, its natural thickness direction from the face G1-G2-G3(-G4) to
//!   the face G5-G6-G7(-G8) (G4-G5-G6 of a CPENTA), each filling the fraction `Ti / sum T`
//!   of it (NX scales the plies to the element's own thickness). A blank Ti or MIDi repeats
//!   the ply below (ply 1 needs both). GPLYIDi: a positive integer unique on the card.
//! - MIDi: a MAT1 or a MAT9. A MAT9's matrix is given in the ply axes: ply x is the CORDM
//!   system's axis 1 projected onto the ply plane (normal to the thickness direction) and
//!   turned by THETAi (degrees) about the thickness direction; ply z is the thickness
//!   direction. `CORDM` blank or 0 = basic, -1 (the element system) is accepted with MAT1
//!   plies only.
//! - `PSDIR` (the material axis that gives ply x and the one along the stack): `13` (the
//!   default) only; other values are an error at the field.
//! - `SB`, `NB`, `GE`, FTi, IFTi, SOUTi and field 9 of a ply (NX writes `ABS` there) are
//!   read and not used; `TREF` is read, and thermal loads on PCOMPS elements are an error.
//! - Mass: the ply densities averaged over the ply thicknesses.

use super::reader::CardReader;
use super::CardId;

#[derive(Clone, Debug, PartialEq)]
pub struct SolidPly {
    pub gplyid: u32,
    pub mid: u32,
    pub t: f64,
    pub theta_deg: f64,
    /// Field position of the ply's MID (for reference errors).
    pub pos: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub struct PComps {
    pub pid: u32,
    /// `Some(cid)` (0 = basic), `None` = -1 (the element system).
    pub cordm: Option<u32>,
    pub tref: f64,
    pub plies: Vec<SolidPly>,
    pub card: CardId,
}

impl PComps {
    pub fn parse(r: &mut CardReader, card: CardId) -> PComps {
        let pid = r.id(2, "PID");
        let cordm = super::csolid::cordm_field(r, 3);
        let psdir = r.opt_int(4, "PSDIR").unwrap_or(13);
        if psdir != 13 {
            let known = [12, 21, 23, 31, 32].contains(&psdir);
            let why = if known {
                format!("PSDIR {psdir} is not supported: only 13 (ply x from material axis 1, plies stacked through the element's thickness)")
            } else {
                format!("PSDIR {psdir} is not one of 12, 13, 21, 23, 31, 32")
            };
            r.error(4, "PSDIR", why, "not supported");
        }
        let _sb = r.opt_real(5, "SB");
        let _nb = r.opt_real(6, "NB");
        let tref = r.real_or(7, "TREF", 0.0);
        let ge = r.opt_real(8, "GE");
        for (pos, name, used) in [
            (5, "SB", true),
            (6, "NB", true),
            (8, "GE", ge.is_some_and(|g| g != 0.0)),
        ] {
            if used && !r.text_at(pos).is_empty() {
                let why = format!("{name} is ignored: smartase computes no failure indices or structural damping of a PCOMPS");
                r.warn(pos, why, "read, no effect");
            }
        }
        r.no_more_until(9, 10);
        let mut plies: Vec<SolidPly> = Vec::new();
        let mut row = 12;
        while row < r.end_pos() {
            if (0..8).all(|i| r.text_at(row + i).is_empty()) {
                row += 10;
                continue;
            }
            let n = plies.len() + 1;
            let gplyid = r.id(row, &format!("GPLYID{n}"));
            if plies.iter().any(|p| p.gplyid == gplyid) {
                r.error(
                    row,
                    &format!("GPLYID{n}"),
                    format!("global ply {gplyid} appears twice on the card"),
                    "repeated ply ID",
                );
            }
            let prev = plies.last().cloned();
            let mid = match (r.opt_id(row + 1, &format!("MID{n}")), &prev) {
                (Some(m), _) => m,
                (None, Some(p)) => p.mid,
                (None, None) => r.id(row + 1, "MID1"),
            };
            let t = match (r.opt_positive(row + 2, &format!("T{n}")), &prev) {
                (Some(t), _) => t,
                (None, Some(p)) => p.t,
                (None, None) => {
                    r.error(row + 2, "T1", "ply 1 needs its thickness", "blank T1");
                    1.0
                }
            };
            let theta_deg = r.real_or(row + 3, &format!("THETA{n}"), 0.0);
            let _ft = r.opt_text(row + 4, &format!("FT{n}"));
            let _ift = r.opt_text(row + 5, &format!("IFT{n}"));
            let sout = r.opt_choice(row + 6, &format!("SOUT{n}"), &["YES", "NO"]);
            let _ninth = r.opt_text(row + 7, "ply field 9");
            let ignored = [
                (
                    row + 4,
                    format!("FT{n}"),
                    "no ply failure indices are computed",
                ),
                (
                    row + 5,
                    format!("IFT{n}"),
                    "no interlaminar failure indices are computed",
                ),
                (
                    row + 6,
                    format!("SOUT{n}"),
                    "no ply stresses of solids are output",
                ),
                (
                    row + 7,
                    format!("field 9 of ply {n}"),
                    "the plies are scaled to the element's thickness",
                ),
            ];
            for (pos, name, why) in ignored {
                let no = pos == row + 6 && sout.as_deref() == Some("NO");
                if !r.text_at(pos).is_empty() && !no {
                    r.warn(pos, format!("{name} is ignored: {why}"), "read, no effect");
                }
            }
            plies.push(SolidPly {
                gplyid,
                mid,
                t,
                theta_deg,
                pos: row + 1,
            });
            row += 10;
        }
        if plies.is_empty() && r.ok() {
            r.error(2, "PID", "a PCOMPS needs at least one ply", "no plies");
        }
        PComps {
            pid,
            cordm,
            tref,
            plies,
            card,
        }
    }
}
