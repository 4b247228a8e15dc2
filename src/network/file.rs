//! The `fibernet-network/1` JSON file (docs/NETWORK.md §2): reading with one typed, one-line
//! error for every malformed file, and writing (one node or fiber per line, numbers at full
//! precision).

use super::graph::Network;
use crate::error::FiberError;
use serde_json::Value;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// The value of the `format` key.
pub const FORMAT: &str = "fibernet-network/1";

fn bad(reason: impl Into<String>) -> FiberError {
    FiberError::NetworkFormat {
        reason: reason.into(),
    }
}

/// Parse a network from the text of a `fibernet-network/1` document.
///
/// `NaN` and `Infinity` (which JSON does not have, but Python's `json` writes) and `null`
/// coordinates are read as non-finite coordinates and refused as such.
///
/// ```
/// use fibernet::network::{network_from_json, FiberError};
/// let net = network_from_json(r#"{"format": "fibernet-network/1", "nodes": [[0, 0], [1, 0]],
///     "fibers": [[0, 1]], "groups": {"bottom": [0], "top": [1]}}"#)?;
/// assert_eq!(net.nodes().len(), 2);
/// let err = network_from_json(r#"{"format": "fibernet-network/1", "nodes": [[0, 0], [1, 0]],
///     "fibers": [[0, 2]], "groups": {}}"#).unwrap_err();
/// assert!(matches!(err, FiberError::FiberNodeIndex { fiber: 0, node: 2, nodes: 2 }));
/// # Ok::<(), FiberError>(())
/// ```
///
/// # Errors
/// [`FiberError::NetworkFormat`] for text that is not JSON, a wrong or missing `format`, a
/// missing key or one of the wrong shape; the errors of [`Network::new`] for bad contents
/// (negative indices are [`FiberError::FiberNodeIndex`]).
pub fn network_from_json(text: &str) -> Result<Network, FiberError> {
    let doc: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => {
            // Python's json module writes NaN, Infinity, -Infinity; read them as null, which
            // the node check then refuses as a non-finite coordinate.
            let patched = text
                .replace("-Infinity", "null")
                .replace("Infinity", "null")
                .replace("NaN", "null");
            serde_json::from_str(&patched).map_err(|_| bad(format!("not JSON: {e}")))?
        }
    };
    let obj = doc
        .as_object()
        .ok_or_else(|| bad("the document is not a JSON object"))?;
    match obj.get("format") {
        Some(Value::String(f)) if f == FORMAT => {}
        Some(other) => {
            return Err(bad(format!("\"format\" must be \"{FORMAT}\", got {other}")));
        }
        None => return Err(bad(format!("\"format\" is missing (\"{FORMAT}\")"))),
    }
    let nodes_v = obj
        .get("nodes")
        .and_then(Value::as_array)
        .ok_or_else(|| bad("\"nodes\" is missing or not an array"))?;
    let mut nodes = Vec::with_capacity(nodes_v.len());
    for (i, p) in nodes_v.iter().enumerate() {
        let pair = p
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| bad(format!("nodes[{i}] is not a pair [x, y]")))?;
        let mut xy = [0.0; 2];
        for (c, v) in pair.iter().enumerate() {
            xy[c] = match v {
                Value::Number(n) => n.as_f64().unwrap_or(f64::NAN),
                Value::Null => f64::NAN,
                _ => return Err(bad(format!("nodes[{i}][{c}] is not a number"))),
            };
        }
        nodes.push(xy);
    }
    let fibers_v = obj
        .get("fibers")
        .and_then(Value::as_array)
        .ok_or_else(|| bad("\"fibers\" is missing or not an array"))?;
    let mut fibers = Vec::with_capacity(fibers_v.len());
    for (f, p) in fibers_v.iter().enumerate() {
        let pair = p
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| bad(format!("fibers[{f}] is not a pair [i, j]")))?;
        let mut ij = [0usize; 2];
        for (c, v) in pair.iter().enumerate() {
            let idx = v
                .as_i64()
                .ok_or_else(|| bad(format!("fibers[{f}][{c}] is not an integer")))?;
            if idx < 0 {
                return Err(FiberError::FiberNodeIndex {
                    fiber: f,
                    node: idx,
                    nodes: nodes.len(),
                });
            }
            ij[c] = idx as usize;
        }
        fibers.push(ij);
    }
    let rest = match obj.get("rest_lengths") {
        None | Some(Value::Null) => None,
        Some(Value::Array(a)) => Some(
            a.iter()
                .enumerate()
                .map(|(f, v)| match v {
                    Value::Number(n) => Ok(n.as_f64().unwrap_or(f64::NAN)),
                    Value::Null => Ok(f64::NAN),
                    _ => Err(bad(format!("rest_lengths[{f}] is not a number"))),
                })
                .collect::<Result<Vec<_>, _>>()?,
        ),
        Some(_) => return Err(bad("\"rest_lengths\" is not an array")),
    };
    let groups_v = obj
        .get("groups")
        .and_then(Value::as_object)
        .ok_or_else(|| bad("\"groups\" is missing or not an object"))?;
    let mut groups = BTreeMap::new();
    for (name, members) in groups_v {
        let arr = members
            .as_array()
            .ok_or_else(|| bad(format!("groups.{name} is not an array")))?;
        let mut g = Vec::with_capacity(arr.len());
        for v in arr {
            match v.as_i64() {
                Some(i) if i >= 0 => g.push(i as usize),
                _ => {
                    return Err(FiberError::NetworkGroup {
                        group: name.clone(),
                        what: format!("holds {v}, not a node index"),
                    });
                }
            }
        }
        groups.insert(name.clone(), g);
    }
    let meta = match obj.get("meta") {
        None | Some(Value::Null) => serde_json::Map::new(),
        Some(Value::Object(m)) => m.clone(),
        Some(_) => return Err(bad("\"meta\" is not an object")),
    };
    Ok(Network::new(nodes, fibers, rest, groups)?.with_meta(meta))
}

/// Read a network file.
///
/// # Errors
/// [`FiberError::NetworkFormat`] if the file cannot be read; as [`network_from_json`].
pub fn read_network(path: &std::path::Path) -> Result<Network, FiberError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| bad(format!("cannot read {}: {e}", path.display())))?;
    network_from_json(&text)
}

fn num(x: f64) -> String {
    // Shortest round-trip representation; integers keep a ".0" so they read back as floats.
    serde_json::to_string(&x).unwrap_or_else(|_| "null".to_string())
}

/// The `fibernet-network/1` document of `net`: one node, fiber or rest length per line, numbers
/// at full precision (shortest round trip), rest lengths omitted when they are the reference
/// distances, groups in name order.
pub fn network_to_json(net: &Network) -> String {
    let mut s = String::with_capacity(64 * (net.nodes().len() + net.fibers().len()));
    let _ = write!(s, "{{\"format\": \"{FORMAT}\",\n\"nodes\": [");
    for (i, p) in net.nodes().iter().enumerate() {
        let sep = if i == 0 { "\n" } else { ",\n" };
        let _ = write!(s, "{sep}[{}, {}]", num(p[0]), num(p[1]));
    }
    s.push_str("\n],\n\"fibers\": [");
    for (f, &[i, j]) in net.fibers().iter().enumerate() {
        let sep = if f == 0 { "\n" } else { ",\n" };
        let _ = write!(s, "{sep}[{i}, {j}]");
    }
    s.push_str("\n],\n");
    if !net.rest_lengths_are_distances() {
        s.push_str("\"rest_lengths\": [");
        for (f, &l) in net.rest_lengths().iter().enumerate() {
            let sep = if f == 0 { "\n" } else { ",\n" };
            let _ = write!(s, "{sep}{}", num(l));
        }
        s.push_str("\n],\n");
    }
    s.push_str("\"groups\": {");
    for (g, (name, members)) in net.groups().iter().enumerate() {
        let sep = if g == 0 { "\n" } else { ",\n" };
        let list: Vec<String> = members.iter().map(|m| m.to_string()).collect();
        let _ = write!(
            s,
            "{sep}{}: [{}]",
            serde_json::to_string(name).unwrap_or_default(),
            list.join(", ")
        );
    }
    s.push_str("\n}");
    if !net.meta().is_empty() {
        let meta = serde_json::to_string(net.meta()).unwrap_or_else(|_| "{}".to_string());
        let _ = write!(s, ",\n\"meta\": {meta}");
    }
    s.push_str("\n}\n");
    s
}

/// Write `net` to `path` as [`network_to_json`].
///
/// # Errors
/// [`FiberError::NetworkFormat`] if the file cannot be written.
pub fn write_network(net: &Network, path: &std::path::Path) -> Result<(), FiberError> {
    std::fs::write(path, network_to_json(net))
        .map_err(|e| bad(format!("cannot write {}: {e}", path.display())))
}
