//! The 3D stress (sphere averages) and the 3D uniaxial point, as f64 and, for the axisymmetric
//! kernel, as a dual number (the cost of AD). Targets of issue 12: axisymmetric <= 2 us, general
//! <= 20 us, a 3D uniaxial point <= 30 us. Medians in docs/NUMERICS.md.

use criterion::{Criterion, criterion_group, criterion_main};
use fibernet::kernel::Kernel;
use fibernet::kernel::sphere::{axisymmetric, principal, principal_stretches};
use fibernet::problems::uniaxial_sphere::solve_uniaxial_sphere;
use fibernet::{PaperLaw, SaenopyLaw, Stretch};
use num_dual::Dual64;
use std::hint::black_box;

fn sphere(c: &mut Criterion) {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    c.bench_function("sphere/axisymmetric f64", |b| {
        b.iter(|| axisymmetric(&law, Kernel::Virial, black_box(0.15), black_box(-0.1)).unwrap())
    });
    c.bench_function("sphere/axisymmetric Dual64", |b| {
        b.iter(|| {
            axisymmetric(
                &law,
                Kernel::Virial,
                Dual64::from(black_box(0.15)).derivative(),
                Dual64::from(black_box(-0.1)),
            )
            .unwrap()
        })
    });
    c.bench_function("sphere/axisymmetric near lock (X = 0.999)", |b| {
        b.iter(|| {
            axisymmetric(
                &law,
                Kernel::Virial,
                black_box(0.3 * 0.999),
                black_box(-0.8),
            )
            .unwrap()
        })
    });
    c.bench_function("sphere/general f64", |b| {
        b.iter(|| principal(&law, Kernel::Virial, black_box([0.15, -0.05, -0.2])).unwrap())
    });
    c.bench_function("sphere/held lx = 1e-6 (diag(1.272, 1, lx))", |b| {
        b.iter(|| principal_stretches(&law, Kernel::Virial, black_box([1.272, 1.0, 1e-6])).unwrap())
    });
    let sae = SaenopyLaw::new(1645.0, Some(0.0008), Some(0.0075), Some(0.033)).unwrap();
    c.bench_function("sphere/axisymmetric saenopy collagen", |b| {
        b.iter(|| axisymmetric(&sae, Kernel::Virial, black_box(0.05), black_box(-0.02)).unwrap())
    });
    c.bench_function("sphere/uniaxial point X = 0.5", |b| {
        b.iter(|| {
            solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Reduced(black_box(0.5))).unwrap()
        })
    });
}

criterion_group!(benches, sphere);
criterion_main!(benches);
