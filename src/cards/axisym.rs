//! NASTRAN-95's axisymmetric harmonic model (conical shells): `AXIC`, `RINGAX`, `POINTAX`,
//! `CCONEAX`, `PCONEAX`, `FORCEAX`, `MOMAX` (User's Manual, bulk data; Theoretical Manual 5.9).
//!
//! | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 |
//! |---|---|---|---|---|---|---|---|---|
//! | AXIC | H | | | | | | | |
//! | RINGAX | ID | | R | Z | | | PS | |
//! | POINTAX | ID | RID | PHI | | | | | |
//! | CCONEAX | EID | PID | RA | RB | | | | |
//! | PCONEAX | ID | MID1 | T1 | MID2 | I | MID3 | T2 | NSM |
//! | | Z1 | Z2 | PHI1 | ... | PHI14 | | | |
//! | FORCEAX | SID | RID | HID | S | FR | FP | FZ | |
//! | MOMAX | SID | RID | HID | S | MR | MP | MZ | |
//! | SPCAX | SID | RID | HID | C | V | | | |
//!
//! - `AXIC`: the highest harmonic H (0..=998); the model's rings carry the Fourier
//!   harmonics n = 0..H of the circumferential variation, the cosine series of the case
//!   control's `AXISYMMETRIC = COSINE` (the default; `SINE` is refused).
//! - `RINGAX`: a ring of radius R > 0 at axial position Z (ID < 10^6). Each harmonic n of the
//!   ring is a point of six DOFs (u_r, u_phi, u_z, theta_r, theta_phi, theta_z), numbered as
//!   NASTRAN-95 numbers them internally, `ID + 10^6 (n + 1)`, and printed as "ring ID, harmonic
//!   n"; PS constrains those components in every harmonic.
//! - `POINTAX`: a point of ring RID at the azimuth PHI (degrees): its six displacements (in
//!   the ring's r, phi, z components) are the sums over the harmonics, cos(n PHI) for u_r,
//!   u_z, theta_phi and sin(n PHI) for u_phi, theta_r, theta_z. Loads on a POINTAX are not
//!   supported (an error).
//! - `CCONEAX`: a conical shell between rings RA and RB (PID defaults to EID), formed per
//!   harmonic by `fem::cone`, with the frustum's mass (rho T1 + NSM) lumped at the rings'
//!   translations (`dof::cones`). Element forces and stresses are not recovered (a warning).
//! - `PCONEAX`: MAT1 materials and sections: membrane thickness T1 (MID1), bending moment of
//!   inertia per unit width I (MID2), transverse shear thickness T2 (MID3); a section is
//!   left out when its MID or its value is blank or zero, and both must be. NSM, Z1, Z2 and
//!   PHIi (stress recovery) are read and have no effect.
//! - Case control: `AXISYMMETRIC = COSINE` (SINE and FLUID are refused); `HARMONICS = ALL,
//!   NONE or n` prints the harmonics up to n (only harmonic 0 when absent, as NASTRAN-95);
//!   an output SET names rings (all their harmonics) and POINTAX points.
//! - `FORCEAX`, `MOMAX`: S times (FR, FP, FZ) or (MR, MP, MZ) on harmonic HID of ring RID,
//!   applied as NASTRAN-95 applies them, to the harmonic's generalized forces unchanged. HID
//!   is a harmonic `n` or a sequence `SnTm` (n through m).
//! - `SPCAX`: components C of harmonic HID of ring RID constrained to V, in SPC set SID (as
//!   an SPC of the harmonic point; HID as on FORCEAX).
//! - The harmonic solid rings CTRAPAX, CTRIAAX (PTRAPAX, PTRIAAX) and PRESAX: see their
//!   section.
//! - Not read yet (the "card is not supported" error): SECTAX, MPCAX, OMITAX, SUPAX, TEMPAX.

use super::load::{LoadDirection, PointLoad, PointLoadKind};
use super::reader::{CardReader, Components};
use super::spc::{Spc, SpcEntry};
use super::CardId;
use crate::deck::Value;

/// NASTRAN-95's internal numbering of the harmonic points: ring ID + 10^6 (n + 1).
pub const HARMONIC_STRIDE: u32 = 1_000_000;

/// The highest harmonic AXIC accepts.
pub const MAX_HARMONIC: u32 = 998;

/// The point of harmonic `n` of ring `ring`.
pub fn harmonic_point(ring: u32, n: u32) -> u32 {
    ring + HARMONIC_STRIDE * (n + 1)
}

/// (ring, harmonic) of a harmonic point ID, `None` for an ordinary point ID.
pub fn ring_harmonic(id: u32) -> Option<(u32, u32)> {
    (id >= HARMONIC_STRIDE).then(|| (id % HARMONIC_STRIDE, id / HARMONIC_STRIDE - 1))
}

/// A point's key in the results: `ring:hN` for a harmonic point (as NASTRAN-95 prints it,
/// ring and harmonic), the ID otherwise.
pub fn point_label(id: u32) -> String {
    ring_harmonic(id).map_or_else(|| id.to_string(), |(ring, n)| format!("{ring}:h{n}"))
}

#[derive(Clone, Debug, PartialEq)]
pub struct Axic {
    pub highest: u32,
    pub card: CardId,
}

impl Axic {
    pub fn parse(r: &mut CardReader, card: CardId) -> Axic {
        let h = r.int(2, "H");
        if !(0..=i64::from(MAX_HARMONIC)).contains(&h) {
            r.error(
                2,
                "H",
                format!("H = {h} is out of range"),
                "must be 0..=998",
            );
        }
        r.no_more(3);
        Axic {
            highest: h.clamp(0, i64::from(MAX_HARMONIC)) as u32,
            card,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Ringax {
    pub id: u32,
    pub r: f64,
    pub z: f64,
    pub ps: Components,
    pub card: CardId,
}

impl Ringax {
    pub fn parse(r: &mut CardReader, card: CardId) -> Ringax {
        let id = r.id(2, "ID");
        if id >= HARMONIC_STRIDE {
            r.error(
                2,
                "ID",
                format!("ring ID {id} is too large"),
                "must be < 1000000",
            );
        }
        r.no_more_until(3, 4);
        let radius = r.real(4, "R");
        if r.ok() && radius <= 0.0 {
            r.error(
                4,
                "R",
                format!("R = {radius}"),
                "the ring radius must be > 0.0",
            );
        }
        let z = r.real_or(5, "Z", 0.0);
        r.no_more_until(6, 8);
        let ps = r.opt_components(8, "PS").unwrap_or_default();
        r.no_more(9);
        Ringax {
            id,
            r: radius,
            z,
            ps,
            card,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Pointax {
    pub id: u32,
    pub rid: u32,
    pub phi_deg: f64,
    pub card: CardId,
}

impl Pointax {
    pub fn parse(r: &mut CardReader, card: CardId) -> Pointax {
        let id = r.id(2, "ID");
        let rid = r.id(3, "RID");
        let phi_deg = r.real_or(4, "PHI", 0.0);
        r.no_more(5);
        Pointax {
            id,
            rid,
            phi_deg,
            card,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct CConeax {
    pub eid: u32,
    pub pid: u32,
    pub rings: [u32; 2],
    pub card: CardId,
}

impl CConeax {
    pub fn parse(r: &mut CardReader, card: CardId) -> CConeax {
        let eid = r.id(2, "EID");
        let pid = r.opt_id(3, "PID").unwrap_or(eid);
        let rings = [r.id(4, "RA"), r.id(5, "RB")];
        if r.ok() && rings[0] == rings[1] {
            r.error(
                5,
                "RB",
                "RA and RB are the same ring",
                "must differ from RA",
            );
        }
        r.no_more(6);
        CConeax {
            eid,
            pid,
            rings,
            card,
        }
    }
}

/// One section of a PCONEAX: material and thickness (or moment of inertia), with the field
/// of the material for messages.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConeSection {
    pub mid: u32,
    pub value: f64,
    pub mid_pos: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub struct PConeax {
    pub pid: u32,
    pub membrane: Option<ConeSection>,
    pub bending: Option<ConeSection>,
    pub shear: Option<ConeSection>,
    pub nsm: f64,
    pub card: CardId,
}

impl PConeax {
    pub fn parse(r: &mut CardReader, card: CardId) -> PConeax {
        let pid = r.id(2, "ID");
        let section = |r: &mut CardReader, pos: usize, mid_name: &str, name: &str| {
            let mid = r.opt_id(pos, mid_name).unwrap_or(0);
            let value = r.real_or(pos + 1, name, 0.0);
            match (mid, value) {
                (0, 0.0) => None,
                (0, _) => {
                    r.error(
                        pos,
                        mid_name,
                        format!("{name} is given without {mid_name}"),
                        "blank",
                    );
                    None
                }
                (_, 0.0) => {
                    r.error(
                        pos + 1,
                        name,
                        format!("{mid_name} is given without {name}"),
                        "blank or zero",
                    );
                    None
                }
                (mid, value) => {
                    if name != "I" && value < 0.0 {
                        r.error(pos + 1, name, format!("{name} = {value}"), "must be > 0.0");
                    }
                    Some(ConeSection {
                        mid,
                        value,
                        mid_pos: pos,
                    })
                }
            }
        };
        let membrane = section(r, 3, "MID1", "T1");
        let bending = section(r, 5, "MID2", "I");
        let shear = section(r, 7, "MID3", "T2");
        let nsm = r.real_or(9, "NSM", 0.0);
        // Z1, Z2, PHI1..PHI14: stress recovery points (no stresses are recovered).
        for pos in [
            12, 13, 14, 15, 16, 17, 18, 19, 22, 23, 24, 25, 26, 27, 28, 29,
        ] {
            r.opt_real(pos, "Z1, Z2, PHIi");
        }
        r.no_more(32);
        PConeax {
            pid,
            membrane,
            bending,
            shear,
            nsm,
            card,
        }
    }
}

/// The harmonics of a FORCEAX/MOMAX HID field: `n` or `SnTm`.
fn harmonics(r: &mut CardReader, pos: usize) -> Vec<u32> {
    let bad = |r: &mut CardReader| {
        r.error(
            pos,
            "HID",
            "HID is not a harmonic",
            "an integer >= 0 or SnTm (n through m)",
        );
        Vec::new()
    };
    match r.value(pos, "HID") {
        Value::Int(n) if (0..=i64::from(MAX_HARMONIC)).contains(&n) => vec![n as u32],
        Value::Text(t) => {
            let parsed = t
                .strip_prefix('S')
                .and_then(|rest| rest.split_once('T'))
                .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)));
            match parsed {
                Some((a, b)) if a <= b && b <= MAX_HARMONIC => (a..=b).collect(),
                _ => bad(r),
            }
        }
        _ => bad(r),
    }
}

/// FORCEAX (`kind` Force) and MOMAX (Moment): one point load per harmonic, on the
/// harmonic points of the ring.
pub fn parse_ring_load(r: &mut CardReader, card: CardId, kind: PointLoadKind) -> Vec<PointLoad> {
    let sid = r.id(2, "SID");
    let rid = r.id(3, "RID");
    let hs = harmonics(r, 4);
    let scale = r.real_or(5, "S", 1.0);
    let names = match kind {
        PointLoadKind::Force => ["FR", "FP", "FZ"],
        PointLoadKind::Moment => ["MR", "MP", "MZ"],
    };
    let n = [
        r.real_or(6, names[0], 0.0),
        r.real_or(7, names[1], 0.0),
        r.real_or(8, names[2], 0.0),
    ];
    r.no_more(9);
    if rid >= HARMONIC_STRIDE {
        r.error(
            3,
            "RID",
            format!("ring ID {rid} is too large"),
            "must be < 1000000",
        );
    }
    if !r.ok() {
        return Vec::new();
    }
    hs.into_iter()
        .map(|h| PointLoad {
            kind,
            sid,
            g: harmonic_point(rid, h),
            scale,
            direction: LoadDirection::Vector { cid: 0, n },
            card,
        })
        .collect()
}

/// SPCAX: the constraint of ring RID's harmonics HID as an SPC of the harmonic points.
pub fn parse_spcax(r: &mut CardReader, card: CardId) -> Spc {
    let sid = r.id(2, "SID");
    let rid = r.id(3, "RID");
    let hs = harmonics(r, 4);
    let c = r.components(5, "C");
    let d = r.real_or(6, "V", 0.0);
    r.no_more(7);
    if rid >= HARMONIC_STRIDE {
        r.error(
            3,
            "RID",
            format!("ring ID {rid} is too large"),
            "must be < 1000000",
        );
    }
    let span = r.span(3);
    let entries = if r.ok() {
        hs.into_iter()
            .map(|h| SpcEntry {
                g: harmonic_point(rid, h),
                c,
                d,
                span,
            })
            .collect()
    } else {
        Vec::new()
    };
    Spc { sid, entries, card }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonic_points_number_as_nastran95() {
        assert_eq!(harmonic_point(50, 0), 1_000_050);
        assert_eq!(harmonic_point(7, 20), 21_000_007);
        assert_eq!(ring_harmonic(21_000_007), Some((7, 20)));
        assert_eq!(ring_harmonic(200), None);
    }
}
