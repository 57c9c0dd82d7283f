//! `harris-hdl eval`: repeatability, pruning and power on the Oxford sets.

use super::DesignArgs;
use anyhow::{Result, bail};
use harris_hdl::design::{Arch, RowBuffers};
use harris_hdl::power;
use std::path::PathBuf;

/// Options of `eval`.
#[derive(clap::Args)]
pub struct EvalArgs {
    /// Folder with one subfolder per set (img1..img6, H1to2p..H1to6p).
    #[arg(long, value_name = "DIR")]
    pub dataset: PathBuf,
    /// Sets to evaluate, comma-separated folder names (a repeated one counts once).
    #[arg(long, default_value = "bikes,leuven,trees,ubc", value_delimiter = ',')]
    pub sets: Vec<String>,
    /// Size the images are resized to (triangle filter), WIDTHxHEIGHT or
    /// `native`.
    #[arg(long, default_value = "640x480")]
    pub size: String,
    /// One absolute threshold T for every image.
    #[arg(long)]
    pub threshold: Option<u32>,
    /// T = F times each image's maximum R. Without either option both
    /// policies are reported (T = 1000000 and F = 0.01).
    #[arg(long, value_name = "F")]
    pub relative_threshold: Option<f64>,
    /// Match tolerance in pixels (0 < epsilon <= 16).
    #[arg(long, default_value_t = 2.5)]
    pub epsilon: f64,
    /// Print exactly one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    /// Power of each set's img1 (Table IV) at this level [default: both
    /// with --report, none without].
    #[arg(long, value_enum)]
    pub power: Option<harris_hdl::power::Level>,
    /// No power columns, even with --report.
    #[arg(long, conflicts_with = "power")]
    pub no_power: bool,
    /// Engine that counts the RTL estimate's toggles.
    #[arg(long, value_enum, default_value_t = harris_hdl::power::Engine::Verilator)]
    pub power_engine: harris_hdl::power::Engine,
    /// Also the gate-level power of the register build (row buffers and NMS
    /// score rows in flip-flops, as in the paper's design): a second Table
    /// IV, like for like with the paper's. Slow: its netlists have some
    /// 60,000 flip-flops (built once each, then cached; the conventional
    /// one at 640x480 took 37 minutes on a 2-core machine).
    #[arg(long)]
    pub register_build: bool,
    /// Clock of the power estimate.
    #[arg(long, default_value_t = 65.0)]
    pub clock_mhz: f64,
    /// Write a Markdown report with PNG plots into this folder.
    #[arg(long, value_name = "OUT_DIR")]
    pub report: Option<PathBuf>,
    /// Also sweep these prune fractions (comma-separated, each 0 < F < 1):
    /// per set and fraction, the pruned share, the mean and maximum
    /// |delta r| of the proposed architecture and, with power, its saving.
    #[arg(long, value_name = "F,F,...", value_delimiter = ',', value_parser = super::parse_fraction)]
    pub prune_fractions: Vec<harris_hdl::design::Fraction>,
    /// Replace the files of an earlier report.
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub design: DesignArgs,
}

/// Evaluates the sets and prints (or writes) the tables.
pub fn run(args: &EvalArgs) -> Result<()> {
    use harris_hdl::eval::{self as ev, Policy};
    let size = if args.size == "native" {
        None
    } else {
        Some(super::parse_size(&args.size).map_err(anyhow::Error::msg)?)
    };
    if let Some(f) = args.relative_threshold
        && !(0.0..=1.0).contains(&f)
    {
        bail!("--relative-threshold {f} is not a fraction in 0 ..= 1");
    }
    if !(args.epsilon > 0.0 && args.epsilon <= ev::MAX_EPSILON) {
        bail!(
            "--epsilon {} is not a distance in pixels, 0 < epsilon <= {}",
            args.epsilon,
            ev::MAX_EPSILON
        );
    }
    let mut set_names: Vec<String> = Vec::new();
    for name in &args.sets {
        ev::check_set_name(name)?;
        if !set_names.contains(name) {
            set_names.push(name.clone());
        }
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
    if args.register_build {
        if level.is_none() {
            bail!("--register-build measures power: give --power or --report");
        }
        if args.design.row_buffers == RowBuffers::Registers {
            bail!(
                "--register-build: the build is the register build already (--row-buffers registers)"
            );
        }
    }
    if let Some(dir) = &args.report {
        harris_hdl::report::check(
            dir,
            &set_names,
            &policies,
            level.is_some(),
            !args.prune_fractions.is_empty(),
            args.force,
        )?;
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    // Progress steps: one per estimate (an architecture at a level).
    let levels = match level {
        None => 0,
        Some(harris_hdl::power::Level::Both) => 2,
        Some(_) => 1,
    };
    let power_steps = Arch::ALL.len() * levels;
    let sweep_steps = args.prune_fractions.len() * (1 + power_steps);
    let register_steps = if args.register_build {
        Arch::ALL.len()
    } else {
        0
    };
    let bar = super::bar(
        (set_names.len() * (policies.len() + power_steps + sweep_steps + register_steps)) as u64,
        "eval {bar:30} {pos}/{len} {msg} [{elapsed}]",
    );
    let fraction = args.design.prune_fraction;
    let settings = level.map(|level| power::Settings {
        level,
        clock_mhz: args.clock_mhz,
        engine: args.power_engine,
        vcd: None,
        breakdown: false,
    });
    let mut results = Vec::new();
    let mut sets = Vec::new();
    let mut power = Vec::new();
    let mut power_registers = Vec::new();
    let mut sweep = Vec::new();
    for name in &set_names {
        bar.set_message(name.clone());
        let set = ev::load_set(&args.dataset, name, size)
            .map_err(|e| anyhow::anyhow!("set {name}: {e:#}"))?;
        for &p in &policies {
            results.push(ev::evaluate(&set, p, args.epsilon, fraction, threads));
            bar.inc(1);
        }
        if let Some(settings) = settings {
            let img = &set.images[0];
            let t = ev::threshold_for(img, policies[0]);
            let mut started = false;
            let designs = args.design.designs(&Arch::ALL, img.width, img.height)?;
            let p = power::compare(img, &designs, t, settings, |what| {
                if started {
                    bar.inc(1);
                }
                started = true;
                bar.set_message(format!("{name}: power, {what}"));
            })
            .map_err(|e| anyhow::anyhow!("set {name}: {e:#}"))?;
            bar.inc(1);
            power.push((name.clone(), p));
            if args.register_build {
                let registers = DesignArgs {
                    row_buffers: RowBuffers::Registers,
                    ..args.design
                };
                let designs = registers.designs(&Arch::ALL, img.width, img.height)?;
                let settings = power::Settings {
                    level: power::Level::Gate,
                    ..settings
                };
                let p = power::compare(img, &designs, t, settings, |what| {
                    bar.set_message(format!("{name}: power, register build, {what}"));
                })
                .map_err(|e| anyhow::anyhow!("set {name}: {e:#}"))?;
                bar.inc(register_steps as u64);
                power_registers.push((name.clone(), p));
            }
        }
        for &f in &args.prune_fractions {
            bar.set_message(format!("{name}: F = {}", f.value()));
            let r = ev::evaluate(&set, policies[0], args.epsilon, f, threads);
            bar.inc(1);
            let mut point = ev::SweepPoint::new(&r, f);
            if let (Some(settings), Some((_, main))) = (settings, power.last()) {
                // At `--prune-fraction`'s own fraction, Table IV's estimates
                // of this set. (Even the conventional top is measured again
                // at another: its registered `prune_num` input differs.)
                let p = if f == fraction {
                    bar.inc(power_steps as u64);
                    main.clone()
                } else {
                    let img = &set.images[0];
                    let designs = DesignArgs {
                        prune_fraction: f,
                        ..args.design
                    }
                    .designs(&Arch::ALL, img.width, img.height)?;
                    let t = ev::threshold_for(img, policies[0]);
                    power::compare(img, &designs, t, settings, |_| bar.inc(1))
                        .map_err(|e| anyhow::anyhow!("set {name}: {e:#}"))?
                };
                let gate = settings.level != power::Level::Rtl;
                let saving = |a: &power::ArchPower| {
                    if gate {
                        a.gate_reduction_percent
                    } else {
                        a.rtl_reduction_percent
                    }
                };
                point.saving_percent =
                    (|| Some([saving(&p[1])?, saving(&p[2])?, saving(&p[3])?]))();
                point.power_level = Some(if gate { "gate" } else { "rtl" });
            }
            sweep.push(point);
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
                power_registers: &power_registers,
                clock_mhz: args.clock_mhz,
                fraction,
                sweep: &sweep,
            },
            args.force,
        )?;
        eprintln!("wrote {} files into {}", written.len(), dir.display());
    }
    if args.json {
        let mut v = serde_json::json!({ "epsilon": args.epsilon, "size": args.size, "results": results, "power": power });
        if args.register_build {
            v["power_registers"] = serde_json::to_value(&power_registers)?;
        }
        if !sweep.is_empty() {
            v["sweep"] = serde_json::to_value(&sweep)?;
        }
        println!("{v}");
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
    if !power_registers.is_empty() {
        println!("Table IV, register build (gate level):");
        println!("{}", report::table_four(&power_registers));
    }
    if !sweep.is_empty() {
        println!(
            "Prune-fraction sweep, img1, {}:",
            report::policy_label(policies[0])
        );
        println!("{}", report::sweep_table(&sweep));
    }
    Ok(())
}
