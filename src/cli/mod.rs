//! Argument parsing (clap) and dispatch. Errors become one line on stderr and exit code 2.

mod network;
mod output;
mod threed;

use clap::{Args, Parser, Subcommand, ValueEnum};
use fibernet::{AnyLaw, FiberError, Kernel, Model, PaperLaw, SaenopyLaw, Stretch, SweepOptions};
use output::Format;

/// Affine statistical fiber-network model: limits, uniaxial stretch, contracting cell.
#[derive(Parser, Debug)]
#[command(name = "fibernet", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Closed-form and asymptotic limits of one law.
    Limits {
        #[command(flatten)]
        law: LawArgs,
        /// Dimension of the network: 2 (circle) or 3 (sphere: 3D uniaxial small strain, the
        /// spherical cell's far field n3, the 3D lock).
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(2..=3))]
        dim: u32,
        /// Print one JSON document.
        #[arg(long)]
        json: bool,
    },
    /// Uniaxial stretch with traction-free sides: one point or a sweep.
    Uniaxial(UniaxialArgs),
    /// A contracting cell in an infinite sheet or a bounded disc (--dim 3: a spherical cell in an
    /// infinite medium or a bounded sphere).
    Cell(CellArgs),
    /// A documented derivation (Markdown with LaTeX) evaluated at the law, with a cross-check.
    Derive {
        /// The topic (see --list).
        topic: Option<String>,
        /// List the topics.
        #[arg(long)]
        list: bool,
        #[command(flatten)]
        law: LawArgs,
    },
    /// Taylor coefficients about lz = 1 of nu, lambda_x, rho and e_zz in e = lz - 1.
    Series {
        #[command(flatten)]
        law: LawArgs,
        /// Highest order, 1..=24.
        #[arg(long, default_value_t = 6, value_parser = clap::value_parser!(u32).range(1..=24))]
        order: u32,
        /// Dimension of the network: 2 (circle) or 3 (sphere, both lateral directions free).
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(2..=3))]
        dim: u32,
        /// Print one JSON document.
        #[arg(long)]
        json: bool,
    },
    /// Discrete fiber networks: generate, or stretch one beside the affine model.
    #[command(subcommand)]
    Network(network::NetworkCommand),
    /// The stress of one deformation gradient (2D or 3D): W, Piola, Cauchy, principal stretches.
    Stress(threed::StressArgs),
    /// Simple shear F = I + gamma e_x e_y: W, dW/dgamma and the stress, one point or a sweep.
    Shear(threed::RheometerArgs),
    /// Extension F = diag(gamma, 1, 1) (2D: diag(gamma, 1)): W, dW/dgamma and the stress.
    Extension(threed::RheometerArgs),
    /// Write the figures as SVG files into --out: every panel of the paper's sections 3 and 4
    /// (with the network simulation points of docs/data) and the network diagnostics, then the
    /// three-dimensional ones (--set paper or --set 3d for one group).
    Figures {
        /// Output folder (created if missing).
        #[arg(long)]
        out: std::path::PathBuf,
        /// Which panels: all (default), paper (the paper's 34 and the 3 network diagnostics), 3d
        /// (the 14 three-dimensional ones).
        #[arg(long, value_enum, default_value_t = FigureSet::All)]
        set: FigureSet,
    },
}

/// The groups of panels `fibernet figures` writes.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
enum FigureSet {
    /// The paper's panels and the network diagnostics, then the three-dimensional ones.
    All,
    /// The paper's sections 3 and 4 and the network diagnostics.
    Paper,
    /// The three-dimensional model: spherical cell, 3D uniaxial stretch, stretch thinning,
    /// saenopy's law in shear and extension.
    #[value(name = "3d")]
    ThreeD,
}

#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("load").required(true).args(["contraction", "traction", "curve"])))]
struct CellArgs {
    #[command(flatten)]
    law: LawArgs,
    /// Cell contraction uc/Rc, in (0, 1).
    #[arg(long, value_parser = parse_unit_open, allow_negative_numbers = true)]
    contraction: Option<f64>,
    /// Boundary traction Sigma_rr(Rc) > 0 (the cell pulls).
    #[arg(long, value_parser = parse_positive, allow_negative_numbers = true)]
    traction: Option<f64>,
    /// Traction-contraction curve: N contractions spread over (0, --max-contraction].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    curve: Option<u32>,
    /// Largest contraction of --curve, in (0, 1) (default 0.3).
    #[arg(long = "max-contraction", value_parser = parse_unit_open, default_value = "0.3", allow_negative_numbers = true)]
    max_contraction: f64,
    /// Fixed outer boundary at R_out/Rc > 1 (omitted: infinite sheet).
    #[arg(long, value_parser = parse_outer, allow_negative_numbers = true)]
    outer: Option<f64>,
    /// Number of field samples, log-spaced in R/Rc over [1, r-max].
    #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    points: u32,
    /// Farthest field sample R/Rc, >= 1 (default 100, or R_out with --outer).
    #[arg(long = "r-max", value_parser = parse_r_max, allow_negative_numbers = true)]
    r_max: Option<f64>,
    /// Infinite sheet: radius R/Rc of the far-field start (--dim 3: at most this radius; the
    /// start is closer where the linear strain is already 1e-6, but beyond 10 r-max).
    #[arg(long = "far-start", default_value = "1e5", value_parser = parse_far_start, allow_negative_numbers = true)]
    far_start: f64,
    /// Dimension: 2 (a disc-shaped cell in a sheet) or 3 (a spherical cell; s3 is then
    /// S3 = <P2(cos theta~)> about the radial axis).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(2..=3))]
    dim: u32,
    /// Output format.
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Print one JSON document (same as --format json).
    #[arg(long, conflicts_with = "format")]
    json: bool,
}

#[derive(Args, Debug, Clone)]
struct LawArgs {
    /// Buckling stiffness ratio eta, in (0, 1].
    #[arg(long, value_parser = parse_eta, allow_negative_numbers = true)]
    eta: Option<f64>,
    /// Limiting fiber strain eps*, > 0, or inf (no stiffening).
    #[arg(long = "eps-star", value_parser = parse_eps_star, default_value = "inf", allow_negative_numbers = true)]
    eps_star: f64,
    /// Fiber law: paper (buckling + stiffening), linear (eta = 1, eps* = inf) or saenopy
    /// (semi-affine fibers: --k, --d0, --lambda-s, --ds).
    #[arg(long, value_enum, default_value_t = LawName::Paper)]
    law: LawName,
    /// saenopy law: linear fiber stiffness k > 0.
    #[arg(long, value_parser = parse_f64, allow_negative_numbers = true)]
    k: Option<f64>,
    /// saenopy law: buckling decay strain d0 > 0 (omitted: linear compression).
    #[arg(long, value_parser = parse_f64, allow_negative_numbers = true)]
    d0: Option<f64>,
    /// saenopy law: strain lambda_s >= 0 where stiffening starts (with --ds; omitted: none).
    #[arg(long = "lambda-s", value_parser = parse_f64, allow_negative_numbers = true)]
    lambda_s: Option<f64>,
    /// saenopy law: stiffening strain scale ds > 0 (with --lambda-s).
    #[arg(long, value_parser = parse_f64, allow_negative_numbers = true)]
    ds: Option<f64>,
    /// Stress integrand: virial (T m m/|m|) or unit (T m m/|m|^2).
    #[arg(long, value_enum, default_value_t = KernelName::Virial)]
    kernel: KernelName,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq)]
enum LawName {
    Paper,
    Linear,
    Saenopy,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq)]
enum KernelName {
    Virial,
    Unit,
}

#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("point").required(true).args(["stretch", "reduced", "sweep"])))]
struct UniaxialArgs {
    #[command(flatten)]
    law: LawArgs,
    /// Axial stretch lz, in (1, 1 + eps*).
    #[arg(long, value_parser = parse_stretch, allow_negative_numbers = true)]
    stretch: Option<f64>,
    /// Reduced stretch (lz - 1)/eps*, in (0, 1); needs a finite eps*.
    #[arg(long, value_parser = parse_unit_open, allow_negative_numbers = true)]
    reduced: Option<f64>,
    /// Sweep of N points of (lz - 1)/eps* over (0, 1), denser near both ends.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=10_000_000))]
    sweep: Option<u32>,
    /// Strain scale of a sweep for a law without a lock (lz - 1 = scale X); default eps*.
    #[arg(long = "max-strain", value_parser = parse_positive, allow_negative_numbers = true)]
    max_strain: Option<f64>,
    /// Dimension of the network: 2 (circle) or 3 (sphere; s is then S3 = <P2(cos theta)>).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(2..=3))]
    dim: u32,
    /// Lateral directions in 3D: both free (default), or `held`: stretch thinning, y held at
    /// stretch 1 and x free (F = diag(lz, 1, lx)); adds lambda_y, sigma_yy, dsigma_yy.
    #[arg(long, value_enum, default_value_t = LateralArg::Free)]
    lateral: LateralArg,
    /// Output format.
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Print one JSON document (same as --format json).
    #[arg(long, conflicts_with = "format")]
    json: bool,
}

/// `--lateral`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
enum LateralArg {
    /// Both lateral directions free of traction.
    Free,
    /// One lateral direction held (stretch thinning; 3D only).
    Held,
}

fn dim_of(d: u32) -> fibernet::Dim {
    if d == 3 {
        fibernet::Dim::Three
    } else {
        fibernet::Dim::Two
    }
}

fn parse_f64(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("'{s}' is not a number"))
}

/// A number accepted by `ok` (every comparison with NaN is false, so NaN is rejected), or the
/// message naming the valid range.
fn parse_checked(s: &str, ok: impl Fn(f64) -> bool, range: &str) -> Result<f64, String> {
    let v = parse_f64(s)?;
    if ok(v) {
        Ok(v)
    } else {
        Err(format!("must be {range}"))
    }
}

fn parse_eta(s: &str) -> Result<f64, String> {
    parse_checked(s, |v| v > 0.0 && v <= 1.0, "a number in (0, 1]")
}

fn parse_eps_star(s: &str) -> Result<f64, String> {
    parse_checked(s, |v| v > 0.0, "a number > 0, or inf")
}

fn parse_stretch(s: &str) -> Result<f64, String> {
    parse_checked(
        s,
        |v| v > 1.0 && v.is_finite(),
        "a finite number in (1, 1 + eps*)",
    )
}

fn parse_unit_open(s: &str) -> Result<f64, String> {
    parse_checked(s, |v| v > 0.0 && v < 1.0, "a number in (0, 1)")
}

fn parse_outer(s: &str) -> Result<f64, String> {
    parse_checked(
        s,
        |v| v > 1.0 && v.is_finite(),
        "a finite number > 1 (R_out/Rc)",
    )
}

fn parse_r_max(s: &str) -> Result<f64, String> {
    parse_checked(s, |v| v >= 1.0 && v.is_finite(), "a finite number >= 1")
}

fn parse_far_start(s: &str) -> Result<f64, String> {
    parse_checked(s, |v| v > 10.0 && v.is_finite(), "a finite number > 10")
}

fn parse_positive(s: &str) -> Result<f64, String> {
    parse_checked(s, |v| v > 0.0 && v.is_finite(), "a finite number > 0")
}

/// A one-line error for the user.
struct UserError(String);

/// A number as `%.6g` would print it (errors name values, not 300-digit decimals).
fn g6(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if (-4..6).contains(&e) {
        let decimals = (5 - e).max(0) as usize;
        let t = format!("{x:.decimals$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    } else {
        let t = format!("{x:.5e}");
        let (m, ex) = t.split_once('e').unwrap_or((&t, "0"));
        let m = if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.')
        } else {
            m
        };
        format!("{m}e{ex}")
    }
}

/// The command-line flag of a library parameter name.
fn flag(name: &str) -> String {
    match name {
        "strain scale" => "--max-strain".into(),
        "max_strain" => "--max-strain".into(),
        n => format!("--{}", n.replace('_', "-")),
    }
}

impl From<FiberError> for UserError {
    fn from(e: FiberError) -> Self {
        UserError(match e {
            FiberError::EtaOutOfRange { eta } => {
                format!("--eta must be in (0, 1], got {}", g6(eta))
            }
            FiberError::EpsStarOutOfRange { eps_star } => {
                format!("--eps-star must be > 0 (or inf), got {}", g6(eps_star))
            }
            FiberError::ReducedOutOfRange { reduced } => format!(
                "--reduced must be in (0, 1) and needs a finite --eps-star, got {}",
                g6(reduced)
            ),
            FiberError::StretchOutOfRange { stretch, upper } => format!(
                "--stretch must be in (1, {}), got {}",
                g6(upper),
                g6(stretch)
            ),
            FiberError::OutOfRange { name, range, value } => {
                format!("{} must be in {range}, got {}", flag(name), g6(value))
            }
            FiberError::BeyondLock { stretch, lock } => format!(
                "a fiber reaches its lock: stretch {} at or beyond 1 + eps* = {}",
                g6(stretch),
                g6(lock)
            ),
            other => other.to_string(),
        })
    }
}

impl LawArgs {
    /// The model these flags describe.
    fn model(&self) -> Result<Model<AnyLaw>, UserError> {
        let law = match self.law {
            LawName::Saenopy => AnyLaw::Saenopy(self.saenopy()?),
            _ => AnyLaw::Paper(self.law()?),
        };
        Ok(Model::new(law)?.with_kernel(self.kernel()))
    }

    /// saenopy's law from --k, --d0, --lambda-s, --ds.
    fn saenopy(&self) -> Result<SaenopyLaw, UserError> {
        if self.eta.is_some() || self.eps_star.is_finite() {
            return Err(UserError(
                "--law saenopy takes --k, --d0, --lambda-s, --ds; drop --eta/--eps-star".into(),
            ));
        }
        let k = self.k.ok_or_else(|| {
            UserError("--k is required with --law saenopy (a finite number > 0)".into())
        })?;
        Ok(SaenopyLaw::new(k, self.d0, self.lambda_s, self.ds)?)
    }

    /// The paper's law (or the linear one) from --eta, --eps-star; refuses saenopy's law for the
    /// commands that are written for the paper's law only (derive, network).
    fn law(&self) -> Result<PaperLaw, UserError> {
        if self.law != LawName::Saenopy
            && (self.k.is_some()
                || self.d0.is_some()
                || self.lambda_s.is_some()
                || self.ds.is_some())
        {
            return Err(UserError(
                "--k, --d0, --lambda-s, --ds belong to --law saenopy".into(),
            ));
        }
        match self.law {
            LawName::Saenopy => Err(UserError(
                "--law saenopy is not available for this command (it takes --law paper or linear)"
                    .into(),
            )),
            LawName::Linear => {
                if self.eta.is_some_and(|e| e != 1.0) || self.eps_star.is_finite() {
                    return Err(UserError(
                        "--law linear fixes eta = 1 and eps* = inf; drop --eta/--eps-star".into(),
                    ));
                }
                Ok(PaperLaw::material_linear())
            }
            LawName::Paper => {
                let eta = self.eta.ok_or_else(|| {
                    UserError("--eta is required with --law paper (a number in (0, 1])".into())
                })?;
                Ok(PaperLaw::new(eta, self.eps_star)?)
            }
        }
    }

    fn kernel(&self) -> Kernel {
        match self.kernel {
            KernelName::Virial => Kernel::Virial,
            KernelName::Unit => Kernel::Unit,
        }
    }
}

/// `--flag -1e-300` and `--flag -inf` as `--flag=-1e-300`: a value that starts with `-` but is a
/// number, after a long flag, is the flag's value (clap would read it as a flag of its own), so
/// that it reaches the range check and gets its message.
fn join_negative_values(args: impl Iterator<Item = String>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for a in args {
        let is_number = a.starts_with('-') && a[1..].parse::<f64>().is_ok();
        if is_number
            && let Some(prev) = out.last_mut()
            && prev.starts_with("--")
            && !prev.contains('=')
            && prev.len() > 2
        {
            prev.push('=');
            prev.push_str(&a);
            continue;
        }
        out.push(a);
    }
    out
}

/// clap's error as one line: its first line, with the indented lines that continue it (the
/// names of missing arguments) joined on, and no usage or tip.
fn one_line(text: &str) -> String {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let mut line = lines
        .next()
        .unwrap_or("error: bad arguments")
        .trim_end()
        .to_string();
    for l in lines {
        if !l.starts_with("  ") {
            break;
        }
        line.push(' ');
        line.push_str(l.trim());
    }
    line
}

/// Parse, run, print; returns the exit code.
pub fn run() -> i32 {
    let cli = match Cli::try_parse_from(join_negative_values(std::env::args())) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    // A bare `fibernet` asks for the help: it goes to stdout, exit 0.
                    print!("{}", e.render());
                    return 0;
                }
                _ => {}
            }
            eprintln!("{}", one_line(&e.render().to_string()));
            return 2;
        }
    };
    let mut out = String::new();
    match dispatch(cli, &mut out) {
        Ok(()) => {
            print!("{out}");
            0
        }
        Err(UserError(msg)) => {
            eprintln!("error: {msg}");
            2
        }
    }
}

fn dispatch(cli: Cli, out: &mut String) -> Result<(), UserError> {
    match cli.command {
        Command::Limits { law, dim, json } => {
            let model = law.model()?;
            let format = if json { Format::Json } else { Format::Table };
            out.push_str(&if dim == 3 {
                output::render_one(&model.limits_sphere()?, format)
            } else {
                output::render_one(&model.limits()?, format)
            });
            Ok(())
        }
        Command::Uniaxial(args) => uniaxial(args, out),
        Command::Network(cmd) => network::run(cmd, out),
        Command::Cell(args) => cell(args, out),
        Command::Derive { topic, list, law } => {
            let names: Vec<&str> = fibernet::report::derive::topics().map(|t| t.name).collect();
            if list {
                let width = fibernet::report::derive::topics()
                    .map(|t| t.name.len())
                    .max()
                    .unwrap_or(0);
                for t in fibernet::report::derive::topics() {
                    out.push_str(&format!("{:<width$} {}\n", t.name, t.title));
                }
                return Ok(());
            }
            let topic = topic.ok_or_else(|| {
                UserError(format!(
                    "TOPIC is required (one of {}; or --list)",
                    names.join(", ")
                ))
            })?;
            if !names.contains(&topic.as_str()) {
                return Err(UserError(format!(
                    "TOPIC must be one of {}, got {topic}",
                    names.join(", ")
                )));
            }
            // The derivations are evaluated at a law; the paper's eta = 0.05, eps* = 0.3 when none is given.
            let l = match (law.law, law.eta) {
                (LawName::Paper, None) if law.eps_star.is_infinite() => PaperLaw::new(0.05, 0.3)?,
                _ => law.law()?,
            };
            out.push_str(&fibernet::report::derive::derive(&topic, &l, law.kernel())?);
            Ok(())
        }
        Command::Series {
            law,
            order,
            dim,
            json,
        } => {
            let s = law.model()?.series_in(dim_of(dim), order as usize)?;
            out.push_str(&output::render_series(&s, json));
            Ok(())
        }
        Command::Stress(args) => threed::stress(args, out),
        Command::Shear(args) => threed::rheometer(args, fibernet::Rheometer::Shear, out),
        Command::Extension(args) => threed::rheometer(args, fibernet::Rheometer::Extension, out),
        Command::Figures { out: dir, set } => {
            use fibernet::report::figures::{FigureSet as Set, render_set};
            let set = match set {
                FigureSet::All => Set::All,
                FigureSet::Paper => Set::Paper,
                FigureSet::ThreeD => Set::ThreeD,
            };
            let written = render_set(&dir, set).map_err(|e| UserError(e.to_string()))?;
            for m in written {
                out.push_str(&format!("{}\n", dir.join(&m.file).display()));
            }
            Ok(())
        }
    }
}

fn cell(args: CellArgs, out: &mut String) -> Result<(), UserError> {
    use fibernet::{CellLoad, CellOptions, Outer};
    let model = args.law.model()?;
    let dim = fibernet::Dim::from_n(args.dim as usize)?;
    let format = if args.json {
        Format::Json
    } else {
        args.format.unwrap_or(Format::Table)
    };
    let outer = match args.outer {
        Some(r) => Outer::Fixed(r),
        None => Outer::Infinite,
    };
    // Default: 100, or the whole disc with --outer.
    let r_max = args.r_max.unwrap_or(args.outer.unwrap_or(100.0));
    if let Some(r) = args.outer
        && r_max > r
    {
        return Err(UserError(format!(
            "--r-max must be in [1, --outer = {r}], got {r_max}"
        )));
    }
    if outer == Outer::Infinite && r_max * 10.0 > args.far_start {
        return Err(UserError(format!(
            "--r-max must be below --far-start/10 = {}, got {r_max}",
            args.far_start / 10.0
        )));
    }
    let opts = CellOptions {
        far_start: args.far_start,
        points: args.points as usize,
        r_max,
        ..CellOptions::default()
    };
    if let Some(m) = args.curve {
        if args.outer.is_some() {
            return Err(UserError(
                "--curve is for the infinite sheet; drop --outer".into(),
            ));
        }
        let us: Vec<f64> = (1..=m)
            .map(|i| args.max_contraction * i as f64 / m as f64)
            .collect();
        let sols: Vec<_> = model
            .traction_curve_in(dim, &us, &opts)?
            .into_iter()
            .map(|c| c.into_solution())
            .collect();
        out.push_str(&output::render_list(&sols, format, "points", |_| true));
        return Ok(());
    }
    let load = match (args.contraction, args.traction) {
        (Some(u), _) => CellLoad::Contraction(u),
        (None, Some(t)) => CellLoad::Traction(t),
        _ => unreachable!("clap requires one of --contraction, --traction, --curve"),
    };
    let sol = model.cell_in(dim, load, outer, &opts)?;
    out.push_str(&output::render_cell(&*sol, format));
    Ok(())
}

fn uniaxial(args: UniaxialArgs, out: &mut String) -> Result<(), UserError> {
    let model = args.law.model()?;
    let format = if args.json {
        Format::Json
    } else {
        args.format.unwrap_or(Format::Table)
    };
    let es = model.law().eps_star();
    if let Some(n) = args.sweep {
        // Out-of-range values are refused by the library (mapped to the flag's name).
        // Held with the virial kernel and no --max-strain: the library ends the sweep at the
        // collapse stretch.
        let held_ends = args.lateral == LateralArg::Held && model.kernel() == Kernel::Virial;
        let max_strain = match (args.max_strain, es.is_finite()) {
            (Some(m), _) => Some(m),
            (None, _) if held_ends => None,
            (None, true) => Some(es),
            (None, false) => {
                return Err(UserError(
                    "--sweep needs a finite --eps-star or a --max-strain (a number > 0)".into(),
                ));
            }
        };
        // Progress on stderr for long sweeps, only when a person is watching.
        let show = n >= 50_000 && std::io::IsTerminal::is_terminal(&std::io::stderr());
        let mut last = 0;
        let opts = SweepOptions {
            points: n as usize,
            max_strain,
        };
        if args.lateral == LateralArg::Held {
            let pts = model.sweep_held(dim_of(args.dim), &opts)?;
            if format == Format::Table {
                out.push_str(&output::uniaxial_table_title(model.law(), model.kernel()));
                out.push_str(
                    "# three dimensions, y held (stretch thinning; s is S3 = <P2(cos theta)>)\n",
                );
            }
            out.push_str(&output::render_list(
                &pts,
                format,
                "points",
                output::uniaxial_table_column,
            ));
            return Ok(());
        }
        if args.dim == 3 {
            let pts = model.sweep_in(fibernet::Dim::Three, &opts)?;
            if format == Format::Table {
                out.push_str(&output::uniaxial_table_title(model.law(), model.kernel()));
                out.push_str("# three dimensions (s is S3 = <P2(cos theta)>)\n");
            }
            out.push_str(&output::render_list(
                &pts,
                format,
                "points",
                output::uniaxial_table_column,
            ));
            return Ok(());
        }
        let pts = model.sweep_with_progress(&opts, |done, total| {
            let pct = 100 * done / total;
            if show && pct >= last + 5 {
                last = pct;
                eprint!("\rsweep: {pct:3}% ({done}/{total})");
                if done == total {
                    eprintln!();
                }
            }
        })?;
        if format == Format::Table {
            out.push_str(&output::uniaxial_table_title(model.law(), model.kernel()));
        }
        out.push_str(&output::render_list(
            &pts,
            format,
            "points",
            output::uniaxial_table_column,
        ));
        if format == Format::Table {
            out.push_str(output::UNIAXIAL_LEGEND);
        }
        return Ok(());
    }
    let input = match (args.stretch, args.reduced) {
        (Some(l), _) => Stretch::Axial(l),
        (None, Some(x)) => Stretch::Reduced(x),
        _ => unreachable!("clap requires one of --stretch, --reduced, --sweep"),
    };
    if args.lateral == LateralArg::Held {
        let p = model.uniaxial_held(dim_of(args.dim), input)?;
        out.push_str(&output::render_one(&p, format));
        return Ok(());
    }
    let p = if args.dim == 3 {
        model.uniaxial_in(fibernet::Dim::Three, input)?
    } else {
        model.uniaxial(input)?
    };
    out.push_str(&output::render_one(&p, format));
    Ok(())
}
