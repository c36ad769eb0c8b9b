//! References of the data without effect on smartase's solutions (dampers, DAREA, LSEQ,
//! design variables): checked all the same, as NASTRAN checks them, and the dampers warned
//! in the solutions where NASTRAN would use them.

use super::Checker;
use crate::cards::damper::{DamperCard, DamperValue};
use crate::cards::executive::Sol;
use crate::diag::{Diagnostic, Span};

pub(super) fn dynamic(c: &mut Checker) {
    let m = c.m;
    for d in m.dampers.values() {
        if let DamperValue::Pid(pid) = d.value {
            let want_viscous = d.kind == DamperCard::Cvisc;
            match m.damper_properties.get(&pid) {
                Some(p) if p.viscous == want_viscous => {}
                Some(p) => {
                    let found = if p.viscous { "PVISC" } else { "PDAMP" };
                    c.wrong_kind(d.card, 3, d.kind.property_name(), pid, found);
                }
                None => c.missing(d.card, 3, d.kind.property_name(), pid),
            }
        }
        for end in &d.ends {
            let span = c.span(d.card, end.pos);
            match d.kind {
                DamperCard::Cvisc => c.grid(d.card, end.pos, end.g),
                DamperCard::Cdamp3 | DamperCard::Cdamp4 => scalar_point(c, d.card, span, end.g),
                _ => point(c, d.card, span, end.g, end.c),
            }
        }
    }
    for set in m.dareas.values() {
        for a in set {
            let span = c.span(a.card, a.pos);
            point(c, a.card, span, a.p, a.c);
        }
    }
    for set in m.lseqs.values() {
        for l in set {
            if let Some(lid) = l.lid {
                if !(m.has_simple_load_set(lid) || m.load_combinations.contains_key(&lid)) {
                    c.missing(l.card, 4, "static load set", lid);
                }
            }
            if let Some(tid) = l.tid {
                if !m.temperature_sets.contains_key(&tid) {
                    c.missing(l.card, 5, "temperature set", tid);
                }
            }
        }
    }
    for d in m.dvprel1s.values() {
        let found = match d.prop_type.as_str() {
            "PDAMP" | "PVISC" => m
                .damper_properties
                .get(&d.pid)
                .map(|p| if p.viscous { "PVISC" } else { "PDAMP" }.to_string()),
            "PSOLID" | "PCOMPS" => m.solid_properties.get(&d.pid).map(|p| {
                c.deck.bulk[crate::model::collect::property_card(p)]
                    .name
                    .clone()
            }),
            _ => m.properties.get(&d.pid).map(|p| {
                c.deck.bulk[crate::model::collect::property_card(p)]
                    .name
                    .clone()
            }),
        };
        match found {
            None => c.missing(d.card, 4, &format!("property ({})", d.prop_type), d.pid),
            Some(name) if name != d.prop_type => {
                c.wrong_kind(d.card, 4, &d.prop_type, d.pid, &name)
            }
            Some(_) => {}
        }
        for &(dvid, _, pos) in &d.terms {
            if !m.desvars.contains_key(&dvid) {
                c.missing(d.card, pos, "DESVAR", dvid);
            }
        }
    }
    // Dampers form NASTRAN's B matrix, which its flutter PK method projects on the modes:
    // there (and in smartase's own ASE solution) leaving them out changes the answer.
    let sol = m.executive.sol.map(|(s, _)| s);
    if matches!(sol, Some(Sol::Flutter | Sol::Ase)) {
        if let Some(d) = m.dampers.values().next() {
            let span = c.deck.bulk[d.card].name_span;
            c.diags.push(
                Diagnostic::warning(
                    "model::dampers-left-out",
                    format!(
                        "{} damping element(s) (CDAMPi, CVISC) are left out of this solution",
                        m.dampers.len()
                    ),
                )
                .label(span, "first damper")
                .help("smartase forms no viscous damping matrix B; NASTRAN's PK flutter method includes its modal projection B_hh (use TABDMP1 modal damping)"),
            );
        }
    }
}

/// A grid with a component 1-6, or a scalar or extra point with component 0.
fn point(c: &mut Checker, card: usize, span: Span, g: u32, comp: u8) {
    if c.m.epoints.contains_key(&g) {
        if comp > 1 {
            let owner = c.name(card).to_string();
            c.diags.push(
                Diagnostic::error(
                    "model::component",
                    format!("{owner}: extra point {g} has only component 0 (or 1)"),
                )
                .label(span, "an extra point has one DOF"),
            );
        }
        return;
    }
    c.point_at(card, span, g, comp);
}

/// A scalar or extra point (CDAMP3, CDAMP4).
fn scalar_point(c: &mut Checker, card: usize, span: Span, g: u32) {
    if c.m.epoints.contains_key(&g) || c.m.spoints.contains_key(&g) {
        return;
    }
    if c.m.grids.contains_key(&g) {
        let owner = c.name(card).to_string();
        c.diags.push(
            Diagnostic::error(
                "model::wrong-kind",
                format!("{owner} connects scalar points, but {g} is a GRID"),
            )
            .label(span, "expected a scalar or extra point"),
        );
    } else {
        c.missing_at(card, span, "scalar or extra point", g);
    }
}
