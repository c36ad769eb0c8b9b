//! NASTRAN-95's axisymmetric rings (CTRAPRG, CTRIARG) and the general element (GENEL) in
//! whole decks, against closed-form solutions.

mod common;

use common::solve_text;

const E: f64 = 2.0e5;
const NU: f64 = 0.3;
const P: f64 = 100.0;
const A: f64 = 1.0;
const B: f64 = 2.0;

/// The radial displacement of the cylinder ([`common::lame`]).
fn lame(r: f64) -> f64 {
    common::lame(r, E, NU, P, A, B)
}

/// `n` rings across the wall, one high (h = 0.1); grids 1..=n+1 at z = 0, 101.. at z = h;
/// T3 held everywhere (plane strain); the pressure on the bore is the ring load
/// p 2 pi a h, half on each inner grid. `tri`: each quadrilateral split into two CTRIARG.
fn cylinder(n: usize, tri: bool) -> String {
    let h = 0.1;
    let mut s =
        String::from("SOL 101\nCEND\nLOAD = 1\nDISP = ALL\nBEGIN BULK\nGRDSET,,,,,,,23456\n");
    for i in 0..=n {
        let r = A + (B - A) * i as f64 / n as f64;
        s += &format!(
            "GRID,{},,{r:.10},0.,0.\nGRID,{},,{r:.10},0.,{h}\n",
            i + 1,
            i + 101
        );
    }
    for i in 0..n {
        let (g1, g2, g3, g4) = (i + 1, i + 2, i + 102, i + 101);
        if tri {
            s += &format!("CTRIARG,{},{g1},{g2},{g3},0.,7\n", 2 * i + 1);
            s += &format!("CTRIARG,{},{g1},{g3},{g4},0.,7\n", 2 * i + 2);
        } else {
            s += &format!("CTRAPRG,{},{g1},{g2},{g3},{g4},0.,7\n", i + 1);
        }
    }
    let f = P * 2.0 * std::f64::consts::PI * A * h / 2.0;
    s += &format!("FORCE,1,1,,{f},1.,0.,0.\nFORCE,1,101,,{f},1.,0.,0.\n");
    s += &format!("MAT1,7,{E:?},,{NU},1.\nENDDATA\n");
    s
}

fn check_lame(tri: bool) {
    let n = 40;
    let r = solve_text("lame.bdf", &cylinder(n, tri));
    let u = &r.json["subcases"][0]["displacements"];
    let mut worst = 0.0f64;
    for i in [0, n / 4, n / 2, n] {
        let radius = A + (B - A) * i as f64 / n as f64;
        for id in [i + 1, i + 101] {
            let v = u[id.to_string()][0].as_f64().unwrap();
            worst = worst.max((v / lame(radius) - 1.0).abs());
        }
    }
    assert!(
        worst < 1e-3,
        "largest relative difference from Lamé {worst:e}"
    );
}

#[test]
fn trapezoidal_rings_give_lames_cylinder() {
    check_lame(false);
}

#[test]
fn triangular_rings_give_lames_cylinder() {
    check_lame(true);
}

/// A cantilever (E A = 6, E I = 0.5, L = 3 in three bays) built of GENELs of each form
/// (Z grounded, K with S given, Z with S computed) and its tip under an axial and a
/// transverse load: u = F L / E A, v = F L^3 / (3 E I), rz = F L^2 / (2 E I).
#[test]
fn genel_chain_is_a_cantilever() {
    let deck = "SOL 101\nCEND\nLOAD = 1\nDISP = ALL\nBEGIN BULK\nGRDSET,,,,,,,345\n\
        GRID,1,,0.,0.,0.,,123456\nGRID,2,,1.,0.,0.\nGRID,3,,2.,0.,0.\nGRID,4,,3.,0.,0.\n\
        GENEL,1,,2,1,2,2,2,6,+A\n+A,Z,.1666666666667,0.,0.,.6666666666667,1.,2.\n\
        GENEL,2,,3,1,3,2,3,6,+B\n+B,UD,,2,1,2,2,2,6,+C\n+C,K,6.,0.,0.,6.,-3.,2.,,+D\n\
        +D,S,1.,0.,0.,0.,1.,1.,0.,+E\n+E,0.,1.\n\
        GENEL,3,,4,1,4,2,4,6,+F\n+F,UD,,3,1,3,2,3,6,+G\n+G,Z,.1666666666667,0.,0.,.6666666666667,1.,2.\n\
        FORCE,1,4,,1.,1.,1.,0.\nENDDATA\n";
    let r = solve_text("genel.bdf", deck);
    let u = common::floats(&r.json["subcases"][0]["displacements"]["4"]);
    let (ea, ei, l): (f64, f64, f64) = (6.0, 0.5, 3.0);
    let expected = [l / ea, l.powi(3) / (3.0 * ei), l * l / (2.0 * ei)];
    for (got, want) in [u[0], u[1], u[5]].into_iter().zip(expected) {
        assert!((got / want - 1.0).abs() < 1e-9, "{u:?} vs {expected:?}");
    }
}
