//! `harris-hdl area`: yosys's Cyclone V synthesis and the area table.

use super::DesignArgs;
use anyhow::Result;

/// Options of `area`.
#[derive(clap::Args)]
pub struct AreaArgs {
    #[command(flatten)]
    pub tops: super::TopsArgs,
    /// The largest frame the core takes, WIDTHxHEIGHT (the depth of the
    /// row buffers; 640x480 is the paper's).
    #[arg(long, value_name = "WxH", default_value = "640x480", value_parser = super::parse_size)]
    pub max_size: (usize, usize),
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    /// Keep each stage a module of its own and estimate it alone (see
    /// `harris_hdl::area`): the stages' ALMs beside the tops' sums.
    #[arg(long)]
    pub by_stage: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Synthesises and prints the area table.
pub fn run(args: &AreaArgs) -> Result<()> {
    let designs = args
        .tops
        .designs(&args.design, args.max_size.0, args.max_size.1)?;
    let bar = super::bar(designs.len() as u64, "yosys {bar:20} {pos}/{len} {msg}");
    let mut results = Vec::new();
    for d in &designs {
        bar.set_message(d.arch().name());
        results.push(if args.by_stage {
            harris_hdl::area::by_stage(d)?
        } else {
            harris_hdl::area::synthesise(d)?
        });
        bar.inc(1);
    }
    bar.finish_and_clear();
    if args.json {
        println!("{}", serde_json::json!({ "results": results }));
        return Ok(());
    }
    println!(
        "yosys synth_intel_alm -family cyclonev{}, frames up to {} x {}, {} interface:",
        if args.by_stage {
            ", each stage kept a module of its own"
        } else {
            ""
        },
        args.max_size.0,
        args.max_size.1,
        args.tops.interface.name()
    );
    println!("| architecture | ALMs (estimate) | LUT cells | FFs | M10K | DSP blocks |");
    println!("|---|---|---|---|---|---|");
    for r in &results {
        println!(
            "| {} | {} | {} | {} | {} | {} |",
            r.arch, r.alm_estimate, r.luts, r.ffs, r.m10k, r.dsp
        );
    }
    if args.by_stage {
        print_stages(&results);
    }
    println!(
        "ALMs ~= max(ALUT6 + ceil((ALUT2..5 + ALUT_ARITH) / 2), ceil(FF / 4)), a lower bound:\n\
         Quartus packs differently and is the authority."
    );
    Ok(())
}

/// The stages' ALM estimates, one column per top (a stage a top lacks is
/// blank).
fn print_stages(results: &[harris_hdl::area::Area]) {
    let mut names: Vec<&str> = Vec::new();
    for r in results {
        for &k in r.stages.iter().flat_map(|s| s.keys()) {
            if !names.contains(&k) {
                names.push(k);
            }
        }
    }
    println!();
    let head: Vec<&str> = results.iter().map(|r| r.arch).collect();
    println!("| stage (ALMs, estimate) | {} |", head.join(" | "));
    println!("|---|{}", "---|".repeat(results.len()));
    for name in names {
        let cells: Vec<String> = results
            .iter()
            .map(|r| {
                r.stages
                    .as_ref()
                    .and_then(|s| s.get(name))
                    .map_or(String::new(), |s| s.alm_estimate.to_string())
            })
            .collect();
        println!("| {name} | {} |", cells.join(" | "));
    }
    println!();
}
