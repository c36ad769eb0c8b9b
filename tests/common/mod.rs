//! Shared by the validation tests: solve a deck of `decks/validation/` and load the
//! MYSTRAN reference of the same name (tests/data/mystran/<deck>.json, made by
//! scripts/reference/mystran_ref.py).

// Each test file uses some of these helpers.
#![allow(dead_code)]

use std::path::Path;

use serde_json::Value;
use smartase::deck::{read_deck_file, read_deck_str, Deck};
use smartase::diag::Diagnostics;
use smartase::model::{Model, Unsupported};

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The reference JSON of a validation deck; it must have been made from the deck as it is
/// (its `deck_sha256`), so a stale reference fails loudly.
pub fn reference(name: &str) -> Value {
    use sha2::Digest;
    let text = std::fs::read(root().join(format!("decks/validation/{name}.bdf"))).unwrap();
    let sha: String = sha2::Sha256::digest(&text)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    let r: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join(format!("tests/data/mystran/{name}.json"))).unwrap(),
    )
    .unwrap();
    assert_eq!(
        r["deck_sha256"].as_str().unwrap(),
        sha,
        "{name}: the reference is stale; rerun scripts/reference/mystran_ref.py"
    );
    r
}

/// Solve a validation deck: its JSON results.
pub fn solve(name: &str) -> Value {
    solve_deck(&format!("decks/validation/{name}.bdf"))
}

/// Solve a deck (path relative to the project root): its JSON results.
pub fn solve_deck(rel: &str) -> Value {
    solve_file(rel).json
}

/// Solve a deck (path relative to the project root): its results, warnings included.
pub fn solve_file(rel: &str) -> smartase::solve::Results {
    let mut d = Diagnostics::default();
    let deck = read_deck_file(&root().join(rel), &mut d).unwrap();
    run_model(rel, &deck, d)
}

/// The reference numbers extracted from a corpus deck's output (`deck` under
/// `tests/corpus/`, e.g. `nastran95/inp/d01101a.inp`; see tests/corpus/references/README.md).
pub fn corpus_reference(deck: &str) -> Value {
    let path = root().join(format!("tests/corpus/references/{deck}.json"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Solve deck text (named `name`, INCLUDEs relative to `decks/`): the results.
pub fn solve_text(name: &str, text: &str) -> smartase::solve::Results {
    let mut d = Diagnostics::default();
    let deck = read_deck_str(name, text, &root().join("decks"), &mut d);
    run_model(name, &deck, d)
}

fn run_model(name: &str, deck: &Deck, mut d: Diagnostics) -> smartase::solve::Results {
    let m = Model::build(deck, Unsupported::Error, &mut d);
    assert!(!d.has_errors(), "{name}: {:?}", d.list);
    smartase::solve::run(&m, deck).unwrap_or_else(|e| {
        panic!(
            "{name}: {:?}",
            e.iter().map(|d| &d.message).collect::<Vec<_>>()
        )
    })
}

pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `smartase run decks/<deck>.bdf -o <temp dir>`: the JSON, the F06 text and the directory
/// (one per call: tests of a file run in parallel on the same decks).
pub fn run_deck(deck: &str) -> (Value, String, std::path::PathBuf) {
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!(
        "smartase-run-{}-{call}-{}",
        std::process::id(),
        deck.replace('/', "_")
    ));
    let _ = std::fs::remove_dir_all(&dir);
    let out = smartase::app::run(
        &root().join(format!("decks/{deck}.bdf")),
        &dir,
        &smartase::app::Options::default(),
    );
    assert_eq!(out.code, 0, "{deck}: {}", out.stderr);
    let stem = Path::new(deck)
        .file_name()
        .unwrap()
        .to_string_lossy()
        .to_string();
    let json =
        serde_json::from_str(&std::fs::read_to_string(dir.join(format!("{stem}.json"))).unwrap())
            .unwrap();
    let f06 = std::fs::read_to_string(dir.join(format!("{stem}.f06"))).unwrap();
    (json, f06, dir)
}

/// The error messages of a deck text: those of reading and cross-referencing it, else (when
/// it reads) those of its solution.
pub fn error_messages(text: &str) -> Vec<String> {
    let mut d = Diagnostics::default();
    let deck = read_deck_str("bad.bdf", text, root(), &mut d);
    let m = Model::build(&deck, Unsupported::Error, &mut d);
    let mut out: Vec<String> = d
        .list
        .iter()
        .filter(|x| x.severity == smartase::diag::Severity::Error)
        .map(|x| x.message.clone())
        .collect();
    if out.is_empty() {
        if let Err(e) = smartase::solve::run(&m, &deck) {
            out.extend(e.iter().map(|x| x.message.clone()));
        }
    }
    out
}

/// Lamé's thick-walled cylinder in plane strain (w = 0), bore radius `a`, outer `b`, under
/// internal pressure `p` (Timoshenko & Goodier, Theory of Elasticity, 33): the radial
/// displacement u(r) = (1 + nu) / E [(1 - 2 nu) C1 r + C2 / r], C1 = p a^2 / (b^2 - a^2),
/// C2 = p a^2 b^2 / (b^2 - a^2).
pub fn lame(r: f64, e: f64, nu: f64, p: f64, a: f64, b: f64) -> f64 {
    let c1 = p * a * a / (b * b - a * a);
    let c2 = p * a * a * b * b / (b * b - a * a);
    (1.0 + nu) / e * ((1.0 - 2.0 * nu) * c1 * r + c2 / r)
}
