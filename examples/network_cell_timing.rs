//! Timed example (docs/NETWORK.md §12): the contracting cell in a z = 12 network at the
//! paper's size (Rc = 2 mean fiber lengths, outer radius 55 Rc: about 75,000 nodes), paper
//! law `eta = 0.05, eps* = 0.3`, contraction `uc = 0.3`, 10 load steps, on one core.
//!
//! ```text
//! cargo build --release --example network_cell_timing
//! /usr/bin/time -v target/release/examples/network_cell_timing [steps] [outer]
//! ```
//!
//! Prints the size of the problem, the time of the generation and of each load step (with its
//! Newton iterations and factorizations), and the profile beside the continuum disc.
use fibernet::PaperLaw;
use fibernet::network::{GenerateOptions, Geometry, NetworkCellOptions, generate, network_cell};
use std::time::Instant;

fn main() -> Result<(), fibernet::FiberError> {
    let mut args = std::env::args().skip(1);
    let steps: usize = args.next().map_or(10, |s| s.parse().expect("steps"));
    let outer: f64 = args
        .next()
        .map_or(110.0, |s| s.parse().expect("outer radius"));
    let law = PaperLaw::new(0.05, 0.3)?;
    let t0 = Instant::now();
    let net = generate(&GenerateOptions::new(
        Geometry::Annulus { inner: 2.0, outer },
        12.0,
        1,
    ))?;
    let t_gen = t0.elapsed();
    let free = net.nodes().len() - net.group("inner")?.len() - net.group("outer")?.len();
    println!(
        "network: {} nodes, {} fibers, {} unknowns; generated in {:.2?}",
        net.nodes().len(),
        net.fibers().len(),
        2 * free,
        t_gen
    );
    let mut opts = NetworkCellOptions::new(0.3, steps);
    opts.bins = 12;
    let t1 = Instant::now();
    let mut last = t1;
    let cell = network_cell(&net, &law, &opts, |done, total| {
        let now = Instant::now();
        println!(
            "step {done}/{total}: {:.2?} (total {:.2?})",
            now - last,
            now - t1
        );
        last = now;
    })?;
    let t_solve = t1.elapsed();
    for (k, s) in cell.steps.iter().enumerate() {
        println!(
            "step {}: uc {:.3}, iterations {}, factorizations {}, substeps {}, residual {:.2e}, squeezed {}, min strain {:.3}",
            k + 1,
            s.contraction,
            s.iterations,
            s.factorizations,
            s.substeps,
            s.residual,
            s.squeezed,
            s.min_strain
        );
    }
    println!("R/Rc      |u|/Rc   continuum   k      continuum   gamma");
    for b in 0..cell.profile.r.len() {
        println!(
            "{:7.3} {:9.4} {:9.4} {:8.4} {:8.4} {:8.3}",
            cell.profile.r[b],
            cell.profile.u[b],
            cell.continuum.u[b],
            cell.profile.k[b],
            cell.continuum.k[b],
            cell.profile.gamma[b]
        );
    }
    println!(
        "generation {:.2?}, solve {:.2?}, total {:.2?}",
        t_gen,
        t_solve,
        t0.elapsed()
    );
    Ok(())
}
