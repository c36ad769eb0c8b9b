//! Solid elements `CHEXA`, `CPENTA`, `CTETRA` and their property `PSOLID`.
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | CHEXA | EID | PID | G1 | G2 | G3 | G4 | G5 | G6 |
//! | | G7 | G8 | G9 | G10 | G11 | G12 | G13 | G14 |
//! | | G15 | G16 | G17 | G18 | G19 | G20 | | |
//! | CPENTA | EID | PID | G1 | G2 | G3 | G4 | G5 | G6 |
//! | | G7 | ... | G14 | | | | | |
//! | | G15 | | | | | | | |
//! | CTETRA | EID | PID | G1 | G2 | G3 | G4 | G5 | G6 |
//! | | G7 | G8 | G9 | G10 | | | | |
//! | PSOLID | PID | MID | CORDM | IN | STRESS | ISOP | FCTN | |
//!
//! - CHEXA: 8 corner grids (G1-G4 a face, G5-G8 the opposite one, G5 above G1) or 20 with
//!   the midside grids; CPENTA: 6 or 15; CTETRA: 4 or 10 (the Quick Reference Guide's
//!   orders; formulations in `docs/elements.md`). Midside grids are all given or none.
//! - PSOLID: MID a MAT1 or MAT9; CORDM the material system (0 or blank = basic, a
//!   rectangular CORDi; -1 = the element system, accepted for MAT1 only); IN, STRESS, ISOP
//!   (integration network and scheme) are read and do not change the formulation, with a
//!   warning when given; FCTN = SMECH (structural) only.

use super::reader::CardReader;
use super::CardId;
use crate::diag::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolidCard {
    Hexa,
    Penta,
    Tetra,
}

impl SolidCard {
    /// (corner grids, grids with the midside ones).
    pub fn counts(self) -> (usize, usize) {
        match self {
            SolidCard::Hexa => (8, 20),
            SolidCard::Penta => (6, 15),
            SolidCard::Tetra => (4, 10),
        }
    }
}

/// Which card family formed the element, and so what `pid` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolidForm {
    /// MSC's CHEXA, CPENTA, CTETRA: `pid` is a PSOLID.
    Psolid,
    /// NASTRAN-95's CHEXA1 (5 tetrahedra) or CHEXA2 (`overlapping`: 10 at half stiffness):
    /// `pid` is the MID of a MAT1 (the card has no property).
    Tetrahedra { overlapping: bool },
    /// NASTRAN-95's isoparametric CIHEX1/2/3: `pid` is a PIHEX; the grids are held in
    /// smartase's order (see `n95_solids`).
    Ihex,
}

#[derive(Clone, Debug, PartialEq)]
pub struct CSolid {
    pub eid: u32,
    pub pid: u32,
    pub kind: SolidCard,
    pub form: SolidForm,
    /// The grids in card order (corners, then the midside ones when given).
    pub g: Vec<(u32, Span)>,
    pub card: CardId,
}

/// Field position of grid `i` (0-based): G1-G6 in fields 4-9, then 8 per continuation.
pub(crate) fn grid_pos(i: usize) -> usize {
    if i < 6 {
        4 + i
    } else {
        let k = i - 6;
        10 * (1 + k / 8) + 2 + k % 8
    }
}

impl CSolid {
    pub fn parse(r: &mut CardReader, card: CardId, kind: SolidCard) -> CSolid {
        let eid = r.id(2, "EID");
        let pid = r.opt_id(3, "PID").unwrap_or(eid);
        let (corners, all) = kind.counts();
        let mut g = Vec::new();
        let mut blank = Vec::new();
        for i in 0..all {
            let pos = grid_pos(i);
            let name = format!("G{}", i + 1);
            match r.opt_int(pos, &name) {
                None | Some(0) => {
                    if i < corners {
                        r.error(
                            pos,
                            &name,
                            "a corner grid is required",
                            "corner grid missing",
                        );
                    }
                    blank.push(i);
                }
                Some(_) => {
                    let id = r.id(pos, &name);
                    if g.iter().any(|&(x, _)| x == id) {
                        r.error(
                            pos,
                            &name,
                            format!("grid {id} appears twice"),
                            "repeated grid",
                        );
                    }
                    g.push((id, r.span(pos)));
                }
            }
        }
        r.no_more(grid_pos(all));
        let midside = g.len().saturating_sub(corners);
        if midside > 0 && midside < all - corners && r.ok() {
            let first = blank
                .iter()
                .copied()
                .find(|&i| i >= corners)
                .unwrap_or(corners);
            r.error(
                grid_pos(first),
                &format!("G{}", first + 1),
                format!(
                    "{midside} of the {} midside grids are given: smartase needs all or none",
                    all - corners
                ),
                "midside grid missing",
            );
        }
        CSolid {
            eid,
            pid,
            kind,
            form: SolidForm::Psolid,
            g,
            card,
        }
    }

    pub fn grids(&self) -> Vec<u32> {
        self.g.iter().map(|g| g.0).collect()
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct PSolid {
    pub pid: u32,
    pub mid: u32,
    /// CORDM: `Some(cid)` (0 = basic) or `None` for -1, the element system.
    pub cordm: Option<u32>,
    pub card: CardId,
}

/// A CORDM field: `Some(cid)` (blank or 0 = basic), `None` for -1 (the element system).
pub(crate) fn cordm_field(r: &mut CardReader, pos: usize) -> Option<u32> {
    match r.opt_int(pos, "CORDM") {
        None | Some(0) => Some(0),
        Some(-1) => None,
        Some(c) if c > 0 && c < 100_000_000 => Some(c as u32),
        Some(c) => {
            r.error(
                pos,
                "CORDM",
                format!("{c} is not -1, 0 or a system ID"),
                "bad CORDM",
            );
            Some(0)
        }
    }
}

impl PSolid {
    pub fn parse(r: &mut CardReader, card: CardId) -> PSolid {
        let pid = r.id(2, "PID");
        let mid = r.id(3, "MID");
        let cordm = cordm_field(r, 4);
        for (pos, name) in [(5, "IN"), (6, "STRESS"), (7, "ISOP")] {
            if !r.text_at(pos).is_empty() {
                r.warn(
                    pos,
                    format!(
                        "{name} is ignored: the element formulation of docs/elements.md is used"
                    ),
                    "read, no effect",
                );
            }
        }
        if let Some(f) = r.opt_text(8, "FCTN") {
            if !f.eq_ignore_ascii_case("SMECH") && !f.eq_ignore_ascii_case("SMEC") {
                r.error(
                    8,
                    "FCTN",
                    format!("FCTN = {f}: only structural solids (SMECH)"),
                    "not supported",
                );
            }
        }
        r.no_more(9);
        PSolid {
            pid,
            mid,
            cordm,
            card,
        }
    }
}
