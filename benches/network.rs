//! Criterion benches of the discrete network (issue 10, "Speed and memory"): on a 70 x 70
//! network with z = 12, one evaluation of energy + forces + Hessian, one Cholesky factorization
//! of the Hessian; one uniaxial load step (Newton to 1e-10) on a 30 x 30 network; and the whole
//! 20-step sweep to reduced stretch 0.9 on the 70 x 70 network.

use criterion::{Criterion, criterion_group, criterion_main};
use fibernet::PaperLaw;
use fibernet::network::system::{Constraints, Evaluation, System};
use fibernet::network::{
    GenerateOptions, Geometry, NetworkUniaxialOptions, generate, network_uniaxial,
};
use fibernet::problems::uniaxial::Stretch;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let geo = Geometry::Rect {
        width: 70.0,
        height: 70.0,
    };
    let net = generate(&GenerateOptions::new(geo, 12.0, 1)).unwrap();
    let n = net.nodes().len();
    let mut fixed = vec![false; 2 * n];
    for &i in net.group("bottom").unwrap() {
        fixed[2 * i] = true;
        fixed[2 * i + 1] = true;
    }
    for &i in net.group("top").unwrap() {
        fixed[2 * i + 1] = true;
    }
    let sys = System::new(&net, &Constraints { fixed }).unwrap();
    let x: Vec<[f64; 2]> = net
        .nodes()
        .iter()
        .map(|p| [p[0] * 0.97, p[1] * 1.05])
        .collect();
    let mut g = c.benchmark_group("network 70x70 z12");
    g.sample_size(20);
    // The solver's path: one `Evaluation` buffer reused across iterations.
    let mut ev = Evaluation::default();
    g.bench_function("energy + gradient + Hessian", |b| {
        b.iter(|| {
            sys.evaluate_into(&net, &law, black_box(&x), true, &mut ev)
                .unwrap()
        })
    });
    // Fresh storage per call (`System::evaluate`): the first touch of new pages included.
    g.bench_function("energy + gradient + Hessian, fresh buffers", |b| {
        b.iter(|| sys.evaluate(&net, &law, black_box(&x), true).unwrap())
    });
    let h = sys.evaluate(&net, &law, &x, true).unwrap().hessian;
    g.bench_function("Cholesky (faer Llt, numeric)", |b| {
        b.iter(|| sys.factor(black_box(&h), 0.0).unwrap())
    });
    g.finish();
    let small = generate(&GenerateOptions::new(
        Geometry::Rect {
            width: 30.0,
            height: 30.0,
        },
        12.0,
        1,
    ))
    .unwrap();
    let mut g = c.benchmark_group("network 30x30 z12");
    g.sample_size(10);
    g.bench_function("one load step to reduced 0.3", |b| {
        b.iter(|| {
            network_uniaxial(
                &small,
                &law,
                &NetworkUniaxialOptions::new(Stretch::Reduced(0.3), 1),
                |_, _| {},
            )
            .unwrap()
        })
    });
    g.finish();
    // The sweep: 70 x 70, z = 12, 20 load steps to reduced stretch 0.9.
    let mut g = c.benchmark_group("network 70x70 z12 sweep");
    g.sample_size(10);
    g.bench_function("20 steps to reduced 0.9", |b| {
        b.iter(|| {
            network_uniaxial(
                &net,
                &law,
                &NetworkUniaxialOptions::new(Stretch::Reduced(0.9), 20),
                |_, _| {},
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(network, benches);
criterion_main!(network);
