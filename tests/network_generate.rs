//! Generated networks (issue 10, "Generation"): on 70 x 70 networks at z = 8 and 12, the bulk
//! connectivity within 1 % of the target, minimum degree >= 3, the orientation moments
//! `|<exp(2 i theta)>|` and `|<cos 4 theta>|` below `3/sqrt(N_fibers)` in the bulk and in a band
//! along each edge, mean length within 2 %, node density uniform within statistical error;
//! reproducibility from the seed.

use fibernet::network::{
    BULK_MARGIN, GenerateOptions, Geometry, Network, generate, network_stats, network_to_json,
    orientation_moments,
};

/// A region of the plane, as a predicate on positions.
type Region<'a> = Box<dyn Fn([f64; 2]) -> bool + 'a>;

/// Width of the edge bands in which isotropy is checked (mean fiber lengths).
const BAND: f64 = 5.0;

fn check(net: &Network, geo: Geometry, z: f64) {
    let stats = network_stats(net, &geo);
    println!("z = {z}: {stats:?}");
    assert!(
        (stats.z_bulk / z - 1.0).abs() < 0.01,
        "z_bulk {}",
        stats.z_bulk
    );
    assert!(stats.min_degree >= 3);
    assert!((stats.length_mean - 1.0).abs() < 0.02);
    let Geometry::Rect { width, height } = geo else {
        unreachable!()
    };
    let nodes = net.nodes();
    let fibers = net.fibers();
    // A fiber belongs to a region by its midpoint (as the generator clips).
    let both = |f: usize, pred: &dyn Fn([f64; 2]) -> bool| {
        let [i, j] = fibers[f];
        pred([
            0.5 * (nodes[i][0] + nodes[j][0]),
            0.5 * (nodes[i][1] + nodes[j][1]),
        ])
    };
    let regions: Vec<(&str, Region)> = vec![
        ("bulk", Box::new(|p| geo.depth(p) > BULK_MARGIN)),
        ("left", Box::new(|p| p[0] < BAND)),
        ("right", Box::new(move |p| p[0] > width - BAND)),
        ("bottom", Box::new(|p| p[1] < BAND)),
        ("top", Box::new(move |p| p[1] > height - BAND)),
    ];
    for (name, pred) in &regions {
        let (s2, c4, n) = orientation_moments(net, (0..fibers.len()).filter(|&f| both(f, pred)));
        let bound = 3.0 / (n as f64).sqrt();
        println!(
            "  {name}: {n} fibers, |<e^2it>| = {s2:.2e}, |<cos 4t>| = {c4:.2e}, bound {bound:.2e}"
        );
        assert!(s2 < bound && c4 < bound, "{name}");
    }
    // Density: node counts in a 7 x 7 grid of cells, and in the outermost strip of width 1
    // along each edge, against the mean density, within 4 Poisson standard deviations.
    // (Nodes of the fringe, the ends of fibers whose midpoints are inside, are left out.)
    let inside: Vec<[f64; 2]> = nodes.iter().copied().filter(|&p| geo.contains(p)).collect();
    let rho = inside.len() as f64 / (width * height);
    let (nx, ny) = (7usize, 7usize);
    let mut counts = vec![0usize; nx * ny];
    for p in &inside {
        let cx = ((p[0] / width * nx as f64) as usize).min(nx - 1);
        let cy = ((p[1] / height * ny as f64) as usize).min(ny - 1);
        counts[cy * nx + cx] += 1;
    }
    let expect = rho * width * height / (nx * ny) as f64;
    for (c, &n) in counts.iter().enumerate() {
        assert!(
            (n as f64 - expect).abs() < 4.0 * expect.sqrt(),
            "cell {c}: {n} nodes, expected {expect:.1}"
        );
    }
    let strips: [(&str, Region, f64); 4] = [
        ("left", Box::new(|p: [f64; 2]| p[0] < 1.0), height),
        (
            "right",
            Box::new(move |p: [f64; 2]| p[0] > width - 1.0),
            height,
        ),
        ("bottom", Box::new(|p: [f64; 2]| p[1] < 1.0), width),
        (
            "top",
            Box::new(move |p: [f64; 2]| p[1] > height - 1.0),
            width,
        ),
    ];
    for (name, pred, len) in &strips {
        let n = inside.iter().filter(|&&p| pred(p)).count() as f64;
        let expect = rho * len;
        println!("  strip {name}: {n} nodes, expected {expect:.1}");
        assert!((n - expect).abs() < 4.0 * expect.sqrt(), "strip {name}");
    }
}

#[test]
fn statistics_of_70_by_70_networks() {
    let geo = Geometry::Rect {
        width: 70.0,
        height: 70.0,
    };
    for z in [8.0, 12.0] {
        let net = generate(&GenerateOptions::new(geo, z, 1)).unwrap();
        check(&net, geo, z);
        net.check_spans("bottom", "top").unwrap();
    }
}

#[test]
fn every_target_connectivity_from_5_to_20() {
    let geo = Geometry::Rect {
        width: 30.0,
        height: 30.0,
    };
    for z in [5.0, 6.5, 10.0, 16.0, 20.0] {
        let net = generate(&GenerateOptions::new(geo, z, 3)).unwrap();
        let s = network_stats(&net, &geo);
        assert!(
            (s.z_bulk / z - 1.0).abs() < 0.01,
            "z {z}: z_bulk {}",
            s.z_bulk
        );
        assert!(s.min_degree >= 3);
        assert!((s.length_mean - 1.0).abs() < 0.02);
    }
    assert!(generate(&GenerateOptions::new(geo, 4.9, 1)).is_err());
    assert!(generate(&GenerateOptions::new(geo, 20.5, 1)).is_err());
}

#[test]
fn annulus_has_its_boundary_groups() {
    let geo = Geometry::Annulus {
        inner: 2.0,
        outer: 20.0,
    };
    let net = generate(&GenerateOptions::new(geo, 12.0, 2)).unwrap();
    net.check_spans("inner", "outer").unwrap();
    let s = network_stats(&net, &geo);
    assert!((s.z_bulk / 12.0 - 1.0).abs() < 0.01);
    for &[i, j] in net.fibers() {
        let (p, q) = (net.nodes()[i], net.nodes()[j]);
        let r = (0.5 * (p[0] + q[0])).hypot(0.5 * (p[1] + q[1]));
        assert!((2.0..=20.0).contains(&r));
    }
}

/// FNV-1a, 64 bit.
fn fnv(text: &str) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

#[test]
fn the_seed_fixes_the_file() {
    let opts = GenerateOptions::new(
        Geometry::Rect {
            width: 12.0,
            height: 12.0,
        },
        8.0,
        42,
    );
    let a = network_to_json(&generate(&opts).unwrap());
    let b = network_to_json(&generate(&opts).unwrap());
    assert_eq!(a, b);
    let c = network_to_json(&generate(&GenerateOptions { seed: 43, ..opts }).unwrap());
    assert_ne!(a, c);
    // The file this generator (meta "generator": "...shortest-first/2") wrote for seed 42 when
    // it was committed (IEEE arithmetic and
    // ChaCha8 only, so the same on every machine); a change here breaks reproducibility of
    // published networks and must be a new generator name in "meta".
    println!("fnv = {:#x}", fnv(&a));
    assert_eq!(fnv(&a), PINNED);
}

const PINNED: u64 = 0xd63dc4db423ffda4;
