//! VTK and SVG export of a network (issue 10/11, "Output a user can take elsewhere"): the VTK
//! file read back with an independent parser gives the positions, the fibers and the per-fiber
//! strain and tension exactly; the SVG draws every fiber once.

use fibernet::network::{
    GenerateOptions, Geometry, NetworkUniaxialOptions, fiber_states, generate, network_uniaxial,
    to_svg, to_vtk,
};
use fibernet::problems::uniaxial::Stretch;
use fibernet::{FiberError, FiberLaw, PaperLaw};

/// The sections of a legacy VTK ASCII file: keyword line -> following numeric tokens.
fn sections(text: &str) -> Vec<(String, Vec<String>)> {
    let mut out: Vec<(String, Vec<String>)> = Vec::new();
    for line in text.lines().skip(3) {
        let first = line.split_whitespace().next().unwrap_or("");
        if first
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic())
        {
            out.push((line.to_string(), Vec::new()));
        } else if let Some(last) = out.last_mut() {
            last.1.extend(line.split_whitespace().map(str::to_string));
        }
    }
    out
}

#[test]
fn vtk_round_trips_positions_fibers_strain_and_tension() {
    let net = generate(&GenerateOptions::new(
        Geometry::Rect {
            width: 8.0,
            height: 8.0,
        },
        8.0,
        4,
    ))
    .unwrap();
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let mut opts = NetworkUniaxialOptions::new(Stretch::Reduced(0.5), 2);
    opts.positions = true;
    let sweep = network_uniaxial(&net, &law, &opts, |_, _| {}).unwrap();
    let x = sweep.steps[1].positions.clone().unwrap();
    let text = to_vtk(&net, &law, &x, "title\nwith a newline").unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("# vtk DataFile Version 3.0"));
    assert_eq!(lines.next(), Some("titlewith a newline"));
    assert_eq!(lines.next(), Some("ASCII"));
    let secs = sections(&text);
    let find = |key: &str| {
        secs.iter()
            .find(|(h, _)| h.starts_with(key))
            .unwrap_or_else(|| panic!("no {key}"))
    };
    let (n, nf) = (net.nodes().len(), net.fibers().len());
    assert_eq!(find("POINTS").0, format!("POINTS {n} double"));
    let pts: Vec<f64> = find("POINTS")
        .1
        .iter()
        .map(|t| t.parse().unwrap())
        .collect();
    for (k, p) in x.iter().enumerate() {
        assert_eq!(
            [pts[3 * k], pts[3 * k + 1], pts[3 * k + 2]],
            [p[0], p[1], 0.0]
        );
    }
    assert_eq!(find("LINES").0, format!("LINES {nf} {}", 3 * nf));
    let cells: Vec<usize> = find("LINES").1.iter().map(|t| t.parse().unwrap()).collect();
    for (f, fib) in net.fibers().iter().enumerate() {
        assert_eq!(&cells[3 * f..3 * f + 3], &[2, fib[0], fib[1]]);
    }
    let st = fiber_states(&net, &law, &x).unwrap();
    let scalars = |name: &str| -> Vec<f64> {
        let i = secs
            .iter()
            .position(|(h, _)| h.starts_with(&format!("SCALARS {name} ")))
            .unwrap();
        // The LOOKUP_TABLE line follows; its values are the numbers after it.
        secs[i + 1].1.iter().map(|t| t.parse().unwrap()).collect()
    };
    assert_eq!(scalars("strain"), st.strain);
    assert_eq!(scalars("tension"), st.tension);
    let buckled: Vec<bool> = scalars("buckled").iter().map(|&b| b == 1.0).collect();
    assert_eq!(buckled, st.buckled);
    // The states themselves: the strain from the positions, the tension from the law.
    for (f, &[i, j]) in net.fibers().iter().enumerate() {
        let l = (x[j][0] - x[i][0]).hypot(x[j][1] - x[i][1]);
        let e = l / net.rest_lengths()[f] - 1.0;
        assert!((st.strain[f] - e).abs() <= 1e-15);
        assert_eq!(st.tension[f], law.tension(st.strain[f]));
        assert_eq!(st.buckled[f], st.strain[f] < 0.0);
    }
    assert!(st.buckled.iter().any(|&b| b) && st.buckled.iter().any(|&b| !b));
    let disp: Vec<f64> = find("VECTORS displacement")
        .1
        .iter()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(disp.len(), 3 * n);
    assert_eq!(disp[0], x[0][0] - net.nodes()[0][0]);
}

#[test]
fn svg_draws_every_fiber_and_the_reference_state_is_unstrained() {
    let net = generate(&GenerateOptions::new(
        Geometry::Rect {
            width: 6.0,
            height: 6.0,
        },
        8.0,
        2,
    ))
    .unwrap();
    let law = PaperLaw::new(0.5, 0.3).unwrap();
    let svg = to_svg(&net, &law, net.nodes(), "a < b & c").unwrap();
    assert!(svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<line ").count(), net.fibers().len());
    // Rounding-level strains of the reference are zero: every fiber grey, none buckled.
    assert_eq!(svg.matches("rgb(150,150,150)").count(), net.fibers().len());
    assert!(svg.contains("a &lt; b &amp; c"));
    let st = fiber_states(&net, &law, net.nodes()).unwrap();
    assert!(st.strain.iter().all(|&e| e == 0.0) && st.buckled.iter().all(|&b| !b));
}

#[test]
fn wrong_positions_are_refused() {
    let net = generate(&GenerateOptions::new(
        Geometry::Rect {
            width: 5.0,
            height: 5.0,
        },
        8.0,
        1,
    ))
    .unwrap();
    let law = PaperLaw::new(0.5, 0.3).unwrap();
    let short = &net.nodes()[1..];
    assert!(matches!(
        to_vtk(&net, &law, short, "").unwrap_err(),
        FiberError::OutOfRange { .. }
    ));
    let mut far = net.nodes().to_vec();
    far[0] = [1e3, 1e3];
    assert!(matches!(
        to_svg(&net, &law, &far, "").unwrap_err(),
        FiberError::BeyondLock { .. }
    ));
    far[0] = [f64::NAN, 0.0];
    assert!(matches!(
        fiber_states(&net, &law, &far).unwrap_err(),
        FiberError::NotANumber { .. }
    ));
}
