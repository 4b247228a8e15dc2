//! The documented derivations (`fibernet::derive`): every topic renders for the paper's parameter
//! sets, the committed `docs/derivations/*.md` are what the code produces (byte for byte here;
//! on another machine's libm a printed number may differ in its last bits, which is accepted, while
//! any other change of text or number fails), and the numbers in the text parse back to the
//! library's values.
//!
//! Regenerate the committed documents with
//! `FIBERNET_REGENERATE=1 cargo test --release --test derivations`.

use fibernet::report::derive::{derive, file_name, paper_sets, topics, write_all};
use fibernet::{Kernel, PaperLaw};
use std::path::{Path, PathBuf};

fn docs_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/derivations")
}

/// The value in the last code span of the table row that starts with `prefix` (the value column
/// of a numbers table).
fn value_in_row(doc: &str, prefix: &str) -> f64 {
    let line = doc
        .lines()
        .find(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no row starting with {prefix:?}"));
    let end = line.rfind('`').expect("a code span");
    let start = line[..end].rfind('`').expect("opening backtick") + 1;
    line[start..end]
        .parse()
        .unwrap_or_else(|e| panic!("{line:?}: {e}"))
}

#[test]
fn every_topic_renders_for_every_set_and_kernel() {
    for (set, law) in paper_sets() {
        for kernel in [Kernel::Virial, Kernel::Unit] {
            for t in topics() {
                let md = derive(t.name, &law, kernel)
                    .unwrap_or_else(|e| panic!("{} for {set} ({kernel:?}): {e}", t.name));
                assert!(md.starts_with("# `"), "{} {set}: no title", t.name);
                assert!(
                    md.contains("## Cross-check"),
                    "{} for {set} ({kernel:?}) has no cross-check",
                    t.name
                );
                assert!(
                    !md.contains("could not be computed"),
                    "{} for {set} ({kernel:?}): a numerical cross-check failed:\n{md}",
                    t.name
                );
                assert!(!md.contains("NaN"), "{} for {set}: NaN in the text", t.name);
            }
        }
    }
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
fn unsupported_combinations_say_so() {
    let lin = PaperLaw::material_linear();
    let paper = PaperLaw::new(0.05, 0.3).unwrap();
    for (topic, law, kernel) in [
        ("near-lock", lin, Kernel::Virial),
        ("near-lock", paper, Kernel::Unit),
        ("lock", lin, Kernel::Virial),
    ] {
        let md = derive(topic, &law, kernel).unwrap();
        assert!(md.contains("Not applicable"), "{topic}: {md}");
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
        let fresh = std::fs::read(path).unwrap();
        match std::fs::read(committed.join(name)) {
            Ok(old) if old == fresh => {}
            // A last-bit difference in a printed number (another libm or CPU) is not drift.
            Ok(old)
                if same_up_to_rounding(
                    &String::from_utf8_lossy(&old),
                    &String::from_utf8_lossy(&fresh),
                ) => {}
            Ok(_) => stale.push(format!("{} differs", name.to_string_lossy())),
            Err(_) => stale.push(format!("{} is missing", name.to_string_lossy())),
        }
    }
    // No stray documents either.
    let expected: Vec<_> = written
        .iter()
        .map(|p| p.file_name().unwrap().to_owned())
        .collect();
    if let Ok(entries) = std::fs::read_dir(&committed) {
        for e in entries.flatten() {
            let n = e.file_name();
            if n.to_string_lossy().ends_with(".md") && !expected.contains(&n) {
                stale.push(format!("{} is not generated", n.to_string_lossy()));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(stale.is_empty(), "{how}:\n  {}", stale.join("\n  "));
    assert_eq!(written.len(), topics().len() * sets.len() + 1);
    assert!(written.last().unwrap().ends_with("README.md"));
    for (set, _) in &sets {
        assert!(committed.join(file_name("series", set)).exists());
    }
}

#[test]
fn numbers_in_the_text_are_the_library_values() {
    use fibernet::analytic::{far_field, lock, small_strain};
    use fibernet::asymptotic::near_lock::near_lock;
    let paper = PaperLaw::new(0.05, 0.3).unwrap();
    let md = derive("small-strain", &paper, Kernel::Virial).unwrap();
    assert_eq!(
        value_in_row(&md, r"| $\nu_c = \cot^2\alpha_0$ |"),
        small_strain::nu_c(0.05).unwrap()
    );
    assert_eq!(
        value_in_row(&md, r"| $(4-\pi)/(4+\pi)$ |"),
        (4.0 - std::f64::consts::PI) / (4.0 + std::f64::consts::PI)
    );
    let md = derive("e0-zz", &paper, Kernel::Virial).unwrap();
    assert_eq!(
        value_in_row(&md, r"| $E^0_{zz}$ |"),
        small_strain::e0_zz(0.05).unwrap()
    );
    let md = derive("far-field", &paper, Kernel::Virial).unwrap();
    let n = value_in_row(&md, r"| $n = \tan^2\alpha_0$ |");
    assert_eq!(n, far_field::exponent(0.05).unwrap());
    assert!((n - 0.2826).abs() < 1e-4, "MODEL.md §6: {n}");
    let md = derive("lock", &paper, Kernel::Virial).unwrap();
    assert_eq!(
        value_in_row(&md, r"| $f_b^{\rm lock}$ |"),
        lock::fb_lock(0.3).unwrap()
    );
    let md = derive("near-lock", &paper, Kernel::Virial).unwrap();
    assert_eq!(value_in_row(&md, "| $D$ |"), near_lock(&paper).unwrap().d);
    let md = derive(
        "linear-moduli",
        &PaperLaw::material_linear(),
        Kernel::Virial,
    )
    .unwrap();
    assert_eq!(value_in_row(&md, r"| $\nu$ |"), 1.0 / 3.0);
    assert_eq!(value_in_row(&md, r"| $E$ |"), 1.0 / 3.0);
}

/// Whether two documents are the same text with the same numbers up to rounding: every maximal
/// run of number characters is compared as a number (relative `1e-9`, or absolute `1e-13` for
/// the rounding-level differences the documents print), everything else byte for byte.
fn same_up_to_rounding(a: &str, b: &str) -> bool {
    fn tokens(s: &str) -> Vec<(bool, &str)> {
        let mut out = Vec::new();
        let bytes = s.as_bytes();
        let is_num = |c: u8| c.is_ascii_digit() || matches!(c, b'.' | b'e' | b'-' | b'+');
        let mut i = 0;
        while i < bytes.len() {
            let start = i;
            // A number starts with a digit, or a sign or point followed by a digit.
            let starts_number = bytes[i].is_ascii_digit()
                || (matches!(bytes[i], b'-' | b'.')
                    && bytes.get(i + 1).is_some_and(|c| c.is_ascii_digit()));
            if starts_number {
                i += 1;
                while i < bytes.len() && is_num(bytes[i]) {
                    i += 1;
                }
                out.push((true, &s[start..i]));
            } else {
                while i < bytes.len()
                    && !(bytes[i].is_ascii_digit()
                        || (matches!(bytes[i], b'-' | b'.')
                            && bytes.get(i + 1).is_some_and(|c| c.is_ascii_digit())))
                {
                    i += 1;
                }
                out.push((false, &s[start..i]));
            }
        }
        out
    }
    let (ta, tb) = (tokens(a), tokens(b));
    ta.len() == tb.len()
        && ta.iter().zip(&tb).all(|(&(na, x), &(nb, y))| {
            if x == y {
                return true;
            }
            if !(na && nb) {
                return false;
            }
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(u), Ok(v)) => {
                    (u - v).abs() <= 1e-9 * u.abs().max(v.abs()) || (u - v).abs() <= 1e-13
                }
                _ => false,
            }
        })
}

#[test]
fn rounding_tolerant_comparison() {
    assert!(same_up_to_rounding("a `1.0000000000000002` b", "a `1.0` b"));
    assert!(same_up_to_rounding("diff `4.4e-16`", "diff `2.2e-16`"));
    assert!(!same_up_to_rounding("a `1.001` b", "a `1.0` b"));
    assert!(!same_up_to_rounding("a `1.0` b", "a `1.0` c"));
}
