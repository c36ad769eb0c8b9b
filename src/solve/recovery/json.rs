//! JSON records of element strains and stresses, keyed by element ID (layout in
//! docs/results.md). Shell fibres and plies carry the printed columns by name.

use serde_json::{json, Map, Value};

use super::{max_shear, principal_of, von_mises, ElementStrains, Quantity};

/// `{ "EID": record }` for every element of `r` (PCOMP plies with SOUT = YES only).
pub fn records(r: &ElementStrains, q: Quantity) -> Map<String, Value> {
    let strain = q == Quantity::Strain;
    let mut out = Map::new();
    for s in &r.shells {
        let values = if strain { &s.strain } else { &s.stress };
        let fibre = |k: usize| {
            let v = values[k];
            let (angle, major, minor) = principal_of(q, &v);
            json!({ "z": s.z[k], "xx": v[0], "yy": v[1], "xy": v[2], "angle": angle,
                    "major": major, "minor": minor, "von_mises": von_mises(major, minor) })
        };
        out.insert(
            s.eid.to_string(),
            json!({ "type": shell_type(s.tria), "axes": "material", "z1": fibre(0), "z2": fibre(1) }),
        );
    }
    for c in &r.composites {
        let plies: Map<String, Value> = c
            .plies
            .iter()
            .filter(|p| p.sout)
            .map(|p| {
                let (v, t) = if strain {
                    (p.strain, p.shear_strain)
                } else {
                    (p.stress, p.shear_stress)
                };
                let (angle, major, minor) = principal_of(q, &v);
                (
                    p.ply.to_string(),
                    json!({ "11": v[0], "22": v[1], "12": v[2], "1z": t[0], "2z": t[1],
                            "angle": angle, "major": major, "minor": minor, "max_shear": max_shear(q, major, minor) }),
                )
            })
            .collect();
        if !plies.is_empty() {
            out.insert(
                c.eid.to_string(),
                json!({ "type": shell_type(c.tria), "axes": "ply", "plies": plies }),
            );
        }
    }
    for b in &r.bars {
        let (ends, axial) = if strain {
            (b.strain_ends, b.axial_strain)
        } else {
            (b.stress_ends, b.axial_stress)
        };
        let max = |e: &[f64; 4]| e.iter().fold(f64::MIN, |m, &x| m.max(x)) + axial;
        let min = |e: &[f64; 4]| e.iter().fold(f64::MAX, |m, &x| m.min(x)) + axial;
        out.insert(
            b.eid.to_string(),
            json!({ "type": "BAR", "end_a": ends[0], "end_b": ends[1], "axial": axial,
                    "end_a_max": max(&ends[0]), "end_a_min": min(&ends[0]),
                    "end_b_max": max(&ends[1]), "end_b_min": min(&ends[1]) }),
        );
    }
    for rod in &r.rods {
        let v = if strain { rod.strain } else { rod.stress };
        out.insert(
            rod.eid.to_string(),
            json!({ "type": if rod.conrod { "CONROD" } else { "ROD" }, "axial": v[0], "torsional": v[1] }),
        );
    }
    out
}

fn shell_type(tria: bool) -> &'static str {
    if tria {
        "TRIA3"
    } else {
        "QUAD4"
    }
}

/// `{ "EID": record }` of the element forces of `r` (layout in docs/results.md).
pub fn force_records(r: &ElementStrains) -> Map<String, Value> {
    let mut out = Map::new();
    let shell = |kind: &str, f: &super::ShellForces| json!({ "type": kind, "axes": "element", "membrane": f.membrane, "moment": f.moment, "shear": f.shear, "thickness": f.thickness });
    for s in &r.shells {
        out.insert(s.eid.to_string(), shell(shell_type(s.tria), &s.forces));
    }
    for c in &r.composites {
        out.insert(c.eid.to_string(), shell(shell_type(c.tria), &c.forces));
    }
    for b in &r.bars {
        let f = &b.forces;
        out.insert(
            b.eid.to_string(),
            json!({ "type": if b.beam { "BEAM" } else { "BAR" }, "moment_a": f.moment_ends[0],
                    "moment_b": f.moment_ends[1], "shear": f.shear, "axial": f.axial, "torque": f.torque }),
        );
    }
    for rod in &r.rods {
        out.insert(
            rod.eid.to_string(),
            json!({ "type": if rod.conrod { "CONROD" } else { "ROD" }, "axial": rod.force[0], "torque": rod.force[1] }),
        );
    }
    for b in &r.bushes {
        out.insert(
            b.eid.to_string(),
            json!({ "type": "BUSH", "axes": "element", "force": &b.force[..3], "moment": &b.force[3..] }),
        );
    }
    for s in &r.springs {
        out.insert(
            s.eid.to_string(),
            json!({ "type": format!("ELAS{}", s.form), "force": s.force }),
        );
    }
    out
}
