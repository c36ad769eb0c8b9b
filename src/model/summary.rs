//! The model summary printed by `smartase check`.

use std::collections::BTreeMap;
use std::fmt::Write;

use super::{xref::box_count, Model};
use crate::deck::Deck;

/// Counts of what a model holds.
#[derive(Debug, Default, serde::Serialize)]
pub struct Summary {
    pub sol: Option<serde_json::Value>,
    pub grids: usize,
    pub scalar_points: usize,
    pub coordinate_systems: usize,
    /// Elements by card name.
    pub elements: BTreeMap<String, usize>,
    pub properties: usize,
    pub materials: usize,
    /// 6 per grid plus 1 per scalar point (the g-set).
    pub dof: usize,
    pub mpc_sets: usize,
    pub spc_sets: usize,
    pub load_sets: usize,
    pub subcases: usize,
    pub aero_panels: usize,
    pub aero_boxes: usize,
    pub splines: usize,
    pub control_surfaces: usize,
}

impl Summary {
    pub fn of(m: &Model, deck: &Deck) -> Summary {
        let mut elements = BTreeMap::new();
        for e in m.elements.values().chain(&m.rigid_elements) {
            let name = deck.bulk[e.card()].name.clone();
            *elements.entry(name).or_insert(0) += 1;
        }
        let boxes = m
            .caero1s
            .values()
            .filter_map(|p| box_count(m, p))
            .map(|(c, s)| c as usize * s as usize)
            .sum();
        Summary {
            sol: m.executive.sol.map(|s| s.0.json()),
            grids: m.grids.len(),
            scalar_points: m.spoints.len(),
            coordinate_systems: m.coords.len(),
            elements,
            properties: m.properties.len() + m.solid_properties.len(),
            materials: m.materials.len(),
            dof: 6 * m.grids.len() + m.spoints.len(),
            mpc_sets: m.mpcs.len() + m.mpcadds.len(),
            spc_sets: m.spcs.len() + m.spcadds.len(),
            load_sets: m.point_loads.len()
                + m.gravs.len()
                + m.rforces.len()
                + m.load_combinations.len(),
            subcases: m.case.subcases.len(),
            aero_panels: m.caero1s.len(),
            aero_boxes: boxes,
            splines: m.splines.len(),
            control_surfaces: m.aesurfs.len(),
        }
    }

    /// The summary as printed by `smartase check`.
    pub fn render(&self, deck_name: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "model summary of {deck_name}");
        let sol = self
            .sol
            .as_ref()
            .map_or("none (bulk data only)".to_string(), |n| {
                format!("SOL {}", n.as_str().map_or(n.to_string(), str::to_string))
            });
        let _ = writeln!(s, "  solution            {sol}");
        let rows = [
            ("grids", self.grids),
            ("scalar points", self.scalar_points),
            ("DOF (g-set)", self.dof),
            ("coordinate systems", self.coordinate_systems),
            ("elements", self.elements.values().sum()),
        ];
        for (k, v) in rows {
            let _ = writeln!(s, "  {k:<19} {v}");
        }
        for (k, v) in &self.elements {
            let _ = writeln!(s, "    {k:<17} {v}");
        }
        let rows = [
            ("properties", self.properties),
            ("materials", self.materials),
            ("SPC sets", self.spc_sets),
            ("MPC sets", self.mpc_sets),
            ("load sets", self.load_sets),
            ("subcases", self.subcases),
            ("aero panels", self.aero_panels),
            ("aero boxes", self.aero_boxes),
            ("splines", self.splines),
            ("control surfaces", self.control_surfaces),
        ];
        for (k, v) in rows {
            let _ = writeln!(s, "  {k:<19} {v}");
        }
        s
    }
}
