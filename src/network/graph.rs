//! The discrete network (docs/NETWORK.md §1): reference node positions, fibers
//! (node pairs) with rest lengths, and named node groups (the grips of uniaxial stretch, the
//! boundaries of the cell), checked once when built.

use crate::error::FiberError;
use std::collections::{BTreeMap, HashMap};

/// A planar fiber network: nodes `X_i` (reference positions in units of the mean fiber length),
/// fibers `f = (i, j)` with rest lengths `L0_f`, and named groups of nodes.
///
/// Every network is valid by construction ([`Network::new`] checks it): finite coordinates,
/// fiber indices in range, no fiber of zero (rest) length, no two fibers on the same node pair,
/// group indices in range.
///
/// ```
/// use fibernet::network::Network;
/// use std::collections::BTreeMap;
/// let net = Network::new(vec![[0.0, 0.0], [1.0, 0.0], [0.5, 0.8]], vec![[0, 1], [1, 2], [2, 0]],
///                        None, BTreeMap::new())?;
/// assert_eq!(net.fibers().len(), 3);
/// approx::assert_relative_eq!(net.rest_lengths()[0], 1.0);
/// assert!(Network::new(vec![[0.0, 0.0], [1.0, 0.0]], vec![[0, 1], [1, 0]], None, BTreeMap::new()).is_err());
/// # Ok::<(), fibernet::FiberError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    nodes: Vec<[f64; 2]>,
    fibers: Vec<[usize; 2]>,
    rest_lengths: Vec<f64>,
    groups: BTreeMap<String, Vec<usize>>,
    meta: serde_json::Map<String, serde_json::Value>,
}

impl Network {
    /// A network of `nodes`, `fibers` (0-based node pairs), rest lengths (`None`: the reference
    /// distances) and `groups`.
    ///
    /// # Errors
    /// [`FiberError::NonFiniteNode`], [`FiberError::FiberNodeIndex`],
    /// [`FiberError::ZeroLengthFiber`] (a fiber on one node, two nodes at one place, or a rest
    /// length that is not finite and positive), [`FiberError::DuplicateFiber`],
    /// [`FiberError::NetworkGroup`] (a group index out of range),
    /// [`FiberError::NetworkFormat`] (as many rest lengths as fibers are needed).
    pub fn new(
        nodes: Vec<[f64; 2]>,
        fibers: Vec<[usize; 2]>,
        rest_lengths: Option<Vec<f64>>,
        groups: BTreeMap<String, Vec<usize>>,
    ) -> Result<Self, FiberError> {
        for (i, p) in nodes.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(FiberError::NonFiniteNode { node: i });
            }
        }
        let n = nodes.len();
        let mut seen: HashMap<(usize, usize), usize> = HashMap::with_capacity(fibers.len());
        for (f, &[i, j]) in fibers.iter().enumerate() {
            for node in [i, j] {
                if node >= n {
                    return Err(FiberError::FiberNodeIndex {
                        fiber: f,
                        node: node as i64,
                        nodes: n,
                    });
                }
            }
            let d = distance(nodes[i], nodes[j]);
            if i == j || d == 0.0 {
                return Err(FiberError::ZeroLengthFiber {
                    fiber: f,
                    length: d,
                });
            }
            if let Some(&first) = seen.get(&(i.min(j), i.max(j))) {
                return Err(FiberError::DuplicateFiber { fiber: f, first });
            }
            seen.insert((i.min(j), i.max(j)), f);
        }
        let rest_lengths = match rest_lengths {
            Some(r) => {
                if r.len() != fibers.len() {
                    return Err(FiberError::NetworkFormat {
                        reason: format!(
                            "\"rest_lengths\" has {} entries for {} fibers",
                            r.len(),
                            fibers.len()
                        ),
                    });
                }
                if let Some(f) = r.iter().position(|&l| !(l.is_finite() && l > 0.0)) {
                    return Err(FiberError::ZeroLengthFiber {
                        fiber: f,
                        length: r[f],
                    });
                }
                r
            }
            None => fibers
                .iter()
                .map(|&[i, j]| distance(nodes[i], nodes[j]))
                .collect(),
        };
        for (name, members) in &groups {
            if let Some(&bad) = members.iter().find(|&&m| m >= n) {
                return Err(FiberError::NetworkGroup {
                    group: name.clone(),
                    what: format!("names node {bad}, but there are {n} nodes (0-based)"),
                });
            }
        }
        Ok(Self {
            nodes,
            fibers,
            rest_lengths,
            groups,
            meta: serde_json::Map::new(),
        })
    }

    /// The same network with `meta` (free-form provenance: generator, seed, target `z`, ...).
    #[must_use]
    pub fn with_meta(self, meta: serde_json::Map<String, serde_json::Value>) -> Self {
        Self { meta, ..self }
    }

    /// Reference node positions.
    pub fn nodes(&self) -> &[[f64; 2]] {
        &self.nodes
    }

    /// Fibers as 0-based node pairs.
    pub fn fibers(&self) -> &[[usize; 2]] {
        &self.fibers
    }

    /// Rest length of every fiber.
    pub fn rest_lengths(&self) -> &[f64] {
        &self.rest_lengths
    }

    /// The named node groups.
    pub fn groups(&self) -> &BTreeMap<String, Vec<usize>> {
        &self.groups
    }

    /// The nodes of group `name`.
    ///
    /// # Errors
    /// [`FiberError::NetworkGroup`] if the group is missing or empty.
    pub fn group(&self, name: &str) -> Result<&[usize], FiberError> {
        match self.groups.get(name) {
            Some(g) if !g.is_empty() => Ok(g),
            Some(_) => Err(FiberError::NetworkGroup {
                group: name.to_string(),
                what: "is empty".to_string(),
            }),
            None => Err(FiberError::NetworkGroup {
                group: name.to_string(),
                what: "is missing".to_string(),
            }),
        }
    }

    /// Free-form provenance.
    pub fn meta(&self) -> &serde_json::Map<String, serde_json::Value> {
        &self.meta
    }

    /// Whether every rest length is the reference distance of its nodes (bit for bit).
    pub fn rest_lengths_are_distances(&self) -> bool {
        self.fibers
            .iter()
            .zip(&self.rest_lengths)
            .all(|(&[i, j], &l)| distance(self.nodes[i], self.nodes[j]) == l)
    }

    /// Number of fibers at each node.
    pub fn degrees(&self) -> Vec<usize> {
        let mut deg = vec![0; self.nodes.len()];
        for &[i, j] in &self.fibers {
            deg[i] += 1;
            deg[j] += 1;
        }
        deg
    }

    /// Connected-component label of every node (labels `0..count`), and the count.
    pub fn components(&self) -> (Vec<usize>, usize) {
        let n = self.nodes.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(p: &mut [usize], mut a: usize) -> usize {
            while p[a] != a {
                p[a] = p[p[a]];
                a = p[a];
            }
            a
        }
        for &[i, j] in &self.fibers {
            let (a, b) = (find(&mut parent, i), find(&mut parent, j));
            if a != b {
                parent[a.max(b)] = a.min(b);
            }
        }
        let mut label = vec![usize::MAX; n];
        let mut count = 0;
        let mut out = vec![0; n];
        for (i, o) in out.iter_mut().enumerate() {
            let r = find(&mut parent, i);
            if label[r] == usize::MAX {
                label[r] = count;
                count += 1;
            }
            *o = label[r];
        }
        (out, count)
    }

    /// Check that one connected component holds nodes of both groups `from` and `to` (the grips
    /// of uniaxial stretch, the boundaries of the cell).
    ///
    /// # Errors
    /// [`FiberError::NetworkGroup`] for a missing or empty group, [`FiberError::NotSpanning`]
    /// when no component joins them.
    pub fn check_spans(&self, from: &str, to: &str) -> Result<(), FiberError> {
        let (a, b) = (self.group(from)?, self.group(to)?);
        let (label, count) = self.components();
        let mut in_a = vec![false; count];
        for &i in a {
            in_a[label[i]] = true;
        }
        if b.iter().any(|&j| in_a[label[j]]) {
            Ok(())
        } else {
            Err(FiberError::NotSpanning {
                from: from.to_string(),
                to: to.to_string(),
            })
        }
    }

    /// Mean rest length.
    pub fn mean_rest_length(&self) -> f64 {
        self.rest_lengths.iter().sum::<f64>() / self.rest_lengths.len().max(1) as f64
    }

    /// The reference bounding box `([x_min, y_min], [x_max, y_max])`.
    pub fn bounding_box(&self) -> ([f64; 2], [f64; 2]) {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in &self.nodes {
            for c in 0..2 {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
        (lo, hi)
    }

    /// The network mapped by `x -> A x + b` (rest lengths scaled with the fibers, as a
    /// reference configuration of its own); groups and meta kept.
    ///
    /// # Errors
    /// As [`Network::new`] (a singular `A` collapses fibers).
    pub fn mapped(&self, a: [[f64; 2]; 2], b: [f64; 2]) -> Result<Self, FiberError> {
        let nodes = self
            .nodes
            .iter()
            .map(|p| {
                [
                    a[0][0] * p[0] + a[0][1] * p[1] + b[0],
                    a[1][0] * p[0] + a[1][1] * p[1] + b[1],
                ]
            })
            .collect();
        let net = Network::new(nodes, self.fibers.clone(), None, self.groups.clone())?;
        Ok(net.with_meta(self.meta.clone()))
    }
}

/// Euclidean distance of two points.
pub(crate) fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}
