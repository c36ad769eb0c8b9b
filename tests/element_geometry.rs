//! Quadrilaterals with an interior angle of 180 degrees or more (src/model/element_geometry.rs):
//!
//! - a CQUAD4 with a straight corner (G2 on the G1-G3 side, MYSTRAN's
//!   Build_Test_Cases/statics/cquad4_bad_quality.bdf shape) is formed, with a warning at the
//!   G2 field, and passes the membrane patch test: under a uniform stress `sigma_x` (its edge
//!   tractions lumped to the corners) every grid moves as `u = sigma x / E`,
//!   `v = -nu sigma y / E` (plane stress, exact for any element that passes the patch test);
//! - a CSHEAR of that shape is refused when it is formed, at the G2 field, as NASTRAN-95's
//!   USER FATAL 2027.

mod common;

use common::{floats, root, solve_text};
use smartase::deck::read_deck_str;
use smartase::diag::{Diagnostics, Severity};
use smartase::model::{Model, Unsupported};

const E: f64 = 1.0e7;
const NU: f64 = 0.25;

/// G1 (0,0) G2 (50,0) G3 (100,0) G4 (100,100): the corner at G2 is 180 degrees.
const GRIDS: &str = "GRID,1,,0.,0.,0.,,3456\nGRID,2,,50.,0.,0.,,3456\n\
                     GRID,3,,100.,0.,0.,,3456\nGRID,4,,100.,100.,0.,,3456\n";

fn diagnostics(text: &str) -> (Diagnostics, String) {
    let mut d = Diagnostics::default();
    let deck = read_deck_str("geometry.bdf", text, &root().join("decks"), &mut d);
    Model::build(&deck, Unsupported::Error, &mut d);
    (d, text.to_string())
}

/// The text under the first label of the first diagnostic of code `code`.
fn labelled(d: &Diagnostics, text: &str, code: &str) -> (Severity, String) {
    let x = d
        .list
        .iter()
        .find(|x| x.code == code)
        .unwrap_or_else(|| panic!("no {code} in {:?}", d.list));
    let s = x.labels[0].span;
    (
        x.severity,
        text[s.start as usize..s.end as usize].to_string(),
    )
}

#[test]
fn straight_corner_cquad4_is_formed_and_passes_the_patch_test() {
    let (t, sigma) = (0.1, 1000.0);
    // Uniform sigma_x: the side x = 100 (length 100) carries +sigma t 100 along x, the
    // diagonal G4-G1 (length 100 sqrt 2, normal (-1, 1)/sqrt 2) -sigma t 100; each half to
    // its two ends. The sides on y = 0 carry nothing.
    let f = sigma * t * 50.0;
    let text = format!(
        "SOL 101\nCEND\nSPC = 1\nLOAD = 5\nDISP = ALL\nBEGIN BULK\n{GRIDS}\
         CQUAD4,10,20,1,2,3,4\nPSHELL,20,30,{t:?}\nMAT1,30,{E:?},,{NU:?}\n\
         SPC1,1,12,1\nSPC1,1,2,2,3\nSPC1,1,6,2\n\
         FORCE,5,3,0,{f:?},1.,0.,0.\nFORCE,5,1,0,{f:?},-1.,0.,0.\nENDDATA\n"
    );
    let (d, text) = diagnostics(&text);
    assert_eq!(
        labelled(&d, &text, "model::element-geometry"),
        (Severity::Warning, "2".to_string()),
        "a warning at the G2 field"
    );
    let r = solve_text("straight_corner.bdf", &text);
    let disp = &r.json["subcases"][0]["displacements"];
    let eps = sigma / E;
    for (g, x, y) in [(2, 50.0, 0.0), (3, 100.0, 0.0), (4, 100.0, 100.0)] {
        let u = floats(&disp[g.to_string()]);
        let (ux, uy) = (eps * x, -NU * eps * y);
        assert!(
            (u[0] - ux).abs() < 1e-9 * eps * 100.0,
            "grid {g} u {} vs {ux}",
            u[0]
        );
        assert!(
            (u[1] - uy).abs() < 1e-9 * eps * 100.0,
            "grid {g} v {} vs {uy}",
            u[1]
        );
    }
}

#[test]
fn straight_corner_cshear_is_refused_at_its_grid() {
    let text = format!(
        "SOL 101\nCEND\nBEGIN BULK\n{GRIDS}CSHEAR,10,20,1,2,3,4\nPSHEAR,20,30,0.1\n\
         MAT1,30,{E:?},,{NU:?}\nENDDATA\n"
    );
    let mut d = Diagnostics::default();
    let deck = read_deck_str("shear.bdf", &text, &root().join("decks"), &mut d);
    let m = Model::build(&deck, Unsupported::Error, &mut d);
    assert!(!d.has_errors(), "{:?}", d.list);
    let errors = smartase::solve::run(&m, &deck).err().expect("refused");
    let e = errors
        .iter()
        .find(|x| x.message.contains("interior angle at G2"))
        .unwrap_or_else(|| panic!("{errors:?}"));
    assert_eq!(e.severity, Severity::Error);
    let s = e.labels[0].span;
    assert_eq!(
        &text[s.start as usize..s.end as usize],
        "2",
        "at the G2 field"
    );
}

#[test]
fn convex_quadrilaterals_are_not_flagged() {
    let text = "SOL 101\nCEND\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n\
                GRID,3,,1.2,1.,0.\nGRID,4,,0.,1.,0.\nCQUAD4,10,20,1,2,3,4\nCSHEAR,11,21,1,2,3,4\n\
                PSHELL,20,30,0.1\nPSHEAR,21,30,0.1\nMAT1,30,1.e7,,0.25\nENDDATA\n";
    let (d, _) = diagnostics(text);
    assert!(
        d.list.iter().all(|x| x.code != "model::element-geometry"),
        "{:?}",
        d.list
    );
}
