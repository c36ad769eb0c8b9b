//! The ASE solution's model from a modal subcase: the modal basis (cleaned modes with FMASS),
//! the PZT actuators, the generalized aerodynamic forces of the columns `[h | c | p]` (modes,
//! AESURF rotations, static control modes) at the ASE Mach number, their rational
//! approximation (Eq. 11), the actuator filters and the outputs (Eq. 13), as the
//! [`AseInputs`] of the direct-force and the control-mode formulations.

use faer::{c64, Mat};

use super::super::error_at;
use super::super::gaf::GafModel;
use super::super::sol103::ModalSubcase;
use super::outputs::{outputs, Output};
use crate::ase::{ActuatorFilter, AseInputs, PiezoFormulation};
use crate::cards::ase::{Ase, FilterTarget, Formulation};
use crate::cards::case::Subcase;
use crate::deck::Deck;
use crate::diag::Diagnostic;
use crate::model::Model;
use crate::rfa::{ColumnPartition, Method, RfaFit, Settings};
use crate::smart::control;

/// Everything the analyses need.
pub struct AseModel {
    /// The formulations the ASE card asks for, with the fit attached: (name, inputs).
    pub formulations: Vec<(&'static str, AseInputs)>,
    pub fit: RfaFit,
    pub outputs: Vec<Output>,
    /// Amplitude of each input for the responses: 1 degree (in radians) for a control
    /// surface, VMAX for a piezoelectric input.
    pub amplitudes: Vec<f64>,
    /// Input labels (surfaces, then piezoelectric inputs).
    pub input_labels: Vec<String>,
    pub n_surfaces: usize,
    /// The PZT INPUT number of each piezoelectric input.
    pub piezo_inputs: Vec<u32>,
    /// Frequencies of the modal basis (Hz).
    pub basis_hz: Vec<f64>,
    pub mach: f64,
    pub ks: Vec<f64>,
    /// Q(ik = 0) of all columns, when k = 0 is tabulated (the static aeroelastic check).
    pub q0: Option<Mat<c64>>,
    pub warnings: Vec<Diagnostic>,
}

/// The modal basis: mass-normalised a-set modes and their eigenvalues.
fn basis(modal: &ModalSubcase) -> (Mat<f64>, Vec<f64>) {
    if let Some(a) = &modal.smart {
        return (a.phi_ah.clone(), a.omega.clone());
    }
    modal
        .modes
        .mass_normalised(modal.structure.sets.a_dofs.len())
}

/// Builds the model of the subcase's ASE card; all errors at once.
pub fn build(
    m: &Model,
    deck: &Deck,
    sc: &Subcase,
    ase: &Ase,
    modal: &ModalSubcase,
) -> Result<AseModel, Vec<Diagnostic>> {
    let s = &modal.structure;
    let mut errors = Vec::new();
    let (phi_ah, lambda) = basis(modal);
    let n_h = lambda.len();
    let phi_h_g: Vec<Vec<f64>> = (0..n_h)
        .map(|h| {
            let col: Vec<f64> = (0..phi_ah.nrows()).map(|i| phi_ah[(i, h)]).collect();
            control::expand_free(&s.sets, &col)
        })
        .collect();
    let smart = modal.smart.as_ref();
    let inputs = smart.map(|a| a.inputs.as_slice()).unwrap_or_default();
    let n_p = inputs.len();
    let want_direct = ase.form != Formulation::ControlMode;
    let want_cmode = ase.form != Formulation::Direct;
    let phi_ap_g: Vec<Vec<f64>> = smart
        .map(|a| a.control.phi_ap_g.clone())
        .unwrap_or_default();

    // Generalized aerodynamic forces [h | c | p] at the ASE Mach number.
    let (gaf, warnings) = GafModel::new(m, deck, &s.sets.g).map_err(|e| {
        e.into_iter()
            .map(|d| {
                d.or_label(
                    deck.bulk[ase.card].name_span,
                    "aerodynamics needed by this ASE",
                )
            })
            .collect::<Vec<_>>()
    })?;
    let n_c = gaf.surface_labels.len();
    let table = super::super::gaf::mkaero_table(m);
    let Some((mach, ks)) = table
        .iter()
        .find(|(mach, _)| (mach - ase.mach).abs() < 1e-9)
        .cloned()
    else {
        let have: Vec<String> = table.iter().map(|(m, _)| format!("{m}")).collect();
        return Err(vec![error_at(
            deck,
            ase.card,
            Some(6),
            "ase::mach",
            format!(
                "ASE {}: Mach {} is not among the MKAERO Mach numbers ({})",
                ase.sid,
                ase.mach,
                if have.is_empty() {
                    "none".into()
                } else {
                    have.join(", ")
                }
            ),
            "this Mach number",
        )
        .help(
            "the generalized forces are tabulated at the MKAERO1/MKAERO2 Mach numbers only",
        )]);
    };
    let b = gaf.semichord();
    let k_max = ks.last().copied().unwrap_or(0.0);
    let rfa_card = ase.rfa.or(sc.select("RFA")).and_then(|id| m.rfas.get(&id));
    extrapolation_check(
        m,
        deck,
        ase,
        rfa_card,
        modal,
        &lambda,
        b,
        k_max,
        &mut errors,
    );
    let motion = gaf.motion(&phi_h_g);
    let n_p_aero = if want_cmode { n_p } else { 0 };
    let mut cols = motion.concat(&gaf.surfaces);
    if n_p_aero > 0 {
        cols = cols.concat(&gaf.motion(&phi_ap_g));
    }
    let dlm = gaf.dlm(mach).map_err(|d| vec![d])?;
    let q = gaf.q(&dlm, &ks, &motion, &cols).map_err(|d| vec![d])?;
    let q0 = (ks.first() == Some(&0.0)).then(|| q[0].clone());

    // Actuator filters: one per AESURF, and one per piezoelectric input (control modes).
    let filter_of = |target: &FilterTarget| m.actfilts.values().find(|f| &f.target == target);
    let mut surface_filters = Vec::new();
    for a in m.aesurfs.values() {
        match filter_of(&FilterTarget::Surface(a.label.clone())) {
            Some(f) => surface_filters.push(filter(deck, f, &mut errors)),
            None => errors.push(error_at(deck, a.card, Some(3), "ase::no-filter", format!("AESURF {} has no ACTFILT: the ASE model needs the actuator of every control surface", a.label), "this control surface")
                .help("add `ACTFILT, id, AESURF, label, a, wn, zeta`")),
        }
    }
    let mut piezo_filters = Vec::new();
    if want_cmode {
        for inp in inputs {
            match filter_of(&FilterTarget::Piezo(inp.input)) {
                Some(f) => piezo_filters.push(filter(deck, f, &mut errors)),
                None => {
                    let card = m
                        .pzts
                        .values()
                        .find(|p| p.input == inp.input)
                        .map(|p| p.card);
                    let mut d = Diagnostic::error("ase::no-filter", format!("PZT input {} has no ACTFILT: the control-mode formulation needs a filter per piezoelectric input", inp.input))
                        .help("add `ACTFILT, id, PZT, input, a, wn, zeta`, or ASE FORM = DIRECT");
                    if let Some(card) = card {
                        d = d.label(deck.bulk[card].name_span, "this actuator");
                    }
                    errors.push(d);
                }
            }
        }
    }

    // Outputs: sensors, then strains.
    let (rows_direct, rows_cmode, outputs) = match outputs(m, deck, ase, modal, &phi_h_g, &phi_ap_g)
    {
        Ok(x) => x,
        Err(e) => {
            errors.extend(e);
            Default::default()
        }
    };

    // The rational approximation.
    let partition = ColumnPartition {
        n_h,
        n_c,
        n_p: n_p_aero,
    };
    let k_hh = Mat::from_fn(n_h, n_h, |i, j| if i == j { lambda[i] } else { 0.0 });
    let m_hh = Mat::<f64>::identity(n_h, n_h);
    let (method, settings) = match rfa_card {
        Some(r) => {
            let physical = super::super::rfa::card::PhysicalInputs {
                m_hh: m_hh.clone(),
                k_hh: k_hh.clone(),
                semichord: b,
                density: ase.density,
            };
            match super::super::rfa::card::settings_from_card(r, m, deck, Some(physical)) {
                Ok(x) => x,
                Err(e) => {
                    errors.extend(e);
                    (Method::MinimumState, Settings::default())
                }
            }
        }
        None => (
            Method::MinimumState,
            default_settings(m, ase, &m_hh, &k_hh, b, &ks),
        ),
    };
    if !errors.is_empty() {
        return Err(errors);
    }
    let fit = crate::rfa::fit(method, &ks, &q, partition, &settings).map_err(|e| {
        vec![match rfa_card {
            Some(r) => super::super::rfa::card::locate(&e, r, deck, "MKAERO1"),
            None => error_at(deck, ase.card, Some(7), "rfa::fit", format!("the default rational approximation (minimum-state, 4 lags, physical weighting) failed: {e}"), "no RFA card named")
                .help("name an RFA card (field RFA) with options that suit the tabulated Q(ik)"),
        }]
    })?;

    let b_hh = modal_damping(m, sc, &lambda);
    let surface_labels = gaf.surface_labels.clone();
    let piezo_labels: Vec<String> = inputs.iter().map(|i| format!("PZT{}", i.input)).collect();
    let base = AseInputs {
        m_hh,
        b_hh,
        k_hh,
        aero: None,
        velocity: ase.velocity,
        density: ase.density,
        semichord: b,
        m_hc: Mat::zeros(n_h, n_c),
        surface_filters,
        piezo: PiezoFormulation::DirectForce {
            f_hp: Mat::zeros(n_h, n_p),
        },
        outputs: Vec::new(),
        mode_labels: (1..=n_h).map(|i| format!("mode {i}")).collect(),
        surface_labels: surface_labels.clone(),
        piezo_labels: piezo_labels.clone(),
    };
    let mut formulations = Vec::new();
    if want_direct {
        let f_hp = match smart {
            Some(a) => phi_ah.transpose() * &a.f_a,
            None => Mat::zeros(n_h, 0),
        };
        let mut x = base.clone().with_fit(&fit);
        x.piezo = PiezoFormulation::DirectForce { f_hp };
        x.outputs = rows_direct;
        formulations.push(("direct", x));
    }
    if want_cmode {
        let m_hp = smart.map_or(Mat::zeros(n_h, 0), |a| a.m_hp.clone());
        let mut x = base.with_fit(&fit);
        x.piezo = PiezoFormulation::ControlMode {
            m_hp,
            filters: piezo_filters,
        };
        x.outputs = rows_cmode;
        formulations.push(("control-mode", x));
    }
    let vmax = smart.map(|a| a.vmax.clone()).unwrap_or_default();
    Ok(AseModel {
        formulations,
        fit,
        outputs,
        amplitudes: std::iter::repeat_n(1f64.to_radians(), n_c)
            .chain(vmax)
            .collect(),
        input_labels: surface_labels.into_iter().chain(piezo_labels).collect(),
        n_surfaces: n_c,
        piezo_inputs: inputs.iter().map(|i| i.input).collect(),
        basis_hz: lambda
            .iter()
            .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect(),
        mach,
        ks,
        q0,
        warnings,
    })
}

/// The lowest and highest velocity of the ASE card's VLIST, if it has one.
fn vlist_range(m: &Model, ase: &Ase) -> Option<(f64, f64)> {
    let list = ase.vlist.and_then(|id| m.flfacts.get(&id))?;
    let v = list.values.iter().copied();
    Some((
        v.clone().fold(f64::INFINITY, f64::min),
        v.fold(f64::NEG_INFINITY, f64::max),
    ))
}

/// The fit without an RFA card: the card's defaults (minimum-state, 4 lags spread over the k
/// range) with Karpel's physical weighting over the model's velocities (VELOCITY and the VLIST
/// range) at the ASE density, and the steady constraint when k = 0 is tabulated.
fn default_settings(
    m: &Model,
    ase: &Ase,
    m_hh: &Mat<f64>,
    k_hh: &Mat<f64>,
    semichord: f64,
    ks: &[f64],
) -> Settings {
    let (lo, hi) = vlist_range(m, ase).map_or((ase.velocity, ase.velocity), |(lo, hi)| {
        (lo.min(ase.velocity), hi.max(ase.velocity))
    });
    Settings {
        weighting: crate::rfa::Weighting::Physical(crate::rfa::PhysicalWeighting {
            m_hh: m_hh.clone(),
            k_hh: k_hh.clone(),
            semichord,
            density: ase.density,
            velocities: (lo, hi),
            floor: 0.01,
        }),
        steady_constraint: ks.first() == Some(&0.0),
        ..Settings::default()
    }
}

fn filter(
    deck: &Deck,
    f: &crate::cards::ase::ActFilt,
    errors: &mut Vec<Diagnostic>,
) -> ActuatorFilter {
    match ActuatorFilter::new(f.roots()) {
        Ok(x) => x,
        Err(e) => {
            errors.push(error_at(
                deck,
                f.card,
                Some(5),
                "ase::filter",
                format!("ACTFILT {}: {e}", f.id),
                "these roots",
            ));
            ActuatorFilter::new([c64::new(-1.0, 0.0); 3]).expect("a stable filter")
        }
    }
}

/// Viscous modal damping of SDAMP (TABDMP1) on the unit-mass modes: b_h = g(f_h) omega_h.
fn modal_damping(m: &Model, sc: &Subcase, lambda: &[f64]) -> Mat<f64> {
    let n = lambda.len();
    let omega: Vec<f64> = lambda.iter().map(|&l| l.max(0.0).sqrt()).collect();
    let b = match sc.select("SDAMP").and_then(|id| m.tabdmp1s.get(&id)) {
        Some(tab) => super::super::flutter::damping::modal_b(tab, &omega, &vec![1.0; n]),
        None => vec![0.0; n],
    };
    Mat::from_fn(n, n, |i, j| if i == j { b[i] } else { 0.0 })
}

/// The velocities of the model (`VELOCITY`, `VLIST`) must stay within the data of the fit
/// unless `EXTRAP = YES`: the highest mode that is not a local-deformation mode must have
/// `k = omega b / V` within the tabulated k, and with physical weighting V must lie in the
/// weighted range VMIN..VMAX of the RFA card.
#[allow(clippy::too_many_arguments)]
fn extrapolation_check(
    m: &Model,
    deck: &Deck,
    ase: &Ase,
    rfa: Option<&crate::cards::rfa::Rfa>,
    modal: &ModalSubcase,
    lambda: &[f64],
    b: f64,
    k_max: f64,
    errors: &mut Vec<Diagnostic>,
) {
    if ase.extrapolate {
        return;
    }
    let local: &[usize] = modal
        .smart
        .as_ref()
        .and_then(|a| a.fm.as_ref())
        .map_or(&[], |t| t.local_modes.as_slice());
    let (mode, omega_max) = lambda
        .iter()
        .enumerate()
        .filter(|(h, _)| !local.contains(&(h + 1)))
        .map(|(h, &l)| (h + 1, l.max(0.0).sqrt()))
        .fold((0, 0.0f64), |a, x| if x.1 > a.1 { x } else { a });
    let mut velocities = vec![(ase.velocity, 4, "VELOCITY")];
    if let Some((lo, hi)) = vlist_range(m, ase) {
        velocities.extend([(lo, 14, "VLIST"), (hi, 14, "VLIST")]);
    }
    let help = "tabulate the data the model needs, or allow extrapolation with ASE EXTRAP = YES";
    for (v, pos, what) in velocities {
        if v.is_nan() || v <= 0.0 {
            continue;
        }
        let k = omega_max * b / v;
        if k > k_max * (1.0 + 1e-9) {
            errors.push(error_at(deck, ase.card, Some(pos), "ase::extrapolation", format!("ASE {}: at {what} V = {v}, mode {mode} ({:.4} Hz) has k = omega b / V = {k:.4}, beyond the largest tabulated k = {k_max}", ase.sid, omega_max / (2.0 * std::f64::consts::PI)), "this velocity")
                .help(help));
        }
        if let Some((r, (lo, hi))) =
            rfa.and_then(|r| r.velocities.filter(|_| r.weight == "PHYS").map(|x| (r, x)))
        {
            if v < lo * (1.0 - 1e-9) || v > hi * (1.0 + 1e-9) {
                errors.push(error_at(deck, ase.card, Some(pos), "ase::extrapolation", format!("ASE {}: {what} V = {v} is outside the velocities VMIN..VMAX = {lo}..{hi} that RFA {} is weighted for", ase.sid, r.sid), "this velocity")
                    .label(deck.bulk[r.card].field_span(16), "the weighted range")
                    .help(help));
            }
        }
    }
}
