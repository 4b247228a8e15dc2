//! Criterion benches of the closed-form solves and the series (issue 3, item 8) and of the cell
//! solver (issue 4, item 8).

use criterion::{Criterion, criterion_group, criterion_main};
use fibernet::analytic::{far_field, small_strain};
use fibernet::asymptotic::series::small_stretch_series;
use fibernet::problems::cell::{CellLoad, CellOptions, Outer, solve_cell, traction_curve};
use fibernet::{Kernel, PaperLaw};
use std::hint::black_box;

fn limits(c: &mut Criterion) {
    let mut g = c.benchmark_group("limits");
    g.bench_function("n(eta)", |b| {
        b.iter(|| far_field::exponent(black_box(0.05)).unwrap())
    });
    g.bench_function("nu_c(eta)", |b| {
        b.iter(|| small_strain::nu_c(black_box(0.05)).unwrap())
    });
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    g.bench_function("series order 6", |b| {
        b.iter(|| small_stretch_series(&law, Kernel::Virial, black_box(6)).unwrap())
    });
    g.finish();
}

fn cell(c: &mut Criterion) {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let o = CellOptions::default();
    let mut g = c.benchmark_group("cell");
    g.sample_size(20);
    g.bench_function("infinite sheet uc=0.3", |b| {
        b.iter(|| {
            solve_cell(
                &law,
                Kernel::Virial,
                CellLoad::Contraction(black_box(0.3)),
                Outer::Infinite,
                &o,
            )
            .unwrap()
        })
    });
    g.bench_function("bounded disc 55 uc=0.3", |b| {
        b.iter(|| {
            solve_cell(
                &law,
                Kernel::Virial,
                CellLoad::Contraction(black_box(0.3)),
                Outer::Fixed(55.0),
                &o,
            )
            .unwrap()
        })
    });
    let us: Vec<f64> = (1..=20).map(|i| 0.3 * i as f64 / 20.0).collect();
    g.bench_function("traction curve 20", |b| {
        b.iter(|| traction_curve(&law, Kernel::Virial, black_box(&us), &o).unwrap())
    });
    g.finish();
}

criterion_group!(benches, limits, cell);
criterion_main!(benches);
