//! `harris-hdl area`: yosys's Cyclone V synthesis and the area table.

use super::DesignArgs;
use anyhow::Result;
use harris_hdl::design::{Arch, Interface};

/// Options of `area`.
#[derive(clap::Args)]
pub struct AreaArgs {
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional, conflicts_with = "all")]
    pub arch: Arch,
    /// All four architectures.
    #[arg(long)]
    pub all: bool,
    /// The ports: the core's own, or the Avalon or AXI wrapped top.
    #[arg(long, value_enum, default_value_t = Interface::Raw)]
    pub interface: Interface,
    /// The largest frame the core takes, WIDTHxHEIGHT (the depth of the
    /// row buffers; 640x480 is the paper's).
    #[arg(long, value_name = "WxH", default_value = "640x480", value_parser = super::parse_size)]
    pub max_size: (usize, usize),
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Synthesises and prints the area table.
pub fn run(args: &AreaArgs) -> Result<()> {
    let designs = args
        .design
        .designs(
            &super::archs(args.arch, args.all),
            args.max_size.0,
            args.max_size.1,
        )?
        .into_iter()
        .map(|d| d.with_interface(args.interface))
        .collect::<Vec<_>>();
    let bar = super::bar(designs.len() as u64, "yosys {bar:20} {pos}/{len} {msg}");
    let mut results = Vec::new();
    for d in &designs {
        bar.set_message(d.arch().name());
        results.push(harris_hdl::area::synthesise(d)?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    if args.json {
        println!("{}", serde_json::json!({ "results": results }));
        return Ok(());
    }
    println!(
        "yosys synth_intel_alm -family cyclonev, frames up to {} x {}, {} interface:",
        args.max_size.0,
        args.max_size.1,
        args.interface.name()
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
