//! Criterion benches of the single-point calls at the edges of the accepted input range (issue 9,
//! "every single-point call answers within 1 s"): each is the library call behind one CLI
//! command of the issue, with the CLI's defaults (`eps* = inf` unless given, 50 field samples to
//! `r-max` = 100 or `R_out`). A call that is refused is timed to its refusal. The measured
//! medians are in README.md ("Performance") and docs/NUMERICS.md.
//!
//! Run: `cargo bench --bench edges`

use criterion::{Criterion, criterion_group, criterion_main};
use fibernet::problems::cell::{CellLoad, CellOptions, Outer, solve_cell};
use fibernet::problems::uniaxial::{Stretch, solve_uniaxial};
use fibernet::{Kernel, PaperLaw};
use std::hint::black_box;

fn opts(r_max: f64) -> CellOptions {
    CellOptions {
        points: 50,
        r_max,
        ..CellOptions::default()
    }
}

fn cells(c: &mut Criterion) {
    let mut g = c.benchmark_group("edges/cell");
    g.sample_size(10);
    let half = PaperLaw::new(0.5, f64::INFINITY).unwrap();
    let linear = PaperLaw::new(1.0, f64::INFINITY).unwrap();
    // `cell --eta 0.5 --kernel unit --contraction 0.999 --outer 1.000001` (was 50 s).
    g.bench_function("unit uc=0.999 outer=1.000001", |b| {
        b.iter(|| {
            let r = solve_cell(
                &half,
                Kernel::Unit,
                CellLoad::Contraction(black_box(0.999)),
                Outer::Fixed(1.000001),
                &opts(1.000001),
            );
            black_box(r.is_ok())
        })
    });
    // `... --contraction 0.99` there (was 14 s).
    g.bench_function("unit uc=0.99 outer=1.000001", |b| {
        b.iter(|| {
            let r = solve_cell(
                &half,
                Kernel::Unit,
                CellLoad::Contraction(black_box(0.99)),
                Outer::Fixed(1.000001),
                &opts(1.000001),
            );
            black_box(r.is_ok())
        })
    });
    // `cell --eta 1 --eps-star inf --contraction 0.999999 --outer 55` (was 6-9 s).
    g.bench_function("linear uc=0.999999 outer=55", |b| {
        b.iter(|| {
            let r = solve_cell(
                &linear,
                Kernel::Virial,
                CellLoad::Contraction(black_box(0.999999)),
                Outer::Fixed(55.0),
                &opts(55.0),
            );
            black_box(r.is_ok())
        })
    });
    // Tiny load: `cell --eta 0.5 --eps-star 0.3 --traction 1e-300 --points 1`.
    let paper = PaperLaw::new(0.5, 0.3).unwrap();
    g.bench_function("traction 1e-300 infinite", |b| {
        b.iter(|| {
            let r = solve_cell(
                &paper,
                Kernel::Virial,
                CellLoad::Traction(black_box(1e-300)),
                Outer::Infinite,
                &CellOptions {
                    points: 1,
                    ..opts(100.0)
                },
            );
            black_box(r.is_ok())
        })
    });
    // Tiny contraction in the paper's disc: `cell --contraction 1e-12 --outer 55` (eta 0.5).
    g.bench_function("uc=1e-12 outer=55", |b| {
        b.iter(|| {
            let r = solve_cell(
                &paper,
                Kernel::Virial,
                CellLoad::Contraction(black_box(1e-12)),
                Outer::Fixed(55.0),
                &opts(55.0),
            );
            black_box(r.is_ok())
        })
    });
    // Huge eps*: `cell --eta 0.5 --eps-star 1e300 --contraction 0.3`.
    let huge = PaperLaw::new(0.5, 1e300).unwrap();
    g.bench_function("eps*=1e300 uc=0.3 infinite", |b| {
        b.iter(|| {
            let r = solve_cell(
                &huge,
                Kernel::Virial,
                CellLoad::Contraction(black_box(0.3)),
                Outer::Infinite,
                &opts(100.0),
            );
            black_box(r.is_ok())
        })
    });
    g.finish();
}

fn uniaxial(c: &mut Criterion) {
    let mut g = c.benchmark_group("edges/uniaxial");
    g.sample_size(20);
    let paper = PaperLaw::new(0.5, 0.3).unwrap();
    // Tiny strain: `uniaxial --eta 0.5 --eps-star 0.3 --reduced 1e-300`.
    g.bench_function("reduced 1e-300", |b| {
        b.iter(|| {
            solve_uniaxial(&paper, Kernel::Virial, Stretch::Reduced(black_box(1e-300))).is_ok()
        })
    });
    // Tiny eps*: `uniaxial --eta 1e-300 --eps-star 1e-12 --reduced 1e-300`.
    let tiny = PaperLaw::new(1e-300, 1e-12).unwrap();
    g.bench_function("eta 1e-300 eps* 1e-12 reduced 1e-300", |b| {
        b.iter(|| {
            solve_uniaxial(&tiny, Kernel::Virial, Stretch::Reduced(black_box(1e-300))).is_ok()
        })
    });
    // Huge eps*: `uniaxial --eta 0.5 --eps-star 1e300 --reduced 1e-290` (strain 1e10) and the
    // refused `--reduced 0.5` (strain 5e299 above the 1e15 cap).
    let huge = PaperLaw::new(0.5, 1e300).unwrap();
    g.bench_function("eps* 1e300 reduced 1e-290", |b| {
        b.iter(|| {
            solve_uniaxial(&huge, Kernel::Virial, Stretch::Reduced(black_box(1e-290))).is_ok()
        })
    });
    g.bench_function("eps* 1e300 reduced 0.5 (refused)", |b| {
        b.iter(|| solve_uniaxial(&huge, Kernel::Virial, Stretch::Reduced(black_box(0.5))).is_ok())
    });
    // Near the lock: `uniaxial --eta 0.05 --eps-star 0.3 --reduced 0.999999`.
    let p05 = PaperLaw::new(0.05, 0.3).unwrap();
    g.bench_function("eta 0.05 reduced 0.999999", |b| {
        b.iter(|| {
            solve_uniaxial(&p05, Kernel::Virial, Stretch::Reduced(black_box(0.999999))).is_ok()
        })
    });
    g.finish();
}

criterion_group!(benches, cells, uniaxial);
criterion_main!(benches);
