//! Criterion bench of `fibernet figures` (issue 9: keep it fast): every panel rendered into a
//! temporary folder, and the section-3 (uniaxial) panels alone.

use criterion::{Criterion, criterion_group, criterion_main};
use fibernet::report::figures::{render_all, render_uniaxial};

fn figures(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("fibernet-bench-figures-{}", std::process::id()));
    let mut g = c.benchmark_group("figures");
    g.sample_size(10);
    g.bench_function("render_all (34 panels)", |b| {
        b.iter(|| render_all(&dir).unwrap())
    });
    g.bench_function("render_uniaxial (14 panels)", |b| {
        b.iter(|| render_uniaxial(&dir).unwrap())
    });
    g.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, figures);
criterion_main!(benches);
