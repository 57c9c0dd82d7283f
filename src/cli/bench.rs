//! `harris-hdl bench`: the speed of an engine.

use super::DesignArgs;
use anyhow::Result;
use harris_hdl::design::Arch;
use harris_hdl::engine::Engine;
use harris_hdl::io;
use indicatif::ProgressBar;
use std::path::PathBuf;

/// Options of `bench`.
#[derive(clap::Args)]
pub struct BenchArgs {
    /// Engine to measure.
    #[arg(long, value_enum, default_value_t = Engine::Model)]
    pub engine: Engine,
    #[command(flatten)]
    pub tops: super::TopsArgs,
    /// Frame size, WIDTHxHEIGHT.
    #[arg(long, default_value = "640x480", value_parser = super::parse_size)]
    pub size: (usize, usize),
    /// Frames per run [default: 50 model, 1 rtl, 10 verilator].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=100000))]
    pub frames: Option<u32>,
    /// Rounds: each runs every top once, each round starting one top later
    /// (so that no top always runs after the same one), and each top's
    /// fastest run is reported (a shared machine's other jobs only slow
    /// runs down).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=100))]
    pub rounds: u32,
    /// Threshold T.
    #[arg(long, default_value_t = 1_000_000)]
    pub threshold: u32,
    /// Print one JSON object per run.
    #[arg(long)]
    pub json: bool,
    /// Also write the benchmark image (the bundled camera, resized) as PNG.
    #[arg(long, value_name = "OUT.png")]
    pub save_image: Option<PathBuf>,
    /// Replace the --save-image file if it exists.
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Runs and prints the benchmarks.
pub fn run(args: &BenchArgs) -> Result<()> {
    let (w, h) = args.size;
    if let Some(out) = &args.save_image {
        io::Outputs::new([]).check("--save-image", out, args.force)?;
    }
    let img = harris_hdl::bench::bench_image(w, h)?;
    if let Some(out) = &args.save_image {
        let png = image::GrayImage::from_raw(w as u32, h as u32, img.pixels.clone()).expect("size");
        let mut bytes = Vec::new();
        png.write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )?;
        io::write_new(out, &bytes, args.force)?;
    }
    let frames = args
        .frames
        .map_or(harris_hdl::bench::default_frames(args.engine), |f| {
            f as usize
        });
    let designs = args.tops.designs(&args.design, w, h)?;
    let mut runs = Vec::new();
    for round in 0..args.rounds {
        let mut results = Vec::new();
        for k in 0..designs.len() {
            let i = (round as usize + k) % designs.len();
            let design = &designs[i];
            let clocks = (w * h * frames) as u64;
            let bar = if args.engine == Engine::Rtl {
                let of = if args.rounds > 1 {
                    format!(" (round {} of {})", round + 1, args.rounds)
                } else {
                    String::new()
                };
                super::bar(
                    clocks,
                    &format!("rtl {{bar:40}} {{pos}}/{{len}} clocks, {{per_sec}}{of}"),
                )
            } else {
                ProgressBar::hidden()
            };
            let r = harris_hdl::bench::bench(
                args.engine,
                design,
                &img,
                frames,
                args.threshold,
                &mut |c| bar.set_position(c.min(clocks)),
            )?;
            results.push((i, r));
            bar.finish_and_clear();
        }
        // In the tops' own order, as `fastest` takes each round.
        results.sort_by_key(|(i, _)| *i);
        runs.push(results.into_iter().map(|(_, r)| r).collect());
    }
    for r in harris_hdl::bench::fastest(runs) {
        if args.json {
            println!("{}", serde_json::to_string(&r)?);
        } else {
            let clocks = r
                .clocks_per_s
                .map_or(String::new(), |c| format!(", {:.0} clocks/s", c));
            let best = if r.rounds > 1 {
                format!(" (fastest of {} rounds)", r.rounds)
            } else {
                String::new()
            };
            let ratio = match r.vs_conventional {
                Some(v) if r.arch != Arch::Conventional.name() => {
                    format!(", {v:.3} x conventional")
                }
                _ => String::new(),
            };
            println!(
                "{} {}{} {}x{}: {} frames in {:.3} s{best}: {:.1} frames/s, {:.1} Mpixel/s{}{ratio}",
                r.engine,
                r.arch,
                r.interface.map_or(String::new(), |i| format!(" {i}")),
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
