//! NASTRAN-95's curved beam (CELBOW) in a whole deck against the NASTRAN-95 output (the
//! closed-form arc checks are the unit tests of `fem::elbow`).

mod common;

use common::floats;

/// NASTRAN-95 test problem T01-18-1A: a 3-D pipe network of CBAR and three 90-degree
/// CELBOW (R = 15) under forces, gravity (the elbows' NSM) and a uniform temperature
/// (which NASTRAN-95 applies to the bars only: message 4015 for the elbows), grid 12
/// moved by an enforced SPC. Reference: `tests/corpus/nastran95/demoout/t01181a.out`
/// (extracted to `tests/corpus/references/nastran95/inp/t01181a.inp.json`). Measured:
/// within 1.1e-5 of the largest displacement (5.61, grid 8 T3).
#[test]
fn nastran95_t01181a_pipe_network_with_elbows() {
    let path = "tests/corpus/nastran95/inp/t01181a.inp";
    let mut d = smartase::diag::Diagnostics::default();
    let deck = smartase::deck::read_deck_file(&common::root().join(path), &mut d).unwrap();
    smartase::model::Model::build(&deck, smartase::model::Unsupported::Error, &mut d);
    assert!(
        d.list
            .iter()
            .any(|w| w.message.contains("CELBOW takes no thermal load")),
        "{:?}",
        d.list.iter().map(|x| &x.message).collect::<Vec<_>>()
    );
    let r = common::solve_file(path);
    let reference = common::corpus_reference("nastran95/inp/t01181a.inp");
    let points = reference["displacements"][0]["points"].as_object().unwrap();
    let largest = floats(&points["8"])[2];
    assert!(largest > 5.6, "{largest}");
    for (grid, want) in points {
        let u = floats(&r.json["subcases"][0]["displacements"][grid]);
        for (c, (g, w)) in u.iter().zip(floats(want)).enumerate() {
            // Rotations judged by the displacement they make over the 15-inch elbows.
            let scale = if c < 3 { 1.0 } else { 15.0 };
            assert!(
                (g - w).abs() * scale < 2e-5 * largest,
                "grid {grid}: {u:?} vs {want}"
            );
        }
    }
}

/// Bad elbow input is a located error, never a number: BETA outside (0, 180), field 9
/// other than 1, v along GA-GB.
#[test]
fn bad_elbows_are_located_errors() {
    let deck = |celbow: &str, beta: &str| {
        format!(
            "SOL 101\nCEND\nLOAD = 1\nSPC = 1\nBEGIN BULK\nGRID,1,,0.,0.,0.\n\
             GRID,2,,10.,10.,0.\n{celbow}\nPELBOW,5,9,1.,1.,1.,2.,,,+P1\n+P1,,,,,,,,,+P2\n\
             +P2,,,,,,,10.,{beta}\nSPC1,1,123456,1\nFORCE,1,2,,1.,1.,0.,0.\n\
             MAT1,9,1.e7,,.3\nENDDATA\n"
        )
    };
    let errors = common::error_messages;
    let e = errors(&deck("CELBOW,1,5,1,2,0.,1.,0.,1", "200."));
    assert!(e.iter().any(|m| m.contains("BETA = 200")), "{e:?}");
    let e = errors(&deck("CELBOW,1,5,1,2,0.,1.,0.,2", "90."));
    assert!(e.iter().any(|m| m.contains("field 9 = 2")), "{e:?}");
    let e = errors(&deck("CELBOW,1,5,1,2,1.,1.,0.,1", "90."));
    assert!(
        e.iter().any(|m| m.contains("v is parallel to GA-GB")),
        "{e:?}"
    );
}
