//! `eval --report`: the paper's tables beside ours, as Markdown, and the
//! plots (repeatability curves, pruning maps, power bars) as PNG.
//!
//! Plots are drawn with plotters into memory and labelled with the bundled
//! DejaVu Sans subset (`assets/`), so they need no font on the machine.

mod plots;

pub use plots::{power_plot, pruning_map, repeatability_plot, stage_plot, sweep_plot};

use crate::design::{Arch, Fraction};
use crate::eval::{Policy, Set, SetResult, SweepPoint};
use crate::power::ArchPower;
use anyhow::{Context, Result};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// The paper's figures (Lam, Bijarniya, Wu), per set.
pub struct Paper {
    pub set: &'static str,
    /// Table II: share of pruned pixels, percent.
    pub pruned_percent: f64,
    /// Table IV: power reduction of the proposed architecture, percent.
    pub power_reduction_percent: f64,
}

pub const PAPER: [Paper; 4] = [
    Paper {
        set: "bikes",
        pruned_percent: 94.46,
        power_reduction_percent: 13.23,
    },
    Paper {
        set: "leuven",
        pruned_percent: 92.01,
        power_reduction_percent: 10.44,
    },
    Paper {
        set: "trees",
        pruned_percent: 68.38,
        power_reduction_percent: 7.55,
    },
    Paper {
        set: "ubc",
        pruned_percent: 88.21,
        power_reduction_percent: 10.07,
    },
];

/// The paper's average |delta r| over all sets (Table I).
pub const PAPER_AVG_DELTA_R: f64 = 0.00485;

fn paper(set: &str) -> Option<&'static Paper> {
    PAPER.iter().find(|p| p.set == set)
}

/// Everything a report is made of.
pub struct Inputs<'a> {
    /// The command line that made it.
    pub command: String,
    pub size: String,
    pub epsilon: f64,
    pub sets: &'a [Set],
    pub results: &'a [SetResult],
    /// Power of img1 per set (under the first policy), when measured.
    pub power: &'a [(String, Vec<ArchPower>)],
    /// The same at the gate level for the register build, when asked for.
    pub power_registers: &'a [(String, Vec<ArchPower>)],
    pub clock_mhz: f64,
    /// The pruning fraction of the proposed architectures.
    pub fraction: Fraction,
    /// The prune-fraction sweep, when asked for.
    pub sweep: &'a [SweepPoint],
}

pub fn policy_label(p: Policy) -> String {
    match p {
        Policy::Absolute(t) => format!("T = {t} for every image"),
        Policy::Relative(f) => format!("T = {f} x each image's maximum R"),
    }
}

fn policy_file(p: Policy) -> String {
    match p {
        Policy::Absolute(t) => format!("repeatability-t{t}.png"),
        Policy::Relative(f) => format!("repeatability-rel{f}.png"),
    }
}

/// Table I under one policy, as Markdown.
pub fn table_one(results: &[SetResult], policy: Policy) -> String {
    let mut s = String::from(
        "| set | corners img1 conv / prop / exact | proposed abs(dr) max / min / avg | exact abs(dr) max / min / avg |\n|---|---|---|---|\n",
    );
    for r in results.iter().filter(|r| r.policy == policy) {
        let [c, p, e] = r.corners_img1;
        let [a, b, m] = r.delta_proposed;
        let [d, f, g] = r.delta_exact;
        let _ = writeln!(
            s,
            "| {} | {c} / {p} / {e} | {a:.5} / {b:.5} / {m:.5} | {d:.5} / {f:.5} / {g:.5} |",
            r.set
        );
    }
    s
}

/// Table II, ours beside the paper's.
pub fn table_two(results: &[SetResult], policy: Policy) -> String {
    let mut s = String::from("| set | pruned (ours) | pruned (paper) |\n|---|---:|---:|\n");
    for r in results.iter().filter(|r| r.policy == policy) {
        let theirs = paper(&r.set).map_or("-".into(), |p| format!("{:.2} %", p.pruned_percent));
        let _ = writeln!(s, "| {} | {:.2} % | {theirs} |", r.set, r.pruned_percent);
    }
    s
}

/// The prune-fraction sweep: per set and fraction, the pruned share, the
/// repeatability change and the power saving.
pub fn sweep_table(points: &[SweepPoint]) -> String {
    let level = points.iter().find_map(|p| p.power_level).unwrap_or("none");
    let mut s = format!(
        "| set | F (num/4096) | pruned | mean abs(dr) | max abs(dr) | saving, proposed ({level}) | saving, exact ({level}) | saving, gated ({level}) |\n|---|---:|---:|---:|---:|---:|---:|---:|\n"
    );
    for p in points {
        let saving = |i: usize| {
            p.saving_percent
                .map_or("-".into(), |v| format!("{:.2} %", v[i]))
        };
        let _ = writeln!(
            s,
            "| {} | {:.4} ({}) | {:.2} % | {:.5} | {:.5} | {} | {} | {} |",
            p.set,
            p.fraction,
            p.fraction_num,
            p.pruned_percent,
            p.delta_mean,
            p.delta_max,
            saving(0),
            saving(1),
            saving(2)
        );
    }
    s
}

/// Table IV, ours (RTL and gate level) beside the paper's.
pub fn table_four(power: &[(String, Vec<ArchPower>)]) -> String {
    let mut s = String::from(
        "| set | conventional mW RTL / gate | proposed mW RTL / gate | reduction RTL / gate | exact reduction RTL / gate | gated reduction RTL / gate | paper reduction |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    let mw = |p: Option<&ArchPower>| {
        let rtl = p
            .and_then(|p| p.rtl.as_ref())
            .map_or("-".into(), |r| format!("{:.3}", r.total_mw));
        let gate = p
            .and_then(|p| p.gate.as_ref())
            .map_or("-".into(), |g| format!("{:.3}", g.total_mw));
        format!("{rtl} / {gate}")
    };
    let cut = |p: Option<&ArchPower>| {
        let f = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.2} %"));
        format!(
            "{} / {}",
            f(p.and_then(|p| p.rtl_reduction_percent)),
            f(p.and_then(|p| p.gate_reduction_percent))
        )
    };
    for (set, results) in power {
        let get = |a: &str| results.iter().find(|r| r.arch == a);
        let theirs = paper(set).map_or("-".into(), |p| {
            format!("{:.2} %", p.power_reduction_percent)
        });
        let _ = writeln!(
            s,
            "| {set} | {} | {} | {} | {} | {} | {theirs} |",
            mw(get(Arch::Conventional.name())),
            mw(get(Arch::Proposed.name())),
            cut(get(Arch::Proposed.name())),
            cut(get(Arch::ProposedExact.name())),
            cut(get(Arch::ProposedGated.name())),
        );
    }
    s
}

const SWEEP_FILE: &str = "fraction-sweep.png";

fn pruning_file(set: &str) -> String {
    format!("pruning-{set}.png")
}

fn stage_file(set: &str) -> String {
    format!("power-stages-{set}.png")
}

/// Creates `dir` if missing and checks every file a report of `sets` under
/// `policies` (with power or not, with a prune-fraction sweep or not)
/// writes into it, before anything is computed or written: existing files
/// are replaced only with `force`.
pub fn check(
    dir: &Path,
    sets: &[String],
    policies: &[Policy],
    power: bool,
    sweep: bool,
    force: bool,
) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!("--report {} is not a folder", dir.display());
    }
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut names: Vec<String> = policies.iter().map(|&p| policy_file(p)).collect();
    names.extend(sets.iter().map(|s| pruning_file(s)));
    if power {
        names.push("power.png".into());
        names.extend(sets.iter().map(|s| stage_file(s)));
    }
    if sweep {
        names.push(SWEEP_FILE.into());
    }
    names.push("report.md".into());
    let mut outputs = crate::io::Outputs::new([]);
    for name in names {
        outputs.check("--report", &dir.join(name), force)?;
    }
    Ok(())
}

/// Writes `report.md` and its plots into `dir` after [`check`]ing them all;
/// existing files are replaced only with `force`. Returns the files written.
pub fn write(dir: &Path, inp: &Inputs, force: bool) -> Result<Vec<PathBuf>> {
    let md_path = dir.join("report.md");
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    let mut policies: Vec<Policy> = Vec::new();
    for r in inp.results {
        if !policies.contains(&r.policy) {
            policies.push(r.policy);
        }
    }
    let mut md = String::new();
    let _ = writeln!(md, "# harris-hdl evaluation report\n");
    let _ = writeln!(
        md,
        "Made by `{}`: images resized to {} (triangle filter), steady state (each image streamed as two identical frames), match tolerance epsilon = {} px, model engine (bit-exact with the hardware).\n",
        inp.command, inp.size, inp.epsilon
    );
    for &p in &policies {
        let _ = writeln!(md, "## Table I: repeatability, {}\n", policy_label(p));
        md += &table_one(inp.results, p);
        let _ = writeln!(
            md,
            "\nPaper: average abs(dr) {PAPER_AVG_DELTA_R} (its threshold is not stated; it reports 477 to 798 corners per image).\n"
        );
        let name = policy_file(p);
        let _ = writeln!(md, "![repeatability]({name})\n");
        files.push((name, repeatability_plot(inp.results, p)?));
    }
    let _ = writeln!(
        md,
        "## Table II: pruned centres of img1 (proposed, {})\n",
        policy_label(policies[0])
    );
    md += &table_two(inp.results, policies[0]);
    md += "\nPruning maps (pruned centres tinted blue):\n\n";
    for set in inp.sets {
        let t = crate::eval::threshold_for(&set.images[0], policies[0]);
        let name = pruning_file(&set.name);
        let _ = writeln!(md, "![{} pruning]({name})", set.name);
        files.push((name, pruning_map(set, t, inp.fraction)?));
    }
    md += "\n";
    if !inp.power.is_empty() {
        let _ = writeln!(
            md,
            "## Table IV: dynamic power of img1 at {} MHz ({})\n",
            inp.clock_mhz,
            policy_label(policies[0])
        );
        md += &table_four(inp.power);
        md += "\nPaper (Quartus Power Analyzer, whole device): Bikes 144.39 -> 125.29 mW. Ours: core dynamic power only, estimated from switching activity (RTL: register and port toggles; gate level: the yosys Cyclone V netlist, net toggles weighted by fanout); coefficients in `src/power/`. Quartus adds real routing, the clock tree, I/O and static power.\n\n";
        if !inp.power_registers.is_empty() {
            md += "### The register build, like for like with the paper (gate level)\n\n";
            md += "The four row buffers and the two NMS score rows built from flip-flops (`--row-buffers registers`), as the paper's design evidently had them; the rest of the design and the rule of the estimate are the same.\n\n";
            md += &table_four(inp.power_registers);
            md += "\n";
        }
        md += "![power](power.png)\n\n";
        files.push(("power.png".into(), power_plot(inp.power, inp.clock_mhz)?));
        for (set, results) in inp.power {
            let name = stage_file(set);
            let _ = writeln!(md, "![{set} per stage]({name})");
            files.push((name, stage_plot(set, results)?));
        }
        md += "\n";
        for (set, results) in inp.power {
            let _ = writeln!(md, "### {set} img1, per stage\n");
            md += &crate::power::markdown(results);
            md += "\n";
        }
    }
    let names: Vec<String> = inp.sets.iter().map(|s| s.name.clone()).collect();
    if !inp.sweep.is_empty() {
        md += "## Choosing the fraction: the prune-fraction sweep\n\n";
        let _ = writeln!(
            md,
            "img1 of each set, {}; power at {} MHz. A larger fraction prunes more and saves more power, at the cost of repeatability.\n",
            policy_label(policies[0]),
            inp.clock_mhz
        );
        md += &sweep_table(inp.sweep);
        let _ = writeln!(md, "\n![fraction sweep]({SWEEP_FILE})\n");
        files.push((SWEEP_FILE.into(), sweep_plot(inp.sweep)?));
    }
    check(
        dir,
        &names,
        &policies,
        !inp.power.is_empty(),
        !inp.sweep.is_empty(),
        force,
    )?;
    let mut written = Vec::new();
    for (name, bytes) in files {
        let path = dir.join(name);
        crate::io::write_new(&path, &bytes, force)?;
        written.push(path);
    }
    crate::io::write_new(&md_path, md.as_bytes(), force)?;
    written.push(md_path);
    Ok(written)
}
