//! `harris-hdl detect`: the corners of images streamed through one core on
//! one engine.

use super::DesignArgs;
use anyhow::Result;
use harris_hdl::design::{Arch, Design, Interface, Pruning};
use harris_hdl::engine::{self, Engine};
use harris_hdl::export::testbench::MAX_GAPS;
use harris_hdl::io;
use harris_hdl::model::{Corner, Frame, Image};
use indicatif::ProgressBar;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Options of `detect`.
#[derive(clap::Args)]
pub struct DetectArgs {
    /// Images to read (PNG, JPEG, PGM/PPM), converted to 8-bit gray; several
    /// stream back to back through one core, as video.
    #[arg(required = true, num_args = 1..)]
    pub images: Vec<PathBuf>,
    /// What computes the corners: the integer model, or the native
    /// simulation of the rust-hdl top level.
    #[arg(long, value_enum, default_value_t = Engine::Model)]
    pub engine: Engine,
    /// Architecture: the conventional pipeline, or the proposed low-power
    /// one in the paper's mode or in the exact mode.
    #[arg(long, value_enum, default_value_t = Arch::Conventional)]
    pub arch: Arch,
    /// The ports the hardware engines drive: the core's own, or the
    /// Avalon or AXI wrapped top (video in, records out, registers); the
    /// corners are the same.
    #[arg(long, value_enum, default_value_t = Interface::Raw)]
    pub interface: Interface,
    /// Proposed architectures: start from reset with the first image
    /// instead of after one unreported copy of it (steady state, as with
    /// video: each frame prunes with the previous frame's maximum).
    #[arg(long)]
    pub cold: bool,
    /// The largest frame the core takes, WIDTHxHEIGHT [default: the
    /// largest width and height of the images].
    #[arg(long, value_name = "WxH", value_parser = super::parse_size)]
    pub max_size: Option<(usize, usize)>,
    /// Probability that the source idles one clock before each pixel
    /// (0 ..= 0.9; the corners do not change; the model ignores it).
    #[arg(long, value_name = "P", default_value_t = 0.0)]
    pub gaps: f64,
    /// Probability that the event sink stalls (holds `event_ready` low) in
    /// each clock (0 ..= 0.9; the corners do not change; the model ignores
    /// it).
    #[arg(long, value_name = "P", default_value_t = 0.0)]
    pub backpressure: f64,
    /// Seed of the idle clocks and the stalls.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Corner threshold T: a corner needs a response R > T (0 ..= 4294967295).
    #[arg(long, default_value_t = 1_000_000)]
    pub threshold: u32,
    /// Print one JSON object per image on stdout, one per line, instead of
    /// the summary.
    #[arg(long)]
    pub json: bool,
    /// Write the image with the corners marked to this PNG file (one image).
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

/// Detects the corners of each image and prints them.
pub fn run(args: &DetectArgs) -> Result<()> {
    let mut outputs = io::Outputs::new(args.images.iter().map(PathBuf::as_path));
    if let Some(out) = &args.overlay {
        if args.images.len() > 1 {
            anyhow::bail!(
                "--overlay takes one image; {} were given",
                args.images.len()
            );
        }
        outputs.check("--overlay", out, args.force)?;
    }
    for (name, p) in [("--gaps", args.gaps), ("--backpressure", args.backpressure)] {
        if !(0.0..=MAX_GAPS).contains(&p) {
            anyhow::bail!("{name} {p} is not a probability in 0 ..= {MAX_GAPS}");
        }
    }
    let images = args
        .images
        .iter()
        .map(|p| io::load_gray(p))
        .collect::<Result<Vec<_>>>()?;
    let (w, h) = args.max_size.unwrap_or_else(|| {
        let w = images.iter().map(|i| i.width).max().unwrap_or(0);
        let h = images.iter().map(|i| i.height).max().unwrap_or(0);
        (w, h)
    });
    let design = args
        .design
        .design(args.arch, w, h)?
        .with_interface(args.interface);
    for (img, path) in images.iter().zip(&args.images) {
        design
            .check_fits(img.width, img.height)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    }
    // The proposed architectures start in steady state: one unreported copy
    // of the first image first, unless --cold.
    let warm = engine::frames_streamed(&design, args.cold) - 1;
    let frames: Vec<&Image> = std::iter::repeat_n(&images[0], warm)
        .chain(&images)
        .collect();
    let start = Instant::now();
    let clocks: u64 = frames.iter().map(|i| (i.width * i.height) as u64).sum();
    let bar = match args.engine {
        Engine::Rtl => super::bar(
            clocks,
            "rtl simulation {bar:40} {pos}/{len} clocks, {per_sec}, eta {eta}",
        ),
        Engine::Model | Engine::Verilator => ProgressBar::hidden(),
    };
    let traffic = harris_hdl::sim::Traffic {
        gaps: args.gaps,
        backpressure: args.backpressure,
        seed: args.seed,
    };
    let run = engine::run_with_traffic(
        args.engine,
        &design,
        &frames,
        args.threshold,
        traffic,
        &mut |c| bar.set_position(c.min(clocks)),
    )?;
    bar.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    for ((img, path), result) in images.iter().zip(&args.images).zip(&run.frames[warm..]) {
        report(args, &design, img, path, result, seconds)?;
    }
    Ok(())
}

/// Prints the result of one image (and writes its overlay).
fn report(
    args: &DetectArgs,
    design: &Design,
    img: &Image,
    path: &Path,
    result: &Frame,
    seconds: f64,
) -> Result<()> {
    let corners = &result.corners;
    if let Some(out) = &args.overlay {
        io::write_new(out, &io::overlay_png(img, corners)?, args.force)?;
    }
    if args.json {
        let report = DetectReport {
            width: img.width,
            height: img.height,
            arch: args.arch.name(),
            engine: args.engine.name(),
            threshold: args.threshold,
            corners,
            pruning: result.pruning.map(|stats| PruningReport {
                stats,
                fraction_num: design.fraction().num(),
            }),
        };
        println!("{}", serde_json::to_string(&report)?);
    } else {
        println!(
            "{}: {} x {}, {} architecture, {} engine, T = {}: {} corners in {:.3} s",
            path.display(),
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
