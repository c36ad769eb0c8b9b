//! The MYSTRAN corpus cantilever plate (Build_Test_Cases/statics/cquad4_pshell_center.bdf,
//! ctria3_pshell_center.bdf: 50 x 50, t = 0.1, E = 1e7, nu = 0.25, clamped along y = 0,
//! PLOAD2 p = 1.1) meshed 16 x 16: the mean tip deflection against MYSTRAN 18.0.0.1's on the
//! same mesh (scripts/corpus/plate_convergence.py prints both: CQUAD4 984.069, CTRIA3 984.268).
//! The one-element decks of the corpus differ from MYSTRAN by 19 % (quad) and 45 % (tria):
//! MYSTRAN's own plate elements (MIN4/MIN3, with pressure moments in its load vector), which
//! converge to the same deflection as ours.

mod common;

use common::{floats, solve_text};

fn tip_deflection(n: usize, tria: bool) -> f64 {
    let h = 50.0 / n as f64;
    let gid = |i: usize, j: usize| 1 + i + (n + 1) * j;
    let mut s = String::from("SOL 101\nCEND\nDISP = ALL\nSPC = 101\nLOAD = 1\nBEGIN BULK\n");
    for j in 0..=n {
        for i in 0..=n {
            s += &format!(
                "GRID,{},,{:?},{:?},0.\n",
                gid(i, j),
                i as f64 * h,
                j as f64 * h
            );
        }
    }
    let mut eid = 0;
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (gid(i, j), gid(i + 1, j), gid(i + 1, j + 1), gid(i, j + 1));
            if tria {
                s += &format!("CTRIA3,{},91,{a},{b},{c}\n", eid + 1);
                s += &format!("CTRIA3,{},91,{a},{c},{d}\n", eid + 2);
                eid += 2;
            } else {
                s += &format!("CQUAD4,{},91,{a},{b},{c},{d}\n", eid + 1);
                eid += 1;
            }
        }
    }
    s += &format!(
        "PSHELL,91,20,0.1,20,1.0,20,0.83333\nMAT1,20,10.+6,4.+6,.25\n\
         PLOAD2,1,1.1,1,THRU,{eid}\nSPC1,101,123456,1,THRU,{}\nPARAM,AUTOSPC,YES\nENDDATA\n",
        n + 1
    );
    let r = solve_text("plate.bdf", &s);
    let d = &r.json["subcases"][0]["displacements"];
    (0..=n)
        .map(|i| floats(&d[gid(i, n).to_string()])[2])
        .sum::<f64>()
        / (n + 1) as f64
}

#[test]
fn quad_mesh_converges_with_mystran() {
    let (ours, mystran) = (tip_deflection(16, false), 984.069);
    assert!(
        (ours / mystran - 1.0).abs() < 1e-3,
        "{ours} vs MYSTRAN {mystran}"
    );
}

#[test]
fn tria_mesh_converges_with_mystran() {
    let (ours, mystran) = (tip_deflection(16, true), 984.268);
    assert!(
        (ours / mystran - 1.0).abs() < 1e-3,
        "{ours} vs MYSTRAN {mystran}"
    );
}
