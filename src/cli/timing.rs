//! `harris-hdl timing`: post-route Fmax on the open ECP5 flow, per seed.

use super::DesignArgs;
use anyhow::{Result, bail};
use harris_hdl::timing::{self, TARGET_MHZ, Tools};
use std::path::PathBuf;

/// Options of `timing`.
#[derive(clap::Args)]
pub struct TimingArgs {
    #[command(flatten)]
    pub tops: super::TopsArgs,
    /// The largest frame the core takes, WIDTHxHEIGHT (1920x1080 is 1080p60
    /// at 150 MHz).
    #[arg(long, value_name = "WxH", default_value = "640x480", value_parser = super::parse_size)]
    pub max_size: (usize, usize),
    /// Placement seeds to route, 1 ..= N (the median is the figure to quote).
    #[arg(long, value_name = "N", default_value_t = 3, value_parser = clap::value_parser!(u64).range(1..=99))]
    pub seeds: u64,
    /// The weight of timing in nextpnr's heap placer
    /// (`--placer-heap-timingweight`; nextpnr's own default is 10).
    #[arg(long, value_name = "N", default_value_t = timing::PLACER_TIMING_WEIGHT, value_parser = clap::value_parser!(u32).range(1..=10000))]
    pub placer_timing_weight: u32,
    /// Also pack each routed design into an ECP5 bitstream (ecppack) in
    /// this folder, as `<top>-<WxH>-seed<N>.bit`.
    #[arg(long, value_name = "DIR")]
    pub bitstream: Option<PathBuf>,
    /// Replace bitstreams already in the `--bitstream` folder.
    #[arg(long)]
    pub force: bool,
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Synthesises, places and routes each design and prints the table.
pub fn run(args: &TimingArgs) -> Result<()> {
    let (w, h) = args.max_size;
    let designs = args.tops.designs(&args.design, w, h)?;
    let seeds: Vec<u64> = (1..=args.seeds).collect();
    if let Some(dir) = &args.bitstream {
        if dir.exists() && !dir.is_dir() {
            bail!("--bitstream: {} is not a folder", dir.display());
        }
        for d in &designs {
            for s in &seeds {
                let bit = dir.join(format!("{}-seed{s}.bit", timing::stem(d)));
                if bit.exists() && !args.force {
                    bail!(
                        "--bitstream: {} exists (--force replaces it)",
                        bit.display()
                    );
                }
            }
        }
        std::fs::create_dir_all(dir)
            .map_err(|e| anyhow::anyhow!("--bitstream: cannot create {}: {e}", dir.display()))?;
    }
    let tools = Tools::get(&mut |line| eprintln!("harris-hdl: {line}"))?;
    let bar = super::bar(
        designs.len() as u64 * (1 + args.seeds),
        "yosys + nextpnr {bar:20} {pos}/{len} {msg} [{elapsed}]",
    );
    let mut results = Vec::new();
    for d in &designs {
        bar.set_message(d.label());
        let tick = || bar.inc(1);
        results.push(timing::time(
            &tools,
            d,
            &seeds,
            args.placer_timing_weight,
            args.bitstream.as_deref(),
            &tick,
        )?);
    }
    bar.finish_and_clear();
    if args.json {
        println!(
            "{}",
            serde_json::json!({
                "tools": timing::PACKAGES,
                "placer_timing_weight": args.placer_timing_weight,
                "results": results
            })
        );
        return Ok(());
    }
    println!(
        "ECP5 LFE5U-85F speed 6 ({} synth_ecp5, {} at {TARGET_MHZ} MHz, \
         placer timing weight {}), frames up to {w} x {h}, {} interface:",
        timing::PACKAGES[0],
        timing::PACKAGES[1],
        args.placer_timing_weight,
        args.tops.interface.name()
    );
    let seed_cols: Vec<String> = seeds.iter().map(|s| format!("seed {s}")).collect();
    println!(
        "| architecture | {} | median | critical path |",
        seed_cols.join(" | ")
    );
    println!("|---|{}---|---|", "---|".repeat(seeds.len()));
    for r in &results {
        let mhz: Vec<String> = r.seeds_mhz.iter().map(|m| format!("{m:.1}")).collect();
        println!(
            "| {} | {} | {:.1} MHz | {} |",
            r.arch,
            mhz.join(" | "),
            r.median_mhz,
            r.critical_path
        );
    }
    for r in &results {
        for b in &r.bitstreams {
            println!("bitstream: {}", b.display());
        }
    }
    println!(
        "Post-route on an open ECP5 flow, not a Cyclone V figure: Quartus is the authority there."
    );
    Ok(())
}
