//! `harris-hdl export`: the Verilog, the Quartus project and a testbench.

use super::DesignArgs;
use anyhow::Result;
use harris_hdl::design::{Arch, Interface};
use harris_hdl::{export, io};
use std::path::PathBuf;

/// Options of `export`.
#[derive(clap::Args)]
pub struct ExportArgs {
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional)]
    pub arch: Arch,
    /// The top level's ports: the core's own, or the Avalon wrapped top
    /// (with a Platform Designer component, `<top>_hw.tcl`) or the AXI one.
    #[arg(long, value_enum, default_value_t = Interface::Raw)]
    pub interface: Interface,
    /// The largest frame the core takes, WIDTHxHEIGHT (each side 7 ..= 4096;
    /// the depth of the row buffers).
    #[arg(long, value_name = "WxH", default_value = "1920x1080", value_parser = super::parse_size)]
    pub max_size: (usize, usize),
    /// Frame sizes of the testbench, streamed in turn [default: 160x120,
    /// 97x71 and 7x7, each cut to the maximum].
    #[arg(long, value_name = "WxH,...", value_delimiter = ',', value_parser = super::parse_size)]
    pub tb_sizes: Vec<(usize, usize)>,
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
    /// Image for the testbench, resized to each of its frame sizes
    /// [default: the bundled camera fixture].
    #[arg(long, value_name = "IMAGE")]
    pub image: Option<PathBuf>,
    /// Threshold T of the testbench.
    #[arg(long, default_value_t = 1_000_000)]
    pub threshold: u32,
    /// Frames the testbench streams, back to back, cycling through the
    /// testbench sizes.
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(1..=16))]
    pub frames: u32,
    /// Probability of an idle clock before each testbench pixel (0 ..= 0.9).
    #[arg(long, default_value_t = 0.0)]
    pub gaps: f64,
    /// Probability that the testbench's event sink stalls (holds
    /// `event_ready` low) in each clock (0 ..= 0.9).
    #[arg(long, default_value_t = 0.0)]
    pub backpressure: f64,
    /// Replace files in the output folder that an export did not write.
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Writes the export and says where.
pub fn run(args: &ExportArgs) -> Result<()> {
    let (mw, mh) = args.max_size;
    let design = args
        .design
        .design(args.arch, mw, mh)?
        .with_interface(args.interface);
    let sizes = if args.tb_sizes.is_empty() {
        [(160, 120), (97, 71), (7, 7)]
            .map(|(w, h)| (w.min(mw), h.min(mh)))
            .to_vec()
    } else {
        args.tb_sizes.clone()
    };
    for &(w, h) in &sizes {
        design
            .check_fits(w, h)
            .map_err(|e| anyhow::anyhow!("--tb-sizes: {e}"))?;
    }
    let source = match &args.image {
        Some(path) => io::load_source(path)?,
        None => harris_hdl::bench::camera()?,
    };
    let mut images = Vec::new();
    for &(w, h) in &sizes {
        images.push(io::resize(&source, w, h)?);
    }
    let frames = (0..args.frames as usize)
        .map(|k| images[k % images.len()].clone())
        .collect();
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
        frames,
        threshold: args.threshold,
        gaps: args.gaps,
        backpressure: args.backpressure,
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
