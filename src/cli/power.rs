//! `harris-hdl power`: dynamic power from switching activity.

use super::DesignArgs;
use anyhow::{Result, bail};
use harris_hdl::design::Arch;
use harris_hdl::io;
use harris_hdl::power::{self as pw, Engine as PowerEngine, Level};
use std::path::PathBuf;

/// Options of `power`.
#[derive(clap::Args)]
pub struct PowerArgs {
    /// Image to stream as two identical frames (the second is measured).
    pub image: PathBuf,
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional, conflicts_with = "all")]
    pub arch: Arch,
    /// All four architectures, with the reduction against the conventional one.
    #[arg(long)]
    pub all: bool,
    /// Engine that counts the toggles of the RTL estimate.
    #[arg(long, value_enum, default_value_t = harris_hdl::power::Engine::Verilator)]
    pub engine: harris_hdl::power::Engine,
    /// Estimates to make: RTL, gate level (yosys netlist) or both.
    #[arg(long, value_enum, default_value_t = harris_hdl::power::Level::Both)]
    pub level: harris_hdl::power::Level,
    /// Clock of the estimate (the paper compares at 65 MHz).
    #[arg(long, default_value_t = 65.0)]
    pub clock_mhz: f64,
    /// Resize the image first, WIDTHxHEIGHT (triangle filter).
    #[arg(long, value_parser = super::parse_size)]
    pub size: Option<(usize, usize)>,
    /// Threshold T.
    #[arg(long, default_value_t = 1_000_000)]
    pub threshold: u32,
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    /// Also write the measured frame's activity as a VCD (signal names of
    /// the exported Verilog), for Quartus's Power Analyzer; one architecture.
    #[arg(long, value_name = "OUT.vcd", conflicts_with = "all")]
    pub vcd: Option<PathBuf>,
    /// Replace the VCD file if it exists.
    #[arg(long)]
    pub force: bool,
    /// Also say where each stage's gate-level power goes, by signal (the
    /// registers and nets of the exported Verilog, and the clock pins of
    /// each register): those above 1 % of their stage, or every one with
    /// --json.
    #[arg(long)]
    pub breakdown: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Estimates and prints the power table.
pub fn run(args: &PowerArgs) -> Result<()> {
    if let Some(v) = &args.vcd {
        io::Outputs::new([args.image.as_path()]).check("--vcd", v, args.force)?;
    }
    if args.breakdown && args.level == Level::Rtl {
        bail!("--breakdown needs the gate-level estimate (--level gate or both)");
    }
    if args.vcd.is_some() && (args.engine != PowerEngine::Verilator || args.level == Level::Gate) {
        bail!(
            "--vcd needs the RTL estimate on Verilator (--engine verilator, --level rtl or both)"
        );
    }
    let img = match args.size {
        Some((w, h)) => io::resize(&io::load_source(&args.image)?, w, h)?,
        None => io::load_gray(&args.image)?,
    };
    let designs = args
        .design
        .designs(&super::archs(args.arch, args.all), img.width, img.height)?;
    let steps = designs.len() as u64 * if args.level == Level::Both { 2 } else { 1 };
    let bar = super::bar(steps, "power {bar:20} {pos}/{len} {msg}");
    let mut first = true;
    let settings = pw::Settings {
        level: args.level,
        clock_mhz: args.clock_mhz,
        engine: args.engine,
        vcd: args.vcd.as_deref(),
        breakdown: args.breakdown,
    };
    let results = pw::compare(&img, &designs, args.threshold, settings, |what| {
        if !first {
            bar.inc(1);
        }
        first = false;
        bar.set_message(what.to_string());
    })?;
    bar.finish_and_clear();
    if args.json {
        println!("{}", serde_json::json!({ "results": results }));
        return Ok(());
    }
    println!(
        "Estimated core dynamic power, {} x {}, {} MHz, T = {}, second of two identical frames:\n",
        img.width, img.height, args.clock_mhz, args.threshold
    );
    print!("{}", pw::markdown(&results));
    if args.breakdown {
        print!("\n{}", pw::breakdown_markdown(&results, 0.01));
    }
    println!(
        "\nEstimates from switching activity and the coefficients documented in src/power; Quartus's Power Analyzer adds real routing, the clock tree and I/O."
    );
    Ok(())
}
