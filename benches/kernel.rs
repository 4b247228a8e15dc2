//! Criterion benches of the stress kernel (f64 and dual numbers, so the cost of AD stays visible)
//! and of the uniaxial solver (issue 2, item 9).

use criterion::{Criterion, criterion_group, criterion_main};
use fibernet::kernel::stress::stress;
use fibernet::kinematics::Deformation;
use fibernet::problems::uniaxial::{Stretch, solve_uniaxial, sweep_uniaxial};
use fibernet::{Kernel, PaperLaw};
use num_dual::{Dual64, DualSVec64};
use std::hint::black_box;

fn kernel(c: &mut Criterion) {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let mut g = c.benchmark_group("sigma");
    // Ordinary range (quadrature on both sides).
    g.bench_function("f64 ordinary", |b| {
        b.iter(|| {
            stress(
                &law,
                Kernel::Virial,
                &Deformation::from_strains(black_box(0.1), black_box(-0.15)),
            )
            .unwrap()
        })
    });
    // Strong anisotropy (closed-form buckled side) near the lock (mapped taut side).
    g.bench_function("f64 near lock", |b| {
        b.iter(|| {
            stress(
                &law,
                Kernel::Virial,
                &Deformation::from_strain_and_log_stretch(black_box(0.2997), black_box(-43.6)),
            )
            .unwrap()
        })
    });
    g.bench_function("Dual64 ordinary", |b| {
        b.iter(|| {
            let e1 = Dual64::new(black_box(0.1), 1.0);
            stress(
                &law,
                Kernel::Virial,
                &Deformation::from_strains(e1, Dual64::from(black_box(-0.15))),
            )
            .unwrap()
        })
    });
    g.bench_function("DualSVec64<2> ordinary", |b| {
        b.iter(|| {
            let e1 = DualSVec64::<2>::from_re(black_box(0.1)).derivative(0);
            let e2 = DualSVec64::<2>::from_re(black_box(-0.15)).derivative(1);
            stress(&law, Kernel::Virial, &Deformation::from_strains(e1, e2)).unwrap()
        })
    });
    g.finish();
}

fn uniaxial(c: &mut Criterion) {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let mut g = c.benchmark_group("uniaxial");
    g.bench_function("one point X=0.5", |b| {
        b.iter(|| solve_uniaxial(&law, Kernel::Virial, Stretch::Reduced(black_box(0.5))).unwrap())
    });
    g.bench_function("one point X=0.999", |b| {
        b.iter(|| solve_uniaxial(&law, Kernel::Virial, Stretch::Reduced(black_box(0.999))).unwrap())
    });
    g.sample_size(20);
    g.bench_function("sweep 1000", |b| {
        b.iter(|| sweep_uniaxial(&law, Kernel::Virial, black_box(1000), 0.3).unwrap())
    });
    g.finish();
}

criterion_group!(benches, kernel, uniaxial);
criterion_main!(benches);
