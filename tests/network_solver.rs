//! The discrete network solver (issue 10, "Proof that it is right"): derivatives against finite
//! differences, the exactly affine triangular lattice against the discrete affine model, the
//! small-strain limit against one linear solve, symmetry, load-step independence, work and
//! energy, and the approach to the affine model with connectivity.

use fibernet::kernel::discrete::{Direction, discrete_stress};
use fibernet::network::solver::minimize;
use fibernet::network::system::{Constraints, Evaluation, System};
use fibernet::network::{
    GenerateOptions, Geometry, Network, NetworkUniaxialOptions, SolverOptions, affine_fit,
    discrete_uniaxial_lateral, fiber_directions, generate, network_uniaxial, virial_stress,
};
use fibernet::problems::uniaxial::Stretch;
use fibernet::{FiberLaw, PaperLaw};
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// A small deterministic generator for test perturbations (not the network's generator).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
    }
}

fn small_net(side: f64, z: f64, seed: u64) -> Network {
    generate(&GenerateOptions::new(
        Geometry::Rect {
            width: side,
            height: side,
        },
        z,
        seed,
    ))
    .unwrap()
}

/// `evaluate_into` with one buffer reused over states (a mixed taut/buckled state, an error
/// part-way through the fibers, a state near the lock, a gradient-only call between) gives
/// every value of a fresh `evaluate`: it zeroes only the node-diagonal slots and overwrites
/// the others, which is right only if every other slot has exactly one writer.
#[test]
fn a_reused_evaluation_buffer_equals_a_fresh_one() {
    let net = small_net(8.0, 8.0, 5);
    let law = PaperLaw::new(0.05, 0.3).unwrap();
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
    let mut rng = Lcg(17);
    let state = |sx: f64, sy: f64, noise: f64, rng: &mut Lcg| -> Vec<[f64; 2]> {
        net.nodes()
            .iter()
            .map(|p| {
                [
                    p[0] * sx + noise * rng.next(),
                    p[1] * sy + noise * rng.next(),
                ]
            })
            .collect()
    };
    let mut buf = Evaluation::default();
    let mut beyond = state(1.0, 1.0, 0.0, &mut rng);
    // The last node moved far away: its fibers pass the lock, after most others are assembled.
    let last = net.fibers().last().unwrap()[1];
    beyond[last][0] += 5.0;
    for (k, x) in [
        state(0.97, 1.05, 0.02, &mut rng),
        beyond,
        state(1.1, 1.2, 0.01, &mut rng),
        state(0.9, 1.27, 0.002, &mut rng),
    ]
    .iter()
    .enumerate()
    {
        let fresh = sys.evaluate(&net, &law, x, true);
        assert_eq!(fresh.is_err(), k == 1, "state {k}");
        let reused = sys.evaluate_into(&net, &law, x, true, &mut buf);
        match fresh {
            Err(e) => {
                assert_eq!(reused.unwrap_err(), e, "state {k}");
                continue;
            }
            Ok(fresh) => {
                reused.unwrap();
                assert_eq!(buf.hessian, fresh.hessian, "state {k}: Hessian");
                assert_eq!(buf.gradient, fresh.gradient, "state {k}: gradient");
                assert_eq!(buf.energy, fresh.energy, "state {k}: energy");
                assert_eq!(buf.max_tension, fresh.max_tension);
                assert_eq!(buf.energy_noise, fresh.energy_noise);
                assert_eq!(buf.force_noise_bound, fresh.force_noise_bound);
            }
        }
        sys.evaluate_into(&net, &law, x, false, &mut buf).unwrap();
        assert!(buf.hessian.is_empty());
    }
}

#[test]
fn gradient_and_hessian_match_finite_differences() {
    let net = small_net(8.0, 8.0, 11);
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let n = net.nodes().len();
    let mut fixed = vec![false; 2 * n];
    for &i in net.group("bottom").unwrap() {
        fixed[2 * i] = true;
        fixed[2 * i + 1] = true;
    }
    let sys = System::new(&net, &Constraints { fixed }).unwrap();
    let mut rng = Lcg(3);
    // Ordinary states, and states near the lock (lz = 1.27, strains up to ~0.29 of eps* = 0.3).
    for (lz, noise) in [(1.05, 0.05), (1.15, 0.03), (1.27, 0.004)] {
        let x: Vec<[f64; 2]> = net
            .nodes()
            .iter()
            .map(|p| {
                [
                    p[0] * (2.0 - lz) + noise * rng.next(),
                    p[1] * lz + noise * rng.next(),
                ]
            })
            .collect();
        let ev = sys.evaluate(&net, &law, &x, true).unwrap();
        let max_strain = net
            .fibers()
            .iter()
            .zip(net.rest_lengths())
            .map(|(&[i, j], &l0)| ((x[j][0] - x[i][0]).hypot(x[j][1] - x[i][1])) / l0 - 1.0)
            .fold(f64::NEG_INFINITY, f64::max);
        println!("lz {lz}: largest strain {max_strain:.4}");
        assert!(max_strain < 0.3);
        // Gradient: central differences of the energy, each free coordinate.
        let h = 1e-6;
        let mut worst: f64 = 0.0;
        for d in (0..2 * n)
            .filter(|&d| sys.free_index(d).is_some())
            .step_by(7)
        {
            let mut xp = x.clone();
            let mut xm = x.clone();
            xp[d / 2][d % 2] += h;
            xm[d / 2][d % 2] -= h;
            let fd = (sys.energy(&net, &law, &xp) - sys.energy(&net, &law, &xm)) / (2.0 * h);
            worst = worst.max((fd - ev.gradient[d]).abs() / ev.max_tension);
        }
        println!("  gradient: worst |fd - g|/max T = {worst:.2e}");
        assert!(worst < 1e-6);
        // Hessian: H v against central differences of the gradient along a random v.
        let v: Vec<f64> = (0..sys.free_count()).map(|_| rng.next()).collect();
        let hv = sys.hessian_times(&ev.hessian, &v);
        let h = 1e-6;
        let mut xp = x.clone();
        let mut xm = x.clone();
        sys.step(&mut xp, &v, h);
        sys.step(&mut xm, &v, -h);
        let gp = sys.gather(&sys.evaluate(&net, &law, &xp, false).unwrap().gradient);
        let gm = sys.gather(&sys.evaluate(&net, &law, &xm, false).unwrap().gradient);
        let (mut num, mut den) = (0.0f64, 0.0f64);
        for k in 0..v.len() {
            let fd = (gp[k] - gm[k]) / (2.0 * h);
            num = num.max((fd - hv[k]).abs());
            den = den.max(hv[k].abs());
        }
        println!("  Hessian: worst |fd - Hv|/max|Hv| = {:.2e}", num / den);
        assert!(num / den < 1e-6);
    }
}

/// A triangular lattice of unit bonds with one bond direction along `y`: `columns` vertical
/// chains of `rows + 1` nodes, odd columns shifted by 1/2.
fn lattice(columns: usize, rows: usize) -> Network {
    let mut nodes = Vec::new();
    for c in 0..columns {
        for r in 0..=rows {
            nodes.push([
                c as f64 * 3f64.sqrt() / 2.0,
                r as f64 + 0.5 * (c % 2) as f64,
            ]);
        }
    }
    let mut fibers = Vec::new();
    for i in 0..nodes.len() {
        for j in i + 1..nodes.len() {
            let d = (nodes[j][0] - nodes[i][0]).hypot(nodes[j][1] - nodes[i][1]);
            if (d - 1.0).abs() < 1e-9 {
                fibers.push([i, j]);
            }
        }
    }
    Network::new(nodes, fibers, None, BTreeMap::new()).unwrap()
}

#[test]
fn triangular_lattice_stretched_along_a_bond_deforms_affinely() {
    let net = lattice(9, 10);
    let n = net.nodes().len();
    // Every column's end nodes are grips, moved as the affine map moves them (the columns are
    // staggered, so the grips are at two heights); one x held against translation.
    let ymax = net.nodes().iter().map(|p| p[1]).fold(0.0, f64::max);
    let dirs: Vec<Direction> = [0.0, PI / 3.0, -PI / 3.0]
        .iter()
        .map(|&a| Direction {
            angle: a,
            weight: 1.0,
        })
        .collect();
    for (law, lz) in [
        (PaperLaw::material_linear(), 1.0 + 1e-6),
        (PaperLaw::material_linear(), 1.1),
        (PaperLaw::new(0.05, 0.3).unwrap(), 1.15),
        // Reduced stretch 0.967: T' = 5e4 there, so the forces' rounding floor leaves lx good to ~1e-12.
        (PaperLaw::new(0.05, 0.3).unwrap(), 1.29),
    ] {
        let mut fixed = vec![false; 2 * n];
        let mut grips = Vec::new();
        for (i, p) in net.nodes().iter().enumerate() {
            if p[1] < 0.75 || p[1] > ymax - 0.75 {
                fixed[2 * i + 1] = true;
                grips.push(i);
            }
        }
        fixed[0] = true;
        let sys = System::new(&net, &Constraints { fixed }).unwrap();
        let mut x: Vec<[f64; 2]> = net.nodes().to_vec();
        // Load in steps (the solver's own stepping is tested on random networks).
        let steps = 10;
        for s in 1..=steps {
            let l = 1.0 + (lz - 1.0) * s as f64 / steps as f64;
            // Predictor: the axial strain on every node (the grips keep it exactly).
            let l_prev = 1.0 + (lz - 1.0) * (s - 1) as f64 / steps as f64;
            for (xi, p) in x.iter_mut().zip(net.nodes()) {
                xi[1] += p[1] * (l - l_prev);
            }
            for &i in &grips {
                x[i][1] = net.nodes()[i][1] * l;
            }
            // Near the lock the bonds carry T ~ 3e3: a tighter relative tolerance for lx to 1e-10.
            let tight = SolverOptions {
                tolerance: 1e-14,
                ..SolverOptions::default()
            };
            minimize(&sys, &net, &law, &mut x, &tight).unwrap();
        }
        let all: Vec<usize> = (0..n).collect();
        let (f, c) = affine_fit(net.nodes(), &x, &all);
        let mut dev: f64 = 0.0;
        for (i, p) in net.nodes().iter().enumerate() {
            let fit = [
                f[0][0] * p[0] + f[0][1] * p[1] + c[0],
                f[1][0] * p[0] + f[1][1] * p[1] + c[1],
            ];
            dev = dev.max((x[i][0] - fit[0]).hypot(x[i][1] - fit[1]));
        }
        let gamma_scale = ((f[0][0] - 1.0).powi(2) + (f[1][1] - 1.0).powi(2)).sqrt();
        let affine = discrete_uniaxial_lateral(&law, &dirs, lz).unwrap();
        let nu = (1.0 - f[0][0]) / (lz - 1.0);
        println!(
            "lz {lz}: lx {:.15} affine {:.15} (diff {:.1e}), nu {nu:.10}, max |x - fit| / |F - I| = {:.1e}",
            f[0][0],
            affine,
            f[0][0] - affine,
            dev / gamma_scale
        );
        assert!(dev / gamma_scale < 1e-8, "not affine");
        assert!((f[1][1] - lz).abs() < 1e-12);
        assert!((f[0][0] - affine).abs() < 1e-10);
        if lz - 1.0 < 1e-5 {
            assert!((nu - 1.0 / 3.0).abs() < 1e-5);
        }
    }
}

#[test]
fn small_strain_equals_one_linear_solve() {
    let net = small_net(10.0, 8.0, 4);
    let law = PaperLaw::material_linear();
    let mut diffs = Vec::new();
    for strain in [1e-5, 1e-6] {
        let mut opts = NetworkUniaxialOptions::new(Stretch::Axial(1.0 + strain), 1);
        opts.positions = true;
        let sweep = network_uniaxial(&net, &law, &opts, |_, _| {}).unwrap();
        let x_nl = sweep.steps[0].positions.clone().unwrap();
        // The linear problem on the same constraints: K_ff u_f = -K_fp u_p, with K the
        // Hessian at the reference state and K u_p by a central difference (exact for a
        // quadratic energy to O(s^2)).
        let n = net.nodes().len();
        let (bottom, top) = (net.group("bottom").unwrap(), net.group("top").unwrap());
        let mean = |g: &[usize]| g.iter().map(|&i| net.nodes()[i][1]).sum::<f64>() / g.len() as f64;
        let h = mean(top) - mean(bottom);
        let mut fixed = vec![false; 2 * n];
        for &i in bottom.iter().chain(top) {
            fixed[2 * i + 1] = true;
        }
        // The anchor: the bottom node nearest the centre line, x held (as the driver does).
        let (lo, hi) = net.bounding_box();
        let xc = 0.5 * (lo[0] + hi[0]);
        let anchor = *bottom
            .iter()
            .min_by(|&&a, &&b| {
                (net.nodes()[a][0] - xc)
                    .abs()
                    .total_cmp(&(net.nodes()[b][0] - xc).abs())
            })
            .unwrap();
        fixed[2 * anchor] = true;
        let sys = System::new(&net, &Constraints { fixed }).unwrap();
        let x0 = net.nodes().to_vec();
        let k0 = sys.evaluate(&net, &law, &x0, true).unwrap().hessian;
        let s = 1e-4;
        let shifted = |sign: f64| {
            let mut x = x0.clone();
            for &i in top {
                x[i][1] += sign * s * strain * h;
            }
            sys.gather(&sys.evaluate(&net, &law, &x, false).unwrap().gradient)
        };
        let (gp, gm) = (shifted(1.0), shifted(-1.0));
        let rhs: Vec<f64> = gp
            .iter()
            .zip(&gm)
            .map(|(a, b)| -(a - b) / (2.0 * s))
            .collect();
        let u = sys.factor(&k0, 0.0).unwrap().unwrap().solve(&rhs);
        let mut x_lin = x0.clone();
        for &i in top {
            x_lin[i][1] += strain * h;
        }
        sys.step(&mut x_lin, &u, 1.0);
        let (mut num, mut den) = (0.0f64, 0.0f64);
        for i in 0..n {
            for c in 0..2 {
                num = num.max((x_nl[i][c] - x_lin[i][c]).abs());
                den = den.max((x_nl[i][c] - x0[i][c]).abs());
            }
        }
        println!(
            "strain {strain:e}: |x_nl - x_lin| / |u| = {:.2e}",
            num / den
        );
        diffs.push(num / den);
    }
    // The difference is the geometric nonlinearity, O(strain): below 1e-5 at strain 1e-6 and
    // shrinking tenfold with the strain.
    assert!(diffs[1] < 1e-5);
    assert!(diffs[0] / diffs[1] > 5.0 && diffs[0] / diffs[1] < 20.0);
}

#[test]
fn mirrored_network_gives_the_mirrored_response_and_energy_is_objective() {
    let net = small_net(10.0, 8.0, 6);
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    // Objectivity: E(R x) = E(x), forces rotate with R, at a deformed state.
    let n = net.nodes().len();
    let sys = System::new(
        &net,
        &Constraints {
            fixed: vec![false; 2 * n],
        },
    )
    .unwrap();
    let mut rng = Lcg(9);
    let x: Vec<[f64; 2]> = net
        .nodes()
        .iter()
        .map(|p| {
            [
                p[0] * 0.95 + 0.02 * rng.next(),
                p[1] * 1.1 + 0.02 * rng.next(),
            ]
        })
        .collect();
    let (c, s) = (0.7f64.cos(), 0.7f64.sin());
    let xr: Vec<[f64; 2]> = x
        .iter()
        .map(|p| [c * p[0] - s * p[1] + 3.0, s * p[0] + c * p[1] - 1.0])
        .collect();
    let (a, b) = (
        sys.evaluate(&net, &law, &x, false).unwrap(),
        sys.evaluate(&net, &law, &xr, false).unwrap(),
    );
    assert!((a.energy - b.energy).abs() < 1e-12 * a.energy);
    for i in 0..n {
        let g = [a.gradient[2 * i], a.gradient[2 * i + 1]];
        let gr = [c * g[0] - s * g[1], s * g[0] + c * g[1]];
        assert!((gr[0] - b.gradient[2 * i]).abs() < 1e-10 * a.max_tension);
        assert!((gr[1] - b.gradient[2 * i + 1]).abs() < 1e-10 * a.max_tension);
    }
    // Mirror x -> W - x: the same sweep, mirrored.
    let (lo, hi) = net.bounding_box();
    let mirrored = net
        .mapped([[-1.0, 0.0], [0.0, 1.0]], [lo[0] + hi[0], 0.0])
        .unwrap();
    let mut opts = NetworkUniaxialOptions::new(Stretch::Reduced(0.5), 3);
    opts.positions = true;
    let s1 = network_uniaxial(&net, &law, &opts, |_, _| {}).unwrap();
    let s2 = network_uniaxial(&mirrored, &law, &opts, |_, _| {}).unwrap();
    for (p, q) in s1.steps.iter().zip(&s2.steps) {
        assert!(
            (p.lambda_x - q.lambda_x).abs() < 1e-9,
            "{} {}",
            p.lambda_x,
            q.lambda_x
        );
        assert!((p.energy / q.energy - 1.0).abs() < 1e-9);
        assert!((p.grip_force / q.grip_force - 1.0).abs() < 1e-8);
        assert!((p.s - q.s).abs() < 1e-9);
    }
    // Positions mirrored, up to the rigid x translation the anchor fixes differently.
    let (xa, xb) = (
        s1.steps[2].positions.as_ref().unwrap(),
        s2.steps[2].positions.as_ref().unwrap(),
    );
    let shift = xa[0][0] + xb[0][0];
    for i in 0..n {
        assert!((xa[i][0] + xb[i][0] - shift).abs() < 1e-8);
        assert!((xa[i][1] - xb[i][1]).abs() < 1e-8);
    }
}

#[test]
fn load_step_size_does_not_change_the_answer_and_work_is_energy() {
    let net = small_net(10.0, 8.0, 8);
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let coarse = network_uniaxial(
        &net,
        &law,
        &NetworkUniaxialOptions::new(Stretch::Reduced(0.6), 2),
        |_, _| {},
    )
    .unwrap();
    let fine = network_uniaxial(
        &net,
        &law,
        &NetworkUniaxialOptions::new(Stretch::Reduced(0.6), 24),
        |_, _| {},
    )
    .unwrap();
    let (a, b) = (coarse.steps.last().unwrap(), fine.steps.last().unwrap());
    println!("coarse lx {:.12} fine {:.12}", a.lambda_x, b.lambda_x);
    assert!((a.lambda_x - b.lambda_x).abs() < 1e-8);
    assert!((a.energy / b.energy - 1.0).abs() < 1e-8);
    // Newton converged at every step to the stated tolerance, on a stable state.
    for s in &fine.steps {
        assert!(s.residual < 1e-10 && !s.regularized && s.iterations < 30);
    }
    // Work of the grip force (force per width times W, through displacement H dlz) against the
    // stored energy: Simpson's rule over the 24 steps (with the unloaded start, energy 0).
    let simpson = |sweep: &fibernet::network::NetworkSweep| {
        let mut f = vec![0.0];
        f.extend(
            sweep
                .steps
                .iter()
                .map(|s| s.grip_force * sweep.width * sweep.grip_distance),
        );
        let dl = sweep.steps[0].stretch - 1.0;
        let m = f.len() - 1;
        let mut w = f[0] + f[m];
        for (k, v) in f.iter().enumerate().take(m).skip(1) {
            w += if k % 2 == 1 { 4.0 * v } else { 2.0 * v };
        }
        w * dl / 3.0
    };
    let half = network_uniaxial(
        &net,
        &law,
        &NetworkUniaxialOptions::new(Stretch::Reduced(0.6), 12),
        |_, _| {},
    )
    .unwrap();
    let (e24, e12) = (
        simpson(&fine) / b.energy - 1.0,
        simpson(&half) / b.energy - 1.0,
    );
    println!("work/energy - 1: 12 steps {e12:.2e}, 24 steps {e24:.2e}");
    assert!(e24.abs() < 1e-4);
    assert!(e12.abs() > 4.0 * e24.abs());
}

#[test]
fn affinely_placed_network_has_the_discrete_affine_stress() {
    let net = small_net(12.0, 12.0, 2);
    let law = PaperLaw::new(0.2, 0.5).unwrap();
    let f = [[0.93, 0.04], [-0.02, 1.12]];
    let x: Vec<[f64; 2]> = net
        .nodes()
        .iter()
        .map(|p| {
            [
                f[0][0] * p[0] + f[0][1] * p[1],
                f[1][0] * p[0] + f[1][1] * p[1],
            ]
        })
        .collect();
    let (lo, hi) = net.bounding_box();
    let a0 = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    let j = f[0][0] * f[1][1] - f[0][1] * f[1][0];
    let s_net = virial_stress(&net, &law, &x, j * a0).unwrap();
    // fiber_directions measures angles from y (axis 1): F in the (y, x) frame.
    let fy = [[f[1][1], f[1][0]], [f[0][1], f[0][0]]];
    let s_aff = discrete_stress(&law, &fiber_directions(&net), fy).unwrap();
    let rho0 = net.rest_lengths().iter().sum::<f64>() / a0;
    let pairs = [
        (s_net[1][1], s_aff[0][0]),
        (s_net[0][0], s_aff[1][1]),
        (s_net[0][1], s_aff[0][1]),
    ];
    for (a, b) in pairs {
        assert!(
            (a - rho0 * b).abs() < 1e-12 * s_net[1][1].abs(),
            "{a} vs {}",
            rho0 * b
        );
    }
}

#[test]
fn tiny_network_matches_the_mpmath_reference() {
    // Reference: tools/ref_network_tiny.py (mpmath, 40 digits) -> tests/data/network_tiny_reference.json.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let net = fibernet::network::read_network(&dir.join("network_tiny.json")).unwrap();
    let text = std::fs::read_to_string(dir.join("network_tiny_reference.json")).unwrap();
    let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
    let num = |v: &serde_json::Value| v.as_str().unwrap().parse::<f64>().unwrap();
    for case in doc["cases"].as_array().unwrap() {
        let eta = case["eta"].as_f64().unwrap();
        let es = case["eps_star"].as_f64().unwrap_or(f64::INFINITY);
        let lz = case["stretch"].as_f64().unwrap();
        let law = PaperLaw::new(eta, es).unwrap();
        let mut opts = NetworkUniaxialOptions::new(Stretch::Axial(lz), 5);
        opts.positions = true;
        let sweep = network_uniaxial(&net, &law, &opts, |_, _| {}).unwrap();
        let last = sweep.steps.last().unwrap();
        let x = last.positions.as_ref().unwrap();
        let mut worst: f64 = 0.0;
        for (p, r) in x.iter().zip(case["positions"].as_array().unwrap()) {
            for c in 0..2 {
                worst = worst.max((p[c] - num(&r[c])).abs());
            }
        }
        let e_ref = num(&case["energy"]);
        let f_ref = num(&case["grip_force"]);
        println!(
            "eta {eta} eps* {es} lz {lz}: positions {worst:.1e}, energy {:.1e}, grip force {:.1e}",
            (last.energy / e_ref - 1.0).abs(),
            (last.grip_force / f_ref - 1.0).abs()
        );
        // The solver stops at a force residual of 1e-10 of the largest tension.
        assert!(worst < 1e-10);
        assert!((last.energy / e_ref - 1.0).abs() < 1e-12);
        assert!((last.grip_force / f_ref - 1.0).abs() < 1e-10);
        let _ = law.lock_strain();
    }
}

/// Mean and standard error of the mean.
fn mean_sem(xs: &[f64]) -> (f64, f64) {
    let m = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / m;
    let var = xs.iter().map(|g| (g - mean).powi(2)).sum::<f64>() / (m - 1.0);
    (mean, (var / m).sqrt())
}

#[test]
fn connectivity_12_follows_the_affine_model_at_low_stretch_and_the_gap_closes_with_z() {
    // Ensembles of 40 x 40 networks (6 seeds each) at z = 6, 8, 12, 16, 20, stretched to
    // reduced 0.5 in 3 steps (eta = 0.05, eps* = 0.3). Measured (docs/NETWORK.md §7):
    // * the non-affinity Gamma falls with z at every step, each drop beyond twice its error;
    // * |k - k_affine| falls from z = 8 on (8 -> 12 -> 16 beyond twice the error; 16 -> 20
    //   within the error, so only "no rise" is asserted there);
    // * z = 6 is the exception: its k crosses the affine curve near reduced 0.5, so there
    //   |k - k_affine| is small (0.014 against 0.032 at z = 8) although Gamma is 3 times z = 8's;
    // * z = 12 stays within 2 % of the affine lambda_x at every step (the paper: "z = 12
    //   follows the theory closely at low k").
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let seeds = 6u64;
    let mut k_gaps = Vec::new();
    let mut gammas = Vec::new();
    for z in [6.0, 8.0, 12.0, 16.0, 20.0] {
        let (gaps, gamma): (Vec<f64>, Vec<f64>) = (0..seeds)
            .map(|seed| {
                let net = small_net(40.0, z, 100 + seed);
                let sweep = network_uniaxial(
                    &net,
                    &law,
                    &NetworkUniaxialOptions::new(Stretch::Reduced(0.5), 3),
                    |_, _| {},
                )
                .unwrap();
                if z == 12.0 {
                    for st in &sweep.steps {
                        let off = st.lambda_x / st.affine.lambda_x - 1.0;
                        assert!(
                            off.abs() < 0.02,
                            "z 12 seed {seed}: lambda_x off by {off:e}"
                        );
                    }
                }
                let s = sweep.steps.last().unwrap();
                ((s.k - s.affine.k).abs(), s.gamma)
            })
            .unzip();
        let (k, g) = (mean_sem(&gaps), mean_sem(&gamma));
        println!(
            "z {z}: <|k - k_affine|> = {:.4} +- {:.4}, <Gamma> = {:.4} +- {:.4}",
            k.0, k.1, g.0, g.1
        );
        k_gaps.push((z, k));
        gammas.push((z, g));
    }
    let drop = |a: (f64, (f64, f64)), b: (f64, (f64, f64))| {
        let ((m0, s0), (m1, s1)) = (a.1, b.1);
        (m0 - m1, (s0 * s0 + s1 * s1).sqrt())
    };
    for w in gammas.windows(2) {
        let (d, e) = drop(w[0], w[1]);
        assert!(
            d > 2.0 * e,
            "Gamma does not fall from z = {} to {}: {d:.4} +- {e:.4}",
            w[0].0,
            w[1].0
        );
    }
    for (i, w) in k_gaps[1..].windows(2).enumerate() {
        let (d, e) = drop(w[0], w[1]);
        let needed = if i < 2 { 2.0 * e } else { -2.0 * e };
        assert!(
            d > needed,
            "|k - k_affine| does not close from z = {} to {}: {d:.4} +- {e:.4}",
            w[0].0,
            w[1].0
        );
    }
}

/// The Hessian at a random admissible state as a dense matrix (free dofs), for checks against
/// nalgebra's symmetric eigen-decomposition (an independent method).
fn dense_hessian(sys: &System, h: &[f64]) -> nalgebra::DMatrix<f64> {
    let n = sys.free_count();
    let mut m = nalgebra::DMatrix::zeros(n, n);
    for c in 0..n {
        let mut e = vec![0.0; n];
        e[c] = 1.0;
        let col = sys.hessian_times(h, &e);
        for r in 0..n {
            m[(r, c)] = col[r];
        }
    }
    m
}

#[test]
fn inertia_count_matches_the_dense_eigenvalues() {
    // A compressed state (lateral squeeze): T/l < 0 on buckled fibers makes H indefinite.
    let net = small_net(6.0, 8.0, 5);
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let n = net.nodes().len();
    let mut fixed = vec![false; 2 * n];
    for &i in net.group("bottom").unwrap() {
        fixed[2 * i] = true;
        fixed[2 * i + 1] = true;
    }
    let sys = System::new(&net, &Constraints { fixed }).unwrap();
    let mut rng = Lcg(17);
    for (sx, sy) in [(1.0, 1.0), (0.9, 1.1), (0.8, 1.05)] {
        let x: Vec<[f64; 2]> = net
            .nodes()
            .iter()
            .map(|p| [sx * p[0] + 0.02 * rng.next(), sy * p[1] + 0.02 * rng.next()])
            .collect();
        let h = sys.evaluate(&net, &law, &x, true).unwrap().hessian;
        let eig = dense_hessian(&sys, &h).symmetric_eigenvalues();
        let mut sorted: Vec<f64> = eig.iter().copied().collect();
        sorted.sort_by(f64::total_cmp);
        // Thresholds halfway between neighbouring eigenvalues (never on one).
        for k in [0, 1, sorted.len() / 3, sorted.len() / 2, sorted.len() - 1] {
            let sigma = if k == 0 {
                sorted[0] - 1.0
            } else {
                0.5 * (sorted[k - 1] + sorted[k])
            };
            let count = sys.eigenvalues_below(&h, sigma).unwrap();
            assert_eq!(count, k, "state ({sx}, {sy}), sigma {sigma}");
        }
    }
}

#[test]
fn a_hinged_rigid_cluster_is_counted_as_one_mechanism_and_changes_nothing_else() {
    // A rigid triangle hanging from one node of the network near a free side (inside the
    // bounding box, outside the central region) turns about that
    // node at zero energy: one mechanism, at every step, and the grip force, the energy and the
    // central region's fit are those of the network without it.
    let net = small_net(10.0, 10.0, 3);
    let (lo, hi) = net.bounding_box();
    let mid_y = 0.5 * (lo[1] + hi[1]);
    let hinge = (0..net.nodes().len())
        .min_by(|&a, &b| {
            let d = |i: usize| {
                let p = net.nodes()[i];
                (p[0] - lo[0]).abs() + (p[1] - mid_y).abs()
            };
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    let p = net.nodes()[hinge];
    let mut nodes = net.nodes().to_vec();
    let mut fibers = net.fibers().to_vec();
    let (b, c) = (nodes.len(), nodes.len() + 1);
    nodes.push([p[0] + 0.9, p[1] + 0.3]);
    nodes.push([p[0] + 0.8, p[1] - 0.6]);
    fibers.extend([[hinge, b], [b, c], [c, hinge]]);
    let with = Network::new(nodes, fibers, None, net.groups().clone()).unwrap();
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let opts = NetworkUniaxialOptions::new(Stretch::Reduced(0.5), 4);
    let plain = network_uniaxial(&net, &law, &opts, |_, _| {}).unwrap();
    let hinged = network_uniaxial(&with, &law, &opts, |_, _| {}).unwrap();
    assert_eq!(hinged.removed_nodes, 0);
    for (a, b) in plain.steps.iter().zip(&hinged.steps) {
        assert_eq!((a.mechanisms, a.regularized), (0, false));
        assert_eq!((b.mechanisms, b.regularized), (1, true));
        for (x, y, what) in [
            (a.grip_force, b.grip_force, "grip force"),
            (a.energy, b.energy, "energy"),
            (a.lambda_x, b.lambda_x, "lambda_x"),
            (a.k, b.k, "k"),
        ] {
            assert!((x - y).abs() <= 1e-9 * x.abs(), "{what}: {x} vs {y}");
        }
    }
}
