//! `harris-hdl detect`: the corners of one image on one engine.

use super::DesignArgs;
use anyhow::Result;
use harris_hdl::design::{Arch, Pruning};
use harris_hdl::engine::{self, Engine};
use harris_hdl::io;
use harris_hdl::model::Corner;
use indicatif::ProgressBar;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// Options of `detect`.
#[derive(clap::Args)]
pub struct DetectArgs {
    /// Image to read (PNG, JPEG, PGM/PPM); converted to 8-bit gray.
    pub image: PathBuf,
    /// What computes the corners: the integer model, or the native
    /// simulation of the rust-hdl top level.
    #[arg(long, value_enum, default_value_t = Engine::Model)]
    pub engine: Engine,
    /// Architecture: the conventional pipeline, or the proposed low-power
    /// one in the paper's mode or in the exact mode.
    #[arg(long, value_enum, default_value_t = Arch::Conventional)]
    pub arch: Arch,
    /// Proposed architectures: report a single frame after reset instead of
    /// the second of two identical frames (steady state, as with video).
    #[arg(long)]
    pub cold: bool,
    /// Corner threshold T: a corner needs a response R > T (0 ..= 4294967295).
    #[arg(long, default_value_t = 1_000_000)]
    pub threshold: u32,
    /// Print exactly one JSON object on stdout instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Write the image with the corners marked to this PNG file.
    #[arg(long, value_name = "OUT.png")]
    pub overlay: Option<PathBuf>,
    /// Replace the overlay file if it exists.
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// `--json`'s object.
#[derive(Serialize)]
struct DetectReport<'a> {
    width: usize,
    height: usize,
    arch: &'a str,
    engine: &'a str,
    threshold: u32,
    corners: &'a [Corner],
    #[serde(skip_serializing_if = "Option::is_none")]
    pruning: Option<PruningReport>,
}

/// The statistics with the fraction's numerator that made them.
#[derive(Serialize)]
struct PruningReport {
    #[serde(flatten)]
    stats: Pruning,
    fraction_num: u32,
}

/// Detects the corners of one image and prints them.
pub fn run(args: &DetectArgs) -> Result<()> {
    let mut outputs = io::Outputs::new([args.image.as_path()]);
    if let Some(out) = &args.overlay {
        outputs.check("--overlay", out, args.force)?;
    }
    let img = io::load_gray(&args.image)?;
    let design = args.design.design(args.arch, img.width, img.height)?;
    let start = Instant::now();
    let clocks = (img.width * img.height * engine::frames_streamed(&design, args.cold)) as u64;
    let bar = match args.engine {
        Engine::Rtl => super::bar(
            clocks,
            "rtl simulation {bar:40} {pos}/{len} clocks, {per_sec}, eta {eta}",
        ),
        Engine::Model | Engine::Verilator => ProgressBar::hidden(),
    };
    let result = engine::detect(
        args.engine,
        &design,
        &img,
        args.threshold,
        args.cold,
        &mut |c| bar.set_position(c.min(clocks)),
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
            pruning: result.pruning.map(|stats| PruningReport {
                stats,
                fraction_num: design.fraction().num(),
            }),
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
