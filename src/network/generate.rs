//! Random isotropic networks (docs/NETWORK.md §3): Poisson-disk nodes, fibers added shortest
//! first between nodes below their degree cap, on a padded domain that is then clipped, scaled to
//! mean fiber length 1. Reproducible from a seed on every machine (ChaCha8, and only integer and
//! IEEE arithmetic in the construction).

use super::graph::{Network, distance};
use crate::error::FiberError;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// The shape of a generated network.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "geometry", rename_all = "snake_case")]
pub enum Geometry {
    /// The rectangle `[0, width] x [0, height]` for uniaxial stretch along `y`, with groups
    /// `bottom` (`y < grip band`) and `top` (`y > height - grip band`).
    Rect {
        /// Width (x extent), in mean fiber lengths.
        width: f64,
        /// Height (y extent, the stretch axis), in mean fiber lengths.
        height: f64,
    },
    /// The annulus `inner <= |X| <= outer` about the origin for the cell, with groups `inner`
    /// (`|X| < inner + grip band`) and `outer` (`|X| > outer - grip band`).
    Annulus {
        /// Inner radius (the cell), in mean fiber lengths.
        inner: f64,
        /// Outer radius, in mean fiber lengths.
        outer: f64,
    },
}

/// What to generate.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct GenerateOptions {
    /// The domain.
    pub geometry: Geometry,
    /// Target mean connectivity (fibers per node), in `[5, 20]`.
    pub z: f64,
    /// The seed of the ChaCha8 stream.
    pub seed: u64,
    /// Depth of the grip (boundary) groups, in mean fiber lengths (default 0.5).
    pub grip_band: f64,
}

impl GenerateOptions {
    /// Options for `geometry` at connectivity `z` and seed `seed`, grip band 0.5.
    pub fn new(geometry: Geometry, z: f64, seed: u64) -> Self {
        Self {
            geometry,
            z,
            seed,
            grip_band: 0.5,
        }
    }
}

/// Padding around the domain, in mean fiber lengths: the construction's own edge effects
/// (missing neighbours, degree deficits) stay in the pad, which is cut away.
const PAD: f64 = 4.0;
/// Distance from the boundary beyond which a node counts as bulk (mean fiber lengths).
pub const BULK_MARGIN: f64 = 3.0;

fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    // 53 random bits: the same double on every machine.
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Bridson's Poisson-disk sampling with minimum distance 1 in `[0, a] x [0, b]`.
fn poisson_disk(a: f64, b: f64, rng: &mut ChaCha8Rng) -> Vec<[f64; 2]> {
    let cell = 1.0 / std::f64::consts::SQRT_2;
    let (nx, ny) = (
        (a / cell).ceil() as usize + 1,
        (b / cell).ceil() as usize + 1,
    );
    let mut grid = vec![u32::MAX; nx * ny];
    let mut pts: Vec<[f64; 2]> = Vec::new();
    let mut active: Vec<usize> = Vec::new();
    let put =
        |p: [f64; 2], pts: &mut Vec<[f64; 2]>, grid: &mut Vec<u32>, active: &mut Vec<usize>| {
            let (cx, cy) = ((p[0] / cell) as usize, (p[1] / cell) as usize);
            grid[cy * nx + cx] = pts.len() as u32;
            active.push(pts.len());
            pts.push(p);
        };
    let first = [uniform(rng) * a, uniform(rng) * b];
    put(first, &mut pts, &mut grid, &mut active);
    while !active.is_empty() {
        let slot = (uniform(rng) * active.len() as f64) as usize;
        let slot = slot.min(active.len() - 1);
        let centre = pts[active[slot]];
        let mut placed = false;
        for _ in 0..30 {
            // Uniform in the annulus 1 <= r < 2.
            let r = (1.0 + 3.0 * uniform(rng)).sqrt();
            let t = 2.0 * PI * uniform(rng);
            let p = [centre[0] + r * t.cos(), centre[1] + r * t.sin()];
            if !(p[0] >= 0.0 && p[0] < a && p[1] >= 0.0 && p[1] < b) {
                continue;
            }
            let (cx, cy) = ((p[0] / cell) as usize, (p[1] / cell) as usize);
            let mut ok = true;
            'scan: for gy in cy.saturating_sub(2)..(cy + 3).min(ny) {
                for gx in cx.saturating_sub(2)..(cx + 3).min(nx) {
                    let q = grid[gy * nx + gx];
                    if q != u32::MAX && distance(pts[q as usize], p) < 1.0 {
                        ok = false;
                        break 'scan;
                    }
                }
            }
            if ok {
                put(p, &mut pts, &mut grid, &mut active);
                placed = true;
                break;
            }
        }
        if !placed {
            active.swap_remove(slot);
        }
    }
    pts
}

/// Candidate pairs closer than `r`, sorted by length (ties by index).
fn candidates(pts: &[[f64; 2]], r: f64) -> Vec<(f64, u32, u32)> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for c in 0..2 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    let nx = ((hi[0] - lo[0]) / r) as usize + 1;
    let ny = ((hi[1] - lo[1]) / r) as usize + 1;
    let mut cells: Vec<Vec<u32>> = vec![Vec::new(); nx * ny];
    let key = |p: [f64; 2]| (((p[0] - lo[0]) / r) as usize, ((p[1] - lo[1]) / r) as usize);
    for (i, &p) in pts.iter().enumerate() {
        let (cx, cy) = key(p);
        cells[cy * nx + cx].push(i as u32);
    }
    let mut out = Vec::new();
    for (i, &p) in pts.iter().enumerate() {
        let (cx, cy) = key(p);
        for gy in cy.saturating_sub(1)..(cy + 2).min(ny) {
            for gx in cx.saturating_sub(1)..(cx + 2).min(nx) {
                for &j in &cells[gy * nx + gx] {
                    if (j as usize) > i {
                        let d = distance(p, pts[j as usize]);
                        if d < r {
                            out.push((d, i as u32, j));
                        }
                    }
                }
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    out
}

/// Shortest-first edges under per-node degree caps.
fn greedy(n: usize, cand: &[(f64, u32, u32)], caps: &[u32]) -> Vec<[usize; 2]> {
    let mut deg = vec![0u32; n];
    let mut edges = Vec::new();
    for &(_, i, j) in cand {
        let (i, j) = (i as usize, j as usize);
        if deg[i] < caps[i] && deg[j] < caps[j] {
            deg[i] += 1;
            deg[j] += 1;
            edges.push([i, j]);
        }
    }
    edges
}

/// Caps `floor(z) + 1` with probability `frac(z)`, from their own stream so that every
/// calibration pass draws the same uniforms.
fn caps(n: usize, z: f64, seed: u64) -> Vec<u32> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1);
    let (base, frac) = (z.floor(), z - z.floor());
    (0..n)
        .map(|_| base as u32 + u32::from(uniform(&mut rng) < frac))
        .collect()
}

impl Geometry {
    fn check(&self) -> Result<(), FiberError> {
        let pos = |name: &'static str, v: f64, min: f64| {
            if v.is_finite() && v >= min && v <= 2000.0 {
                Ok(())
            } else {
                Err(FiberError::OutOfRange {
                    name,
                    range: "[4, 2000] mean fiber lengths (finite)",
                    value: v,
                })
            }
        };
        match *self {
            Geometry::Rect { width, height } => {
                pos("width", width, 4.0)?;
                pos("height", height, 4.0)
            }
            Geometry::Annulus { inner, outer } => {
                if !(inner.is_finite() && inner > 0.0) {
                    return Err(FiberError::OutOfRange {
                        name: "inner",
                        range: "(0, outer - 4]",
                        value: inner,
                    });
                }
                pos("outer", outer, inner + 4.0)
            }
        }
    }

    /// The bounding box of the domain.
    fn bbox(&self) -> ([f64; 2], [f64; 2]) {
        match *self {
            Geometry::Rect { width, height } => ([0.0, 0.0], [width, height]),
            Geometry::Annulus { outer, .. } => ([-outer, -outer], [outer, outer]),
        }
    }

    /// Whether `p` lies in the domain.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        match *self {
            Geometry::Rect { width, height } => {
                p[0] >= 0.0 && p[0] <= width && p[1] >= 0.0 && p[1] <= height
            }
            Geometry::Annulus { inner, outer } => {
                let r = p[0].hypot(p[1]);
                r >= inner && r <= outer
            }
        }
    }

    /// Distance from `p` (inside) to the nearest boundary.
    pub fn depth(&self, p: [f64; 2]) -> f64 {
        match *self {
            Geometry::Rect { width, height } => p[0].min(width - p[0]).min(p[1]).min(height - p[1]),
            Geometry::Annulus { inner, outer } => {
                let r = p[0].hypot(p[1]);
                (r - inner).min(outer - r)
            }
        }
    }
}

/// Generate a network (docs/NETWORK.md §3).
///
/// Nodes are a Poisson-disk sample (Bridson) of a padded box; each node gets a degree cap
/// `floor(z')` or `floor(z') + 1` (mean `z'`); fibers are added shortest first between nodes
/// both below their cap; `z'` is calibrated (three passes) so that the mean degree of the nodes
/// inside the domain is `z`. The coordinates are then scaled so that the mean fiber length is 1,
/// the network is clipped to the domain (fibers whose midpoint is inside are kept, with their
/// end nodes), nodes of degree
/// below 3 are removed repeatedly, and the largest connected component is kept.
///
/// ```
/// use fibernet::network::{generate, GenerateOptions, Geometry};
/// let net = generate(&GenerateOptions::new(Geometry::Rect { width: 12.0, height: 12.0 }, 8.0, 1))?;
/// assert!(net.degrees().iter().all(|&d| d >= 3));
/// assert!((net.mean_rest_length() - 1.0).abs() < 0.05);
/// # Ok::<(), fibernet::FiberError>(())
/// ```
///
/// # Errors
/// [`FiberError::OutOfRange`] for `z` outside `[5, 20]`, a side below 4 or above 2000 mean
/// fiber lengths, a grip band outside `(0, 2]`; [`FiberError::NotSpanning`] if the result does
/// not join its two boundary groups.
pub fn generate(opts: &GenerateOptions) -> Result<Network, FiberError> {
    if !(opts.z.is_finite() && (5.0..=20.0).contains(&opts.z)) {
        return Err(FiberError::OutOfRange {
            name: "z",
            range: "[5, 20]",
            value: opts.z,
        });
    }
    if !(opts.grip_band > 0.0 && opts.grip_band <= 2.0) {
        return Err(FiberError::OutOfRange {
            name: "grip band",
            range: "(0, 2]",
            value: opts.grip_band,
        });
    }
    let geo = opts.geometry;
    geo.check()?;
    let (lo, hi) = geo.bbox();
    // Mean fiber length in units of the Poisson-disk distance: a first guess, then measured.
    let mut ell = 0.45 * opts.z.sqrt();
    for _attempt in 0..4 {
        let (a, b) = (
            (hi[0] - lo[0] + 2.0 * PAD) * ell,
            (hi[1] - lo[1] + 2.0 * PAD) * ell,
        );
        let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
        let pts = poisson_disk(a, b, &mut rng);
        let rho = pts.len() as f64 / (a * b);
        let cand = candidates(&pts, (3.0 * opts.z / (PI * rho)).sqrt());
        // Which nodes lie in the domain if the guess of ell is right (the calibration set).
        let to_final = |p: [f64; 2], ell: f64| [p[0] / ell - PAD + lo[0], p[1] / ell - PAD + lo[1]];
        let inside: Vec<bool> = pts
            .iter()
            .map(|&p| geo.contains(to_final(p, ell)))
            .collect();
        let mut zc = opts.z;
        let mut edges = Vec::new();
        for _pass in 0..4 {
            edges = greedy(pts.len(), &cand, &caps(pts.len(), zc, opts.seed));
            let mut deg = vec![0usize; pts.len()];
            for &[i, j] in &edges {
                deg[i] += 1;
                deg[j] += 1;
            }
            let (sum, cnt) = deg
                .iter()
                .zip(&inside)
                .filter(|(_, in_)| **in_)
                .fold((0usize, 0usize), |(s, c), (d, _)| (s + d, c + 1));
            let zm = sum as f64 / cnt.max(1) as f64;
            if (zm - opts.z).abs() < 2e-4 * opts.z {
                break;
            }
            zc += opts.z - zm;
        }
        let lens: Vec<f64> = edges
            .iter()
            .filter(|&&[i, j]| inside[i] && inside[j])
            .map(|&[i, j]| distance(pts[i], pts[j]))
            .collect();
        let measured = lens.iter().sum::<f64>() / lens.len().max(1) as f64;
        if (measured / ell - 1.0).abs() > 0.02 {
            ell = measured;
            continue;
        }
        let final_pts: Vec<[f64; 2]> = pts.iter().map(|&p| to_final(p, measured)).collect();
        return clip(&final_pts, &edges, opts, measured);
    }
    Err(FiberError::NoConvergence {
        solver: "network generation",
        reason: "the mean fiber length did not settle".to_string(),
    })
}

fn clip(
    pts: &[[f64; 2]],
    edges: &[[usize; 2]],
    opts: &GenerateOptions,
    scale: f64,
) -> Result<Network, FiberError> {
    let geo = opts.geometry;
    let n = pts.len();
    // A fiber is kept when its midpoint lies in the domain: that test does not depend on the
    // fiber's direction, so the kept fibers are isotropic up to the boundary (keeping fibers
    // with both ends inside would favour fibers parallel to the edge near it). Their end
    // nodes are kept, some up to half a fiber length outside.
    let mut keep: Vec<bool> = edges
        .iter()
        .map(|&[i, j]| geo.contains([0.5 * (pts[i][0] + pts[j][0]), 0.5 * (pts[i][1] + pts[j][1])]))
        .collect();
    let mut alive = vec![false; n];
    for (e, &[i, j]) in edges.iter().enumerate() {
        if keep[e] {
            alive[i] = true;
            alive[j] = true;
        }
    }
    // Remove nodes of degree < 3 until none is left (each removal can lower a neighbour).
    loop {
        let mut deg = vec![0usize; n];
        for (e, &[i, j]) in edges.iter().enumerate() {
            if keep[e] {
                deg[i] += 1;
                deg[j] += 1;
            }
        }
        let mut changed = false;
        for i in 0..n {
            if alive[i] && deg[i] < 3 {
                alive[i] = false;
                changed = true;
            }
        }
        if !changed {
            break;
        }
        for (e, &[i, j]) in edges.iter().enumerate() {
            keep[e] = keep[e] && alive[i] && alive[j];
        }
    }
    let mut index = vec![usize::MAX; n];
    let mut nodes = Vec::new();
    for i in 0..n {
        if alive[i] {
            index[i] = nodes.len();
            nodes.push(pts[i]);
        }
    }
    let fibers: Vec<[usize; 2]> = edges
        .iter()
        .zip(&keep)
        .filter(|(_, k)| **k)
        .map(|(&[i, j], _)| [index[i], index[j]])
        .collect();
    let net = Network::new(nodes, fibers, None, BTreeMap::new())?;
    // The largest connected component.
    let (label, count) = net.components();
    let mut size = vec![0usize; count];
    for &l in &label {
        size[l] += 1;
    }
    let big = (0..count)
        .max_by_key(|&c| (size[c], usize::MAX - c))
        .unwrap_or(0);
    // Its nodes numbered along a Z-order curve and its fibers sorted by node, so that the
    // solver's assembly touches nearby memory (docs/NETWORK.md §4).
    let (lo, _) = net.bounding_box();
    let mut kept: Vec<usize> = (0..net.nodes().len())
        .filter(|&i| label[i] == big)
        .collect();
    kept.sort_by_cached_key(|&i| {
        let p = net.nodes()[i];
        (super::system::morton(p[0] - lo[0], p[1] - lo[1]), i)
    });
    let mut index = vec![usize::MAX; net.nodes().len()];
    let mut nodes = Vec::with_capacity(kept.len());
    for &i in &kept {
        index[i] = nodes.len();
        nodes.push(net.nodes()[i]);
    }
    let mut fibers: Vec<[usize; 2]> = net
        .fibers()
        .iter()
        .filter(|&&[i, _]| label[i] == big)
        .map(|&[i, j]| [index[i].min(index[j]), index[i].max(index[j])])
        .collect();
    fibers.sort_unstable();
    let band = opts.grip_band;
    let mut groups = BTreeMap::new();
    let (a, b) = match geo {
        Geometry::Rect { height, .. } => {
            groups.insert(
                "bottom".to_string(),
                (0..nodes.len()).filter(|&i| nodes[i][1] < band).collect(),
            );
            groups.insert(
                "top".to_string(),
                (0..nodes.len())
                    .filter(|&i| nodes[i][1] > height - band)
                    .collect(),
            );
            ("bottom", "top")
        }
        Geometry::Annulus { inner, outer } => {
            let r = |i: usize| nodes[i][0].hypot(nodes[i][1]);
            groups.insert(
                "inner".to_string(),
                (0..nodes.len()).filter(|&i| r(i) < inner + band).collect(),
            );
            groups.insert(
                "outer".to_string(),
                (0..nodes.len()).filter(|&i| r(i) > outer - band).collect(),
            );
            ("inner", "outer")
        }
    };
    let mut meta = serde_json::Map::new();
    meta.insert(
        "generator".into(),
        // /2: as /1 (same nodes and fibers), numbered along a Z-order curve.
        "fibernet poisson-disk shortest-first/2".into(),
    );
    meta.insert("seed".into(), opts.seed.into());
    meta.insert("z_target".into(), opts.z.into());
    meta.insert("grip_band".into(), band.into());
    meta.insert("disk_distance".into(), (1.0 / scale).into());
    if let Ok(serde_json::Value::Object(g)) = serde_json::to_value(geo) {
        meta.extend(g);
    }
    let net = Network::new(nodes, fibers, None, groups)?.with_meta(meta);
    net.check_spans(a, b)?;
    Ok(net)
}

/// Summary statistics of a network (docs/NETWORK.md §3; the `network generate` keys).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NetworkStats {
    /// Number of nodes.
    pub nodes: usize,
    /// Number of fibers.
    pub fibers: usize,
    /// Mean degree `2 N_fibers / N_nodes`.
    pub z_mean: f64,
    /// Mean degree of the bulk nodes (farther than [`BULK_MARGIN`] from the boundary).
    pub z_bulk: f64,
    /// Mean rest length.
    pub length_mean: f64,
    /// `|<exp(2 i theta)>|` over all fibers (0 for isotropy).
    pub s0: f64,
    /// `|<cos 4 theta>|` over all fibers (0 for isotropy).
    pub cos4: f64,
    /// Smallest degree.
    pub min_degree: usize,
}

/// Orientation moments `(|<exp(2 i theta)>|, |<cos 4 theta>|)` of the reference fibers `which`.
pub fn orientation_moments(net: &Network, which: impl Iterator<Item = usize>) -> (f64, f64, usize) {
    let (mut c2, mut s2, mut c4, mut n) = (0.0, 0.0, 0.0, 0usize);
    for f in which {
        let [i, j] = net.fibers()[f];
        let (p, q) = (net.nodes()[i], net.nodes()[j]);
        let t = (q[1] - p[1]).atan2(q[0] - p[0]);
        c2 += (2.0 * t).cos();
        s2 += (2.0 * t).sin();
        c4 += (4.0 * t).cos();
        n += 1;
    }
    let m = n.max(1) as f64;
    ((c2 / m).hypot(s2 / m), (c4 / m).abs(), n)
}

/// The statistics of `net`, the bulk taken as the nodes farther than [`BULK_MARGIN`] from the
/// boundary of `geometry`.
pub fn network_stats(net: &Network, geometry: &Geometry) -> NetworkStats {
    let deg = net.degrees();
    let bulk: Vec<usize> = (0..net.nodes().len())
        .filter(|&i| geometry.depth(net.nodes()[i]) > BULK_MARGIN)
        .collect();
    let z_bulk = bulk.iter().map(|&i| deg[i]).sum::<usize>() as f64 / bulk.len().max(1) as f64;
    let (s0, cos4, _) = orientation_moments(net, 0..net.fibers().len());
    NetworkStats {
        nodes: net.nodes().len(),
        fibers: net.fibers().len(),
        z_mean: 2.0 * net.fibers().len() as f64 / net.nodes().len().max(1) as f64,
        z_bulk,
        length_mean: net.mean_rest_length(),
        s0,
        cos4,
        min_degree: deg.iter().copied().min().unwrap_or(0),
    }
}
