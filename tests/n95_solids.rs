//! NASTRAN-95's solid cards through decks: CIHEX1/2/3 with PIHEX and PLOAD3, CHEXA1/CHEXA2
//! with their own MAT1, MAT6; against closed forms and with their diagnostics.
//!
//! - a unit brick of one CIHEX (grids numbered as the NASTRAN-95 manual's figures) on rollers,
//!   pulled by PLOAD3 on its x = 1 face (positive outward): `u = p x / E`, `v = -nu p y / E`,
//!   `w = -nu p z / E`, exact for all three, and the total load `p A`;
//! - a CHEXA2 brick heated uniformly (TEMPD) on rollers: free expansion `u = alpha dT x`
//!   exactly, no stress; a CHEXA1 the same;
//! - MAT6 written as the MAT1's C gives the MAT1's displacements;
//! - bad cards: PLOAD3 on a CHEXA1, grids that are not diagonal corners, PIHEX NIP = 5.

mod common;

use common::{floats, solve_text};

const E: f64 = 1000.0;
const NU: f64 = 0.25;

/// Natural coordinates of the grids in the NASTRAN-95 card order (bulk data manual, CIHEX2 and
/// CIHEX3 remark 2): around the bottom face with `between` grids per edge, the vertical edges'
/// levels, the top face.
fn card_coords(between: usize) -> Vec<[f64; 3]> {
    let ring = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    let face = |z: f64| {
        let mut v = Vec::new();
        for c in 0..4 {
            let (a, b) = (ring[c], ring[(c + 1) % 4]);
            for s in 0..=between {
                let t = s as f64 / (between + 1) as f64;
                v.push([a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1), z]);
            }
        }
        v
    };
    let mut out = face(-1.0);
    for s in 1..=between {
        let z = -1.0 + 2.0 * s as f64 / (between + 1) as f64;
        out.extend(ring.iter().map(|&(x, y)| [x, y, z]));
    }
    out.extend(face(1.0));
    out
}

/// A brick [0, 2] x [0, 1] x [0, 1.5] as one element `card` (grids 1..n in card order).
fn brick(card: &str, between: usize, pid: u32) -> (String, Vec<[f64; 3]>) {
    let nat = if between == 0 {
        // CIHEX1 / CHEXA1 / CHEXA2: G1-G4 the bottom face, G5-G8 the top.
        let mut v: Vec<[f64; 3]> = card_coords(0);
        v.truncate(8);
        v
    } else {
        card_coords(between)
    };
    let size = [2.0, 1.0, 1.5];
    let x: Vec<[f64; 3]> = nat
        .iter()
        .map(|p| std::array::from_fn(|d| 0.5 * (p[d] + 1.0) * size[d]))
        .collect();
    let mut s = String::new();
    for (i, p) in x.iter().enumerate() {
        s.push_str(&format!(
            "GRID,{},,{:.10},{:.10},{:.10}\n",
            i + 1,
            p[0],
            p[1],
            p[2]
        ));
    }
    let ids: Vec<String> = (1..=x.len()).map(|i| i.to_string()).collect();
    s.push_str(&format!("{card},7,{pid},{}\n", ids[..6].join(",")));
    for chunk in ids[6..].chunks(8) {
        s.push_str(&format!(",{}\n", chunk.join(",")));
    }
    // Rollers on x = 0, y = 0, z = 0.
    for (i, p) in x.iter().enumerate() {
        let c: String = (0..3)
            .filter(|&d| p[d] == 0.0)
            .map(|d| char::from(b'1' + d as u8))
            .collect();
        if !c.is_empty() {
            s.push_str(&format!("SPC1,1,{c},{}\n", i + 1));
        }
    }
    (s, x)
}

fn deck(case: &str, bulk: &str) -> String {
    format!("SOL 101\nCEND\nSPC = 1\n{case}DISP = ALL\nOLOAD = ALL\nBEGIN BULK\nPARAM,AUTOSPC,YES\n{bulk}ENDDATA\n")
}

fn check_field(
    r: &smartase::solve::Results,
    x: &[[f64; 3]],
    want: impl Fn(&[f64; 3]) -> [f64; 3],
    what: &str,
) {
    let sc = &r.json["subcases"][0];
    for (i, p) in x.iter().enumerate() {
        let u = floats(&sc["displacements"][(i + 1).to_string()]);
        let w = want(p);
        for d in 0..3 {
            assert!(
                (u[d] - w[d]).abs() < 1e-9,
                "{what} grid {}: {u:?} vs {w:?}",
                i + 1
            );
        }
    }
}

#[test]
fn cihex_tension_by_pload3_is_exact() {
    let p = 3.0;
    for (card, between, nip) in [("CIHEX1", 0, ""), ("CIHEX2", 1, ""), ("CIHEX3", 2, "4")] {
        let (mut bulk, x) = brick(card, between, 5);
        bulk.push_str(&format!("PIHEX,5,9,,{nip}\nMAT1,9,{E:.1},,{NU}\n"));
        // The x = 2 face through its diagonal corners: the bottom face's second corner and
        // the top face's third.
        let n = x.len();
        let g2 = between + 2;
        let g_top = n - 4 * (between + 1) + 2 * (between + 1) + 1;
        assert_eq!((x[g2 - 1][0], x[g_top - 1][0]), (2.0, 2.0), "{card}");
        bulk.push_str(&format!("PLOAD3,2,{p:.1},7,{g2},{g_top}\n"));
        let r = solve_text("pload3.bdf", &deck("LOAD = 2\n", &bulk));
        let total: f64 = r.json["subcases"][0]["applied_loads"]
            .as_object()
            .unwrap()
            .values()
            .map(|v| floats(v)[0])
            .sum();
        assert!((total - p * 1.5).abs() < 1e-12, "{card}: total {total}");
        let s = p / E;
        check_field(&r, &x, |q| [s * q[0], -NU * s * q[1], -NU * s * q[2]], card);
    }
}

#[test]
fn chexa1_and_chexa2_expand_freely_under_a_uniform_temperature() {
    let (alpha, dt) = (1e-3, 40.0);
    for card in ["CHEXA1", "CHEXA2"] {
        let (mut bulk, x) = brick(card, 0, 9);
        bulk.push_str(&format!(
            "MAT1,9,{E:.1},,{NU},,{alpha},10.\nTEMPD,3,{:.1}\n",
            10.0 + dt
        ));
        let r = solve_text("free.bdf", &deck("TEMPERATURE(LOAD) = 3\n", &bulk));
        let e = alpha * dt;
        check_field(&r, &x, |q| [e * q[0], e * q[1], e * q[2]], card);
    }
}

#[test]
fn mat6_as_the_mat1_matrix_gives_the_mat1_result() {
    let lam = E * NU / ((1.0 + NU) * (1.0 - 2.0 * NU));
    let mu = E / (2.0 * (1.0 + NU));
    let d = lam + 2.0 * mu;
    let mat6 = format!(
        "MAT6,9,{d:.10},{lam:.10},{lam:.10},0.,0.,0.,{d:.10}\n,{lam:.10},0.,0.,0.,{d:.10},0.,0.,0.\n,{mu:.10},0.,0.,{mu:.10},0.,{mu:.10}\n"
    );
    let run = |mat: &str| {
        let (mut bulk, _) = brick("CIHEX2", 1, 5);
        // Shear and tension on the x = 2 face (FORCE on a corner is enough to compare).
        bulk.push_str(&format!(
            "PIHEX,5,9,30\nCORD2R,30,,0.,0.,0.,0.,0.,1.\n,1.,0.,0.\n{mat}"
        ));
        bulk.push_str("FORCE,2,15,,1.,0.3,0.5,0.2\n");
        let r = solve_text("mat6.bdf", &deck("LOAD = 2\n", &bulk));
        floats(&r.json["subcases"][0]["displacements"]["15"])
    };
    let a = run(&format!("MAT1,9,{E:.1},,{NU}\n"));
    let b = run(&mat6);
    assert!(a[0].abs() > 1e-4);
    for k in 0..3 {
        assert!((a[k] - b[k]).abs() < 1e-9 * a[0].abs(), "{a:?} vs {b:?}");
    }
}

/// The error messages of a deck that must not read.
fn errors(bulk: &str) -> Vec<String> {
    common::error_messages(&deck("LOAD = 2\n", bulk))
}

#[test]
fn bad_n95_solid_cards_are_located_errors() {
    let (chexa, _) = brick("CHEXA1", 0, 9);
    let e = errors(&format!("{chexa}MAT1,9,{E:.1},,{NU}\nPLOAD3,2,1.,7,2,7\n"));
    assert!(
        e.iter().any(|m| m.contains("cannot take a pressure")),
        "{e:?}"
    );

    let (ihex, _) = brick("CIHEX1", 0, 5);
    let e = errors(&format!("{ihex}PIHEX,5,9,,5\nMAT1,9,{E:.1},,{NU}\n"));
    assert!(e.iter().any(|m| m.contains("NIP = 5")), "{e:?}");

    // G1 and G2 share an edge: no face.
    let e = errors(&format!(
        "{ihex}PIHEX,5,9\nMAT1,9,{E:.1},,{NU}\nPLOAD3,2,1.,7,1,2\n"
    ));
    assert!(
        e.iter().any(|m| m.contains("not diagonally opposite")),
        "{e:?}"
    );

    // CHEXA1's MID must be a MAT1, a PIHEX's a MAT1 or MAT6.
    let e = errors(&format!("{chexa}PIHEX,9,3\nMAT1,3,{E:.1},,{NU}\n"));
    assert!(!e.is_empty(), "CHEXA1 naming a PIHEX read");
}
