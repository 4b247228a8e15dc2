//! The contracting cell in a discrete network (issue 11; docs/NETWORK.md §10-11): at a tiny
//! contraction the network's profile against the linear continuum disc, the decay of `|u|` at
//! z = 12 against the continuum disc of the paper law, radial symmetry in the mean, ensembles
//! independent of the number of threads, typed errors.
//!
//! Every reference is an independent computation named where it is used: the library's
//! continuum cell solver (`problems::cell`, the shooting of MODEL.md §5, itself checked
//! against `tools/ref_cell.py` by `tests/reference_cell.rs`), applied with the same estimators
//! to the same nodes, and quantities recomputed here from the node positions.
//!
//! Sizes are smaller than the paper's (outer 15 Rc and 30 Rc instead of 55 Rc, Rc = 2 mean
//! fiber lengths) so that the whole binary runs in well under a minute in release.

use fibernet::network::{
    CellProfile, GenerateOptions, Geometry, NetworkCell, NetworkCellOptions,
    NetworkUniaxialOptions, cell_ensemble, generate, network_cell, uniaxial_ensemble,
};
use fibernet::problems::uniaxial::Stretch;
use fibernet::{FiberError, LinearLaw, PaperLaw};
use std::sync::OnceLock;

fn mean_sem(xs: &[f64]) -> (f64, f64) {
    let m = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / m;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (m - 1.0);
    (mean, (var / m).sqrt())
}

fn annulus(inner: f64, outer: f64, z: f64) -> GenerateOptions {
    GenerateOptions::new(Geometry::Annulus { inner, outer }, z, 1)
}

/// At `uc = 1e-4` with the linear law, every bin's `|u|` and `k - 1` of the network against the
/// linear continuum disc (same law, same contraction, cell and outer radii the attachment radii
/// of the groups) evaluated with the same estimators at the same nodes, over 6 seeds (annulus
/// Rc = 2, outer 12 Rc). Measured (docs/NETWORK.md §10): the network's
/// `|u|` is 4-5 % below the disc's beyond the first bin, 2.6-3.6 standard errors, and `k - 1`
/// 4-6 % below; the criterion is 3 standard errors plus a 5 % allowance
/// for the continuum's cell radius (the attachment radius is one choice of the radius a
/// discrete rim presents; the mean radius of the grip nodes differs from it by ~3 %, which
/// moves `u` by ~6 %). The first bin touches the grip nodes (a boundary layer of the
/// discrete network) and is checked to 15 % for `u`, 50 % for `k - 1` (measured 0.92 and 0.62).
#[test]
fn tiny_contraction_matches_the_linear_continuum_disc() {
    let seeds: Vec<u64> = (1..=6).collect();
    let mut opts = NetworkCellOptions::new(1e-4, 1);
    opts.bins = 6;
    let ens = cell_ensemble(
        &annulus(2.0, 24.0, 12.0),
        &seeds,
        &LinearLaw,
        &opts,
        |_, _| {},
    )
    .unwrap();
    let bins = opts.bins;
    let mut rows = Vec::new();
    for b in 0..bins {
        let ratio: Vec<f64> = ens
            .runs
            .iter()
            .map(|r| r.profile.u[b] / r.continuum.u[b])
            .collect();
        let (m, e) = mean_sem(&ratio);
        let dk: Vec<f64> = ens
            .runs
            .iter()
            .map(|r| (r.profile.k[b] - 1.0) / (r.continuum.k[b] - 1.0))
            .collect();
        let (mk, ek) = mean_sem(&dk);
        eprintln!(
            "bin {b}: r = {:.2}, u network/continuum = {m:.4} +- {e:.4}, (k - 1) ratio = {mk:.4} +- {ek:.4}",
            ens.runs[0].profile.r[b]
        );
        rows.push((m, e, mk, ek));
    }
    for (b, &(m, e, mk, ek)) in rows.iter().enumerate() {
        if b == 0 {
            assert!((m - 1.0).abs() < 0.15, "bin 0: u ratio {m}");
            assert!((mk - 1.0).abs() < 0.5, "bin 0: k - 1 ratio {mk}");
        } else {
            assert!(
                (m - 1.0).abs() < 3.0 * e + 0.05,
                "bin {b}: u ratio {m} +- {e}"
            );
            assert!(
                (mk - 1.0).abs() < 3.0 * ek + 0.05,
                "bin {b}: k - 1 ratio {mk} +- {ek}"
            );
        }
    }
    // The profiles' own checks: u decreasing outward, the continuum's Gamma (the estimator's
    // curvature floor) far below the network's.
    for r in &ens.runs {
        assert!(r.profile.u.windows(2).all(|w| w[0] > w[1]));
        assert!(r.continuum.gamma.iter().all(|&g| g < 0.05));
        assert_eq!(r.steps[0].squeezed, 0);
    }
}

/// The z = 12 ensemble of the decay and symmetry tests: paper law `eta = 0.05, eps* = 0.3`,
/// `uc = 1e-3` (the small-strain regime, where the far-field exponent `n(eta)` holds),
/// annulus `Rc = 2`, outer `22 Rc` (the paper: 55 Rc), 3 seeds.
fn z12() -> &'static Vec<NetworkCell> {
    static RUNS: OnceLock<Vec<NetworkCell>> = OnceLock::new();
    RUNS.get_or_init(|| {
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        let mut opts = NetworkCellOptions::new(1e-3, 1);
        opts.bins = 9;
        opts.positions = true;
        let seeds: Vec<u64> = (1..=3).collect();
        cell_ensemble(&annulus(2.0, 44.0, 12.0), &seeds, &law, &opts, |_, _| {})
            .unwrap()
            .runs
    })
}

/// Least-squares slope of `-ln u` against `ln r` over the bins with `3 <= r <= 20`.
fn decay_exponent(p: &CellProfile) -> f64 {
    let pts: Vec<(f64, f64)> =
        p.r.iter()
            .zip(&p.u)
            .filter(|(r, _)| (3.0..=20.0).contains(*r))
            .map(|(r, u)| (r.ln(), -u.ln()))
            .collect();
    assert!(pts.len() >= 4, "bins between 3 and 20 Rc: {}", pts.len());
    let m = pts.len() as f64;
    let (xm, ym) = (
        pts.iter().map(|p| p.0).sum::<f64>() / m,
        pts.iter().map(|p| p.1).sum::<f64>() / m,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - xm) * (p.1 - ym)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - xm).powi(2)).sum();
    sxy / sxx
}

/// The decay exponent of `|u|` between 3 and 20 Rc at z = 12: the network's over 3 seeds
/// against the continuum disc's (the library's cell solver for the same law, contraction and
/// radii, the same fit at the same nodes). The disc is held at 22 Rc, so its exponent over
/// [3, 20] is far above the infinite sheet's `n(0.05) = 0.2826` (`analytic::far_field::exponent`,
/// printed beside it): with `n` this small the held rim dominates the decay. Measured
/// (docs/NETWORK.md §10, 4 seeds): at outer 30 Rc network 0.9693 +- 0.0011, disc 0.9639, a
/// difference of 0.0054 +- 0.0005 (10 standard errors, 0.6 % of the exponent); at outer 25 Rc
/// 1.0150 +- 0.0029 against 1.0126, difference 0.0025 +- 0.0013 (2 standard errors). The
/// criterion is 3 standard errors plus 1 % of the disc's exponent.
#[test]
fn decay_follows_the_continuum_exponent_at_z12() {
    let runs = z12();
    let net: Vec<f64> = runs.iter().map(|r| decay_exponent(&r.profile)).collect();
    let cont: Vec<f64> = runs.iter().map(|r| decay_exponent(&r.continuum)).collect();
    let diff: Vec<f64> = net.iter().zip(&cont).map(|(a, b)| a - b).collect();
    let (mn, en) = mean_sem(&net);
    let (mc, _) = mean_sem(&cont);
    let (md, ed) = mean_sem(&diff);
    eprintln!(
        "decay exponent over [3, 20] Rc: network {mn:.4} +- {en:.4}, continuum disc {mc:.4}, difference {md:.4} +- {ed:.4}, infinite sheet n = {:?}",
        runs[0].n
    );
    assert!(md.abs() < 3.0 * ed + 0.01 * mc, "{md} +- {ed}");
    // The disc decays faster than the infinite sheet, which decays like n.
    let n = runs[0].n.unwrap();
    assert!((n - 0.2826).abs() < 1e-3 && mc > n);
}

/// Radial symmetry in the mean: the mean inward radial displacement of the free nodes with
/// `3 <= R/Rc <= 10` in each of the four quadrants, computed here from the node positions. Per
/// seed, each quadrant's deviation from the seed's mean over the quadrants; the mean deviation of
/// each quadrant over the seeds is within 3 standard errors, the standard error pooled over all
/// seeds and quadrants (3 seeds alone give a poor per-quadrant estimate).
#[test]
fn radially_symmetric_in_the_mean() {
    let runs = z12();
    let mut dev = vec![Vec::new(); 4];
    let mut level = 0.0;
    for (k, r) in runs.iter().enumerate() {
        let pos = r.steps.last().unwrap().positions.as_ref().unwrap();
        // The reference nodes again (the same generator and seed).
        let net = generate(&GenerateOptions {
            seed: k as u64 + 1,
            ..annulus(2.0, 44.0, 12.0)
        })
        .unwrap();
        let rc = r.radius;
        let (mut sum, mut count) = ([0.0; 4], [0usize; 4]);
        for (p, x) in net.nodes().iter().zip(pos) {
            let big_r = p[0].hypot(p[1]);
            if !(3.0 * rc..=10.0 * rc).contains(&big_r) {
                continue;
            }
            let q = match (p[0] >= 0.0, p[1] >= 0.0) {
                (true, true) => 0,
                (false, true) => 1,
                (false, false) => 2,
                (true, false) => 3,
            };
            let ur = ((x[0] - p[0]) * p[0] + (x[1] - p[1]) * p[1]) / big_r;
            sum[q] -= ur / rc;
            count[q] += 1;
        }
        let u: Vec<f64> = (0..4).map(|q| sum[q] / count[q] as f64).collect();
        let m = u.iter().sum::<f64>() / 4.0;
        level += m / runs.len() as f64;
        for q in 0..4 {
            dev[q].push(u[q] - m);
        }
    }
    let all: Vec<f64> = dev.iter().flatten().copied().collect();
    // Deviations from a mean over 4 quadrants have 3 degrees of freedom per seed.
    let var = all.iter().map(|d| d * d).sum::<f64>() / (3.0 * runs.len() as f64);
    let sem = (var / runs.len() as f64).sqrt();
    let means: Vec<f64> = dev
        .iter()
        .map(|v| v.iter().sum::<f64>() / v.len() as f64)
        .collect();
    eprintln!(
        "mean |u|/Rc over [3, 10] Rc: {level:.4e}; quadrant deviations {means:?}, pooled standard error {sem:.3e}"
    );
    assert!(level > 0.0);
    for (q, d) in means.iter().enumerate() {
        assert!(d.abs() < 3.0 * sem, "quadrant {q}: {d} +- {sem}");
    }
}

/// An ensemble's results do not depend on the number of threads: 1 and 2 threads give the
/// same JSON to the bit, for the cell and for uniaxial stretch.
#[test]
fn ensembles_do_not_depend_on_the_thread_count() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let seeds = [3u64, 4, 5];
    let mut copts = NetworkCellOptions::new(0.2, 2);
    copts.bins = 4;
    let uopts = NetworkUniaxialOptions::new(Stretch::Reduced(0.4), 2);
    let rect = GenerateOptions::new(
        Geometry::Rect {
            width: 10.0,
            height: 10.0,
        },
        8.0,
        1,
    );
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let c =
                cell_ensemble(&annulus(2.0, 14.0, 12.0), &seeds, &law, &copts, |_, _| {}).unwrap();
            let u = uniaxial_ensemble(&rect, &seeds, &law, &uopts, |_, _| {}).unwrap();
            (
                serde_json::to_string(&c).unwrap(),
                serde_json::to_string(&u).unwrap(),
            )
        })
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one.0, two.0);
    assert_eq!(one.1, two.1);
    // And a run of the ensemble equals the same seed run alone.
    let alone = network_cell(
        &generate(&GenerateOptions {
            seed: 4,
            ..annulus(2.0, 14.0, 12.0)
        })
        .unwrap(),
        &law,
        &copts,
        |_, _| {},
    )
    .unwrap();
    let ens: serde_json::Value = serde_json::from_str(&one.0).unwrap();
    assert_eq!(ens["runs"][1], serde_json::to_value(&alone).unwrap());
    assert!(ens["summary"]["profile"]["u"][0]["mean"].as_f64().is_some());
}

/// Typed errors for a bad contraction, no steps, too many bins.
#[test]
fn typed_errors() {
    let net = generate(&annulus(2.0, 10.0, 12.0)).unwrap();
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for uc in [0.0, 1.0, -0.1, f64::NAN] {
        let e = network_cell(&net, &law, &NetworkCellOptions::new(uc, 1), |_, _| {});
        assert!(matches!(
            e,
            Err(FiberError::OutOfRange {
                name: "contraction",
                ..
            })
        ));
    }
    let e = network_cell(&net, &law, &NetworkCellOptions::new(0.1, 0), |_, _| {});
    assert!(matches!(
        e,
        Err(FiberError::OutOfRange { name: "steps", .. })
    ));
    let mut opts = NetworkCellOptions::new(0.1, 1);
    opts.bins = 5000;
    let e = network_cell(&net, &law, &opts, |_, _| {});
    assert!(matches!(
        e,
        Err(FiberError::OutOfRange { name: "bins", .. })
    ));
}
