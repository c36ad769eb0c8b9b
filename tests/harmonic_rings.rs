//! NASTRAN-95's harmonic solid rings (CTRAPAX, CTRIAAX with PRESAX) against Lamé's thick
//! cylinder and against the NASTRAN-95 demonstration outputs of the corpus decks.

mod common;

use common::{floats, solve_text};

const E: f64 = 2.0e5;
const NU: f64 = 0.3;
const P: f64 = 100.0;
const A: f64 = 1.0;
const B: f64 = 2.0;

/// The radial displacement of the cylinder ([`common::lame`]).
fn lame(r: f64) -> f64 {
    common::lame(r, E, NU, P, A, B)
}

/// `n` harmonic rings across the wall, one high; rings 1..=n+1 at z = 0, 101.. at z = h,
/// u_z and the torsion held (plane strain); PRESAX p on the bore all round (0..360 deg).
/// AXIC 2: the pressure is axisymmetric, so harmonics 1 and 2 must stay at rest.
fn cylinder(n: usize, tri: bool) -> String {
    let h = 0.1;
    let mut s =
        String::from("SOL 101\nCEND\nLOAD = 1\nDISP = ALL\nHARMONICS = ALL\nBEGIN BULK\nAXIC,2\n");
    for i in 0..=n {
        let r = A + (B - A) * i as f64 / n as f64;
        s += &format!(
            "RINGAX,{},,{r:.10},0.,,,23456\nRINGAX,{},,{r:.10},{h},,,23456\n",
            i + 1,
            i + 101
        );
    }
    for i in 0..n {
        let (g1, g2, g3, g4) = (i + 1, i + 2, i + 102, i + 101);
        if tri {
            s += &format!("CTRIAAX,{},8,{g1},{g2},{g3}\n", 2 * i + 1);
            s += &format!("CTRIAAX,{},8,{g1},{g3},{g4}\n", 2 * i + 2);
        } else {
            s += &format!("CTRAPAX,{},7,{g1},{g2},{g3},{g4}\n", i + 1);
        }
    }
    s += &format!("PRESAX,1,{P:?},1,101,0.,360.\n");
    s += &format!("PTRAPAX,7,,9\nPTRIAAX,8,,9\nMAT1,9,{E:?},,{NU},1.\nENDDATA\n");
    s
}

fn check_lame(tri: bool) {
    let n = 40;
    let r = solve_text("lame_ax.bdf", &cylinder(n, tri));
    let u = &r.json["subcases"][0]["displacements"];
    let mut worst = 0.0f64;
    for i in [0, n / 4, n / 2, n] {
        let radius = A + (B - A) * i as f64 / n as f64;
        for id in [i + 1, i + 101] {
            let v = floats(&u[format!("{id}:h0")])[0];
            worst = worst.max((v / lame(radius) - 1.0).abs());
            for h in [1, 2] {
                let rest = floats(&u[format!("{id}:h{h}")]);
                assert!(rest.iter().all(|x| x.abs() < 1e-12 * lame(A)), "{rest:?}");
            }
        }
    }
    assert!(
        worst < 2e-3,
        "largest relative difference from Lamé {worst:e}"
    );
}

#[test]
fn trapezoidal_harmonic_rings_give_lames_cylinder() {
    check_lame(false);
}

#[test]
fn triangular_harmonic_rings_give_lames_cylinder() {
    check_lame(true);
}

/// NASTRAN-95 demonstration problem D01-15-1A: a thick cylinder of CTRAPAX and CTRIAAX
/// under a PRESAX patch (7.162 degrees either side of phi = 0), harmonics 0..10. Reference:
/// `tests/corpus/nastran95/demoout/d01151a.out` (extracted to
/// `tests/corpus/references/nastran95/inp/d01151a.inp.json`: the POINTAX displacements and
/// every printed ring harmonic). Measured: within 2.1e-6 of the largest displacement.
#[test]
fn nastran95_d01151a_cylinder_under_a_pressure_patch() {
    let got = common::solve_deck("tests/corpus/nastran95/inp/d01151a.inp");
    let reference = common::corpus_reference("nastran95/inp/d01151a.inp");
    let points = reference["displacements"][0]["points"].as_object().unwrap();
    assert!(points.len() > 1000);
    let largest = floats(&points["11"])[0].abs();
    assert!(largest > 0.027, "{largest}");
    for (point, want) in points {
        let u = floats(&got["subcases"][0]["displacements"][point]);
        for (g, w) in u.iter().zip(floats(want)) {
            assert!(
                (g - w).abs() < 1e-5 * largest,
                "point {point}: {u:?} vs {want}"
            );
        }
    }
}

/// NASTRAN-95 test problem T03-09-1A: free vibrations of a free short thick cylinder of
/// CTRAPAX, harmonics 0 and 1, coupled mass (PARAM COUPMASS 1). Reference:
/// `tests/corpus/nastran95/demoout/t03091a.out`: 1090.003, 1660.250, 1760.034, 1988.622,
/// 2071.862 Hz above the axial rigid-body mode. Measured: within 3e-7.
#[test]
fn nastran95_t03091a_free_cylinder_modes() {
    let got = common::solve_deck("tests/corpus/nastran95/inp/t03091a.inp");
    let modes = got["subcases"][0]["modes"].as_array().unwrap();
    let hz: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(hz[0] < 1.0, "{hz:?}");
    let want = [1090.003, 1660.250, 1760.034, 1988.622, 2071.862];
    for (g, w) in hz[1..].iter().zip(want) {
        assert!((g / w - 1.0).abs() < 1e-6, "{hz:?}");
    }
    assert_eq!(hz.len(), 6, "{hz:?}");
}

/// Bad harmonic-ring input is a located error: a CTRIAAX naming a PTRAPAX, a PRESAX on a
/// ring that does not exist, a trapezoid whose radii differ more than tenfold.
#[test]
fn bad_harmonic_rings_are_errors() {
    let errors = |bulk: &str| {
        let text = format!(
            "SOL 101\nCEND\nLOAD = 1\nBEGIN BULK\nAXIC,1\nRINGAX,1,,1.,0.,,,3456\n\
             RINGAX,2,,20.,0.,,,3456\nRINGAX,3,,20.,1.,,,3456\nRINGAX,4,,1.,1.,,,3456\n\
             PTRAPAX,7,,9\nMAT1,9,1.e7,,.3\n{bulk}ENDDATA\n"
        );
        common::error_messages(&text)
    };
    let e = errors("CTRIAAX,2,7,1,2,3\nPRESAX,1,10.,1,4,0.,10.\n");
    assert!(e.iter().any(|m| m.contains("is a PTRAPAX")), "{e:?}");
    let e = errors("CTRAPAX,1,7,1,2,3,4\nPRESAX,1,10.,1,99,0.,10.\n");
    assert!(e.iter().any(|m| m.contains("RINGAX 99")), "{e:?}");
    let e = errors("CTRAPAX,1,7,1,2,3,4\nPRESAX,1,10.,1,4,0.,10.\n");
    assert!(e.iter().any(|m| m.contains("20.0000 > 10")), "{e:?}");
}

/// A thermal load on harmonic rings is not formed yet: a warning at the request says so
/// (never a silent zero load).
#[test]
fn thermal_load_on_harmonic_rings_is_a_warning() {
    let text = cylinder(2, false)
        .replace("LOAD = 1\n", "LOAD = 1\nTEMPERATURE(LOAD) = 5\n")
        .replace("ENDDATA", "TEMPD,5,100.\nENDDATA");
    let mut d = smartase::diag::Diagnostics::default();
    let deck = smartase::deck::read_deck_str("hot.bdf", &text, common::root(), &mut d);
    smartase::model::Model::build(&deck, smartase::model::Unsupported::Error, &mut d);
    let messages: Vec<&String> = d.list.iter().map(|x| &x.message).collect();
    assert!(
        messages
            .iter()
            .any(|m| m.contains("CTRAPAX / CTRIAAX take no thermal load")),
        "{messages:?}"
    );
}
