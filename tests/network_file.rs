//! The `fibernet-network/1` file (issue 10, "Networks"): round trip, and one typed error for
//! every malformed file the issue lists.

use fibernet::FiberError;
use fibernet::network::{
    GenerateOptions, Geometry, Network, generate, network_from_json, network_to_json,
};

fn doc(nodes: &str, fibers: &str, extra: &str) -> String {
    format!(
        r#"{{"format": "fibernet-network/1", "nodes": {nodes}, "fibers": {fibers}, "groups": {{"bottom": [0], "top": [2]}}{extra}}}"#
    )
}

const NODES: &str = "[[0, 0], [1, 0], [0.5, 1]]";

#[test]
fn round_trip_is_exact() {
    let net = generate(&GenerateOptions::new(
        Geometry::Rect {
            width: 8.0,
            height: 8.0,
        },
        8.0,
        5,
    ))
    .unwrap();
    let text = network_to_json(&net);
    let back = network_from_json(&text).unwrap();
    assert!(back == net, "the round trip changed the network");
    assert_eq!(network_to_json(&back), text);
    // Explicit rest lengths survive too.
    let rest: Vec<f64> = net.rest_lengths().iter().map(|l| l * 1.01).collect();
    let pre = Network::new(
        net.nodes().to_vec(),
        net.fibers().to_vec(),
        Some(rest),
        net.groups().clone(),
    )
    .unwrap();
    let text = network_to_json(&pre);
    assert!(text.contains("\"rest_lengths\""));
    assert!(network_from_json(&text).unwrap() == pre);
}

#[test]
fn malformed_files_get_their_own_error() {
    let ok = doc(NODES, "[[0, 1], [1, 2], [2, 0]]", "");
    assert!(network_from_json(&ok).is_ok());
    // Not JSON, wrong format, missing keys.
    assert!(matches!(
        network_from_json("{nodes: 1"),
        Err(FiberError::NetworkFormat { .. })
    ));
    assert!(matches!(
        network_from_json(&ok.replace("fibernet-network/1", "fibernet-network/2")),
        Err(FiberError::NetworkFormat { .. })
    ));
    assert!(matches!(
        network_from_json(r#"{"format": "fibernet-network/1", "nodes": [[0, 0]], "groups": {}}"#),
        Err(FiberError::NetworkFormat { .. })
    ));
    assert!(matches!(
        network_from_json(&doc("[[0, 0], [1]]", "[]", "")),
        Err(FiberError::NetworkFormat { .. })
    ));
    // Bad indices (too large, negative).
    assert!(matches!(
        network_from_json(&doc(NODES, "[[0, 1], [1, 3]]", "")),
        Err(FiberError::FiberNodeIndex {
            fiber: 1,
            node: 3,
            nodes: 3
        })
    ));
    assert!(matches!(
        network_from_json(&doc(NODES, "[[0, -1]]", "")),
        Err(FiberError::FiberNodeIndex {
            fiber: 0,
            node: -1,
            ..
        })
    ));
    // Zero-length fibers: a node to itself, two nodes at one place, a zero rest length.
    assert!(matches!(
        network_from_json(&doc(NODES, "[[0, 1], [2, 2]]", "")),
        Err(FiberError::ZeroLengthFiber { fiber: 1, .. })
    ));
    assert!(matches!(
        network_from_json(&doc("[[0, 0], [1, 0], [1, 0]]", "[[0, 1], [1, 2]]", "")),
        Err(FiberError::ZeroLengthFiber { fiber: 1, .. })
    ));
    assert!(matches!(
        network_from_json(&doc(
            NODES,
            "[[0, 1], [1, 2]]",
            r#", "rest_lengths": [1, 0]"#
        )),
        Err(FiberError::ZeroLengthFiber { fiber: 1, .. })
    ));
    assert!(matches!(
        network_from_json(&doc(NODES, "[[0, 1], [1, 2]]", r#", "rest_lengths": [1]"#)),
        Err(FiberError::NetworkFormat { .. })
    ));
    // Duplicate fibers (either order).
    assert!(matches!(
        network_from_json(&doc(NODES, "[[0, 1], [1, 2], [1, 0]]", "")),
        Err(FiberError::DuplicateFiber { fiber: 2, first: 0 })
    ));
    // Non-finite coordinates: NaN / Infinity as Python writes them, and null.
    for bad in [
        "[[0, 0], [NaN, 0], [0.5, 1]]",
        "[[0, 0], [1, 0], [0.5, -Infinity]]",
        "[[0, 0], [1, null], [0.5, 1]]",
    ] {
        let err = network_from_json(&doc(bad, "[[0, 2]]", "")).unwrap_err();
        assert!(
            matches!(err, FiberError::NonFiniteNode { .. }),
            "{bad}: {err}"
        );
    }
    // Groups: an index out of range; a missing or empty group where a problem needs it.
    assert!(matches!(
        network_from_json(&ok.replace(r#""top": [2]"#, r#""top": [7]"#)),
        Err(FiberError::NetworkGroup { .. })
    ));
    let no_top = network_from_json(&ok.replace(r#", "top": [2]"#, "")).unwrap();
    assert!(matches!(
        no_top.check_spans("bottom", "top"),
        Err(FiberError::NetworkGroup { ref group, .. }) if group == "top"
    ));
    // A network whose grips are in different components.
    let split = network_from_json(
        r#"{"format": "fibernet-network/1", "nodes": [[0, 0], [1, 0], [0, 5], [1, 5]],
        "fibers": [[0, 1], [2, 3]], "groups": {"bottom": [0, 1], "top": [2, 3]}}"#,
    )
    .unwrap();
    assert!(matches!(
        split.check_spans("bottom", "top"),
        Err(FiberError::NotSpanning { .. })
    ));
    // Every message is one line.
    for e in [
        network_from_json("{nodes: 1").unwrap_err(),
        split.check_spans("bottom", "top").unwrap_err(),
    ] {
        assert!(!e.to_string().contains('\n'));
    }
}
