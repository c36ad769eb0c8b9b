//! Element forces on small decks with closed-form answers, and MSC's signs. References:
//! a cantilever of length L under a tip load P has the bending moment P (L - x) and the
//! shear P (statics); MSC prints both positive for a tip load along +y (plane 1) or +z
//! (plane 2) (the CBAR 13 of pyNastran's static_solid_shell_bar.f06: its M1, M2, V1, V2
//! and its grid point forces fix the signs, src/solve/recovery/lines.rs); a rod carries
//! the applied axial force and torque; a plate strip pulled by N_x has FX = N_x.

use super::tests::{close, f, solve, strip, BAR};

#[test]
fn cantilever_bar_forces_are_p_times_lever_arm() {
    let out = solve(&BAR.replace("STRAIN = ALL", "FORCE = ALL"));
    let (p, l) = (100.0, 2.0);
    // Subcase 1: P along z (plane 2); subcase 2: P along y (plane 1).
    for (sc, plane) in [(0, 1), (1, 0)] {
        let s = &out["subcases"][sc]["forces"];
        for (eid, x_a) in [("1", 0.0), ("2", 1.0)] {
            let rec = &s[eid];
            assert_eq!(rec["type"], "BAR");
            for (end, x) in [("moment_a", x_a), ("moment_b", x_a + 1.0)] {
                let got = f(&rec[end][plane]);
                assert!(
                    (got - p * (l - x)).abs() < 1e-9 * p * l,
                    "{eid} {end}: {got}"
                );
            }
            close(f(&rec["shear"][plane]), p, 1e-9, "shear");
            for other in [
                &rec["moment_a"][1 - plane],
                &rec["shear"][1 - plane],
                &rec["axial"],
            ] {
                assert!(f(other).abs() < 1e-9 * p, "{eid}: {rec}");
            }
        }
    }
    // Subcase 3: 1000 N tension.
    let s = &out["subcases"][2]["forces"];
    close(f(&s["1"]["axial"]), 1000.0, 1e-9, "axial");
    close(f(&s["2"]["axial"]), 1000.0, 1e-9, "axial");
}

#[test]
fn cantilever_beam_forces_match_the_bar() {
    // The same cantilever of CBEAMs: the stations are the ends, with the CBAR's values.
    let deck = BAR
        .replace("STRAIN = ALL", "FORCE = ALL")
        .replace("CBAR,", "CBEAM,")
        .replace(
            "PBAR,1,1,1.-3,2.-7,8.-7,1.-7,,,\n,0.02,0.05,0.02,-0.05,-0.02,0.05,-0.02,-0.05",
            "PBEAM,1,1,1.-3,2.-7,8.-7,,1.-7",
        );
    let out = solve(&deck);
    let rec = &out["subcases"][0]["forces"]["1"];
    assert_eq!(rec["type"], "BEAM");
    close(f(&rec["moment_a"][1]), 200.0, 1e-9, "end A moment, plane 2");
    close(f(&rec["shear"][1]), 100.0, 1e-9, "shear, plane 2");
}

#[test]
fn rod_carries_the_applied_force_and_torque() {
    let out = solve(
        "SOL 101\nCEND\nSPC = 1\nLOAD = 1\nFORCE = ALL\nBEGIN BULK
GRID,1,,0.,0.,0.\nGRID,2,,2.,0.,0.\nCROD,7,1,1,2\nPROD,1,1,4.-4,3.-8,0.01
MAT1,1,2.+11,8.+10,\nSPC1,1,123456,1\nSPC1,1,2356,2
FORCE,1,2,,1000.,1.,0.,0.\nMOMENT,1,2,,6.,1.,0.,0.\nENDDATA\n",
    );
    let rec = &out["subcases"][0]["forces"]["7"];
    close(f(&rec["axial"]), 1000.0, 1e-9, "axial force");
    close(f(&rec["torque"]), 6.0, 1e-9, "torque");
}

#[test]
fn plate_strip_membrane_force_is_nx() {
    // N_x = 2e4 N/m along x: FX = N_x, FY = FXY = 0 in the element axes whatever the
    // material angle (NASTRAN prints shell forces in the element axes); no moments.
    let deck = strip("PSHELL,1,1,0.002,1\nMAT1,1,7.+10,,0.3", "30.")
        .replace("STRAIN = ALL", "FORCE = ALL");
    let out = solve(&deck);
    let n = 2e4;
    for eid in ["1", "2", "3", "4"] {
        let rec = &out["subcases"][0]["forces"][eid];
        assert_eq!(rec["axes"], "element");
        let want = [n, 0.0, 0.0];
        for k in 0..3 {
            let got = f(&rec["membrane"][k]);
            assert!((got - want[k]).abs() < 1e-8 * n, "{eid} N[{k}]: {got}");
            assert!(f(&rec["moment"][k]).abs() < 1e-8 * n, "{eid}: {rec}");
        }
    }
}

#[test]
fn springs_in_series_carry_the_applied_load() {
    // Two CELAS2 in series (k1 = 1000, k2 = 3000) grounded at grid 1's T1 and loaded by
    // P = 600 at grid 3: each carries P; the first in tension from u1 - u2 < 0 means a
    // force k (u1 - u2) = -P, as MSC prints it (F = K (U1 - U2)). A CELAS4 between two
    // scalar points with an SLOAD carries the load with the same sign rule (and so does the
    // CELAS1 from the second point to ground), and a CBUSH under a lateral load at GB
    // carries it in FORCE-Y (MSC: F = K (U_B - U_A), cbush.f06 of pyNastran's unit decks).
    let out = solve(
        "SOL 101\nCEND\nSPC = 1\nLOAD = 1\nFORCE = ALL\nBEGIN BULK
GRID,1,,0.,0.,0.,,23456\nGRID,2,,1.,0.,0.,,23456\nGRID,3,,2.,0.,0.,,23456
CELAS2,1,1000.,1,1,2,1\nCELAS2,2,3000.,2,1,3,1\nSPC1,1,1,1
FORCE,1,3,,600.,1.,0.,0.
SPOINT,11,12\nCELAS4,5,50.,11,12\nCELAS1,6,9,12\nPELAS,9,25.\nSLOAD,1,11,-4.
GRID,21,,0.,0.,5.,,13456\nGRID,22,,1.,0.,5.,,13456\nCBUSH,7,8,21,22,0.,1.,0.\nPBUSH,8,K,1.,200.,1.,1.,1.,1.
FORCE,1,22,,7.,0.,1.,0.\nSPC1,1,2,21\nENDDATA\n",
    );
    let s = &out["subcases"][0]["forces"];
    assert_eq!(s["1"]["type"], "ELAS2");
    close(f(&s["1"]["force"]), -600.0, 1e-9, "spring 1");
    close(f(&s["2"]["force"]), -600.0, 1e-9, "spring 2");
    // SLOAD -4 at point 11: u11 - u12 = -4 / 50.
    close(f(&s["5"]["force"]), -4.0, 1e-9, "CELAS4");
    close(f(&s["6"]["force"]), -4.0, 1e-9, "CELAS1 to ground");
    assert_eq!(s["7"]["type"], "BUSH");
    close(f(&s["7"]["force"][1]), 7.0, 1e-9, "CBUSH FORCE-Y");
}
