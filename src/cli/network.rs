//! `fibernet network generate | uniaxial` (INTERFACE.md, "fibernet network"): thin parsing and
//! formatting around `fibernet::network`.

use super::output::{self, Format};
use super::{LawArgs, UserError, parse_positive, parse_unit_open};
use clap::{Args, Subcommand, ValueEnum};
use fibernet::network::{
    GenerateOptions, Geometry, Network, NetworkUniaxialOptions, ensemble_summary, generate,
    network_stats, network_uniaxial, read_network, to_svg, to_vtk, write_network,
};
use fibernet::problems::uniaxial::Stretch;
use serde_json::{Map, Value, json};
use std::path::PathBuf;

/// Discrete fiber networks: generation, files, non-affine equilibrium.
#[derive(Subcommand, Debug)]
pub(super) enum NetworkCommand {
    /// Generate a random isotropic network and print its statistics.
    Generate {
        #[command(flatten)]
        gen_args: GenArgs,
        /// Write the network to this file (fibernet-network/1 JSON).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        export: ExportArgs,
        /// Print one JSON document.
        #[arg(long)]
        json: bool,
    },
    /// Uniaxial stretch of a network (read or generated), beside the affine model.
    Uniaxial(UniaxialNetArgs),
}

/// Files for other programs: the network with per-fiber strain, tension and buckled flag.
#[derive(Args, Debug, Clone)]
pub(super) struct ExportArgs {
    /// Write the network (the final state of a sweep) as legacy VTK polydata (ParaView, VisIt).
    #[arg(long)]
    vtk: Option<PathBuf>,
    /// Write an SVG drawing of the network (the final state of a sweep), fibers coloured by strain.
    #[arg(long)]
    svg: Option<PathBuf>,
}

impl ExportArgs {
    fn any(&self) -> bool {
        self.vtk.is_some() || self.svg.is_some()
    }

    fn write<L: fibernet::FiberLaw>(
        &self,
        net: &Network,
        law: &L,
        x: &[[f64; 2]],
        title: &str,
    ) -> Result<(), UserError> {
        let save = |flag: &str, path: &PathBuf, text: String| {
            std::fs::write(path, text)
                .map_err(|e| UserError(format!("{flag}: cannot write {}: {e}", path.display())))
        };
        if let Some(path) = &self.vtk {
            save("--vtk", path, to_vtk(net, law, x, title)?)?;
        }
        if let Some(path) = &self.svg {
            save("--svg", path, to_svg(net, law, x, title)?)?;
        }
        Ok(())
    }
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq)]
pub(super) enum GeometryName {
    Rect,
    Annulus,
}

#[derive(Args, Debug, Clone)]
pub(super) struct GenArgs {
    /// Domain: rect (uniaxial) or annulus (cell).
    #[arg(long, value_enum, default_value_t = GeometryName::Rect)]
    geometry: GeometryName,
    /// Rectangle width, in mean fiber lengths, in [4, 2000].
    #[arg(long, default_value_t = 70.0)]
    width: f64,
    /// Rectangle height (the stretch axis), in mean fiber lengths, in [4, 2000].
    #[arg(long, default_value_t = 70.0)]
    height: f64,
    /// Annulus inner radius, in mean fiber lengths.
    #[arg(long, default_value_t = 2.0)]
    inner: f64,
    /// Annulus outer radius, in mean fiber lengths (>= inner + 4).
    #[arg(long = "outer", default_value_t = 110.0)]
    outer_radius: f64,
    /// Target mean connectivity, in [5, 20].
    #[arg(long, default_value_t = 12.0)]
    z: f64,
    /// Seed of the generator (ChaCha8).
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

impl GenArgs {
    fn geometry(&self) -> Geometry {
        match self.geometry {
            GeometryName::Rect => Geometry::Rect {
                width: self.width,
                height: self.height,
            },
            GeometryName::Annulus => Geometry::Annulus {
                inner: self.inner,
                outer: self.outer_radius,
            },
        }
    }

    fn options(&self, seed: u64) -> GenerateOptions {
        GenerateOptions::new(self.geometry(), self.z, seed)
    }
}

#[derive(Args, Debug)]
pub(super) struct UniaxialNetArgs {
    #[command(flatten)]
    law: LawArgs,
    /// Read the network from this file (groups "bottom" and "top"); else generate one.
    #[arg(long)]
    network: Option<PathBuf>,
    #[command(flatten)]
    gen_args: GenArgs,
    /// Largest reduced stretch (lz - 1)/eps*, in (0, 1) (default 0.9; needs a finite eps*).
    #[arg(long = "max-reduced", value_parser = parse_unit_open, allow_negative_numbers = true, conflicts_with = "max_stretch")]
    max_reduced: Option<f64>,
    /// Largest grip stretch lz, > 1.
    #[arg(long = "max-stretch", value_parser = parse_positive, allow_negative_numbers = true)]
    max_stretch: Option<f64>,
    /// Load steps.
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    steps: u32,
    /// Ensemble over this many seeds (seed, seed + 1, ...): every value as {mean, sem}.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    seeds: u32,
    /// Bins of the orientation histogram.
    #[arg(long, default_value_t = 18, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    bins: u32,
    /// Write the final node positions here (JSON, same layout as "nodes").
    #[arg(long)]
    positions: Option<PathBuf>,
    #[command(flatten)]
    export: ExportArgs,
    /// Output format.
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Print one JSON document (same as --format json).
    #[arg(long, conflicts_with = "format")]
    json: bool,
}

pub(super) fn run(cmd: NetworkCommand, out: &mut String) -> Result<(), UserError> {
    match cmd {
        NetworkCommand::Generate {
            gen_args,
            out: file,
            export,
            json,
        } => {
            let geo = gen_args.geometry();
            let net = generate(&gen_args.options(gen_args.seed))?;
            if let Some(path) = file {
                write_network(&net, &path)?;
            }
            let title = format!("fibernet network, seed {}, z {}", gen_args.seed, gen_args.z);
            export.write(&net, &fibernet::LinearLaw, net.nodes(), &title)?;
            let stats = network_stats(&net, &geo);
            out.push_str(&if json {
                output::json(&stats)
            } else {
                output::render_one(&stats, Format::Table)
            });
            Ok(())
        }
        NetworkCommand::Uniaxial(args) => uniaxial(args, out),
    }
}

/// The keys of a step shown in the table (the affine values beside them as `affine_*`).
fn table_key(k: &str) -> bool {
    matches!(
        k,
        "stretch"
            | "lambda_x"
            | "affine_lambda_x"
            | "k"
            | "affine_k"
            | "nu"
            | "s"
            | "affine_s"
            | "rho"
            | "fb"
            | "grip_force"
            | "affine_grip_force"
            | "gamma"
            | "iterations"
            | "residual"
    )
}

/// A step with its `affine` object flattened to `affine_*` columns (CSV, tables).
fn flatten(step: &Value) -> Map<String, Value> {
    let mut m = Map::new();
    if let Value::Object(o) = step {
        for (k, v) in o {
            match (k.as_str(), v) {
                ("affine", Value::Object(a)) => {
                    for (ak, av) in a {
                        let av = match av.get("mean") {
                            Some(mean) => mean.clone(),
                            None => av.clone(),
                        };
                        m.insert(format!("affine_{ak}"), av);
                    }
                }
                ("histogram", _) => {}
                (_, Value::Object(ms)) if ms.contains_key("mean") => {
                    m.insert(k.clone(), ms["mean"].clone());
                    m.insert(format!("{k}_sem"), ms["sem"].clone());
                }
                _ => {
                    m.insert(k.clone(), v.clone());
                }
            }
        }
    }
    m
}

fn uniaxial(args: UniaxialNetArgs, out: &mut String) -> Result<(), UserError> {
    let law = args.law.law()?;
    let format = if args.json {
        Format::Json
    } else {
        args.format.unwrap_or(Format::Table)
    };
    let max = match (
        args.max_stretch,
        args.max_reduced,
        law.eps_star().is_finite(),
    ) {
        (Some(l), _, _) => Stretch::Axial(l),
        (None, Some(x), _) => Stretch::Reduced(x),
        (None, None, true) => Stretch::Reduced(0.9),
        (None, None, false) => {
            return Err(UserError(
                "--max-stretch is required for a law without a lock (a number > 1)".into(),
            ));
        }
    };
    if args.network.is_some() && args.seeds > 1 {
        return Err(UserError(
            "--seeds must be 1 with --network (an ensemble is generated)".into(),
        ));
    }
    let mut opts = NetworkUniaxialOptions::new(max, args.steps as usize);
    opts.bins = args.bins as usize;
    opts.positions = args.positions.is_some() || args.export.any();
    opts.kernel = args.law.kernel();
    let show = std::io::IsTerminal::is_terminal(&std::io::stderr());
    let mut runs: Vec<Value> = Vec::new();
    let mut head = Map::new();
    for s in 0..args.seeds as u64 {
        let net: Network = match &args.network {
            Some(path) => read_network(path)?,
            None => generate(&args.gen_args.options(args.gen_args.seed + s))?,
        };
        let seeds = args.seeds;
        let sweep = network_uniaxial(&net, &law, &opts, |done, total| {
            if show {
                eprint!(
                    "\rnetwork uniaxial: seed {}/{seeds}, step {done}/{total}",
                    s + 1
                );
                if done == total && s + 1 == seeds as u64 {
                    eprintln!();
                }
            }
        })?;
        if let (Some(path), Some(last)) = (&args.positions, sweep.steps.last())
            && s == 0
        {
            let pos = last.positions.clone().unwrap_or_default();
            let doc = json!({"stretch": last.stretch, "positions": pos});
            std::fs::write(path, output::json(&doc)).map_err(|e| {
                UserError(format!("--positions: cannot write {}: {e}", path.display()))
            })?;
        }
        if let (Some(last), 0) = (sweep.steps.last(), s)
            && let Some(pos) = &last.positions
        {
            let title = format!("fibernet network uniaxial, lz = {}", last.stretch);
            args.export.write(&net, &law, pos, &title)?;
        }
        if s == 0 {
            head.insert("grip_distance".into(), json!(sweep.grip_distance));
            head.insert("width".into(), json!(sweep.width));
            head.insert("rho0".into(), json!(sweep.rho0));
            head.insert("removed_nodes".into(), json!(sweep.removed_nodes));
        }
        runs.push(serde_json::to_value(&sweep.steps).map_err(|e| UserError(e.to_string()))?);
    }
    let steps = if runs.len() == 1 {
        runs.pop().unwrap_or(Value::Null)
    } else {
        ensemble_summary(&runs)
    };
    match format {
        Format::Json => {
            let mut doc = Map::new();
            doc.insert("steps".into(), steps);
            if args.seeds == 1 {
                doc.extend(head);
            } else {
                doc.insert("seeds".into(), json!(args.seeds));
            }
            out.push_str(&output::json(&Value::Object(doc)));
        }
        f => {
            let rows: Vec<Map<String, Value>> = steps
                .as_array()
                .map(|a| a.iter().map(flatten).collect())
                .unwrap_or_default();
            out.push_str(&output::rows(&rows, f, table_key));
        }
    }
    Ok(())
}
