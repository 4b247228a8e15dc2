//! Sizes and timings of the network system on a 70 x 70, z = 12 network (a profiling aid).
use fibernet::PaperLaw;
use fibernet::network::system::{Constraints, System};
use fibernet::network::{GenerateOptions, Geometry, generate};
use std::time::Instant;

fn main() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let side: f64 = std::env::args().nth(1).map_or(70.0, |s| s.parse().unwrap());
    let t = Instant::now();
    let net = generate(&GenerateOptions::new(
        Geometry::Rect {
            width: side,
            height: side,
        },
        12.0,
        1,
    ))
    .unwrap();
    println!("generate: {:?}", t.elapsed());
    let n = net.nodes().len();
    let mut fixed = vec![false; 2 * n];
    for &i in net.group("bottom").unwrap() {
        fixed[2 * i] = true;
        fixed[2 * i + 1] = true;
    }
    for &i in net.group("top").unwrap() {
        fixed[2 * i + 1] = true;
    }
    let t = Instant::now();
    let sys = System::new(&net, &Constraints { fixed }).unwrap();
    println!("symbolic: {:?}", t.elapsed());
    println!(
        "nodes {n}, fibers {}, free {}, nnz(H upper) {}, nnz(L) {}",
        net.fibers().len(),
        sys.free_count(),
        sys.nonzeros(),
        sys.factor_nonzeros()
    );
    let x: Vec<[f64; 2]> = net
        .nodes()
        .iter()
        .map(|p| [p[0] * 0.97, p[1] * 1.05])
        .collect();
    let t = Instant::now();
    let ev = sys.evaluate(&net, &law, &x, true).unwrap();
    println!("evaluate: {:?}", t.elapsed());
    if std::env::args().nth(2).as_deref() == Some("eval") {
        let mut s = 0.0;
        let reps: usize = std::env::args().nth(3).map_or(200, |s| s.parse().unwrap());
        for _ in 0..reps {
            s += sys.evaluate(&net, &law, &x, true).unwrap().energy;
        }
        println!("200 evaluations {s}");
        return;
    }
    let f = sys.factor(&ev.hessian, 0.0).unwrap().unwrap();
    let t = Instant::now();
    for _ in 0..10 {
        std::hint::black_box(f.solve(&vec![1.0; sys.free_count()]));
    }
    println!("solve: {:?}", t.elapsed() / 10);
    for _ in 0..3 {
        let t = Instant::now();
        let f = sys.factor(&ev.hessian, 0.0).unwrap();
        println!("factor: {:?} ok={}", t.elapsed(), f.is_some());
    }
}
