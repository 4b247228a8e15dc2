//! The spherical-cell figures (`fibernet::report::figures::render_sphere`): every panel is
//! written, with its curves and legend. Set `FIBERNET_SPHERE_FIGURES=DIR` to keep the files.
#![cfg(feature = "figures")]

use fibernet::report::figures::render_sphere;

#[test]
fn sphere_panels_render() {
    let dir = std::env::var("FIBERNET_SPHERE_FIGURES").map_or_else(
        |_| std::env::temp_dir().join(format!("fibernet-sphere-fig-{}", std::process::id())),
        std::path::PathBuf::from,
    );
    let m = render_sphere(&dir).expect("render_sphere");
    assert_eq!(m.len(), 7);
    assert_eq!(m[0].file, "fig-sphere-exponent.svg");
    assert_eq!(m[0].series, 4);
    for p in &m[1..] {
        assert_eq!(p.series, 7, "{}", p.file);
        let svg = std::fs::read_to_string(dir.join(&p.file)).unwrap();
        assert!(svg.contains("<svg") && !svg.contains("NaN"), "{}", p.file);
    }
    if std::env::var("FIBERNET_SPHERE_FIGURES").is_err() {
        std::fs::remove_dir_all(&dir).ok();
    }
}
