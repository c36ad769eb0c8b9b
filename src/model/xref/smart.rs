//! Cross-reference checks of the smart-structure and ASE cards: PZT, PZTFM, FMDMIG, FMELEM,
//! ASE, ACTFILT and ASESENS.

use super::super::{Element, Property};
use crate::diag::Diagnostic;

use super::Checker;

/// PZT patches: shell elements that exist, a ply the property has, a CID that exists;
/// PZTFM to an existing patch.
pub(super) fn smart(c: &mut Checker) {
    let m = c.m;
    for p in m.pzts.values() {
        if let Some(cid) = p.cid {
            c.coord(p.card, 8, cid);
        }
        for &(eid, span) in &p.elements {
            match m.elements.get(&eid) {
                None => c.missing_at(p.card, span, "element", eid),
                Some(Element::Shell(s)) => {
                    if let (Some(ply), Some(prop)) = (p.ply, m.properties.get(&s.pid)) {
                        let n = match prop {
                            Property::Composite(pc) => pc.plies.len(),
                            _ => 0,
                        };
                        if ply as usize > n {
                            let what = if n == 0 {
                                format!("element {eid} is not a PCOMP element, so it has no ply {ply} (leave PLY blank for a PSHELL patch)")
                            } else {
                                format!("element {eid} has no ply {ply} (its PCOMP has {n})")
                            };
                            c.diags.push(
                                Diagnostic::error(
                                    "model::bad-ply",
                                    format!("PZT {}: {what}", p.id),
                                )
                                .label(span, "this patch element")
                                .label(c.span(p.card, 9), "PLY given here"),
                            );
                        }
                    }
                }
                Some(other) => {
                    let name = c.name(other.card()).to_string();
                    c.diags.push(
                        Diagnostic::error(
                            "model::wrong-kind",
                            format!(
                                "PZT {}: element {eid} is a {name}, not a shell (CQUAD4 or CTRIA3)",
                                p.id
                            ),
                        )
                        .label(span, "a patch element must be a shell or membrane element"),
                    );
                }
            }
        }
    }
    for set in m.pztfms.values() {
        for f in set {
            if !m.pzts.contains_key(&f.pzt) {
                c.missing(f.card, 3, "PZT", f.pzt);
            }
        }
    }
    for set in m.fmdmigs.values() {
        for f in set {
            if !m.dmigs.contains_key(&f.name) {
                c.missing_at(f.card, f.name_span, "DMIG", &f.name);
            }
        }
    }
    for f in m.fmelems.values().flatten() {
        for &(eid, span) in &f.ids {
            match m.elements.get(&eid) {
                None => c.missing_at(f.card, span, "mass element (CONM2, CMASS1, CMASS2)", eid),
                Some(e) if !e.is_mass() => {
                    let name = c.name(e.card()).to_string();
                    c.diags.push(
                        Diagnostic::error(
                            "model::fmelem-not-mass",
                            format!("FMELEM {} names element {eid}, a {name}: only CONM2, CMASS1 and CMASS2 can be fictitious masses", f.sid),
                        )
                        .label(span, "not a mass element"),
                    );
                }
                Some(_) => {}
            }
        }
    }
}

/// ASE: the sets it names exist; ACTFILT: its surface or piezoelectric input exists;
/// ASESENS: its grid exists.
pub(super) fn ase(c: &mut Checker) {
    let m = c.m;
    for a in m.ases.values() {
        if let Some(id) = a.sensors {
            if !m.asesens.contains_key(&id) {
                c.missing(a.card, 12, "ASESENS set", id);
            }
        }
        if let Some(id) = a.strains {
            if !m.set1s.contains_key(&id) {
                c.missing(a.card, 13, "SET1", id);
            }
        }
        if let Some(id) = a.vlist {
            if !m.flfacts.contains_key(&id) {
                c.missing(a.card, 14, "FLFACT", id);
            }
        }
    }
    for f in m.actfilts.values() {
        match &f.target {
            crate::cards::ase::FilterTarget::Surface(label) => {
                if !m.aesurfs.values().any(|s| &s.label == label) {
                    c.missing(f.card, 4, "AESURF with LABEL", label);
                }
            }
            crate::cards::ase::FilterTarget::Piezo(input) => {
                if !m.pzts.values().any(|p| p.input == *input) {
                    c.missing(f.card, 4, "PZT with INPUT", input);
                }
            }
        }
    }
    for s in m.asesens.values().flatten() {
        if !m.grids.contains_key(&s.grid) {
            c.missing(s.card, 4, "GRID", s.grid);
        }
    }
}
