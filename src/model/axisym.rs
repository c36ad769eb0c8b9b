//! NASTRAN-95's axisymmetric harmonic model in the model's points: each RINGAX becomes one
//! point of six DOFs per harmonic n = 0..H of AXIC (ID `ring + 10^6 (n + 1)`, at (R, 0, Z) in
//! basic, whose T1, T2, T3 are u_r, u_phi, u_z there), constrained by the ring's PS; each
//! POINTAX a point at (R cos PHI, R sin PHI, Z) whose displacements the harmonics define
//! (`dof::constraints`). The rest of the pipeline (DOF sets, SPC, loads, output) sees them
//! as grids; the output labels them by ring and harmonic.

use std::collections::BTreeMap;

use crate::cards::axisym::{harmonic_point, Axic, Pointax, Ringax};
use crate::cards::grid::Grid;
use crate::cards::reader::Components;
use crate::deck::Deck;
use crate::diag::{Diagnostic, Diagnostics};
use crate::model::{Element, Model};

/// The AXIC card and the rings and points of the harmonic model.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Axisym {
    pub axic: Option<Axic>,
    pub rings: BTreeMap<u32, Ringax>,
    pub points: BTreeMap<u32, Pointax>,
    /// PRESAX cards (turned into harmonic point loads by [`expand`]).
    pub presax: Vec<crate::cards::ringax::Presax>,
}

impl Axisym {
    /// The harmonics 0..=H of the model (empty without AXIC).
    pub fn harmonics(&self) -> std::ops::RangeInclusive<u32> {
        match &self.axic {
            Some(a) => 0..=a.highest,
            #[allow(clippy::reversed_empty_ranges)]
            None => 1..=0,
        }
    }
}

impl Axisym {
    /// The highest harmonic the output prints (case control HARMONICS: ALL, NONE, n; only
    /// harmonic 0 when absent, as NASTRAN-95 does); `None` for none.
    pub fn printed_harmonics(&self, cc: &crate::cards::case::CaseControl) -> Option<u32> {
        let value = cc
            .axisym
            .iter()
            .rev()
            .find(|(name, _, _)| *name == "HARMONICS")
            .map(|(_, v, _)| v.to_ascii_uppercase());
        match value.as_deref() {
            None => Some(0),
            Some("ALL") => Some(u32::MAX),
            Some("NONE") => None,
            Some(n) => n.parse().ok(),
        }
    }
}

/// Add the harmonic points and the POINTAX points to the model's grids; check AXIC, the
/// case control's AXISYMMETRIC and the IDs.
pub fn expand(m: &mut Model, deck: &Deck, diags: &mut Diagnostics) {
    let Some(axic) = m.axisym.axic.clone() else {
        no_axic(m, deck, diags);
        return;
    };
    for (name, value, span) in &m.case.axisym {
        let harmonics_ok = matches!(value.to_ascii_uppercase().as_str(), "ALL" | "NONE")
            || value.parse::<u32>().is_ok();
        if *name == "HARMONICS" && !harmonics_ok {
            diags.push(
                Diagnostic::error("case::bad-value", format!("HARMONICS = {value}"))
                    .label(*span, "HARMONICS takes ALL, NONE or a harmonic n >= 0"),
            );
        }
        if *name == "AXISYMMETRIC" && !value.eq_ignore_ascii_case("COSINE") {
            diags.push(
                Diagnostic::error(
                    "model::axisymmetric",
                    format!("AXISYMMETRIC = {value} is not supported"),
                )
                .label(*span, "only COSINE (the symmetric series) is supported"),
            );
        }
    }
    if let Some(g) = m.grids.values().next() {
        diags.push(
            Diagnostic::error(
                "model::axic-grid",
                "GRID cards are not allowed with AXIC (NASTRAN-95's User's Manual)",
            )
            .label(deck.bulk[g.card].field_span(1), "not allowed with AXIC")
            .label(deck.bulk[axic.card].field_span(1), "the axisymmetric model"),
        );
        return;
    }
    let mut grids = BTreeMap::new();
    for ring in m.axisym.rings.values() {
        for n in 0..=axic.highest {
            let id = harmonic_point(ring.id, n);
            grids.insert(
                id,
                Grid {
                    id,
                    cp: 0,
                    x: [ring.r, 0.0, ring.z],
                    cd: 0,
                    ps: ring.ps,
                    card: ring.card,
                },
            );
        }
    }
    for p in m.axisym.points.values() {
        let raw = &deck.bulk[p.card];
        if let Some(first) = m.axisym.rings.get(&p.id) {
            diags.push(
                Diagnostic::error(
                    "model::duplicate-id",
                    format!("POINTAX {} has the ID of a RINGAX", p.id),
                )
                .label(raw.field_span(2), "defined again here")
                .label(deck.bulk[first.card].field_span(2), "the RINGAX"),
            );
            continue;
        }
        let Some(ring) = m.axisym.rings.get(&p.rid) else {
            diags.push(
                Diagnostic::error(
                    "model::missing-ref",
                    format!(
                        "POINTAX {} refers to RINGAX {}, which does not exist",
                        p.id, p.rid
                    ),
                )
                .label(raw.field_span(3), format!("no RINGAX {}", p.rid)),
            );
            continue;
        };
        let phi = p.phi_deg.to_radians();
        grids.insert(
            p.id,
            Grid {
                id: p.id,
                cp: 0,
                x: [ring.r * phi.cos(), ring.r * phi.sin(), ring.z],
                cd: 0,
                ps: Components::default(),
                card: p.card,
            },
        );
    }
    m.grids = grids;
    presax_loads(m, deck, axic.highest, diags);
    ring_references(m, deck, axic.highest, diags);
    for loads in m.point_loads.values() {
        for l in loads.iter().filter(|l| m.axisym.points.contains_key(&l.g)) {
            diags.push(
                Diagnostic::error(
                    "model::pointax-load",
                    format!(
                        "{} on POINTAX {} is not supported: load the ring's harmonics (FORCEAX, MOMAX)",
                        deck.bulk[l.card].name, l.g
                    ),
                )
                .label(deck.bulk[l.card].field_span(3), "a POINTAX"),
            );
        }
    }
}

/// Without AXIC: the harmonic cards and statements have nothing to act on.
fn no_axic(m: &Model, deck: &Deck, diags: &mut Diagnostics) {
    let first_card = m
        .axisym
        .rings
        .values()
        .map(|r| r.card)
        .chain(m.axisym.points.values().map(|p| p.card))
        .chain(m.elements.values().filter_map(|e| match e {
            Element::Cone(c) => Some(c.card),
            Element::RingAx(c) => Some(c.card),
            _ => None,
        }))
        .min();
    if let Some(card) = first_card {
        let raw = &deck.bulk[card];
        diags.push(
            Diagnostic::error(
                "model::no-axic",
                format!("{} is allowed only with an AXIC card", raw.name),
            )
            .label(raw.field_span(1), "needs AXIC (the highest harmonic)"),
        );
    }
    for (name, _, span) in &m.case.axisym {
        diags.push(
            Diagnostic::warning(
                "case::no-effect",
                format!("{name} has no effect without an AXIC card in the bulk data"),
            )
            .label(*span, "no effect"),
        );
    }
}

/// FORCEAX, MOMAX and SPCAX on a ring that does not exist or above AXIC's highest
/// harmonic: reported at the card (once per card) and left out.
fn ring_references(m: &mut Model, deck: &Deck, highest: u32, diags: &mut Diagnostics) {
    let mut reported = std::collections::BTreeSet::new();
    let rings = &m.axisym.rings;
    let mut keep = |g: u32, card: crate::cards::CardId| {
        let Some((ring, n)) = crate::cards::axisym::ring_harmonic(g) else {
            return true;
        };
        let (pos, message, label) = if !rings.contains_key(&ring) {
            (
                3,
                format!("refers to RINGAX {ring}, which does not exist"),
                format!("no RINGAX {ring}"),
            )
        } else if n > highest {
            (
                4,
                format!("names harmonic {n}, above AXIC's highest harmonic {highest}"),
                format!("harmonics 0..{highest}"),
            )
        } else {
            return true;
        };
        if reported.insert(card) {
            let raw = &deck.bulk[card];
            diags.push(
                Diagnostic::error("model::missing-ref", format!("{} {message}", raw.name))
                    .label(raw.field_span(pos), label),
            );
        }
        false
    };
    for loads in m.point_loads.values_mut() {
        loads.retain(|l| keep(l.g, l.card));
    }
    for spcs in m.spcs.values_mut() {
        for s in spcs.iter_mut() {
            let card = s.card;
            s.entries.retain(|e| keep(e.g, card));
        }
    }
}

/// PRESAX -> the harmonic point loads of its two rings (`cards::ringax` gives the rule).
fn presax_loads(m: &mut Model, deck: &Deck, highest: u32, diags: &mut Diagnostics) {
    use crate::cards::load::{LoadDirection, PointLoad, PointLoadKind};
    for p in std::mem::take(&mut m.axisym.presax) {
        let raw = &deck.bulk[p.card];
        let mut at = [[0.0; 2]; 2];
        let mut found = true;
        for (i, id) in p.rings.iter().enumerate() {
            match m.axisym.rings.get(id) {
                Some(ring) => at[i] = [ring.r, ring.z],
                None => {
                    found = false;
                    diags.push(
                        Diagnostic::error(
                            "model::missing-ref",
                            format!("PRESAX refers to RINGAX {id}, which does not exist"),
                        )
                        .label(raw.field_span(4 + i), format!("no RINGAX {id}")),
                    );
                }
            }
        }
        if !found {
            continue;
        }
        for n in 0..=highest {
            let Some(forces) = p.harmonic_forces(n, at[0], at[1]) else {
                diags.push(
                    Diagnostic::error(
                        "model::presax-rings",
                        "PRESAX: rings RID1 and RID2 are at the same place",
                    )
                    .label(
                        raw.field_span(5),
                        "the pressure needs a surface between the rings",
                    ),
                );
                break;
            };
            for (ring, [fr, fz]) in p.rings.iter().zip(forces) {
                m.point_loads.entry(p.sid).or_default().push(PointLoad {
                    kind: PointLoadKind::Force,
                    sid: p.sid,
                    g: harmonic_point(*ring, n),
                    scale: 1.0,
                    direction: LoadDirection::Vector {
                        cid: 0,
                        n: [fr, 0.0, fz],
                    },
                    card: p.card,
                });
            }
        }
    }
}
