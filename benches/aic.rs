//! AIC benchmark (not a test): wall time and peak memory of the doublet-lattice AIC for
//! 200, 800 and 2000 boxes at Mach 0.5, one reduced frequency and 17 reduced frequencies.
//!
//! The wing is mirror-symmetric about `y = 0`, so `DlmGeometry::new` solves it as its
//! symmetric and antisymmetric halves; `direct` solves it whole, the cost of any layout
//! without that symmetry.
//!
//! `pressures` times `DlmGeometry::pressures` for 10 mode columns (LU solves, the generalized
//! forces' path) instead of the explicit AIC.
//!
//! Run: `cargo bench --bench aic` (optionally `-- 200 800` to choose sizes, `-- --single
//! 2000 quartic 1 [direct] [pressures]` for one run in a fresh process, as
//! bench/aic_compare.sh does to measure peak memory per case).

use faer::Mat;
use num_complex::Complex64 as c64;
use smartase::aero::{
    caero1_boxes, equal_divisions, Caero1Panel, DlmGeometry, DlmSettings, Kernel, Symmetry,
};
use std::time::Instant;

/// Rectangular full wing, chord 1, span 8, `n` boxes (nc chordwise x ns spanwise).
fn wing(n: usize) -> Vec<smartase::aero::BoxGeometry> {
    let (nc, ns) = match n {
        200 => (10, 20),
        800 => (20, 40),
        2000 => (20, 100),
        _ => {
            let nc = ((n as f64 / 5.0).sqrt().round() as usize).max(1);
            (nc, n.div_ceil(nc))
        }
    };
    let p = Caero1Panel {
        p1: [0.0, -4.0, 0.0],
        x12: 1.0,
        p4: [0.0, 4.0, 0.0],
        x43: 1.0,
    };
    caero1_boxes(1, &p, &equal_divisions(nc), &equal_divisions(ns)).unwrap()
}

/// A memory figure of this process from /proc/self/status (Linux), in MB: `VmRSS` now, or
/// `VmHWM` the peak.
fn status_mb(key: &str) -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with(key)).and_then(|l| {
                l.split_whitespace()
                    .nth(1)
                    .and_then(|v| v.parse::<f64>().ok())
            })
        })
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

/// Normalwash columns for the `pressures` mode: 10 smooth mode shapes.
fn mode_columns(boxes: &[smartase::aero::BoxGeometry]) -> Mat<c64> {
    Mat::from_fn(boxes.len(), 10, |i, c| {
        let [x, y, _] = boxes[i].collocation;
        c64::new((c as f64 * y).cos(), 0.3 * c as f64 * x)
    })
}

/// `direct`: solve the (mirror-symmetric) wing whole, as any non-symmetric layout is.
/// `pressures`: the pressures of 10 modes by LU solves (what a Q_hh needs) instead of the
/// explicit AIC.
fn run(n: usize, kernel: Kernel, n_k: usize, direct: bool, pressures: bool) {
    let boxes = wing(n);
    let settings = DlmSettings {
        kernel,
        symmetry: Symmetry::NONE,
        reference_semichord: 0.5,
    };
    let ks: Vec<f64> = if n_k == 1 {
        vec![0.5]
    } else {
        (0..n_k)
            .map(|i| 0.05 + 1.95 * i as f64 / (n_k - 1) as f64)
            .collect()
    };
    let t0 = Instant::now();
    let geo = if direct {
        DlmGeometry::without_mirror_split(&boxes, 0.5, &settings)
    } else {
        DlmGeometry::new(&boxes, 0.5, &settings)
    }
    .unwrap();
    let t_geo = t0.elapsed().as_secs_f64();
    let mut t_aic = 0.0;
    let mut check = 0.0;
    if pressures {
        // All k in one call, as the generalized forces of a Mach number are made.
        let w: Vec<Mat<c64>> = ks.iter().map(|_| mode_columns(&boxes)).collect();
        let t = Instant::now();
        let cp = geo.pressures_many(&ks, &w).unwrap();
        t_aic = t.elapsed().as_secs_f64();
        check = cp.iter().map(|cp| cp[(0, 0)].re).sum();
    } else {
        for &k in &ks {
            let t = Instant::now();
            let q = geo.aic(k).unwrap();
            let dt = t.elapsed().as_secs_f64();
            t_aic += dt;
            if std::env::var_os("AIC_VERBOSE").is_some() {
                println!(
                    "  k = {k:.4}: AIC {dt:.3} s, RSS {:.0} MB",
                    status_mb("VmRSS:")
                );
            }
            check += q[(0, 0)].re;
        }
    }
    println!(
        "boxes {:5} kernel {:9} n_k {:2} {} {}: total {:7.3} s (geometry+VLM {:.3} s, per k {:.3} s), peak RSS {:.0} MB [check {:.6e}]",
        boxes.len(),
        format!("{kernel:?}"),
        ks.len(),
        if geo.is_mirror_split() { "mirror split" } else { "whole       " },
        if pressures { "pressures" } else { "AIC      " },
        t_geo + t_aic,
        t_geo,
        t_aic / ks.len() as f64,
        status_mb("VmHWM:"),
        check
    );
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    if args.first().map(String::as_str) == Some("--single") {
        let n: usize = args[1].parse().unwrap();
        let kernel = if args[2] == "parabolic" {
            Kernel::Parabolic
        } else {
            Kernel::Quartic
        };
        let n_k: usize = args[3].parse().unwrap();
        let flag = |f: &str| args[4..].iter().any(|a| a == f);
        run(n, kernel, n_k, flag("direct"), flag("pressures"));
        return;
    }
    let sizes: Vec<usize> = if args.is_empty() {
        vec![200, 800, 2000]
    } else {
        args.iter().filter_map(|a| a.parse().ok()).collect()
    };
    println!("rayon threads: {}", rayon::current_num_threads());
    for &n in &sizes {
        for kernel in [Kernel::Quartic, Kernel::Parabolic] {
            for n_k in [1, 17] {
                for direct in [false, true] {
                    run(n, kernel, n_k, direct, false);
                }
            }
        }
    }
}
