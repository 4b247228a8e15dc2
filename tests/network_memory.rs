//! Memory of the network solver at 100,000 nodes (issue 10, "Speed and memory": 100,000 nodes
//! fit in 1 GiB). This test is its own binary, so the process's peak resident set (`VmHWM` in
//! `/proc/self/status`, Linux) is that of generating the network and solving one load step of
//! uniaxial stretch on it (the sparse system, its symbolic and numeric Cholesky factors, the
//! Newton iterations and the observables).

use fibernet::PaperLaw;
use fibernet::network::{
    GenerateOptions, Geometry, NetworkUniaxialOptions, generate, network_uniaxial,
};
use fibernet::problems::uniaxial::Stretch;

fn peak_resident_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

#[test]
fn one_hundred_thousand_nodes_fit_in_one_gibibyte() {
    // 218 x 218 mean fiber lengths at z = 12 holds about 101,000 nodes (2.1 per unit area).
    let net = generate(&GenerateOptions::new(
        Geometry::Rect {
            width: 218.0,
            height: 218.0,
        },
        12.0,
        1,
    ))
    .unwrap();
    let n = net.nodes().len();
    assert!(n >= 100_000, "{n} nodes");
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let sweep = network_uniaxial(
        &net,
        &law,
        &NetworkUniaxialOptions::new(Stretch::Axial(1.01), 1),
        |_, _| {},
    )
    .unwrap();
    let step = &sweep.steps[0];
    assert!(step.residual < 1e-10, "residual {}", step.residual);
    let peak = peak_resident_bytes();
    println!(
        "nodes {n}, fibers {}, {} iterations, {} factorizations, peak RSS {:?} MiB",
        net.fibers().len(),
        step.iterations,
        step.factorizations,
        peak.map(|b| b / (1 << 20))
    );
    if let Some(peak) = peak {
        assert!(peak < 1 << 30, "peak resident set {peak} bytes");
    }
}
