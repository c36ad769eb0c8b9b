//! RSSCON shell-to-solid ties -> m-set equations (see [`crate::cards::rsscon`]).
//!
//! A shell grid `S` on the line from solid grid `A` to solid grid `B` (`d = x_B - x_A`,
//! `t = (x_S - x_A) . d / |d|^2`) follows the line: `u_S = (1 - t) u_A + t u_B`, and its
//! rotation is the line's, `theta_S = d x (u_B - u_A) / |d|^2 + alpha d/|d|`, where the
//! rotation `alpha` about the line is free. In the shell grid's CD system the free rotation
//! is carried by the component `k` most nearly along `d`; the other two are dependent on
//! it and on the solid translations. A shell grid that is `A` or `B` itself keeps its own
//! translations. A shell grid tied by two RSSCONs to the same line is tied once; to two
//! different lines, it is an error.

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};

use super::constraints::Equation;
use super::gset::GSet;
use super::DofError;
use crate::cards::rsscon::{Rsscon, RssconKind};
use crate::cards::CardId;
use crate::model::{Element, Model};

/// How far off the line (a fraction of its length) a shell grid may be (MSC's TOLRSC).
const LINE_TOLERANCE: f64 = 0.05;
/// The line of an ELEM tie must make at most about 60 degrees with the shell normal.
const MIN_NORMAL_COSINE: f64 = 0.5;

/// A shell grid and the solid line it is tied to.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Tie {
    shell: u32,
    a: u32,
    b: u32,
    card: CardId,
}

/// The equations of every RSSCON of the model.
pub fn equations(m: &Model, g: &GSet, eqs: &mut Vec<Equation>, errors: &mut Vec<DofError>) {
    let mut tied: BTreeMap<u32, Tie> = BTreeMap::new();
    for e in &m.rigid_elements {
        let Element::Rsscon(r) = e else { continue };
        let ties = match ties(m, r) {
            Ok(t) => t,
            Err(e) => {
                errors.push(e);
                continue;
            }
        };
        for t in ties {
            match tied.get(&t.shell) {
                Some(old) if same_line(old, &t) => {}
                Some(old) => errors.push(DofError::new(
                    t.card,
                    None,
                    format!(
                        "shell grid {} is tied to the solid line {}-{} here and to the line {}-{} by the RSSCON at bulk entry {}",
                        t.shell, t.a, t.b, old.a, old.b, old.card + 1
                    ),
                )),
                None => {
                    tied.insert(t.shell, t);
                }
            }
        }
    }
    for t in tied.values() {
        if let Err(e) = tie_equations(m, g, t, eqs) {
            errors.push(e);
        }
    }
}

fn same_line(x: &Tie, y: &Tie) -> bool {
    (x.a, x.b) == (y.a, y.b) || (x.a, x.b) == (y.b, y.a)
}

fn xyz(m: &Model, g: u32) -> Option<Vector3<f64>> {
    m.grid_xyz.get(&g).copied()
}

/// `t` along the line A-B of the point `x`, and its distance from the line over |d|.
fn on_line(xa: &Vector3<f64>, xb: &Vector3<f64>, x: &Vector3<f64>) -> Option<(f64, f64)> {
    let d = xb - xa;
    let l2 = d.norm_squared();
    if l2 == 0.0 {
        return None;
    }
    let t = (x - xa).dot(&d) / l2;
    let off = (x - xa - d * t).norm() / l2.sqrt();
    Some((t, off))
}

/// The ties of one RSSCON.
fn ties(m: &Model, r: &Rsscon) -> Result<Vec<Tie>, DofError> {
    match &r.kind {
        RssconKind::Grids(links) => {
            let mut out = Vec::new();
            for l in links {
                let (s, a, b) = (l.shell.0, l.a.0, l.b.0);
                let (Some(xs), Some(xa), Some(xb)) = (xyz(m, s), xyz(m, a), xyz(m, b)) else {
                    continue; // reported by the cross-reference check
                };
                match on_line(&xa, &xb, &xs) {
                    Some((t, off))
                        if off <= LINE_TOLERANCE
                            && (-LINE_TOLERANCE..=1.0 + LINE_TOLERANCE).contains(&t) => {}
                    _ => {
                        return Err(DofError::new(
                            r.card,
                            None,
                            format!("shell grid {s} does not lie on the line from solid grid {a} to solid grid {b} (within 5 % of its length)"),
                        ))
                    }
                }
                out.push(Tie {
                    shell: s,
                    a,
                    b,
                    card: r.card,
                });
            }
            Ok(out)
        }
        RssconKind::Elements { shell, solid } => element_ties(m, r, shell.0, solid.0),
    }
}

/// TYPE = ELEM: each shell grid on a line between two solid grids roughly along the shell
/// normal, tied to the longest such line.
fn element_ties(m: &Model, r: &Rsscon, shell: u32, solid: u32) -> Result<Vec<Tie>, DofError> {
    let (corners, shell_grids) = match m.elements.get(&shell) {
        Some(Element::Shell(s)) => (s.g.clone(), s.g.clone()),
        Some(Element::QuadraticShell(s)) => (s.corners.g.clone(), s.grids()),
        _ => return Ok(Vec::new()), // reported by the cross-reference check
    };
    let Some(Element::Solid(sol)) = m.elements.get(&solid) else {
        return Ok(Vec::new());
    };
    let cx: Vec<Vector3<f64>> = corners.iter().filter_map(|&g| xyz(m, g)).collect();
    let normal = match cx.len() {
        3 => (cx[1] - cx[0]).cross(&(cx[2] - cx[0])),
        4 => (cx[2] - cx[0]).cross(&(cx[3] - cx[1])),
        _ => return Ok(Vec::new()),
    };
    if normal.norm() == 0.0 {
        return Err(DofError::new(
            r.card,
            Some(4),
            format!("shell element {shell} is degenerate: it has no normal"),
        ));
    }
    let n = normal.normalize();
    let solid_grids: Vec<(u32, Vector3<f64>)> = sol
        .grids()
        .into_iter()
        .filter_map(|g| Some((g, xyz(m, g)?)))
        .collect();
    let mut out = Vec::new();
    for &s in &shell_grids {
        let Some(xs) = xyz(m, s) else { continue };
        let mut best: Option<(f64, u32, u32)> = None;
        for (i, (a, xa)) in solid_grids.iter().enumerate() {
            for (b, xb) in &solid_grids[i + 1..] {
                let d = xb - xa;
                let len = d.norm();
                if len == 0.0 || (d.dot(&n) / len).abs() < MIN_NORMAL_COSINE {
                    continue;
                }
                let Some((t, off)) = on_line(xa, xb, &xs) else {
                    continue;
                };
                let inside = (-LINE_TOLERANCE..=1.0 + LINE_TOLERANCE).contains(&t);
                if inside && off <= LINE_TOLERANCE && best.is_none_or(|(l, _, _)| len > l) {
                    best = Some((len, *a, *b));
                }
            }
        }
        if let Some((_, a, b)) = best {
            out.push(Tie {
                shell: s,
                a,
                b,
                card: r.card,
            });
        }
    }
    if out.len() < 2 {
        return Err(DofError::new(
            r.card,
            Some(4),
            format!("no edge of shell element {shell} lies on a face of solid element {solid}: fewer than two of its grids are on a line through the solid along the shell normal"),
        ));
    }
    Ok(out)
}

fn skew(d: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -d.z, d.y, d.z, 0.0, -d.x, -d.y, d.x, 0.0)
}

/// The equations of one shell grid tied to a line.
fn tie_equations(m: &Model, g: &GSet, t: &Tie, eqs: &mut Vec<Equation>) -> Result<(), DofError> {
    let (Some((s0, ts)), Some((a0, ta)), Some((b0, tb))) =
        (g.grid(t.shell), g.grid(t.a), g.grid(t.b))
    else {
        return Ok(());
    };
    let (Some(xs), Some(xa), Some(xb)) = (xyz(m, t.shell), xyz(m, t.a), xyz(m, t.b)) else {
        return Ok(());
    };
    let d = xb - xa;
    let l2 = d.norm_squared();
    let tau = (xs - xa).dot(&d) / l2;
    let push = |eqs: &mut Vec<Equation>, dep: usize, terms: Vec<(usize, f64)>| {
        let terms = terms
            .into_iter()
            .filter(|&(i, c)| i != dep && c.abs() > 1e-14)
            .collect();
        eqs.push(Equation {
            dependent: dep,
            terms,
            card: t.card,
        });
    };
    // Translations: u_S(cd) = T_S^T ((1 - t) T_A u_A + t T_B u_B).
    if t.shell != t.a && t.shell != t.b {
        let ca = ts.transpose() * ta * (1.0 - tau);
        let cb = ts.transpose() * tb * tau;
        for j in 0..3 {
            let terms = (0..3)
                .map(|i| (a0 + i, ca[(j, i)]))
                .chain((0..3).map(|i| (b0 + i, cb[(j, i)])))
                .collect();
            push(eqs, s0 + j, terms);
        }
    }
    // Rotations: theta_S(cd) = R (T_B u_B - T_A u_A) + v alpha, R = T_S^T [d x] / |d|^2,
    // v = T_S^T d/|d|; alpha carried by the component k most nearly along d.
    let r = ts.transpose() * skew(&d) / l2;
    let (ra, rb) = (r * ta, r * tb);
    let v = ts.transpose() * d / l2.sqrt();
    let k = v.iamax();
    for j in (0..3).filter(|&j| j != k) {
        let f = v[j] / v[k];
        let terms = (0..3)
            .map(|i| (a0 + i, -(ra[(j, i)] - f * ra[(k, i)])))
            .chain((0..3).map(|i| (b0 + i, rb[(j, i)] - f * rb[(k, i)])))
            .chain(std::iter::once((s0 + 3 + k, f)))
            .collect();
        push(eqs, s0 + 3 + j, terms);
    }
    Ok(())
}
