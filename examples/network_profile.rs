//! Sizes and timings of the network system (a profiling aid, docs/NETWORK.md §4): the Hessian's
//! and the Cholesky factor's entries, the factorization's flop count (deterministic), and the
//! times of one assembly, one factorization and one solve, on one core.
//!
//! ```text
//! cargo build --release --example network_profile
//! target/release/examples/network_profile rect 70            # the 70 x 70 bench network
//! target/release/examples/network_profile annulus 110        # the paper-size cell network
//! target/release/examples/network_profile rect 70 eval 200   # 200 assemblies (for perf)
//! ```
//!
//! `ORDERING=amd` in the environment for faer's minimum degree instead of the nested dissection.
//! The state is a uniform stretch of the reference (every fiber taut: the Hessian factors).
use fibernet::PaperLaw;
use fibernet::network::system::{Constraints, Evaluation, Ordering, System};
use fibernet::network::{GenerateOptions, Geometry, generate};
use std::time::Instant;

/// CPU time of this thread (Linux `/proc/thread-self/schedstat`, nanoseconds), 0 elsewhere:
/// the machine may be shared, and the wall clock then measures the others too.
fn cpu_seconds() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(0.0, |ns| ns * 1e-9)
}

fn main() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let kind = args.first().map_or("rect", String::as_str);
    let size: f64 = args.get(1).map_or(70.0, |s| s.parse().expect("size"));
    let geo = match kind {
        "rect" => Geometry::Rect {
            width: size,
            height: size,
        },
        "annulus" => Geometry::Annulus {
            inner: 2.0,
            outer: size,
        },
        other => panic!("geometry {other}: rect or annulus"),
    };
    let t = Instant::now();
    let net = generate(&GenerateOptions::new(geo, 12.0, 1)).unwrap();
    println!("generate: {:.2?}", t.elapsed());
    let n = net.nodes().len();
    let mut fixed = vec![false; 2 * n];
    let (held, half_held) = if kind == "rect" {
        ("bottom", "top")
    } else {
        ("inner", "outer")
    };
    for &i in net.group(held).unwrap() {
        fixed[2 * i] = true;
        fixed[2 * i + 1] = true;
    }
    for &i in net.group(half_held).unwrap() {
        fixed[2 * i + 1] = true;
        if kind == "annulus" {
            fixed[2 * i] = true;
        }
    }
    let t = Instant::now();
    let ordering = match std::env::var("ORDERING").as_deref() {
        Ok("amd") => Ordering::Amd,
        _ => Ordering::NestedDissection,
    };
    let sys = System::with_ordering(&net, &Constraints { fixed }, ordering).unwrap();
    println!("ordering {ordering:?}");
    println!("pattern + ordering + symbolic: {:.2?}", t.elapsed());
    println!(
        "nodes {n}, fibers {}, free {}, nnz(H upper) {}, nnz(L) {}, flops {:.3e}, supernodal {}",
        net.fibers().len(),
        sys.free_count(),
        sys.nonzeros(),
        sys.factor_nonzeros(),
        sys.factor_flops(),
        sys.supernodal()
    );
    // `SX=0.97` for the bench's state (fibers of both signs of strain).
    let sx: f64 = std::env::var("SX").map_or(1.03, |s| s.parse().expect("SX"));
    let x: Vec<[f64; 2]> = net
        .nodes()
        .iter()
        .map(|p| [p[0] * sx, p[1] * 1.05])
        .collect();
    let (t, c) = (Instant::now(), cpu_seconds());
    let ev = sys.evaluate(&net, &law, &x, true).unwrap();
    println!(
        "evaluate: {:.2?} wall, {:.4} s CPU",
        t.elapsed(),
        cpu_seconds() - c
    );
    if args.get(2).map(String::as_str) == Some("eval") {
        let mut s = 0.0;
        let reps: usize = args.get(3).map_or(200, |s| s.parse().unwrap());
        // The solver's path: one buffer for every evaluation.
        let mut buf = Evaluation::default();
        let fresh = std::env::var("FRESH").is_ok();
        let mut times = Vec::with_capacity(reps);
        for _ in 0..reps {
            let t = Instant::now();
            if fresh {
                s += sys.evaluate(&net, &law, &x, true).unwrap().energy;
            } else {
                sys.evaluate_into(&net, &law, &x, true, &mut buf).unwrap();
                s += buf.energy;
            }
            times.push(t.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        println!(
            "evaluate{}: median {:.3} ms, best {:.3} ms",
            if fresh { " (fresh buffers)" } else { "_into" },
            1e3 * times[reps / 2],
            1e3 * times[0]
        );
        println!("{reps} evaluations {s}");
        return;
    }
    let f = sys.factor(&ev.hessian, 0.0).unwrap().unwrap();
    let (t, c) = (Instant::now(), cpu_seconds());
    for _ in 0..5 {
        std::hint::black_box(f.solve(&vec![1.0; sys.free_count()]));
    }
    println!(
        "solve: {:.2?} wall, {:.4} s CPU",
        t.elapsed() / 5,
        (cpu_seconds() - c) / 5.0
    );
    drop(f);
    for _ in 0..3 {
        let (t, c) = (Instant::now(), cpu_seconds());
        let f = sys.factor(&ev.hessian, 0.0).unwrap();
        println!(
            "factor: {:.2?} wall, {:.3} s CPU, ok={}",
            t.elapsed(),
            cpu_seconds() - c,
            f.is_some()
        );
    }
}
