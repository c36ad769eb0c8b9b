//! PCOMPS layered solids against analytic references:
//!
//! - a brick of two plies (E1 = 1e7 through the bottom quarter, E2 = 3e7 above, nu = 0)
//!   stretched along x by the consistent nodal forces of the uniform strain e = 1e-3:
//!   bottom grids `e int (1 - z) E(z) dz / 2`, top grids `e int z E(z) dz / 2` (unit width
//!   and height). The exact solution, u = e x everywhere, is in the element's space, so
//!   every grid of the face x = 1 moves by 1e-3 exactly; plies misplaced through the
//!   thickness (or averaged) would tilt that face;
//! - the NX deck composite_solids/test.bdf (two identical MAT1 plies) is the homogeneous
//!   solid: the same displacements as its PCOMPS replaced by a PSOLID of that MAT1.

mod common;

use common::{floats, root, solve_text};

fn brick(property: &str, fb: f64, ft: f64) -> String {
    let mut bulk = String::new();
    let xyz = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
        [0.0, 1.0, 1.0],
    ];
    for (i, x) in xyz.iter().enumerate() {
        bulk += &format!("GRID,{},,{:?},{:?},{:?},,456\n", i + 1, x[0], x[1], x[2]);
    }
    // x = 0 face held in x; grid 1 in y and z, grid 4 in z, grid 5 in y.
    bulk += "SPC1,1,1,1,4,5,8\nSPC1,1,23,1\nSPC1,1,3,4\nSPC1,1,2,5\n";
    bulk += "CHEXA,1,7,1,2,3,4,5,6,\n,7,8\n";
    bulk += property;
    bulk += "MAT1,1,1.e7,,0.0\nMAT1,2,3.e7,,0.0\n";
    for (g, f) in [(2, fb), (3, fb), (6, ft), (7, ft)] {
        bulk += &format!("FORCE,1,{g},0,{f:?},1.0,0.0,0.0\n");
    }
    format!("SOL 101\nCEND\nSPC = 1\nLOAD = 1\nDISP = ALL\nBEGIN BULK\n{bulk}ENDDATA\n")
}

#[test]
fn a_two_ply_brick_in_uniform_tension_is_exact() {
    let e = 1e-3;
    // int_0^1 (1 - z) E dz = 1e7 (0.25 - 0.03125) + 3e7 (0.5 - 0.21875) = 1.0625e7;
    // int_0^1 z E dz = 1e7 0.03125 + 3e7 (0.5 - 0.03125) = 1.4375e7.
    let (fb, ft) = (e * 1.0625e7 / 2.0, e * 1.4375e7 / 2.0);
    let pcomps = "PCOMPS,7\n,1,1,0.5,0.0\n,2,2,1.5,30.0\n";
    let r = solve_text("pcomps.bdf", &brick(pcomps, fb, ft));
    let d = &r.json["subcases"][0]["displacements"];
    for g in [2, 3, 6, 7] {
        let u = floats(&d[g.to_string()]);
        assert!(
            (u[0] - e).abs() < 1e-12,
            "grid {g}: u1 = {} (exact {e})",
            u[0]
        );
        assert!(u[1].abs() < 1e-12 && u[2].abs() < 1e-12, "grid {g}: {u:?}");
    }
    // The same plies upside down (the stiff one at the bottom) tilt the face.
    let flipped = "PCOMPS,7\n,2,2,1.5,0.0\n,1,1,0.5,0.0\n";
    let r = solve_text("pcomps.bdf", &brick(flipped, fb, ft));
    let d = &r.json["subcases"][0]["displacements"];
    let (bottom, top) = (floats(&d["2"])[0], floats(&d["6"])[0]);
    assert!((top - bottom).abs() > 1e-4, "bottom {bottom}, top {top}");
}

#[test]
fn identical_isotropic_plies_are_the_homogeneous_solid() {
    let path = root().join("tests/corpus/pynastran/models/nx/composite_solids/test.bdf");
    // The deck asks for stresses only: ask for its displacements too.
    let text = std::fs::read_to_string(path)
        .unwrap()
        .replacen("SPC = 1", "DISP = ALL\nSPC = 1", 1);
    let start = text.find("PCOMPS").unwrap();
    let end = start + text[start..].find("$*").unwrap();
    let homogeneous = format!("{}PSOLID,2,1\n{}", &text[..start], &text[end..]);
    let a = solve_text("test.bdf", &text).json["subcases"][0]["displacements"].clone();
    let b = solve_text("psolid.bdf", &homogeneous).json["subcases"][0]["displacements"].clone();
    let scale = b
        .as_object()
        .unwrap()
        .values()
        .flat_map(floats)
        .fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(scale > 1e-9, "the load must deform the model: {scale}");
    for (g, v) in b.as_object().unwrap() {
        for (x, y) in floats(&a[g]).iter().zip(floats(v)) {
            assert!((x - y).abs() < 1e-9 * scale, "grid {g}: {x} vs {y}");
        }
    }
}
