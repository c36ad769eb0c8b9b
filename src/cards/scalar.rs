//! Scalar elements: `CELAS1`, `CELAS2` (springs), `CMASS1`, `CMASS2` (masses) and their
//! properties `PELAS`, `PMASS`.
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | CELAS1 | EID | PID | G1 | C1 | G2 | C2 | | |
//! | CELAS2 | EID | K | G1 | C1 | G2 | C2 | GE | S |
//! | CMASS1 | EID | PID | G1 | C1 | G2 | C2 | | |
//! | CMASS2 | EID | M | G1 | C1 | G2 | C2 | | |
//! | CELAS3 | EID | PID | S1 | S2 | | | | |
//! | CELAS4 | EID | K | S1 | S2 | | | | |
//! | CMASS3 | EID | PID | S1 | S2 | | | | |
//! | CMASS4 | EID | M | S1 | S2 | | | | |
//! | PELAS | PID1 | K1 | GE1 | S1 | PID2 | K2 | GE2 | S2 |
//! | PMASS | PID1 | M1 | PID2 | M2 | PID3 | M3 | PID4 | M4 |
//!
//! Each end is a grid with one component (1-6, in the grid's displacement system) or a
//! scalar point (component 0 or blank); CELAS3, CELAS4, CMASS3 and CMASS4 connect scalar
//! points only (S1, S2). A blank or zero point grounds that end. The element acts
//! on the difference u(G1,C1) - u(G2,C2).

use super::reader::{CardReader, Components};
use super::CardId;

/// One end of a scalar element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScalarEnd {
    pub g: u32,
    /// 0 for a scalar point, else 1-6.
    pub c: u8,
    /// Field position of G (for reference errors).
    pub pos: usize,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScalarKind {
    Spring,
    Mass,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ScalarValue {
    /// PELAS or PMASS ID.
    Pid(u32),
    /// The value given on the element (CELAS2 K, CMASS2 M).
    Value(f64),
}

#[derive(Clone, Debug, PartialEq)]
pub struct ScalarElement {
    pub kind: ScalarKind,
    pub eid: u32,
    pub value: ScalarValue,
    pub ends: Vec<ScalarEnd>,
    pub ge: f64,
    /// The card's form, 1-4 (CELAS1 .. CELAS4, CMASS1 .. CMASS4): the force tables name it.
    pub form: u8,
    pub card: CardId,
}

/// Field 3: the property ID (CELAS1/3, CMASS1/3; blank = EID) or the value (K or M).
fn value_field(r: &mut CardReader, eid: u32, kind: ScalarKind, with_pid: bool) -> ScalarValue {
    if with_pid {
        ScalarValue::Pid(r.opt_id(3, "PID").unwrap_or(eid))
    } else {
        let name = if kind == ScalarKind::Spring { "K" } else { "M" };
        ScalarValue::Value(r.real_or(3, name, 0.0))
    }
}

impl ScalarElement {
    /// `with_pid`: CELAS1/CMASS1 (field 3 a property ID) or CELAS2/CMASS2 (a value).
    pub fn parse(
        r: &mut CardReader,
        card: CardId,
        kind: ScalarKind,
        with_pid: bool,
    ) -> ScalarElement {
        let eid = r.id(2, "EID");
        let value = value_field(r, eid, kind, with_pid);
        let mut ends = Vec::new();
        for (gp, name_g, name_c) in [(4, "G1", "C1"), (6, "G2", "C2")] {
            let g = r.opt_point_or_ground(gp, name_g);
            let c = r.opt_components(gp + 1, name_c).unwrap_or_default();
            if c.iter().count() > 1 {
                r.error(
                    gp + 1,
                    name_c,
                    "a scalar element connects one component",
                    "a single digit 1-6, or 0",
                );
            }
            match g {
                Some(g) => ends.push(ScalarEnd {
                    g,
                    c: c.iter().next().unwrap_or(0),
                    pos: gp,
                }),
                None if c != Components::default() => r.error(
                    gp,
                    name_g,
                    "a component is given without a grid",
                    "grid missing",
                ),
                None => {}
            }
        }
        if ends.is_empty() && r.ok() {
            r.error(
                4,
                "G1",
                "the element connects no point",
                "G1 or G2 required",
            );
        }
        let ge = if kind == ScalarKind::Spring && !with_pid {
            r.real_or(8, "GE", 0.0)
        } else {
            0.0
        };
        if kind == ScalarKind::Spring && !with_pid {
            let _s = r.opt_real(9, "S");
        }
        r.no_more(if kind == ScalarKind::Spring && !with_pid {
            10
        } else {
            8
        });
        ScalarElement {
            kind,
            eid,
            value,
            ends,
            ge,
            form: if with_pid { 1 } else { 2 },
            card,
        }
    }
}

impl ScalarElement {
    /// CELAS3/CMASS3 (`with_pid`) and CELAS4/CMASS4: between scalar points S1, S2.
    pub fn parse_scalar_points(
        r: &mut CardReader,
        card: CardId,
        kind: ScalarKind,
        with_pid: bool,
    ) -> ScalarElement {
        let eid = r.id(2, "EID");
        let value = value_field(r, eid, kind, with_pid);
        let ends: Vec<ScalarEnd> = [(4, "S1"), (5, "S2")]
            .into_iter()
            .filter_map(|(pos, name)| {
                r.opt_point_or_ground(pos, name)
                    .map(|g| ScalarEnd { g, c: 0, pos })
            })
            .collect();
        if ends.is_empty() && r.ok() {
            r.error(
                4,
                "S1",
                "the element connects no point",
                "S1 or S2 required",
            );
        }
        r.no_more(6);
        ScalarElement {
            kind,
            eid,
            value,
            ends,
            ge: 0.0,
            form: if with_pid { 3 } else { 4 },
            card,
        }
    }
}

/// A `PELAS` or `PMASS` entry (each card defines up to two, or four for PMASS).
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarProperty {
    pub kind: ScalarKind,
    pub pid: u32,
    pub value: f64,
    pub ge: f64,
    pub card: CardId,
    pub pos: usize,
}

impl ScalarProperty {
    pub fn parse(r: &mut CardReader, card: CardId, kind: ScalarKind) -> Vec<ScalarProperty> {
        let (starts, width): (&[usize], usize) = match kind {
            ScalarKind::Spring => (&[2, 6], 4),
            ScalarKind::Mass => (&[2, 4, 6, 8], 2),
        };
        let mut out = Vec::new();
        for &p in starts {
            if p > 2 && r.text_at(p).is_empty() {
                continue;
            }
            let pid = r.id(p, "PID");
            let value = r.real_or(
                p + 1,
                if kind == ScalarKind::Spring { "K" } else { "M" },
                0.0,
            );
            let ge = if width == 4 {
                r.real_or(p + 2, "GE", 0.0)
            } else {
                0.0
            };
            if width == 4 {
                let _s = r.opt_real(p + 3, "S");
            }
            out.push(ScalarProperty {
                kind,
                pid,
                value,
                ge,
                card,
                pos: p,
            });
        }
        r.no_more(10);
        out
    }
}
