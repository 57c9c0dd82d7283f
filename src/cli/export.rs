//! `harris-hdl export`: the Verilog, the Quartus project and a testbench.

use super::DesignArgs;
use anyhow::Result;
use harris_hdl::design::Arch;
use harris_hdl::{export, io};
use std::path::PathBuf;

/// Options of `export`.
#[derive(clap::Args)]
pub struct ExportArgs {
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional)]
    pub arch: Arch,
    /// Frame width the hardware is built for (7 ..= 1024).
    #[arg(long, default_value_t = 640)]
    pub width: usize,
    /// Frame height the hardware is built for (7 ..= 1024).
    #[arg(long, default_value_t = 480)]
    pub height: usize,
    /// Clock frequency of the timing constraints.
    #[arg(long, default_value_t = 65.0)]
    pub clock_mhz: f64,
    /// Pin map (see synth/pins.toml); without it the project is an
    /// evaluation project with virtual pins.
    #[arg(long, value_name = "FILE")]
    pub pins: Option<PathBuf>,
    /// Virtual pins for every port but the clock, even with --pins.
    #[arg(long)]
    pub evaluation: bool,
    /// Output folder [default: synth/out/ARCH-WxH].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Image for the testbench, resized to the frame size
    /// [default: the bundled camera fixture].
    #[arg(long, value_name = "IMAGE")]
    pub image: Option<PathBuf>,
    /// Threshold T of the testbench.
    #[arg(long, default_value_t = 1_000_000)]
    pub threshold: u32,
    /// Frames the testbench streams.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=16))]
    pub frames: u32,
    /// Probability of an idle clock before each testbench pixel (0 ..= 0.9).
    #[arg(long, default_value_t = 0.0)]
    pub gaps: f64,
    /// Replace files in the output folder that an export did not write.
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Writes the export and says where.
pub fn run(args: &ExportArgs) -> Result<()> {
    let design = args.design.design(args.arch, args.width, args.height)?;
    let source = match &args.image {
        Some(path) => io::load_source(path)?,
        None => harris_hdl::bench::camera()?,
    };
    let img = io::resize(&source, args.width, args.height)?;
    let pins = match &args.pins {
        Some(p) => (
            std::fs::read_to_string(p)
                .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", p.display()))?,
            p.display().to_string(),
        ),
        None => (
            export::quartus::DEFAULT_PINS.to_string(),
            "synth/pins.toml (built in)".to_string(),
        ),
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| export::default_out(&design));
    let files = export::export(&export::ExportOptions {
        design,
        clock_mhz: args.clock_mhz,
        pins,
        evaluation: args.evaluation || args.pins.is_none(),
        out: out.clone(),
        image: img,
        threshold: args.threshold,
        frames: args.frames as usize,
        gaps: args.gaps,
        force: args.force,
        inputs: args.image.iter().chain(&args.pins).cloned().collect(),
    })?;
    println!("{} exported to {}:", design.label(), out.display());
    for f in files {
        println!("  {}", f.display());
    }
    println!(
        "run the testbench: cd {} && iverilog -o tb.vvp tb_{top}.v {top}.v && vvp tb.vvp",
        out.display(),
        top = design.module_name()
    );
    Ok(())
}
