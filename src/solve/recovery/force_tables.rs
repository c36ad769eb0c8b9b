//! The F06 tables of element forces (case control FORCE / ELFORCE), in MSC's layout: CBAR
//! (one line per element), CBEAM (one line per station, the ends), CROD / CONROD (two
//! elements per line), QUAD4 / TRIA3 centre forces (one line per element; in the element
//! axes), CBUSH (one line per element, element axes), CELAS1-4
//! (four elements per line). Signs and axes: [`super::lines`], [`super::shells`].

use std::fmt::Write;

use super::tables::ModeLabel;
use super::ElementStrains;
use crate::output::f06::{sci, F06};

/// Print every non-empty force table of `r`, each on its own page.
pub fn print(f: &mut F06, subcase: u32, r: &ElementStrains, mode: Option<&ModeLabel>) {
    let start = |f: &mut F06| {
        f.page(Some(subcase));
        if let Some(m) = mode {
            super::tables::mode_label(f, m);
        }
    };
    let bars: Vec<_> = r.bars.iter().filter(|b| !b.beam).collect();
    if !bars.is_empty() {
        start(f);
        bar_table(f, &bars);
    }
    let beams: Vec<_> = r.bars.iter().filter(|b| b.beam).collect();
    if !beams.is_empty() {
        start(f);
        beam_table(f, &beams);
    }
    for conrod in [false, true] {
        let rods: Vec<_> = r.rods.iter().filter(|x| x.conrod == conrod).collect();
        if !rods.is_empty() {
            start(f);
            rod_table(f, conrod, &rods);
        }
    }
    for tria in [false, true] {
        let shells: Vec<(u32, &super::ShellForces)> = r
            .shells
            .iter()
            .filter(|s| s.tria == tria)
            .map(|s| (s.eid, &s.forces))
            .chain(
                r.composites
                    .iter()
                    .filter(|s| s.tria == tria)
                    .map(|s| (s.eid, &s.forces)),
            )
            .collect();
        if !shells.is_empty() {
            start(f);
            shell_table(f, tria, shells);
        }
    }
    if !r.bushes.is_empty() {
        start(f);
        bush_table(f, &r.bushes);
    }
    for form in 1..=4 {
        let springs: Vec<_> = r.springs.iter().filter(|x| x.form == form).collect();
        if !springs.is_empty() {
            start(f);
            spring_table(f, form, &springs);
        }
    }
}

/// Values below 1e-10 of the table's largest print as 0.0 (round-off).
fn chopped(values: &[f64], floor: f64) -> Vec<String> {
    values
        .iter()
        .map(|&x| sci(if x.abs() < floor { 0.0 } else { x }, 6))
        .collect()
}

fn floor_of(values: impl Iterator<Item = f64>) -> f64 {
    1e-10 * values.fold(0.0f64, |m, x| m.max(x.abs()))
}

fn bar_values(b: &super::BarResult) -> [f64; 8] {
    let x = &b.forces;
    [
        x.moment_ends[0][0],
        x.moment_ends[0][1],
        x.moment_ends[1][0],
        x.moment_ends[1][1],
        x.shear[0],
        x.shear[1],
        x.axial,
        x.torque,
    ]
}

fn bar_table(f: &mut F06, bars: &[&super::BarResult]) {
    f.heading("FORCES IN BAR ELEMENTS (CBAR)");
    let t = &mut f.text;
    let _ = writeln!(t, "0    ELEMENT         BEND-MOMENT END-A            BEND-MOMENT END-B                - SHEAR -               AXIAL");
    let _ = writeln!(t, "       ID.         PLANE 1       PLANE 2        PLANE 1       PLANE 2        PLANE 1       PLANE 2         FORCE         TORQUE");
    let floor = floor_of(bars.iter().flat_map(|b| bar_values(b)));
    for b in bars {
        let v = chopped(&bar_values(b), floor);
        let _ = writeln!(
            t,
            "{:>13}     {:<13} {:<13}  {:<13} {:<13}  {:<13} {:<13}  {:<13}  {}",
            b.eid, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]
        );
    }
}

fn beam_table(f: &mut F06, beams: &[&super::BarResult]) {
    f.heading("FORCES IN BEAM ELEMENTS (CBEAM)");
    let t = &mut f.text;
    let _ = writeln!(t, "                    STAT DIST/   - BENDING MOMENTS -            - WEB  SHEARS -           AXIAL          TOTAL          WARPING");
    let _ = writeln!(t, "   ELEMENT-ID  GRID   LENGTH    PLANE 1       PLANE 2        PLANE 1       PLANE 2        FORCE          TORQUE         TORQUE");
    let floor = floor_of(beams.iter().flat_map(|b| bar_values(b)));
    for b in beams {
        let _ = writeln!(t, "0{:>12}", b.eid);
        let x = &b.forces;
        for (end, station) in [(0, "0.000"), (1, "1.000")] {
            let v = chopped(
                &[
                    x.moment_ends[end][0],
                    x.moment_ends[end][1],
                    x.shear[0],
                    x.shear[1],
                    x.axial,
                    x.torque,
                ],
                floor,
            );
            let _ = writeln!(
                t,
                "{:>19}   {station}    {:<13} {:<13}  {:<13} {:<13}  {:<13}  {:<13}  0.0",
                b.grids[end], v[0], v[1], v[2], v[3], v[4], v[5]
            );
        }
    }
}

fn rod_table(f: &mut F06, conrod: bool, rods: &[&super::RodResult]) {
    let name = if conrod { "CONROD" } else { "CROD" };
    f.heading(&format!("FORCES IN ROD ELEMENTS ({name})"));
    let t = &mut f.text;
    let _ = writeln!(t, "       ELEMENT           AXIAL                                     ELEMENT           AXIAL");
    let _ = writeln!(t, "         ID.             FORCE          TORQUE                       ID.             FORCE          TORQUE");
    let floor = floor_of(rods.iter().flat_map(|r| r.force));
    for pair in rods.chunks(2) {
        for r in pair {
            let v = chopped(&r.force, floor);
            let _ = write!(
                t,
                "{:>14}        {:<13}  {:<13}         ",
                r.eid, v[0], v[1]
            );
        }
        let _ = writeln!(t);
    }
}

fn shell_values(s: &super::ShellForces) -> [f64; 8] {
    let (n, m, q) = (s.membrane, s.moment, s.shear);
    [n[0], n[1], n[2], m[0], m[1], m[2], q[0], q[1]]
}

fn shell_table(f: &mut F06, tria: bool, shells: Vec<(u32, &super::ShellForces)>) {
    let (kind, name) = if tria {
        ("TRIANGULAR", "TRIA3")
    } else {
        ("QUADRILATERAL", "QUAD4")
    };
    f.heading(&format!("FORCES IN {kind} ELEMENTS ({name})"));
    let t = &mut f.text;
    let _ = writeln!(t, "    ELEMENT                - MEMBRANE  FORCES -                        - BENDING  MOMENTS -              - TRANSVERSE SHEAR FORCES -");
    let _ = writeln!(t, "      ID              FX            FY            FXY             MX            MY            MXY             QX            QY");
    let mut shells = shells;
    shells.sort_by_key(|s| s.0);
    let floor = floor_of(shells.iter().flat_map(|s| shell_values(s.1)));
    for (eid, s) in shells {
        let v = chopped(&shell_values(s), floor);
        let _ = writeln!(
            t,
            "{eid:>11}      {:<13} {:<13} {:<13}   {:<13} {:<13} {:<13}   {:<13} {}",
            v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]
        );
    }
}

fn bush_table(f: &mut F06, bushes: &[super::BushResult]) {
    f.heading("FORCES IN BUSH ELEMENTS (CBUSH)");
    let t = &mut f.text;
    let _ = writeln!(t, " ");
    let _ = writeln!(t, "                  ELEMENT-ID        FORCE-X       FORCE-Y       FORCE-Z      MOMENT-X      MOMENT-Y      MOMENT-Z");
    let floor = floor_of(bushes.iter().flat_map(|b| b.force));
    for b in bushes {
        let v = chopped(&b.force, floor);
        let _ = writeln!(
            t,
            "0{:>27}      {:<13} {:<13} {:<13} {:<13} {:<13} {}",
            b.eid, v[0], v[1], v[2], v[3], v[4], v[5]
        );
    }
}

fn spring_table(f: &mut F06, form: u8, springs: &[&super::SpringResult]) {
    f.heading(&format!("FORCES IN SCALAR SPRINGS (CELAS{form})"));
    let t = &mut f.text;
    let _ = writeln!(t, "      ELEMENT         FORCE            ELEMENT         FORCE            ELEMENT         FORCE            ELEMENT         FORCE");
    let _ = writeln!(t, "        ID.                              ID.                              ID.                              ID.");
    let floor = floor_of(springs.iter().map(|s| s.force));
    for line in springs.chunks(4) {
        for s in line {
            let v = chopped(&[s.force], floor);
            let _ = write!(t, "{:>13}      {:<13}      ", s.eid, v[0]);
        }
        let _ = writeln!(t);
    }
}
