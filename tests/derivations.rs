//! The documented derivations (`fibernet::report::derive`): every topic passes its own
//! cross-checks, or refuses with a one-line reason, over a grid of laws that spans the whole
//! accepted range (both kernels); the committed `docs/derivations/*.md` are exactly what the code
//! produces (plain comparison: the documents print a fixed number of significant digits); and the
//! numbers in the text are the library's values.
//!
//! Regenerate the committed documents with
//! `FIBERNET_REGENERATE=1 cargo test --release --test derivations`.

use fibernet::report::derive::{
    derive, derive_checked, derive_sets, file_name, paper_sets, topics, write_all,
};
use fibernet::{FiberError, Kernel, PaperLaw};
use std::path::{Path, PathBuf};

fn docs_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/derivations")
}

/// The cells of the table row that starts with `prefix`, after the first two columns, parsed
/// from their code spans.
fn values_in_row(doc: &str, prefix: &str) -> Vec<f64> {
    let line = doc
        .lines()
        .find(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no row starting with {prefix:?}"));
    line.split('|')
        .skip(3)
        .filter_map(|c| {
            let c = c.trim();
            c.strip_prefix('`')?.strip_suffix('`')?.parse().ok()
        })
        .collect()
}

/// Equal at the documents' ten significant digits.
fn same_printed(printed: f64, value: f64) -> bool {
    (printed - value).abs() <= 5e-10 * value.abs()
}

/// The laws of the grid: tiny, ordinary and unit `eta`; tiny, ordinary, large, huge and
/// infinite `eps*` (with `eta = 1, eps* = inf` the linear law).
fn grid() -> Vec<PaperLaw> {
    let mut laws = Vec::new();
    for eta in [1e-300, 1e-30, 1e-9, 0.05, 0.5, 1.0] {
        for es in [1e-12, 0.3, 10.0, 1e300, f64::INFINITY] {
            laws.push(PaperLaw::new(eta, es).unwrap());
        }
    }
    laws
}

/// A refusal must be a one-line message with a reason.
fn assert_one_line(e: &FiberError, what: &str) {
    let m = e.to_string();
    assert!(
        !m.contains('\n') && m.len() > 20,
        "{what}: a refusal must be one line with its reason, got {m:?}"
    );
}

#[test]
fn every_topic_passes_its_checks_or_refuses_over_the_grid() {
    let mut failures = Vec::new();
    let mut passed = 0;
    let mut refused = 0;
    let mut reasons: std::collections::BTreeMap<String, usize> = Default::default();
    for law in grid() {
        for kernel in [Kernel::Virial, Kernel::Unit] {
            for t in topics() {
                let what = format!(
                    "{} at eta {:e}, eps* {:e}, {kernel:?}",
                    t.name,
                    law.eta(),
                    law.eps_star()
                );
                match derive_checked(t.name, &law, kernel) {
                    Ok(d) => {
                        assert!(d.text.contains("## Cross-check"), "{what}: no cross-check");
                        assert!(!d.checks.is_empty(), "{what}: no checks");
                        assert!(!d.text.contains("NaN"), "{what}: NaN in the text");
                        for c in d.checks.iter().filter(|c| !c.passes()) {
                            failures.push(format!(
                                "{what}: {} closed {:e} numeric {:e} tolerance {:e}",
                                c.quantity, c.closed, c.numeric, c.tolerance
                            ));
                        }
                        passed += 1;
                    }
                    Err(e) => {
                        assert_one_line(&e, &what);
                        *reasons.entry(format!("{}: {e}", t.name)).or_default() += 1;
                        refused += 1;
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failed checks:\n{}",
        failures.len(),
        failures.join("\n")
    );
    // The grid is not all refusals: most topics are evaluated at most laws.
    assert!(
        passed > 3 * refused,
        "{passed} documents, {refused} refusals"
    );
}

#[test]
fn the_reproducers_of_issue_9() {
    // Each printed a wrong number; now each passes its checks or refuses with a reason.
    for (topic, eta, es) in [
        ("orientation", 0.5, 10.0),
        ("density", 0.5, 10.0),
        ("crossover", 1e-9, 1.289),
        ("lock", 0.5, 1e300),
    ] {
        let law = PaperLaw::new(eta, es).unwrap();
        match derive_checked(topic, &law, Kernel::Virial) {
            Ok(d) => assert!(d.passes(), "{topic} {eta} {es}:\n{}", d.text),
            Err(e) => assert_one_line(&e, topic),
        }
    }
    let law = PaperLaw::new(0.5, 10.0).unwrap();
    let md = derive("density", &law, Kernel::Virial).unwrap();
    let row = md
        .lines()
        .find(|l| l.contains(r"$\pi/\mathrm{area}$"))
        .unwrap();
    assert!(row.ends_with("| yes |"), "{row}");
}

#[test]
fn unknown_topic_is_an_error_that_lists_the_topics() {
    let e = derive("nope", &PaperLaw::material_linear(), Kernel::Virial).unwrap_err();
    let msg = e.to_string();
    for t in topics() {
        assert!(msg.contains(t.name), "{msg} does not list {}", t.name);
    }
}

#[test]
fn laws_outside_a_topic_are_refused_with_a_reason() {
    let lin = PaperLaw::material_linear();
    let paper = PaperLaw::new(0.05, 0.3).unwrap();
    for (topic, law, kernel, reason) in [
        ("near-lock", lin, Kernel::Virial, "finite eps*"),
        ("near-lock", paper, Kernel::Unit, "virial kernel"),
        ("lock", lin, Kernel::Virial, "finite eps*"),
    ] {
        let e = derive(topic, &law, kernel).unwrap_err();
        assert!(matches!(e, FiberError::Unsupported { .. }), "{topic}: {e}");
        assert!(e.to_string().contains(reason), "{topic}: {e}");
    }
}

#[test]
fn committed_docs_match_regeneration() {
    let sets = paper_sets();
    let committed = docs_dir();
    if std::env::var_os("FIBERNET_REGENERATE").is_some() {
        write_all(&committed, &sets).expect("write docs/derivations");
    }
    let tmp = std::env::temp_dir().join(format!("fibernet-derivations-{}", std::process::id()));
    let written = write_all(&tmp, &sets).expect("write to a temporary directory");
    let how = "docs/derivations is out of date with the code; regenerate it with \
               `FIBERNET_REGENERATE=1 cargo test --release --test derivations` and review the diff";
    let mut stale = Vec::new();
    for path in &written {
        let name = path.file_name().unwrap();
        let fresh = std::fs::read_to_string(path).unwrap();
        match std::fs::read_to_string(committed.join(name)) {
            Ok(old) if old == fresh => {}
            Ok(_) => stale.push(format!("{} differs", name.to_string_lossy())),
            Err(_) => stale.push(format!("{} is missing", name.to_string_lossy())),
        }
    }
    let expected: Vec<_> = written
        .iter()
        .map(|p| p.file_name().unwrap().to_owned())
        .collect();
    for e in std::fs::read_dir(&committed).unwrap().flatten() {
        let n = e.file_name();
        if n.to_string_lossy().ends_with(".md") && !expected.contains(&n) {
            stale.push(format!("{} is not generated", n.to_string_lossy()));
        }
    }
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(stale.is_empty(), "{how}:\n  {}", stale.join("\n  "));
    assert_eq!(written.len(), topics().count() + 1);
}

#[test]
fn committed_docs_pass_their_checks_at_every_set() {
    let sets = paper_sets();
    for t in topics() {
        let d = derive_sets(t.name, &sets).unwrap();
        assert!(d.passes(), "{}:\n{}", t.name, d.text);
        assert!(!d.text.contains("**no**"), "{}", t.name);
        // One column per evaluated set in the numbers table.
        let head = d
            .text
            .lines()
            .find(|l| l.starts_with("| quantity | from |"))
            .unwrap_or_else(|| panic!("{}: no numbers table", t.name));
        let columns = head.matches('`').count() / 2;
        let refused = d.text.matches("Not evaluated").count();
        assert!(columns >= 1 && columns <= sets.len(), "{}: {head}", t.name);
        if refused == 0 {
            assert_eq!(columns, sets.len(), "{}: {head}", t.name);
        }
        assert!(!d.text.contains("@1"), "{}: positional placeholder", t.name);
    }
    assert_eq!(file_name("series"), "series.md");
}

#[test]
fn numbers_in_the_text_are_the_library_values() {
    use fibernet::analytic::{eta_laws, far_field, lock, small_strain};
    use fibernet::asymptotic::near_lock::near_lock;
    let paper = PaperLaw::new(0.05, 0.3).unwrap();
    let one = |topic: &str, row: &str| {
        let md = derive(topic, &paper, Kernel::Virial).unwrap();
        let v = values_in_row(&md, row);
        assert_eq!(v.len(), 1, "{topic} {row}: {v:?}");
        v[0]
    };
    let checks = [
        (
            one("small-strain", r"| $\nu_c = \cot^2\alpha_0$ |"),
            small_strain::nu_c(0.05).unwrap(),
        ),
        (
            one("e0-zz", r"| $E^0_{zz}$ |"),
            small_strain::e0_zz(0.05).unwrap(),
        ),
        (
            one("far-field", r"| $n = \tan^2\alpha_0$ |"),
            far_field::exponent(0.05).unwrap(),
        ),
        (
            one("lock", r"| $f_b^{\rm lock}$ |"),
            lock::fb_lock(0.3).unwrap(),
        ),
        (one("near-lock", "| $D$ |"), near_lock(&paper).unwrap().d),
        (
            one("eta-laws", r"| $4a_\ast/(3\pi)$ |"),
            eta_laws::e0_zz_small_eta_leading(0.05),
        ),
    ];
    for (printed, value) in checks {
        assert!(same_printed(printed, value), "{printed} vs {value}");
    }
    // MODEL.md §6: n(0.05) = 0.2826.
    assert!((checks[2].0 - 0.2826).abs() < 1e-4);
    // The committed document has one value per set, in the order of the sets.
    let d = derive_sets("linear-moduli", &paper_sets()).unwrap();
    let v = values_in_row(&d.text, r"| $\nu$ |");
    assert_eq!(v.len(), 3);
    assert!(v.iter().all(|&x| same_printed(x, 1.0 / 3.0)));
}

/// `E0_zz` as `eta -> 0` against `tools/ref_e0_small_eta.py` (60-digit solution of
/// eq:nu0_transcendental), and the rate at which it approaches `4 a*/(3 pi)`: the relative
/// remainder over `a*^2` tends to `-10/21`, itself with a remainder `O(a*^2)`.
#[test]
fn e0_zz_small_eta_law_and_its_rate() {
    use fibernet::analytic::{eta_laws, small_strain};
    // tools/ref_e0_small_eta.py
    let reference: [(f64, f64); 5] = [
        (1e-12, 0.0022741829933575845086),
        (1e-10, 0.005712074746814472949),
        (1e-8, 0.014341516551153798407),
        (1e-6, 0.035920709259855709903),
        (1e-4, 0.088635391117336427628),
    ];
    let mut coef = Vec::new();
    for (eta, want) in reference {
        let got = small_strain::e0_zz(eta).unwrap();
        assert!(
            (got - want).abs() < 1e-12 * want,
            "eta {eta}: {got} vs {want}"
        );
        let a = eta_laws::a_star(eta);
        coef.push((
            a,
            (want / eta_laws::e0_zz_small_eta_leading(eta) - 1.0) / (a * a),
        ));
    }
    for &(a, c) in &coef {
        // (E0/lead - 1)/a*^2 = -10/21 + O(a*^2), with a coefficient below 1.
        assert!((c + 10.0 / 21.0).abs() < a * a, "a* {a}: {c}");
    }
    // The rate: the remainder of the coefficient shrinks like a*^2 (power 2 in a*).
    let r = |i: usize, j: usize| {
        let (a1, c1) = coef[i];
        let (a2, c2) = coef[j];
        ((c2 + 10.0 / 21.0).abs() / (c1 + 10.0 / 21.0).abs()).ln() / (a2 / a1).ln()
    };
    for (i, j) in [(0, 1), (1, 2), (2, 3)] {
        assert!((r(i, j) - 2.0).abs() < 0.1, "{i} {j}: {}", r(i, j));
    }
    // The corrected law is off by O(a*^5): relative O(a*^4).
    for (eta, want) in reference {
        let a = eta_laws::a_star(eta);
        let rel = (eta_laws::e0_zz_small_eta(eta) / want - 1.0).abs();
        assert!(rel < a.powi(4), "eta {eta}: {rel}");
    }
}
