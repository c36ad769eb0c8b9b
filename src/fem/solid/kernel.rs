//! Isoparametric kernel: Jacobians, strain-displacement matrices, stiffness integration and
//! the condensed incompatible modes of the 8-node brick.
//!
//! Internally the element works on 3 translations per grid (`3 n` DOFs, grid-major);
//! [`expand`] places a `3 n` matrix on the `6 n` DOFs `[T1 T2 T3 R1 R2 R3]` per grid.

use nalgebra::{DMatrix, Matrix3, Matrix6, SMatrix, Vector3};

use super::shape::{self, Rule};
use super::{SolidElement, SolidKind, SolidOptions};
use crate::fem::error::FemError;

/// An evaluated integration (or recovery) point.
pub(crate) struct Point {
    pub nat: Vector3<f64>,
    pub n: Vec<f64>,
    /// `dN_i / dx` (basic).
    pub dndx: Vec<Vector3<f64>>,
    /// Jacobian `J[(a, b)] = dx_b / dp_a`.
    pub j: Matrix3<f64>,
    pub det: f64,
}

/// Largest distance between two corner grids (length scale for the Jacobian check).
fn size(el: &SolidElement) -> f64 {
    let c = &el.x[..el.kind.n_corners()];
    let mut d: f64 = 0.0;
    for a in c {
        for b in c {
            d = d.max((a - b).norm());
        }
    }
    d
}

/// Evaluates the mapping at natural point `nat`; `what` names the point in errors.
pub(crate) fn point(el: &SolidElement, nat: &Vector3<f64>, what: &str) -> Result<Point, FemError> {
    let s = shape::shape(el.kind, nat);
    let mut j = Matrix3::zeros();
    for (d, x) in s.dn.iter().zip(&el.x) {
        j += d * x.transpose();
    }
    let det = j.determinant();
    // The natural volumes are 8 (hexa), 1 (penta), 1/6 (tetra); det J ~ V / that.
    let tol = 1e-10 * size(el).powi(3);
    let ji = j.try_inverse().filter(|_| det > tol && det.is_finite());
    let Some(ji) = ji else {
        return Err(FemError::DegenerateGeometry(format!(
            "{}: Jacobian determinant {det:.6e} at {what} (natural {:.4}, {:.4}, {:.4}) is not \
             positive: inverted, degenerate or badly distorted element (check the grid order)",
            el.kind.card(),
            nat.x,
            nat.y,
            nat.z
        )));
    };
    let dndx = s.dn.iter().map(|d| ji * d).collect();
    Ok(Point {
        nat: *nat,
        n: s.n,
        dndx,
        j,
        det,
    })
}

/// Strain-displacement matrix on the `3 n` translations: `[exx eyy ezz gxy gyz gzx] = B u`.
pub(crate) fn b_matrix(dndx: &[Vector3<f64>]) -> DMatrix<f64> {
    let mut b = DMatrix::zeros(6, 3 * dndx.len());
    for (i, d) in dndx.iter().enumerate() {
        b.fixed_view_mut::<6, 3>(0, 3 * i).copy_from(&block(d));
    }
    b
}

/// The 6 x 3 strain block of a displacement `N (u, v, w)` whose shape gradient is `d`.
pub(crate) fn block(d: &Vector3<f64>) -> SMatrix<f64, 6, 3> {
    SMatrix::<f64, 6, 3>::new(
        d.x, 0.0, 0.0, //
        0.0, d.y, 0.0, //
        0.0, 0.0, d.z, //
        d.y, d.x, 0.0, //
        0.0, d.z, d.y, //
        d.z, 0.0, d.x,
    )
}

/// Places a `3 n` matrix on the `6 n` grid DOFs (rotations get zero rows and columns).
pub(crate) fn expand(k3: &DMatrix<f64>) -> DMatrix<f64> {
    let n = k3.nrows() / 3;
    let idx = |i: usize| 6 * (i / 3) + i % 3;
    let mut k = DMatrix::zeros(6 * n, 6 * n);
    for j in 0..3 * n {
        for i in 0..3 * n {
            k[(idx(i), idx(j))] = k3[(i, j)];
        }
    }
    k
}

/// Places the columns of a `6 x 3n` strain matrix on the `6 n` grid DOFs.
pub(crate) fn expand_columns(b3: &DMatrix<f64>) -> DMatrix<f64> {
    let n = b3.ncols() / 3;
    let mut b = DMatrix::zeros(b3.nrows(), 6 * n);
    for j in 0..3 * n {
        b.set_column(6 * (j / 3) + j % 3, &b3.column(j));
    }
    b
}

/// Stiffness integration rule of the element.
pub(crate) fn stiffness_rule(kind: SolidKind, opts: &SolidOptions) -> Rule {
    match kind {
        SolidKind::Hexa8 => shape::hexa_rule(opts.hexa_gauss.unwrap_or(2)),
        SolidKind::Hexa20 => {
            shape::hexa_rule(
                opts.hexa_gauss
                    .unwrap_or(if opts.hexa20_reduced { 2 } else { 3 }),
            )
        }
        // NASTRAN-95's default for its CIHEX3 (PIHEX NIP blank): 3 x 3 x 3.
        SolidKind::Hexa32 => shape::hexa_rule(opts.hexa_gauss.unwrap_or(3)),
        SolidKind::Penta6 => shape::penta_rule(3, 2),
        SolidKind::Penta15 => shape::penta_rule(7, 3),
        SolidKind::Tetra4 => shape::tetra_rule(1),
        SolidKind::Tetra10 => shape::tetra_rule(4),
    }
}

/// Wilson's incompatible modes of the 8-node brick, `u_c += a_(3m+c) (1 - p_m^2)`, with
/// Taylor's correction: gradients through the centre Jacobian scaled by `det J0 / det J`.
pub(crate) struct Bubbles {
    j0_inv: Matrix3<f64>,
    det0: f64,
    /// Internal amplitudes from the grid translations: `a = T u` (9 x 3n).
    pub t: DMatrix<f64>,
}

impl Bubbles {
    /// Strain rows of the nine modes at a point (6 x 9).
    pub fn rows(&self, p: &Point) -> SMatrix<f64, 6, 9> {
        let s = self.det0 / p.det;
        let mut g = SMatrix::<f64, 6, 9>::zeros();
        for m in 0..3 {
            let mut dp = Vector3::zeros();
            dp[m] = -2.0 * p.nat[m];
            let d = self.j0_inv * dp * s;
            g.fixed_view_mut::<6, 3>(0, 3 * m).copy_from(&block(&d));
        }
        g
    }
}

/// The element's stiffness on the `3 n` translations, and the condensed internal modes.
pub(crate) fn stiffness3(
    el: &SolidElement,
    c: &Matrix6<f64>,
    opts: &SolidOptions,
) -> Result<(DMatrix<f64>, Option<Bubbles>), FemError> {
    super::material::check(c)?;
    let rule: Vec<(Vector3<f64>, f64, &Matrix6<f64>)> = stiffness_rule(el.kind, opts)
        .into_iter()
        .map(|(nat, w)| (nat, w, c))
        .collect();
    stiffness3_at(el, &rule, opts)
}

/// [`stiffness3`] of a layered element: layer `(zeta0, zeta1, C)` fills the natural
/// thickness coordinate (the third) from `zeta0` to `zeta1`; each layer is integrated with
/// the element's rule mapped onto it.
pub(crate) fn stiffness3_layered(
    el: &SolidElement,
    layers: &[(f64, f64, Matrix6<f64>)],
    opts: &SolidOptions,
) -> Result<(DMatrix<f64>, Option<Bubbles>), FemError> {
    let base = stiffness_rule(el.kind, opts);
    let mut rule = Vec::new();
    for (z0, z1, c) in layers {
        super::material::check(c)?;
        let h = 0.5 * (z1 - z0);
        for (nat, w) in &base {
            let z = z0 + (nat.z + 1.0) * h;
            rule.push((Vector3::new(nat.x, nat.y, z), w * h, c));
        }
    }
    stiffness3_at(el, &rule, opts)
}

/// The stiffness integrated over `rule` (natural point, weight, material at the point).
fn stiffness3_at(
    el: &SolidElement,
    rule: &[(Vector3<f64>, f64, &Matrix6<f64>)],
    opts: &SolidOptions,
) -> Result<(DMatrix<f64>, Option<Bubbles>), FemError> {
    el.check()?;
    let nd = 3 * el.kind.n_nodes();
    let mut k = DMatrix::zeros(nd, nd);
    let bubbles = el.kind == SolidKind::Hexa8 && opts.hexa_incompatible_modes;
    let mut bub = None;
    if bubbles {
        let p0 = point(el, &Vector3::zeros(), "the centre")?;
        let j0_inv = p0.j.try_inverse().unwrap_or_else(Matrix3::zeros);
        bub = Some(Bubbles {
            j0_inv,
            det0: p0.det,
            t: DMatrix::zeros(9, nd),
        });
    }
    let mut kaa = SMatrix::<f64, 9, 9>::zeros();
    let mut kau = DMatrix::zeros(9, nd);
    for (i, &(nat, w, c)) in rule.iter().enumerate() {
        let p = point(el, &nat, &format!("integration point {}", i + 1))?;
        let b = b_matrix(&p.dndx);
        let cb = c * &b;
        let dv = p.det * w;
        k += b.transpose() * &cb * dv;
        if let Some(bb) = &bub {
            let g = bb.rows(&p);
            kaa += g.transpose() * c * g * dv;
            kau += g.transpose() * &cb * dv;
        }
    }
    if let Some(bb) = &mut bub {
        let ch = kaa.cholesky().ok_or_else(|| {
            FemError::DegenerateGeometry(format!(
                "{}: the incompatible-mode block is singular",
                el.kind.card()
            ))
        })?;
        let kaa_inv = ch.inverse();
        let kaa_inv = DMatrix::from_column_slice(9, 9, kaa_inv.as_slice());
        bb.t = -(&kaa_inv * &kau);
        k += kau.transpose() * &bb.t;
    }
    Ok((0.5 * (&k + k.transpose()), bub))
}
