//! One spherical-cell solve (issue 12 target: <= 20 ms): the infinite medium (one inward
//! integration with the cell as an event) and the bounded sphere (shooting), the paper's law
//! `eta = 0.05, eps* = 0.3`, `uc/Rc = 0.3`, no fields. Medians in docs/NUMERICS.md §12.

use criterion::{Criterion, criterion_group, criterion_main};
use fibernet::problems::cell::{CellLoad, CellOptions, Outer, solve_cell_in};
use fibernet::{Dim, Kernel, PaperLaw};
use std::hint::black_box;

fn sphere_cell(c: &mut Criterion) {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let opts = CellOptions::default();
    let mut g = c.benchmark_group("sphere_cell");
    g.sample_size(20);
    g.bench_function("infinite uc = 0.3", |b| {
        b.iter(|| {
            solve_cell_in(
                &law,
                Kernel::Virial,
                Dim::Three,
                CellLoad::Contraction(black_box(0.3)),
                Outer::Infinite,
                &opts,
            )
            .unwrap()
        })
    });
    g.bench_function("bounded R_out = 10, uc = 0.3", |b| {
        b.iter(|| {
            solve_cell_in(
                &law,
                Kernel::Virial,
                Dim::Three,
                CellLoad::Contraction(black_box(0.3)),
                Outer::Fixed(10.0),
                &opts,
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, sphere_cell);
criterion_main!(benches);
