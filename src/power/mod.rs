//! Dynamic power from switching activity (the paper's Table IV), estimated.
//!
//! This module is the RTL estimate; [`gate`] is the gate-level one. The
//! design runs on two identical frames, either as the exported Verilog in
//! Verilator with toggle coverage or natively with the counting probe of
//! [`native`] (the same points, the same names); the counts are zeroed at
//! the first `frame_done`, so they cover the second frame (steady state).
//! Every bit toggle of every net is counted once: at the deepest module
//! where the net is a port or a local signal (a parent's stub wire
//! `child$port` is the child's port again and is skipped). Toggles are
//! grouped by pipeline stage, and turned into energy with the coefficients
//! below, for Cyclone V's 28 nm fabric at its 1.1 V core (`E = C V^2 / 2`
//! per transition):
//!
//! | kind | energy | reasoning |
//! |---|---|---|
//! | logic net bit toggle | 12 fJ | a LUT or flip-flop output with local routing to two or three loads, about 20 fF |
//! | multiplier port bit toggle | 60 fJ | an input bit of a DSP multiplier flips a column of the partial-product array, about five times a net |
//! | block-RAM port bit toggle | 30 fJ | address and data bits drive decoders and bit lines of the M10K, about 2.5 times a net |
//! | flip-flop clock, per flip-flop and clock | 6 fJ | the clock pin and its share of the local clock spine, about 5 fF charged and discharged each cycle |
//!
//! `P = E_frame * f_clk / clocks`. This is an estimate of the core's
//! dynamic power from RTL activity: Quartus's Power Analyzer adds what
//! placement decides (real routing lengths, the global clock tree, I/O) and
//! is the authority; the comparison between architectures at the same clock
//! is what the figure is for.

use crate::design::{Arch, Design};
use crate::model::Image;
use crate::stages::Part;
use crate::top::Top;
use crate::verilator::Flavour;
use anyhow::{Context, Result, bail};
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet};

pub mod gate;
pub mod native;

/// Energy per logic net bit toggle, joules.
pub const E_NET: f64 = 12e-15;
/// Energy per multiplier port bit toggle, joules.
pub const E_DSP: f64 = 60e-15;
/// Energy per block-RAM port bit toggle, joules.
pub const E_RAM: f64 = 30e-15;
/// Clock energy per flip-flop and clock, joules.
pub const E_CLOCK: f64 = 6e-15;

/// One toggle-coverage point: module instance, signal bit, count.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Point {
    pub hier: String,
    pub name: String,
    pub count: u64,
}

/// Parses Verilator's `coverage.dat` (toggle points only).
pub fn parse_coverage(text: &str) -> Vec<Point> {
    let mut out = Vec::new();
    for line in text.lines() {
        let Some(rest) = line.strip_prefix("C '") else {
            continue;
        };
        let Some((keys, count)) = rest.rsplit_once("' ") else {
            continue;
        };
        let Ok(count) = count.trim().parse::<u64>() else {
            continue;
        };
        let (mut hier, mut name, mut page) = (None, None, None);
        for kv in keys.split('\u{1}') {
            if let Some((k, v)) = kv.split_once('\u{2}') {
                match k {
                    "h" => hier = Some(v.to_string()),
                    "o" => name = Some(v.to_string()),
                    "page" => page = Some(v),
                    _ => {}
                }
            }
        }
        if let (Some(hier), Some(name), Some(page)) = (hier, name, page)
            && page.starts_with("v_toggle")
        {
            // Verilator writes the `$` of rust-hdl's names as `__024`.
            let (hier, name) = (hier.replace("__024", "$"), name.replace("__024", "$"));
            out.push(Point { hier, name, count });
        }
    }
    out
}

/// Activity of one stage in the measured frame.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct StageActivity {
    /// Logic net bit toggles of the data path.
    pub net_toggles: u64,
    /// Net bit toggles of the stream tags (valid, x, y) the stage carries.
    pub control_toggles: u64,
    /// Multiplier port bit toggles.
    pub dsp_toggles: u64,
    /// Block-RAM port bit toggles.
    pub ram_toggles: u64,
    /// Flip-flop bits (clocked every cycle).
    pub flip_flops: u64,
    /// Estimated dynamic power, milliwatts.
    pub mw: f64,
}

/// Where a module instance's toggles go, from its path below the top:
/// the stage its top-level field belongs to (the top's `STAGES`), and what
/// kind of part of that stage it lies in (the stage's `PARTS`), if any.
/// Array elements (`rows$0`) are their field's. An instance that no table
/// names is an error, so a renamed field cannot move its power silently.
pub fn classify(arch: Arch, path: &[&str]) -> Result<(&'static str, Option<Part>)> {
    let field = |s: &str| s.split('$').next().unwrap_or(s).to_string();
    let Some(first) = path.first() else {
        return Ok(("ports", None));
    };
    let member = crate::top::stages(arch)
        .iter()
        .find(|m| m.field == field(first))
        .with_context(|| {
            format!(
                "instance {first} of the {} top level is in no stage (see its STAGES)",
                arch.name()
            )
        })?;
    let part = path.get(1).and_then(|child| {
        member
            .parts
            .iter()
            .find(|(f, _)| *f == field(child))
            .map(|&(_, p)| p)
    });
    Ok((member.stage, part))
}

/// Groups toggle points by stage, each net bit once (see the module doc),
/// over `clocks` measured clocks at `clock_mhz`.
pub fn activity(
    arch: Arch,
    points: &[Point],
    clocks: u64,
    clock_mhz: f64,
) -> Result<BTreeMap<&'static str, StageActivity>> {
    let instances: BTreeSet<&str> = points.iter().map(|p| p.hier.as_str()).collect();
    let top = instances
        .iter()
        .min_by_key(|h| h.len())
        .copied()
        .unwrap_or("");
    let mut out: BTreeMap<&'static str, StageActivity> = BTreeMap::new();
    for p in points {
        let base = p.name.split('[').next().unwrap_or(&p.name);
        // A stub `child$port` of a child instance is that child's port.
        if let Some((child, _)) = base.split_once('$') {
            let is_stub = instances.iter().any(|i| {
                i.strip_prefix(p.hier.as_str())
                    .and_then(|r| r.strip_prefix('.'))
                    .is_some_and(|r| {
                        r == child || r.starts_with(&format!("{child}$")) && !r.contains('.')
                    })
            });
            if is_stub {
                continue;
            }
        }
        let below: Vec<&str> = p
            .hier
            .strip_prefix(top)
            .unwrap_or("")
            .split('.')
            .filter(|s| !s.is_empty())
            .collect();
        let (stage, part) = classify(arch, &below)?;
        let a = out.entry(stage).or_default();
        if part == Some(Part::Multiplier) && base == "product" {
            // The multiplier's full-width product is a wire of its Verilog
            // alone; its ports a, b and p are what every engine sees.
            continue;
        }
        if matches!(base, "clock" | "read_clock" | "write_clock") {
            // The clock is counted per flip-flop below, not as a net.
        } else if part == Some(Part::Control) || base.starts_with("tag") {
            // A tag splitter or pipe, or a stage's `tag_in`/`tag_out`.
            a.control_toggles += p.count;
        } else if part == Some(Part::Multiplier) {
            a.dsp_toggles += p.count;
        } else if part == Some(Part::Ram) {
            a.ram_toggles += p.count;
        } else {
            a.net_toggles += p.count;
        }
        // A DFF instance's `q` bits are its flip-flops.
        if base == "q" {
            a.flip_flops += 1;
        }
    }
    let seconds = clocks as f64 / (clock_mhz * 1e6);
    for a in out.values_mut() {
        let joules = E_NET * (a.net_toggles + a.control_toggles) as f64
            + E_DSP * a.dsp_toggles as f64
            + E_RAM * a.ram_toggles as f64
            + E_CLOCK * (a.flip_flops * clocks) as f64;
        a.mw = joules / seconds * 1e3;
    }
    Ok(out)
}

/// The power estimate of one architecture on one image.
#[derive(Clone, Debug, Serialize)]
pub struct PowerReport {
    pub arch: &'static str,
    /// The engine that counted the toggles.
    pub engine: &'static str,
    pub width: usize,
    pub height: usize,
    pub clock_mhz: f64,
    /// Clocks of the measured (second) frame.
    pub clocks: u64,
    pub stages: BTreeMap<&'static str, StageActivity>,
    pub total_mw: f64,
}

/// What counts the toggles of the RTL estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Engine {
    /// Native rust-hdl simulation with a toggle-counting probe (no tools needed).
    Rtl,
    /// Verilator with toggle coverage on the exported Verilog.
    Verilator,
}

impl Engine {
    pub fn name(self) -> &'static str {
        match self {
            Engine::Rtl => "rtl",
            Engine::Verilator => "verilator",
        }
    }
}

fn check_clock(clock_mhz: f64) -> Result<()> {
    if !(clock_mhz > 0.0 && clock_mhz <= 1000.0) {
        bail!("--clock-mhz {clock_mhz} is not a clock frequency (0 < f <= 1000)");
    }
    Ok(())
}

/// Runs `img` (of the design's size) as two identical frames through
/// `design` on `engine` and estimates the second frame's power; on
/// Verilator, `vcd` also receives the measured frame's activity with the
/// exported Verilog's signal names (for Quartus's Power Analyzer, which the
/// export's `.qsf` points at `<top>.vcd`).
pub fn estimate(
    img: &Image,
    design: &Design,
    t: u32,
    clock_mhz: f64,
    engine: Engine,
    vcd: Option<&std::path::Path>,
) -> Result<PowerReport> {
    check_clock(clock_mhz)?;
    let (points, clocks) = match engine {
        Engine::Verilator => verilator_toggles(img, design, t, clock_mhz, vcd)?,
        Engine::Rtl if vcd.is_some() => bail!("a VCD needs the Verilator engine"),
        Engine::Rtl => native_toggles(img, design, t)?,
    };
    report(img, design.arch(), engine, clock_mhz, &points, clocks)
}

fn report(
    img: &Image,
    arch: Arch,
    engine: Engine,
    clock_mhz: f64,
    points: &[Point],
    clocks: u64,
) -> Result<PowerReport> {
    let stages = activity(arch, points, clocks, clock_mhz)?;
    Ok(PowerReport {
        arch: arch.name(),
        engine: engine.name(),
        width: img.width,
        height: img.height,
        clock_mhz,
        clocks,
        total_mw: stages.values().map(|a| a.mw).sum(),
        stages,
    })
}

/// The toggle points of the native simulation and the clocks measured.
pub fn native_toggles(img: &Image, design: &Design, t: u32) -> Result<(Vec<Point>, u64)> {
    native::toggles(
        Top::new(design),
        design.module_name(),
        &[img, img],
        t,
        design.fraction(),
    )
}

/// The toggle points of Verilator's coverage and the clocks measured.
pub fn verilator_toggles(
    img: &Image,
    design: &Design,
    t: u32,
    clock_mhz: f64,
    vcd: Option<&std::path::Path>,
) -> Result<(Vec<Point>, u64)> {
    let flavour = if vcd.is_some() {
        Flavour::CoverageTrace
    } else {
        Flavour::Coverage
    };
    let binary = crate::verilator::build_flavour(design, flavour)?;
    // The harness writes the VCD beside its place, moved there once complete.
    let staged = vcd.map(crate::io::Staged::new).transpose()?;
    let mut extra = Vec::new();
    if let Some(v) = &staged {
        extra.push(v.tmp().as_os_str().to_owned());
        extra.push(((1e6 / clock_mhz).round() as u64).to_string().into());
    }
    let cov = crate::verilator::run_coverage(&binary, design, &[img, img], t, &extra)?;
    if let Some(v) = staged {
        v.commit(true)?;
    }
    Ok((parse_coverage(&cov.text), cov.measured))
}

/// Which estimates to make.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Level {
    /// The RTL estimate (register and port toggles).
    Rtl,
    /// The gate-level estimate (yosys netlist, fanout-weighted net toggles).
    Gate,
    /// Both, side by side.
    Both,
}

/// The estimates of one architecture, with the reduction against the
/// conventional architecture where it was measured too.
#[derive(Clone, Debug, Serialize)]
pub struct ArchPower {
    pub arch: &'static str,
    pub rtl: Option<PowerReport>,
    pub gate: Option<gate::GateReport>,
    pub rtl_reduction_percent: Option<f64>,
    pub gate_reduction_percent: Option<f64>,
}

/// What [`compare`] measures: the level, the clock, the engine of the
/// RTL estimate and where its VCD goes (one design only).
#[derive(Clone, Copy, Debug)]
pub struct Settings<'a> {
    /// Which estimates.
    pub level: Level,
    /// Clock of the estimate, MHz.
    pub clock_mhz: f64,
    /// What counts the RTL estimate's toggles.
    pub engine: Engine,
    /// A VCD of the RTL estimate's measured frame.
    pub vcd: Option<&'a std::path::Path>,
    /// The gate-level estimate by signal too ([`gate::GateStage::signals`]).
    pub breakdown: bool,
}

/// Estimates the power of each of `designs` on `img` (two identical
/// frames, the second measured); `step` is told each estimate as it
/// starts.
pub fn compare(
    img: &Image,
    designs: &[Design],
    t: u32,
    s: Settings,
    mut step: impl FnMut(&str),
) -> Result<Vec<ArchPower>> {
    check_clock(s.clock_mhz)?;
    if s.vcd.is_some() && designs.len() != 1 {
        bail!("a VCD is written for one architecture at a time");
    }
    let mut out: Vec<ArchPower> = Vec::new();
    for design in designs {
        let arch = design.arch();
        let rtl = if s.level != Level::Gate {
            step(&format!("{} rtl ({})", arch.name(), s.engine.name()));
            Some(estimate(img, design, t, s.clock_mhz, s.engine, s.vcd)?)
        } else {
            None
        };
        let gate = if s.level != Level::Rtl {
            step(&format!("{} gate level", arch.name()));
            Some(gate::estimate(img, design, t, s.clock_mhz, s.breakdown)?)
        } else {
            None
        };
        out.push(ArchPower {
            arch: arch.name(),
            rtl,
            gate,
            rtl_reduction_percent: None,
            gate_reduction_percent: None,
        });
    }
    let base = out
        .iter()
        .find(|p| p.arch == Arch::Conventional.name())
        .map(|p| {
            (
                p.rtl.as_ref().map(|r| r.total_mw),
                p.gate.as_ref().map(|g| g.total_mw),
            )
        });
    if let Some((rtl_base, gate_base)) = base {
        let cut = |b: Option<f64>, mw: Option<f64>| Some(100.0 * (b? - mw?) / b?);
        for p in &mut out {
            p.rtl_reduction_percent = cut(rtl_base, p.rtl.as_ref().map(|r| r.total_mw));
            p.gate_reduction_percent = cut(gate_base, p.gate.as_ref().map(|g| g.total_mw));
        }
    }
    Ok(out)
}

/// Markdown tables of where each stage's gate-level power goes
/// ([`gate::GateStage::signals`], `power --breakdown`): per architecture
/// and stage, the signals with at least `min_share` of the stage's
/// energy, the rest in one row.
pub fn breakdown_markdown(results: &[ArchPower], min_share: f64) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    for g in results.iter().filter_map(|r| r.gate.as_ref()) {
        let _ = writeln!(
            s,
            "Where the gate-level power of {} goes, by signal (at least {} % of its stage):\n",
            g.arch,
            100.0 * min_share
        );
        s += "| stage | signal | mW | share of stage |\n|---|---|---:|---:|\n";
        for (stage, st) in &g.stages {
            let total: u64 = st.signals.iter().map(|p| p.fj).sum();
            let (mut rest_fj, mut rest_mw, mut rest_n) = (0, 0.0, 0);
            for p in &st.signals {
                if (p.fj as f64) < min_share * total as f64 {
                    (rest_fj, rest_mw, rest_n) = (rest_fj + p.fj, rest_mw + p.mw, rest_n + 1);
                    continue;
                }
                let share = 100.0 * p.fj as f64 / total as f64;
                let _ = writeln!(s, "| {stage} | {} | {:.4} | {share:.1} % |", p.name, p.mw);
            }
            if rest_n > 0 {
                let share = 100.0 * rest_fj as f64 / total as f64;
                let _ = writeln!(
                    s,
                    "| {stage} | {rest_n} other signals | {rest_mw:.4} | {share:.1} % |"
                );
            }
        }
        s += "\n";
    }
    s
}

/// Markdown tables of [`compare`]'s results: per-stage toggles and power
/// for each estimate made, then the totals with the reductions.
pub fn markdown(results: &[ArchPower]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let rtl: Vec<&PowerReport> = results.iter().filter_map(|r| r.rtl.as_ref()).collect();
    let gate: Vec<&gate::GateReport> = results.iter().filter_map(|r| r.gate.as_ref()).collect();
    if let Some(first) = rtl.first() {
        let stages: BTreeSet<&str> = rtl.iter().flat_map(|r| r.stages.keys().copied()).collect();
        let _ = writeln!(
            s,
            "RTL estimate ({} engine), toggles of registers and ports per stage:\n",
            first.engine
        );
        s += "| stage |";
        for r in &rtl {
            let _ = write!(s, " {} toggles | mW |", r.arch);
        }
        let _ = writeln!(s, "\n|---|{}", "---:|---:|".repeat(rtl.len()));
        for st in &stages {
            let _ = write!(s, "| {st} |");
            for r in &rtl {
                match r.stages.get(st) {
                    Some(a) => {
                        let n = a.net_toggles + a.control_toggles + a.dsp_toggles + a.ram_toggles;
                        let _ = write!(s, " {n} | {:.3} |", a.mw);
                    }
                    None => s += " - | - |",
                }
            }
            s += "\n";
        }
        s += "\n";
    }
    if !gate.is_empty() {
        let stages: BTreeSet<&str> = gate.iter().flat_map(|r| r.stages.keys().copied()).collect();
        s += "Gate-level estimate (yosys Cyclone V netlist), net toggles and load-pin toggles per stage:\n\n";
        s += "| stage |";
        for r in &gate {
            let _ = write!(s, " {} nets | pins | mW |", r.arch);
        }
        let _ = writeln!(s, "\n|---|{}", "---:|---:|---:|".repeat(gate.len()));
        for st in &stages {
            let _ = write!(s, "| {st} |");
            for r in &gate {
                match r.stages.get(st) {
                    Some(g) => {
                        let pins = g.pin_toggles
                            + g.clock_pin_toggles
                            + g.dsp_pin_toggles
                            + g.ram_pin_toggles;
                        let _ = write!(s, " {} | {pins} | {:.3} |", g.net_toggles, g.mw);
                    }
                    None => s += " - | - | - |",
                }
            }
            s += "\n";
        }
        s += "\n";
    }
    s += "| architecture | RTL mW | RTL reduction | gate-level mW | gate-level reduction |\n|---|---:|---:|---:|---:|\n";
    let pct = |p: Option<f64>| p.map_or("-".to_string(), |p| format!("{p:.2} %"));
    for r in results {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} |",
            r.arch,
            r.rtl
                .as_ref()
                .map_or("-".into(), |p| format!("{:.3}", p.total_mw)),
            pct(r.rtl_reduction_percent),
            r.gate
                .as_ref()
                .map_or("-".into(), |p| format!("{:.3}", p.total_mw)),
            pct(r.gate_reduction_percent),
        );
    }
    s
}
