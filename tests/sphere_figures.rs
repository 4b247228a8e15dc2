//! The three-dimensional figures (`fibernet::report::figures::render_3d`): every panel is
//! written with its curves and legend, and `fibernet figures` writes them after the paper's
//! (`--set 3d` alone). Set `FIBERNET_SPHERE_FIGURES=DIR` to keep the files. The SVG checks
//! (well-formed, texts apart, curves inside) are in `tests/figures.rs`.
#![cfg(feature = "figures")]

use fibernet::report::figures::{render_3d, render_sphere, render_threed};

#[test]
fn sphere_panels_render() {
    let dir = std::env::var("FIBERNET_SPHERE_FIGURES").map_or_else(
        |_| std::env::temp_dir().join(format!("fibernet-sphere-fig-{}", std::process::id())),
        std::path::PathBuf::from,
    );
    let m = render_3d(&dir).expect("render_3d");
    assert_eq!(m.len(), 15);
    let sphere = render_sphere(&dir).expect("render_sphere");
    let threed = render_threed(&dir).expect("render_threed");
    assert_eq!(sphere.len() + threed.len(), m.len());
    assert_eq!(&m[..sphere.len()], &sphere[..]);
    assert_eq!(&m[sphere.len()..], &threed[..]);
    assert_eq!(m[0].file, "fig-sphere-exponent.svg");
    assert_eq!(m[0].series, 4);
    for p in &m[1..7] {
        assert_eq!(p.series, 7, "{}", p.file);
    }
    for p in &m {
        let svg = std::fs::read_to_string(dir.join(&p.file)).unwrap();
        assert!(svg.contains("<svg") && !svg.contains("NaN"), "{}", p.file);
    }
    if std::env::var("FIBERNET_SPHERE_FIGURES").is_err() {
        std::fs::remove_dir_all(&dir).ok();
    }
}

#[cfg(feature = "cli")]
/// `fibernet figures --set 3d` writes the 14 three-dimensional panels and nothing else, one
/// path a line; a bad `--set` is refused.
#[test]
fn the_cli_writes_the_3d_set() {
    let dir = std::env::temp_dir().join(format!("fibernet-fig-cli-3d-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_fibernet"))
        .args(["figures", "--set", "3d", "--out"])
        .arg(&dir)
        .output()
        .expect("run fibernet");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    assert_eq!(lines.len(), 15);
    assert!(
        lines[0].ends_with("fig-sphere-exponent.svg"),
        "{}",
        lines[0]
    );
    assert!(
        lines[14].ends_with("fig-saenopy-extension.svg"),
        "{}",
        lines[14]
    );
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 15);
    std::fs::remove_dir_all(&dir).ok();
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_fibernet"))
        .args(["figures", "--set", "4d", "--out"])
        .arg(&dir)
        .output()
        .expect("run fibernet");
    assert_eq!(bad.status.code(), Some(2));
    assert!(bad.stdout.is_empty());
}
