//! `harris-hdl`: the command line.

use anyhow::{Result, bail};
use clap::{Parser, Subcommand};
use harris_hdl::detect::{self as det, Arch, Engine};
use harris_hdl::model::proposed::Pruning;
use harris_hdl::{export, io, model};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "harris-hdl",
    version,
    about = "Stream-based Harris corner detector: bit-exact model and rust-hdl hardware"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Detect the corners of one image.
    Detect(DetectArgs),
    /// Write the Verilog of a top level, its Quartus project and a testbench.
    Export(ExportArgs),
    /// Synthesise with yosys for Cyclone V and report the area (Table III).
    Area(AreaArgs),
    /// Measure the speed of an engine.
    Bench(BenchArgs),
    /// Repeatability and pruning on the Oxford sets (Tables I and II).
    Eval(EvalArgs),
    /// Estimate dynamic power from switching activity (Table IV).
    Power(PowerArgs),
}

#[derive(clap::Args)]
struct PowerArgs {
    /// Image to stream as two identical frames (the second is measured).
    image: PathBuf,
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional, conflicts_with = "all")]
    arch: Arch,
    /// All three architectures, with the reduction against the conventional one.
    #[arg(long)]
    all: bool,
    /// Engine that counts the toggles of the RTL estimate.
    #[arg(long, value_enum, default_value_t = harris_hdl::power::Engine::Verilator)]
    engine: harris_hdl::power::Engine,
    /// Estimates to make: RTL, gate level (yosys netlist) or both.
    #[arg(long, value_enum, default_value_t = harris_hdl::power::Level::Both)]
    level: harris_hdl::power::Level,
    /// Clock of the estimate (the paper compares at 65 MHz).
    #[arg(long, default_value_t = 65.0)]
    clock_mhz: f64,
    /// Resize the image first, WIDTHxHEIGHT (triangle filter).
    #[arg(long, value_parser = parse_size)]
    size: Option<(usize, usize)>,
    /// Threshold T.
    #[arg(long, default_value_t = 1_000_000)]
    threshold: u32,
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Also write the measured frame's activity as a VCD (signal names of
    /// the exported Verilog), for Quartus's Power Analyzer; one architecture.
    #[arg(long, value_name = "OUT.vcd", conflicts_with = "all")]
    vcd: Option<PathBuf>,
    /// Replace the VCD file if it exists.
    #[arg(long)]
    force: bool,
}

fn power(args: &PowerArgs) -> Result<()> {
    if let Some(v) = &args.vcd {
        if v.exists() && !args.force {
            bail!("{} exists already; pass --force to replace it", v.display());
        }
        let dir = v
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(std::path::Path::new("."));
        if !dir.is_dir() {
            bail!("cannot write {}: no folder {}", v.display(), dir.display());
        }
    }
    use harris_hdl::power::{self as pw, Engine as PowerEngine, Level};
    if args.vcd.is_some() && (args.engine != PowerEngine::Verilator || args.level == Level::Gate) {
        bail!(
            "--vcd needs the RTL estimate on Verilator (--engine verilator, --level rtl or both)"
        );
    }
    let mut img = io::load_gray(&args.image)?;
    if let Some((w, h)) = args.size {
        img = io::resize(&img, w, h)?;
    }
    let archs: Vec<Arch> = if args.all {
        Arch::ALL.to_vec()
    } else {
        vec![args.arch]
    };
    let steps = archs.len() as u64 * if args.level == Level::Both { 2 } else { 1 };
    let bar = ProgressBar::new(steps).with_style(
        ProgressStyle::with_template("power {bar:20} {pos}/{len} {msg}").expect("template"),
    );
    let mut first = true;
    let results = pw::compare(
        &img,
        &archs,
        args.threshold,
        args.clock_mhz,
        args.engine,
        args.level,
        |what| {
            if !first {
                bar.inc(1);
            }
            first = false;
            bar.set_message(what.to_string());
        },
    )?;
    bar.finish_and_clear();
    if let Some(v) = &args.vcd {
        pw::estimate_with_vcd(&img, archs[0], args.threshold, args.clock_mhz, v)?;
    }
    if args.json {
        println!("{}", serde_json::json!({ "results": results }));
        return Ok(());
    }
    println!(
        "Estimated core dynamic power, {} x {}, {} MHz, T = {}, second of two identical frames:\n",
        img.width, img.height, args.clock_mhz, args.threshold
    );
    print!("{}", pw::markdown(&results));
    println!(
        "\nEstimates from switching activity and the coefficients documented in src/power; Quartus's Power Analyzer adds real routing, the clock tree and I/O."
    );
    Ok(())
}

#[derive(clap::Args)]
struct EvalArgs {
    /// Folder with one subfolder per set (img1..img6, H1to2p..H1to6p).
    #[arg(long, value_name = "DIR")]
    dataset: PathBuf,
    /// Sets to evaluate, comma-separated.
    #[arg(long, default_value = "bikes,leuven,trees,ubc", value_delimiter = ',')]
    sets: Vec<String>,
    /// Size the images are resized to (triangle filter), WIDTHxHEIGHT or
    /// `native`.
    #[arg(long, default_value = "640x480")]
    size: String,
    /// One absolute threshold T for every image.
    #[arg(long)]
    threshold: Option<u32>,
    /// T = F times each image's maximum R. Without either option both
    /// policies are reported (T = 1000000 and F = 0.01).
    #[arg(long, value_name = "F")]
    relative_threshold: Option<f64>,
    /// Match tolerance in pixels.
    #[arg(long, default_value_t = 2.5)]
    epsilon: f64,
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    json: bool,
    /// Power of each set's img1 (Table IV) at this level [default: both
    /// with --report, none without].
    #[arg(long, value_enum)]
    power: Option<harris_hdl::power::Level>,
    /// No power columns, even with --report.
    #[arg(long, conflicts_with = "power")]
    no_power: bool,
    /// Engine that counts the RTL estimate's toggles.
    #[arg(long, value_enum, default_value_t = harris_hdl::power::Engine::Verilator)]
    power_engine: harris_hdl::power::Engine,
    /// Clock of the power estimate.
    #[arg(long, default_value_t = 65.0)]
    clock_mhz: f64,
    /// Write a Markdown report with PNG plots into this folder.
    #[arg(long, value_name = "OUT_DIR")]
    report: Option<PathBuf>,
    /// Replace the files of an earlier report.
    #[arg(long)]
    force: bool,
}

fn eval(args: &EvalArgs) -> Result<()> {
    use harris_hdl::eval::{self as ev, Policy};
    let size = if args.size == "native" {
        None
    } else {
        Some(parse_size(&args.size).map_err(anyhow::Error::msg)?)
    };
    if let Some(f) = args.relative_threshold
        && !(0.0..=1.0).contains(&f)
    {
        bail!("--relative-threshold {f} is not a fraction in 0 ..= 1");
    }
    if !(args.epsilon > 0.0) {
        bail!("--epsilon {} is not a positive distance", args.epsilon);
    }
    let mut policies = Vec::new();
    if let Some(t) = args.threshold {
        policies.push(Policy::Absolute(t));
    }
    if let Some(f) = args.relative_threshold {
        policies.push(Policy::Relative(f));
    }
    if policies.is_empty() {
        policies = vec![Policy::Absolute(1_000_000), Policy::Relative(0.01)];
    }
    let level = match (args.power, args.no_power, &args.report) {
        (_, true, _) => None,
        (Some(l), _, _) => Some(l),
        (None, _, Some(_)) => Some(harris_hdl::power::Level::Both),
        (None, _, None) => None,
    };
    if let Some(dir) = &args.report
        && dir.join("report.md").exists()
        && !args.force
    {
        bail!(
            "{} exists already; pass --force to replace it",
            dir.join("report.md").display()
        );
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let power_steps = match level {
        None => 0,
        Some(harris_hdl::power::Level::Both) => 6,
        Some(_) => 3,
    };
    let bar = ProgressBar::new((args.sets.len() * (policies.len() + power_steps)) as u64)
        .with_style(
            ProgressStyle::with_template("eval {bar:30} {pos}/{len} {msg} [{elapsed}]")
                .expect("template"),
        );
    let mut results = Vec::new();
    let mut sets = Vec::new();
    let mut power = Vec::new();
    for name in &args.sets {
        bar.set_message(name.clone());
        let set = ev::load_set(&args.dataset, name, size)
            .map_err(|e| anyhow::anyhow!("set {name}: {e:#}"))?;
        for &p in &policies {
            results.push(ev::evaluate(&set, p, args.epsilon, threads));
            bar.inc(1);
        }
        if let Some(level) = level {
            let img = &set.images[0];
            let t = ev::threshold_for(img, policies[0]);
            let mut started = false;
            let p = harris_hdl::power::compare(
                img,
                &Arch::ALL,
                t,
                args.clock_mhz,
                args.power_engine,
                level,
                |what| {
                    if started {
                        bar.inc(1);
                    }
                    started = true;
                    bar.set_message(format!("{name}: power, {what}"));
                },
            )
            .map_err(|e| anyhow::anyhow!("set {name}: {e:#}"))?;
            bar.inc(1);
            power.push((name.clone(), p));
        }
        sets.push(set);
    }
    bar.finish_and_clear();
    if let Some(dir) = &args.report {
        let command = std::iter::once("harris-hdl".to_string())
            .chain(std::env::args().skip(1))
            .collect::<Vec<_>>()
            .join(" ");
        let written = harris_hdl::report::write(
            dir,
            &harris_hdl::report::Inputs {
                command,
                size: args.size.clone(),
                epsilon: args.epsilon,
                sets: &sets,
                results: &results,
                power: &power,
                clock_mhz: args.clock_mhz,
            },
            args.force,
        )?;
        eprintln!("wrote {} files into {}", written.len(), dir.display());
    }
    if args.json {
        println!(
            "{}",
            serde_json::json!({ "epsilon": args.epsilon, "size": args.size, "results": results, "power": power })
        );
        return Ok(());
    }
    use harris_hdl::report;
    for &p in &policies {
        let label = report::policy_label(p);
        println!(
            "Table I, {label}, epsilon = {} px, size {}:",
            args.epsilon, args.size
        );
        println!("{}", report::table_one(&results, p));
    }
    println!("Table II, pruned centres of img1 (proposed, steady state):");
    println!("{}", report::table_two(&results, policies[0]));
    if !power.is_empty() {
        println!(
            "Table IV, dynamic power of img1 at {} MHz (estimates):",
            args.clock_mhz
        );
        println!("{}", report::table_four(&power));
    }
    Ok(())
}

#[derive(clap::Args)]
struct BenchArgs {
    /// Engine to measure.
    #[arg(long, value_enum, default_value_t = Engine::Model)]
    engine: Engine,
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional, conflicts_with = "all")]
    arch: Arch,
    /// All three architectures.
    #[arg(long)]
    all: bool,
    /// Frame size, WIDTHxHEIGHT.
    #[arg(long, default_value = "640x480", value_parser = parse_size)]
    size: (usize, usize),
    /// Frames per run [default: 50 model, 1 rtl, 10 verilator].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=100000))]
    frames: Option<u32>,
    /// Threshold T.
    #[arg(long, default_value_t = 1_000_000)]
    threshold: u32,
    /// Print one JSON object per run.
    #[arg(long)]
    json: bool,
    /// Also write the benchmark image (the bundled camera, resized) as PNG.
    #[arg(long, value_name = "OUT.png")]
    save_image: Option<PathBuf>,
}

fn parse_size(s: &str) -> Result<(usize, usize), String> {
    let (w, h) = s
        .split_once('x')
        .ok_or_else(|| format!("'{s}' is not WIDTHxHEIGHT"))?;
    let w: usize = w
        .parse()
        .map_err(|_| format!("'{s}' is not WIDTHxHEIGHT"))?;
    let h: usize = h
        .parse()
        .map_err(|_| format!("'{s}' is not WIDTHxHEIGHT"))?;
    harris_hdl::params::check_frame_size(w, h)?;
    Ok((w, h))
}

fn bench(args: &BenchArgs) -> Result<()> {
    let (w, h) = args.size;
    let img = harris_hdl::bench::bench_image(w, h)?;
    if let Some(out) = &args.save_image {
        let png = image::GrayImage::from_raw(w as u32, h as u32, img.pixels.clone()).expect("size");
        let mut bytes = Vec::new();
        png.write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )?;
        io::write_new(out, &bytes, true)?;
    }
    let frames = args
        .frames
        .map_or(harris_hdl::bench::default_frames(args.engine), |f| {
            f as usize
        });
    let archs: Vec<Arch> = if args.all {
        Arch::ALL.to_vec()
    } else {
        vec![args.arch]
    };
    for arch in archs {
        let clocks = (w * h * frames) as u64;
        let bar = if args.engine == Engine::Rtl {
            ProgressBar::new(clocks).with_style(
                ProgressStyle::with_template("rtl {bar:40} {pos}/{len} clocks, {per_sec}")
                    .expect("template"),
            )
        } else {
            ProgressBar::hidden()
        };
        let r =
            harris_hdl::bench::bench(args.engine, arch, &img, frames, args.threshold, &mut |c| {
                bar.set_position(c.min(clocks))
            })?;
        bar.finish_and_clear();
        if args.json {
            println!("{}", serde_json::to_string(&r)?);
        } else {
            let clocks = r
                .clocks_per_s
                .map_or(String::new(), |c| format!(", {:.0} clocks/s", c));
            println!(
                "{} {} {}x{}: {} frames in {:.3} s: {:.1} frames/s, {:.1} Mpixel/s{}",
                r.engine,
                r.arch,
                r.width,
                r.height,
                r.frames,
                r.seconds,
                r.frames as f64 / r.seconds,
                r.mpix_per_s,
                clocks
            );
        }
    }
    Ok(())
}

#[derive(clap::Args)]
struct AreaArgs {
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional, conflicts_with = "all")]
    arch: Arch,
    /// All three architectures.
    #[arg(long)]
    all: bool,
    /// Frame width the hardware is built for.
    #[arg(long, default_value_t = 640)]
    width: usize,
    /// Frame height the hardware is built for.
    #[arg(long, default_value_t = 480)]
    height: usize,
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    json: bool,
}

fn area(args: &AreaArgs) -> Result<()> {
    harris_hdl::params::check_frame_size(args.width, args.height).map_err(anyhow::Error::msg)?;
    let archs: Vec<Arch> = if args.all {
        Arch::ALL.to_vec()
    } else {
        vec![args.arch]
    };
    let bar = ProgressBar::new(archs.len() as u64).with_style(
        ProgressStyle::with_template("yosys {bar:20} {pos}/{len} {msg}").expect("template"),
    );
    let mut results = Vec::new();
    for a in archs {
        bar.set_message(a.name());
        results.push(harris_hdl::area::synthesise(a, args.width, args.height)?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    if args.json {
        println!("{}", serde_json::json!({ "results": results }));
        return Ok(());
    }
    println!(
        "yosys synth_intel_alm -family cyclonev, {} x {} frames:",
        args.width, args.height
    );
    println!("| architecture | ALMs (estimate) | LUT cells | FFs | M10K | DSP blocks |");
    println!("|---|---|---|---|---|---|");
    for r in &results {
        println!(
            "| {} | {} | {} | {} | {} | {} |",
            r.arch, r.alm_estimate, r.luts, r.ffs, r.m10k, r.dsp
        );
    }
    println!(
        "ALMs ~= max(ALUT6 + ceil((ALUT2..5 + ALUT_ARITH) / 2), ceil(FF / 4)), a lower bound:\n\
         Quartus packs differently and is the authority."
    );
    Ok(())
}

#[derive(clap::Args)]
struct ExportArgs {
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional)]
    arch: Arch,
    /// Frame width the hardware is built for (7 ..= 1024).
    #[arg(long, default_value_t = 640)]
    width: usize,
    /// Frame height the hardware is built for (7 ..= 1024).
    #[arg(long, default_value_t = 480)]
    height: usize,
    /// Clock frequency of the timing constraints.
    #[arg(long, default_value_t = 65.0)]
    clock_mhz: f64,
    /// Pin map (see synth/pins.toml); without it the project is an
    /// evaluation project with virtual pins.
    #[arg(long, value_name = "FILE")]
    pins: Option<PathBuf>,
    /// Virtual pins for every port but the clock, even with --pins.
    #[arg(long)]
    evaluation: bool,
    /// Output folder [default: synth/out/ARCH-WxH].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Image for the testbench, resized to the frame size
    /// [default: the bundled camera fixture].
    #[arg(long, value_name = "IMAGE")]
    image: Option<PathBuf>,
    /// Threshold T of the testbench.
    #[arg(long, default_value_t = 1_000_000)]
    threshold: u32,
    /// Frames the testbench streams.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=16))]
    frames: u32,
    /// Probability of an idle clock before each testbench pixel.
    #[arg(long, default_value_t = 0.0)]
    gaps: f64,
    /// Replace files in the output folder that an export did not write.
    #[arg(long)]
    force: bool,
}

fn export(args: &ExportArgs) -> Result<()> {
    harris_hdl::params::check_frame_size(args.width, args.height).map_err(anyhow::Error::msg)?;
    if !(0.0..1.0).contains(&args.gaps) {
        bail!("--gaps {} is not a probability below 1", args.gaps);
    }
    let source = match &args.image {
        Some(path) => io::load_gray(path)?,
        None => harris_hdl::bench::bench_image(160, 120)?,
    };
    let img = io::resize(&source, args.width, args.height)?;
    let pins = match &args.pins {
        Some(p) => (
            std::fs::read_to_string(p)
                .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", p.display()))?,
            p.display().to_string(),
        ),
        None => (
            export::DEFAULT_PINS.to_string(),
            "synth/pins.toml (built in)".to_string(),
        ),
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| export::default_out(args.arch, args.width, args.height));
    let files = export::export(&export::ExportOptions {
        arch: args.arch,
        width: args.width,
        height: args.height,
        clock_mhz: args.clock_mhz,
        pins,
        evaluation: args.evaluation || args.pins.is_none(),
        out: out.clone(),
        image: img,
        threshold: args.threshold,
        frames: args.frames as usize,
        gaps: args.gaps,
        force: args.force,
    })?;
    println!(
        "{} {} x {} exported to {}:",
        args.arch.name(),
        args.width,
        args.height,
        out.display()
    );
    for f in files {
        println!("  {}", f.display());
    }
    println!(
        "run the testbench: cd {} && iverilog -o tb.vvp tb_{top}.v {top}.v && vvp tb.vvp",
        out.display(),
        top = export::top_name(args.arch)
    );
    Ok(())
}

#[derive(clap::Args)]
struct DetectArgs {
    /// Image to read (PNG, JPEG, PGM/PPM); converted to 8-bit gray.
    image: PathBuf,
    /// What computes the corners: the integer model, or the native
    /// simulation of the rust-hdl top level.
    #[arg(long, value_enum, default_value_t = Engine::Model)]
    engine: Engine,
    /// Architecture: the conventional pipeline, or the proposed low-power
    /// one in the paper's mode or in the exact mode.
    #[arg(long, value_enum, default_value_t = Arch::Conventional)]
    arch: Arch,
    /// Proposed architectures: report a single frame after reset instead of
    /// the second of two identical frames (steady state, as with video).
    #[arg(long)]
    cold: bool,
    /// Corner threshold T: a corner needs a response R > T (0 ..= 4294967295).
    #[arg(long, default_value_t = 1_000_000)]
    threshold: u32,
    /// Print exactly one JSON object on stdout instead of the summary.
    #[arg(long)]
    json: bool,
    /// Write the image with the corners marked to this PNG file.
    #[arg(long, value_name = "OUT.png")]
    overlay: Option<PathBuf>,
    /// Replace the overlay file if it exists.
    #[arg(long)]
    force: bool,
}

#[derive(Serialize)]
struct DetectReport<'a> {
    width: usize,
    height: usize,
    arch: &'a str,
    engine: &'a str,
    threshold: u32,
    corners: &'a [model::Corner],
    #[serde(skip_serializing_if = "Option::is_none")]
    pruning: Option<Pruning>,
}

fn detect(args: &DetectArgs) -> Result<()> {
    if let Some(out) = &args.overlay {
        if out.exists() && out.canonicalize().ok() == args.image.canonicalize().ok() {
            bail!("--overlay {} would replace the input image", out.display());
        }
        if out.exists() && !args.force {
            bail!(
                "{} exists already; pass --force to replace it",
                out.display()
            );
        }
    }
    let img = io::load_gray(&args.image)?;
    let start = Instant::now();
    let clocks = (img.width * img.height * det::frames_streamed(args.arch, args.cold)) as u64;
    let bar = match args.engine {
        Engine::Rtl => ProgressBar::new(clocks).with_style(
            ProgressStyle::with_template(
                "rtl simulation {bar:40} {pos}/{len} clocks, {per_sec}, eta {eta}",
            )
            .expect("template"),
        ),
        Engine::Model | Engine::Verilator => ProgressBar::hidden(),
    };
    let result = det::detect(
        &img,
        args.arch,
        args.engine,
        args.threshold,
        args.cold,
        |c| bar.set_position(c.min(clocks)),
    )?;
    bar.finish_and_clear();
    let corners = result.corners;
    let seconds = start.elapsed().as_secs_f64();
    if let Some(out) = &args.overlay {
        io::write_new(out, &io::overlay_png(&img, &corners)?, args.force)?;
    }
    if args.json {
        let report = DetectReport {
            width: img.width,
            height: img.height,
            arch: args.arch.name(),
            engine: args.engine.name(),
            threshold: args.threshold,
            corners: &corners,
            pruning: result.pruning,
        };
        println!("{}", serde_json::to_string(&report)?);
    } else {
        println!(
            "{}: {} x {}, {} architecture, {} engine, T = {}: {} corners in {:.3} s",
            args.image.display(),
            img.width,
            img.height,
            args.arch.name(),
            args.engine.name(),
            args.threshold,
            corners.len(),
            seconds
        );
        if let Some(p) = result.pruning {
            println!(
                "  pruned centres: {} of {} ({:.2} %), frame max q = {}, prune threshold t = {}",
                p.pruned,
                p.centres,
                100.0 * p.pruned as f64 / p.centres as f64,
                p.frame_max,
                p.prune_threshold
            );
        }
        let mut strongest = corners.clone();
        strongest.sort_by(|a, b| b.score.cmp(&a.score).then((a.y, a.x).cmp(&(b.y, b.x))));
        for c in strongest.iter().take(5) {
            println!("  ({:4}, {:4})  S = {}", c.x, c.y, c.score);
        }
        if let Some(out) = &args.overlay {
            println!("overlay written to {}", out.display());
        }
    }
    Ok(())
}

/// clap's message folded into one line.
fn one_line(err: &clap::Error) -> String {
    err.render()
        .to_string()
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("For more information") && !l.starts_with("Usage:")
        })
        .collect::<Vec<_>>()
        .join(" ")
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            print!("{e}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("harris-hdl: {}", one_line(&e).trim_start_matches("error: "));
            return ExitCode::from(2);
        }
    };
    let result = match &cli.command {
        Command::Detect(args) => detect(args),
        Command::Export(args) => export(args),
        Command::Area(args) => area(args),
        Command::Bench(args) => bench(args),
        Command::Eval(args) => eval(args),
        Command::Power(args) => power(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("harris-hdl: {e:#}");
            ExitCode::FAILURE
        }
    }
}
