//! Unit checks of the building blocks against analytic results and quadrature.

use super::super::integrate::{line_integrals, station_weights};
use super::super::kernel::{Approximation, KernelStation, Series};
use super::super::lanes::{C4, F4};
use super::super::*;
use faer::Mat;
use num_complex::Complex64 as c64;

/// The values in lanes (the last one repeated to fill four), for the lane functions.
fn lanes(v: &[f64]) -> F4 {
    F4::from([0, 1, 2, 3].map(|l| v[l.min(v.len() - 1)]))
}

/// Composite Simpson rule on [a, b] with n (even) intervals.
fn simpson(f: impl Fn(f64) -> c64, a: f64, b: f64, n: usize) -> c64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        s += w * f(a + i as f64 * h);
    }
    s * (h / 3.0)
}

#[test]
fn exponential_fits_of_one_minus_u_over_sqrt() {
    // Reference: the exact function 1 - u / sqrt(1 + u^2) that the tables approximate
    // (Laschka 1963; Desmarais 1982, whose stated accuracy is much better than Laschka's).
    let mut max_l: f64 = 0.0;
    let mut max_d: f64 = 0.0;
    for i in 0..=4000 {
        let u = i as f64 * 0.01;
        let exact = 1.0 - u / (1.0 + u * u).sqrt();
        max_l = max_l.max((Approximation::Laschka.approx(u) - exact).abs());
        max_d = max_d.max((Approximation::Desmarais.approx(u) - exact).abs());
    }
    assert!(max_l < 5e-3, "Laschka max error {max_l}");
    assert!(max_d < 5e-4, "Desmarais max error {max_d}");
}

#[test]
fn integrals_i1_i2_against_quadrature() {
    // I1 = int_{u1}^inf e^{-i k1 u} (1+u^2)^{-3/2} du, I2 with exponent -5/2, by Simpson in
    // u = tan(theta) (smooth, finite interval).
    for approx in [Approximation::Laschka, Approximation::Desmarais] {
        let series = Series::new(approx);
        // Four u1 per call, of both signs in one call (the reflection is chosen by lane).
        for u1s in [[-8.0, -1.5, -0.2, 0.0], [0.3, 2.0, 10.0, -0.7]] {
            for &k1 in &[0.0, 0.3, 1.0, 3.0] {
                let (i1, i2, _) = series.i1_i2::<true>(&series.at(lanes(&u1s)), F4::splat(k1));
                for (l, &u1) in u1s.iter().enumerate() {
                    let th0 = f64::atan(u1);
                    let th1 = std::f64::consts::FRAC_PI_2;
                    let q1 = simpson(
                        |th| {
                            let u = th.tan();
                            c64::from_polar(th.cos(), -k1 * u)
                        },
                        th0,
                        th1 - 1e-9,
                        200_000,
                    );
                    let q2 = simpson(
                        |th| {
                            let u = th.tan();
                            c64::from_polar(th.cos().powi(3), -k1 * u)
                        },
                        th0,
                        th1 - 1e-9,
                        200_000,
                    );
                    let (i1, i2) = (i1.lane(l), i2.lane(l));
                    let tol = match approx {
                        Approximation::Laschka => 1e-2,
                        Approximation::Desmarais => 2e-3,
                    };
                    assert!(
                        (i1 - q1).norm() < tol,
                        "{approx:?} I1 u1={u1} k1={k1}: {i1} vs {q1}"
                    );
                    assert!(
                        (i2 - q2).norm() < tol,
                        "{approx:?} I2 u1={u1} k1={k1}: {i2} vs {q2}"
                    );
                }
            }
        }
    }
}

#[test]
fn kernel_increment_vanishes_at_zero_frequency() {
    // Landahl's K1, K2 at k = 0 reduce analytically to K10 = -1 - x0/R and
    // K20 = 2 + x0/R (2 + beta^2 r1^2/R^2) (Rodden 1971, eqs. 15-16).
    let series = Series::new(Approximation::Desmarais);
    for &mach in &[0.0, 0.5, 0.9] {
        let beta2 = 1.0 - mach * mach;
        for x0s in [[-3.0, -0.2, 0.0, 0.4], [5.0, 0.0, -0.2, 2.0]] {
            for &r1 in &[0.05, 0.7, 4.0] {
                let one = C4::splat(c64::new(1.0, 0.0));
                let station = KernelStation::new(&series, lanes(&x0s), F4::splat(r1), mach, beta2);
                let (a, b) = station.increment::<true>(&series, 0.0, one);
                for (l, x0) in x0s.iter().enumerate() {
                    assert!(
                        a.lane(l).norm() < 1e-12 && b.lane(l).norm() < 1e-12,
                        "M={mach} x0={x0} r1={r1}"
                    );
                }
            }
        }
    }
}

#[test]
fn station_weights_integrate_polynomials_against_quadrature() {
    // The weights of the station values give the closed-form spanwise integrals of the
    // polynomial through them against 1/r^2 and 1/r^4: compared with Simpson quadrature
    // (points off the plane, full value), a quartic through five stations and a parabola
    // through three.
    let e = 0.7;
    let c = [0.3, -0.5, 1.1, 0.2, -0.6];
    let points = [(0.1, 0.3), (1.4, 0.2), (-3.0, 1.5), (0.0, 0.05)];
    let ys = points.map(|p| p.0);
    let ints = line_integrals(lanes(&ys), lanes(&points.map(|p| p.1)), e, false);
    for degree in [2, 4] {
        let poly = |eta: f64| (0..=degree).map(|m| c[m] * eta.powi(m as i32)).sum::<f64>();
        let sum = |w: &[F4], fractions: &[f64]| {
            w.iter()
                .zip(fractions)
                .fold(F4::ZERO, |acc, (&w, &f)| acc + w * poly(f * e))
        };
        let weighted = |ints: &[F4; 5]| match degree {
            2 => sum(
                &station_weights::<3>(ints, lanes(&ys), e),
                &[-1.0, 0.0, 1.0],
            ),
            _ => sum(
                &station_weights::<5>(ints, lanes(&ys), e),
                &[-1.0, -0.5, 0.0, 0.5, 1.0],
            ),
        };
        let (a1, a2) = (weighted(&ints.j), weighted(&ints.g));
        for (l, &(y, z)) in points.iter().enumerate() {
            // int P / r^(2 power), r^2 = (y - eta)^2 + z^2.
            let quadrature = |power: i32| {
                let f = |eta: f64| poly(eta) / ((y - eta).powi(2) + z * z).powi(power);
                simpson(|eta| c64::new(f(eta), 0.0), -e, e, 400_000).re
            };
            let (num1, num2) = (quadrature(1), quadrature(2));
            let (a1, a2) = (a1.to_array()[l], a2.to_array()[l]);
            assert!(
                (a1 - num1).abs() < 1e-7 * num1.abs().max(1.0),
                "J degree {degree} y={y} z={z}: {a1} {num1}"
            );
            assert!(
                (a2 - num2).abs() < 1e-6 * num2.abs().max(1.0),
                "G degree {degree} y={y} z={z}: {a2} {num2}"
            );
        }
    }
}

#[test]
fn box_geometry_of_a_unit_box() {
    let b = BoxGeometry::new(
        7,
        0,
        [[0., 0., 0.], [2., 0., 0.], [2., 1., 0.], [0., 1., 0.]],
    )
    .unwrap();
    assert_eq!(b.id, 7);
    assert!((b.area - 2.0).abs() < 1e-15);
    assert_eq!(b.normal, [0.0, 0.0, 1.0]);
    assert_eq!(b.collocation, [1.5, 0.5, 0.0]);
    assert_eq!(b.load_point, [0.5, 0.5, 0.0]);
    assert!((b.chord - 2.0).abs() < 1e-15 && (b.span - 1.0).abs() < 1e-15);
    // A vertical box (fin) with P1 at the root and P4 at the tip has normal -y.
    let f = BoxGeometry::new(
        1,
        0,
        [[0., 0., 0.], [1., 0., 0.], [1., 0., 1.], [0., 0., 1.]],
    )
    .unwrap();
    assert!((f.normal[1] + 1.0).abs() < 1e-15);
}

#[test]
fn caero1_order_ids_and_area() {
    // Trapezoid: root chord 2, tip chord 1, LE sweep, span 3: area 4.5.
    let panel = Caero1Panel {
        p1: [0., 0., 0.],
        x12: 2.0,
        p4: [1., 3., 0.],
        x43: 1.0,
    };
    let boxes = caero1_boxes(1001, &panel, &[0.0, 0.25, 1.0], &equal_divisions(3)).unwrap();
    assert_eq!(boxes.len(), 6);
    let ids: Vec<u64> = boxes.iter().map(|b| b.id).collect();
    assert_eq!(ids, vec![1001, 1002, 1003, 1004, 1005, 1006]);
    // Box 1002 is the second chordwise box of the first strip.
    assert!((boxes[1].corners[0][0] - 0.5).abs() < 1e-14);
    assert!(boxes[1].corners[0][1].abs() < 1e-14);
    // Box 1003 starts the second strip at y = 1 (LE at x = 1/3).
    assert!((boxes[2].corners[0][1] - 1.0).abs() < 1e-14);
    assert!((boxes[2].corners[0][0] - 1.0 / 3.0).abs() < 1e-14);
    let area: f64 = boxes.iter().map(|b| b.area).sum();
    assert!((area - 4.5).abs() < 1e-12);
    assert!(caero1_boxes(1, &panel, &[0.0, 0.5], &[0.0, 1.0]).is_err());
    assert!(caero1_boxes(1, &panel, &[0.0, 0.6, 0.5, 1.0], &[0.0, 1.0]).is_err());
}

#[test]
fn bad_input_is_a_typed_error() {
    let good = [[[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]]];
    for mach in [1.0, 1.2, -0.1, f64::NAN, f64::INFINITY] {
        let r = aic(&good, mach, 0.1, 0.5, Kernel::Quartic, Symmetry::NONE);
        assert!(
            matches!(r, Err(AeroError::InvalidMach { .. })),
            "mach {mach}"
        );
    }
    for k in [-0.1, f64::NAN] {
        let r = aic(&good, 0.5, k, 0.5, Kernel::Parabolic, Symmetry::NONE);
        assert!(
            matches!(r, Err(AeroError::InvalidReducedFrequency { .. })),
            "k {k}"
        );
    }
    let r = aic(&good, 0.5, 0.1, 0.0, Kernel::Parabolic, Symmetry::NONE);
    assert!(matches!(r, Err(AeroError::InvalidSemichord { .. })));
    let degenerate = [
        good[0],
        [[0., 2., 0.], [0., 2., 0.], [1., 3., 0.], [1., 3., 0.]],
    ];
    let r = aic(&degenerate, 0.5, 0.1, 0.5, Kernel::Quartic, Symmetry::NONE);
    assert!(
        matches!(r, Err(AeroError::DegenerateBox { index: 1, .. })),
        "{r:?}"
    );
    let nan = [[[0., 0., f64::NAN], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]]];
    let r = aic(&nan, 0.5, 0.1, 0.5, Kernel::Quartic, Symmetry::NONE);
    assert!(matches!(r, Err(AeroError::NonFiniteCorner { index: 0 })));
    let r = aic(&[], 0.5, 0.1, 0.5, Kernel::Quartic, Symmetry::NONE);
    assert!(matches!(r, Err(AeroError::NoBoxes)));
}

#[test]
fn coincident_boxes_give_a_singular_normalwash_error() {
    let b = [[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]];
    let c = [[0., 1., 0.], [1., 1., 0.], [1., 2., 0.], [0., 2., 0.]];
    let r = aic(&[b, c, b], 0.3, 0.4, 0.5, Kernel::Quartic, Symmetry::NONE);
    assert!(
        matches!(r, Err(AeroError::SingularNormalwash { .. })),
        "{r:?}"
    );
}

#[test]
fn batched_frequencies_equal_single_calls_and_k0_is_the_vortex_lattice() {
    // Several k share the kernel's frequency-independent work in batches (at most
    // MAX_BATCH = 8, so the 11 below take two); each k must come out exactly as when
    // computed alone. A swept half wing with its XZ image, and a full wing (mirror split).
    let half = super::panel([0.0, 0.0, 0.0], 1.0, [0.3, 1.5, 0.0], 0.7, 3, 4);
    let full = super::panel([0.3, -1.5, 0.0], 0.7, [0.3, 1.5, 0.0], 0.7, 2, 6);
    let ks = [0.0, 0.3, 1.2, 0.05, 2.0, 0.7, 0.0, 1.5, 0.1, 0.9, 3.0];
    for (boxes, xz) in [(half, Mirror::Symmetric), (full, Mirror::None)] {
        let settings = DlmSettings {
            kernel: Kernel::Quartic,
            symmetry: Symmetry::xz(xz),
            reference_semichord: 0.5,
        };
        let geo = DlmGeometry::new(&boxes, 0.6, &settings).unwrap();
        assert_eq!(geo.is_mirror_split(), xz == Mirror::None);
        let many = geo.aic_many(&ks).unwrap();
        let w: Vec<Mat<c64>> = ks
            .iter()
            .map(|&k| Mat::from_fn(boxes.len(), 2, |i, c| c64::new(1.0 + (i * c) as f64, k)))
            .collect();
        let cp = geo.pressures_many(&ks, &w).unwrap();
        for (i, &k) in ks.iter().enumerate() {
            assert!(
                (&many[i] - geo.aic(k).unwrap()).norm_max() == 0.0,
                "AIC k={k}"
            );
            assert!(
                (&cp[i] - geo.pressures(k, &w[i]).unwrap()).norm_max() == 0.0,
                "Cp k={k}"
            );
        }
        // k = 0: the normalwash matrix is the steady vortex lattice exactly.
        let d0 = geo.normalwash(0.0).unwrap();
        let vlm = geo.steady_normalwash();
        for i in 0..boxes.len() {
            for j in 0..boxes.len() {
                assert_eq!(d0[(i, j)], c64::new(vlm[(i, j)], 0.0));
            }
        }
    }
}

#[test]
fn shared_stations_equal_the_unshared_evaluation() {
    // Spanwise neighbours share the kernel at their common doublet-line end: the normalwash
    // must equal that of every station evaluated per box (to round-off of the station
    // coordinates). A swept, tapered wing with a winglet on its tip edge (the chain goes on
    // across the kink, with non-planar pairs), a tail whose collocation points lie on the
    // wing's box edge lines (two-sided pairs), with XZ and XY images (mirrored doublet lines
    // share reversed ends), and the full wing split into its halves.
    use super::super::lattice::Lattice;
    use super::super::mirror::MirrorPairs;
    let mut half = super::panel([0.0, 0.0, 0.0], 1.0, [0.4, 1.5, 0.0], 0.6, 3, 6);
    half.extend(super::panel(
        [0.4, 1.5, 0.0],
        0.6,
        [0.6, 1.5, 0.5],
        0.4,
        3,
        2,
    ));
    half.extend(super::panel(
        [3.0, 0.5, 0.1],
        0.5,
        [3.0, 1.0, 0.1],
        0.5,
        2,
        2,
    ));
    let mut full = super::panel([0.3, -1.5, 0.0], 0.7, [0.3, 1.5, 0.0], 0.7, 2, 8);
    full.extend(super::panel(
        [0.3, 1.5, 0.0],
        0.7,
        [0.5, 1.5, 0.4],
        0.5,
        2,
        2,
    ));
    full.extend(super::panel(
        [0.5, -1.5, 0.4],
        0.5,
        [0.3, -1.5, 0.0],
        0.7,
        2,
        2,
    ));
    let cases = [
        (&half, Mirror::None, Mirror::None, false),
        (&half, Mirror::Symmetric, Mirror::Symmetric, false),
        (&half, Mirror::Antisymmetric, Mirror::None, false),
        (&full, Mirror::Symmetric, Mirror::None, true),
    ];
    for (boxes, xz, xy, split) in cases {
        for kernel in [Kernel::Parabolic, Kernel::Quartic] {
            let settings = DlmSettings {
                kernel,
                symmetry: Symmetry { xz, xy },
                reference_semichord: 0.5,
            };
            let modelled = if split {
                MirrorPairs::find(boxes)
                    .expect("a mirror-symmetric wing")
                    .half_boxes(boxes)
            } else {
                boxes.clone()
            };
            let chained = Lattice::new(&modelled, 0.6, &settings, split).unwrap();
            assert!(chained.linked_boxes() > modelled.len() / 2);
            let ks = [0.3, 1.7];
            let normalwash = |l: &Lattice| {
                let mut d = l.normalwash_storage(ks.len());
                l.normalwash_parts(&ks, &mut d).unwrap();
                d
            };
            let shared = normalwash(&chained);
            let alone = normalwash(&chained.without_chains());
            for (a, b) in shared.iter().flatten().zip(alone.iter().flatten()) {
                let dev = (a - b).norm_max() / b.norm_max();
                assert!(dev < 1e-12, "{xz:?} {xy:?} {kernel:?}: {dev:e}");
            }
        }
    }
}

#[test]
fn receiver_on_a_trailing_edge_line_stays_finite() {
    // Tail collocation points exactly behind the wing's box edges (y = 0.5, 1.0): the
    // coplanar finite part (and the VLM's trailing leg) is singular there. The AIC must stay
    // finite, and the total lift must be close to that with the tail moved by 0.05 (a tenth
    // of a box span) to either side, away from the singular lines.
    let wing = super::panel([0.0, 0.0, 0.0], 1.0, [0.0, 1.0, 0.0], 1.0, 2, 2);
    let lift = |y0: f64| -> f64 {
        let mut boxes = wing.clone();
        boxes.extend(super::panel(
            [3.0, y0, 0.0],
            0.5,
            [3.0, y0 + 1.0, 0.0],
            0.5,
            2,
            2,
        ));
        let settings = DlmSettings {
            kernel: Kernel::Quartic,
            symmetry: Symmetry::NONE,
            reference_semichord: 0.5,
        };
        let q = DlmGeometry::new(&boxes, 0.5, &settings)
            .unwrap()
            .aic(0.7)
            .unwrap();
        let w = vec![c64::new(1.0, 0.0); boxes.len()];
        let cp = super::mat_vec(&q, &w);
        assert!(cp.iter().all(|c| c.re.is_finite() && c.im.is_finite()));
        let (cl, _) = super::totals(&boxes, &cp, 0.0, 1.0, 1.0);
        cl.norm()
    };
    let on_edge = lift(0.25);
    let nearby = 0.5 * (lift(0.2) + lift(0.3));
    let rel = (on_edge - nearby).abs() / nearby;
    eprintln!("lift on edge {on_edge}, nearby {nearby}, rel {rel}");
    assert!(rel < 0.05, "{on_edge} vs {nearby}");
}
