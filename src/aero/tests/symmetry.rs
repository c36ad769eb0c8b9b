//! Symmetry images: a half model with a plane of symmetry must reproduce the full mirrored
//! model's symmetric (or antisymmetric) response at k > 0. The reference is the full model
//! computed without images by the same code (an exact identity, to round-off).

use super::super::*;
use super::{mat_vec, mirror_y, modes, panel};
use num_complex::Complex64 as c64;

fn max_dev(a: &[c64], b: &[c64]) -> f64 {
    let peak = b.iter().map(|z| z.norm()).fold(0.0, f64::max);
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
        / peak
}

/// Largest entry difference over the largest entry.
fn mat_dev(a: &faer::Mat<c64>, b: &faer::Mat<c64>) -> f64 {
    let flat = |m: &faer::Mat<c64>| -> Vec<c64> {
        (0..m.ncols())
            .flat_map(|j| (0..m.nrows()).map(move |i| m[(i, j)]))
            .collect()
    };
    max_dev(&flat(a), &flat(b))
}

fn check_xz(right: &[BoxGeometry], kernel: Kernel, mach: f64, k: f64) {
    let b = 0.5;
    let left = mirror_y(right);
    let full: Vec<BoxGeometry> = left.iter().chain(right).cloned().collect();
    let n = right.len();
    let settings = |symmetry| DlmSettings {
        kernel,
        symmetry,
        reference_semichord: b,
    };
    let q_full = DlmGeometry::without_mirror_split(&full, mach, &settings(Symmetry::NONE))
        .unwrap()
        .aic(k)
        .unwrap();
    let [_, w_right] = modes(right, k, b, 0.25);
    for (mirror, sign) in [(Mirror::Symmetric, 1.0), (Mirror::Antisymmetric, -1.0)] {
        let q_half = DlmGeometry::new(right, mach, &settings(Symmetry::xz(mirror)))
            .unwrap()
            .aic(k)
            .unwrap();
        let cp_half = mat_vec(&q_half, &w_right);
        let w_full: Vec<c64> = w_right
            .iter()
            .map(|w| w * sign)
            .chain(w_right.iter().copied())
            .collect();
        let cp_full = mat_vec(&q_full, &w_full);
        let dev = max_dev(&cp_half, &cp_full[n..]);
        assert!(dev < 1e-9, "{kernel:?} {mirror:?} M={mach} k={k}: {dev:e}");
        // The left half carries the mirrored (or opposite) pressures.
        let dev_l = max_dev(
            &cp_full[..n].iter().map(|c| c * sign).collect::<Vec<_>>(),
            &cp_full[n..],
        );
        assert!(
            dev_l < 1e-9,
            "{kernel:?} {mirror:?}: full model not symmetric {dev_l:e}"
        );
    }
}

#[test]
fn half_model_xz_equals_full_model_planar_swept() {
    let right = panel([0.0, 0.0, 0.0], 1.0, [0.6, 2.0, 0.0], 0.5, 5, 8);
    for kernel in [Kernel::Quartic, Kernel::Parabolic] {
        check_xz(&right, kernel, 0.5, 0.8);
        check_xz(&right, kernel, 0.0, 2.0);
    }
}

#[test]
fn half_model_xz_equals_full_model_nonplanar() {
    // Dihedral wing plus a winglet-like fin at the tip: non-planar pairs with the images.
    let mut right = panel([0.0, 0.0, 0.0], 1.0, [0.2, 1.8, 0.3], 0.8, 4, 6);
    right.extend(panel([0.2, 1.8, 0.3], 0.8, [0.4, 1.9, 0.9], 0.5, 4, 3));
    for kernel in [Kernel::Quartic, Kernel::Parabolic] {
        check_xz(&right, kernel, 0.7, 1.0);
    }
}

#[test]
fn ground_effect_half_model_xy_equals_full_model() {
    // Wing at height 0.4 above z = 0: the XY image (geometric mirror, Symmetric) must equal
    // the full model wing + mirrored wing with mirrored motion.
    let upper = panel([0.0, -1.5, 0.4], 1.0, [0.0, 1.5, 0.4], 1.0, 4, 10);
    let lower: Vec<BoxGeometry> = upper.iter().map(|b| b.mirrored(2)).collect();
    let full: Vec<BoxGeometry> = upper.iter().chain(&lower).cloned().collect();
    let (k, b, mach) = (0.6, 0.5, 0.3);
    let s = |symmetry| DlmSettings {
        kernel: Kernel::Quartic,
        symmetry,
        reference_semichord: b,
    };
    let q_full = DlmGeometry::without_mirror_split(&full, mach, &s(Symmetry::NONE))
        .unwrap()
        .aic(k)
        .unwrap();
    let q_half = DlmGeometry::new(
        &upper,
        mach,
        &s(Symmetry {
            xz: Mirror::None,
            xy: Mirror::Symmetric,
        }),
    )
    .unwrap()
    .aic(k)
    .unwrap();
    let [_, w] = modes(&upper, k, b, 0.25);
    let w_full: Vec<c64> = w.iter().chain(&w).copied().collect();
    let dev = max_dev(
        &mat_vec(&q_half, &w),
        &mat_vec(&q_full, &w_full)[..upper.len()],
    );
    assert!(dev < 1e-9, "ground effect: {dev:e}");
    // Ground effect raises the steady lift of a wing at height 0.4 c (physical check).
    let lift = |q: &faer::Mat<c64>, boxes: &[BoxGeometry]| -> f64 {
        let cp = mat_vec(q, &vec![c64::new(1.0, 0.0); boxes.len()]);
        boxes.iter().zip(&cp).map(|(bx, c)| c.re * bx.area).sum()
    };
    let free = DlmGeometry::new(&upper, mach, &s(Symmetry::NONE))
        .unwrap()
        .aic(0.0)
        .unwrap();
    let ground = DlmGeometry::new(
        &upper,
        mach,
        &s(Symmetry {
            xz: Mirror::None,
            xy: Mirror::Symmetric,
        }),
    )
    .unwrap()
    .aic(0.0)
    .unwrap();
    assert!(lift(&ground, &upper) > 1.05 * lift(&free, &upper));
}

#[test]
fn mirror_split_of_a_full_model_equals_the_whole_solution() {
    // A full model whose boxes are mirror pairs is solved as its SYMXZ = +1 and -1 halves
    // (dlm.rs, mirror.rs); the reference is the same full model solved whole. Cases: the
    // left half as the mirror image (normals mirrored), the left half defined the other way
    // round (normals opposite, sign -1), and a non-planar wing with a fin.
    let wing = panel([0.0, 0.0, 0.0], 1.0, [0.6, 2.0, 0.0], 0.5, 4, 6);
    let mut fin = panel([0.0, 0.0, 0.0], 1.0, [0.2, 1.8, 0.3], 0.8, 3, 5);
    fin.extend(panel([0.2, 1.8, 0.3], 0.8, [0.4, 1.9, 0.9], 0.5, 3, 3));
    let reversed: Vec<BoxGeometry> = wing
        .iter()
        .map(|b| {
            let m = |p: [f64; 3]| [p[0], -p[1], p[2]];
            let [p1, p2, p3, p4] = b.corners;
            BoxGeometry::new(b.id, 0, [m(p1), m(p2), m(p3), m(p4)]).unwrap()
        })
        .collect();
    let cases = [
        ("mirrored", [mirror_y(&wing), wing.clone()].concat()),
        ("reversed", [reversed, wing.clone()].concat()),
        ("fin", [fin.clone(), mirror_y(&fin)].concat()),
    ];
    for (name, full) in &cases {
        for kernel in [Kernel::Quartic, Kernel::Parabolic] {
            let settings = DlmSettings {
                kernel,
                symmetry: Symmetry::NONE,
                reference_semichord: 0.5,
            };
            let split = DlmGeometry::new(full, 0.6, &settings).unwrap();
            let whole = DlmGeometry::without_mirror_split(full, 0.6, &settings).unwrap();
            assert!(
                split.is_mirror_split() && !whole.is_mirror_split(),
                "{name}"
            );
            for k in [0.0, 0.4, 1.5] {
                let dev = mat_dev(&split.aic(k).unwrap(), &whole.aic(k).unwrap());
                assert!(dev < 1e-12, "{name} {kernel:?} k={k}: AIC {dev:e}");
                let dev = mat_dev(&split.normalwash(k).unwrap(), &whole.normalwash(k).unwrap());
                assert!(dev < 1e-12, "{name} {kernel:?} k={k}: D {dev:e}");
                // Pressures by LU solves (split and whole) against the explicit AIC.
                let [heave, pitch] = modes(full, k, 0.5, 0.25);
                let w = faer::Mat::from_fn(full.len(), 2, |i, c| [heave[i], pitch[i]][c]);
                let cp = whole.aic(k).unwrap() * &w;
                for geo in [&split, &whole] {
                    let dev = mat_dev(&geo.pressures(k, &w).unwrap(), &cp);
                    assert!(dev < 1e-12, "{name} {kernel:?} k={k}: pressures {dev:e}");
                }
            }
            let (s, w) = (split.steady_normalwash(), whole.steady_normalwash());
            let to_c = |m: &faer::Mat<f64>| {
                faer::Mat::from_fn(m.nrows(), m.ncols(), |i, j| c64::new(m[(i, j)], 0.0))
            };
            assert!(mat_dev(&to_c(&s), &to_c(&w)) < 1e-13, "{name}: VLM");
        }
    }
    // Not split: one side only, or a box across the plane y = 0.
    let settings = DlmSettings::default();
    assert!(!DlmGeometry::new(&wing, 0.5, &settings)
        .unwrap()
        .is_mirror_split());
    let across = panel([0.0, -1.0, 0.0], 1.0, [0.0, 1.0, 0.0], 1.0, 2, 3);
    assert!(!DlmGeometry::new(&across, 0.5, &settings)
        .unwrap()
        .is_mirror_split());
    let even = panel([0.0, -1.0, 0.0], 1.0, [0.0, 1.0, 0.0], 1.0, 2, 4);
    assert!(DlmGeometry::new(&even, 0.5, &settings)
        .unwrap()
        .is_mirror_split());
}
