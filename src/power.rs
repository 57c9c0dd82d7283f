//! Dynamic power from switching activity (the paper's Table IV), estimated.
//!
//! The exported Verilog runs in Verilator with toggle coverage on two
//! identical frames; the counts are zeroed at the first `frame_done`, so
//! they cover the second frame (steady state). Every bit toggle of every
//! net is counted once: at the deepest module where the net is a port or a
//! local signal (a parent's stub wire `child$port` is the child's port
//! again and is skipped). Toggles are grouped by pipeline stage, and turned
//! into energy with the coefficients below, for Cyclone V's 28 nm fabric at
//! its 1.1 V core (`E = C V^2 / 2` per transition):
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

use crate::detect::Arch;
use crate::export::stream_inputs;
use crate::model::Image;
use crate::sim;
use crate::verilator::Flavour;
use anyhow::{Context, Result, bail};
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet};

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
        if let (Some(hier), Some(name), Some(page)) = (hier, name, page) {
            if page.starts_with("v_toggle") {
                // Verilator writes the `$` of rust-hdl's names as `__024`.
                let (hier, name) = (hier.replace("__024", "$"), name.replace("__024", "$"));
                out.push(Point { hier, name, count });
            }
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

/// The stage a module instance belongs to, from its path below the top.
pub fn stage_of(path: &[&str]) -> &'static str {
    match path.first().map(|s| s.split('$').next().unwrap_or(s)) {
        None => "ports",
        Some("position" | "window") => "row buffers and window",
        Some("gradient") => "gradient",
        Some("ncdzp") => "ncdzp",
        Some("product") => "product",
        Some("smoothing") => "smoothing",
        Some("rpg") => "rpg",
        Some("response") => "response",
        Some("nms") => "nms",
        Some(_) => "control",
    }
}

/// Groups toggle points by stage, each net bit once (see the module doc),
/// over `clocks` measured clocks at `clock_mhz`.
pub fn activity(
    points: &[Point],
    clocks: u64,
    clock_mhz: f64,
) -> BTreeMap<&'static str, StageActivity> {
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
        let a = out.entry(stage_of(&below)).or_default();
        let leaf = below.last().copied().unwrap_or("");
        if matches!(base, "clock" | "read_clock" | "write_clock") {
            // The clock is counted per flip-flop below, not as a net.
        } else if below.iter().any(|c| c.starts_with("tags")) || base.starts_with("tag") {
            a.control_toggles += p.count;
        } else if leaf.starts_with("mul_") {
            a.dsp_toggles += p.count;
        } else if leaf.starts_with("rows$") {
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
    out
}

/// The power estimate of one architecture on one image.
#[derive(Clone, Debug, Serialize)]
pub struct PowerReport {
    pub arch: &'static str,
    pub width: usize,
    pub height: usize,
    pub clock_mhz: f64,
    /// Clocks of the measured (second) frame.
    pub clocks: u64,
    pub stages: BTreeMap<&'static str, StageActivity>,
    pub total_mw: f64,
}

/// Runs `img` as two identical frames through the Verilator model of
/// `arch` with toggle coverage and estimates the second frame's power.
pub fn estimate(img: &Image, arch: Arch, t: u32, clock_mhz: f64) -> Result<PowerReport> {
    estimate_with_vcd(img, arch, t, clock_mhz, None)
}

/// [`estimate`], also writing the measured frame's activity as a VCD whose
/// signal names are those of the exported Verilog (for Quartus's Power
/// Analyzer, which the export's `.qsf` points at `<top>.vcd`).
pub fn estimate_with_vcd(
    img: &Image,
    arch: Arch,
    t: u32,
    clock_mhz: f64,
    vcd: Option<&std::path::Path>,
) -> Result<PowerReport> {
    if !(clock_mhz > 0.0 && clock_mhz <= 1000.0) {
        bail!("--clock-mhz {clock_mhz} is not a clock frequency (0 < f <= 1000)");
    }
    let flavour = if vcd.is_some() {
        Flavour::CoverageTrace
    } else {
        Flavour::Coverage
    };
    let binary = crate::verilator::build_flavour(arch, img.width, img.height, flavour)?;
    let dir = std::env::temp_dir().join(format!(
        "harris-hdl-power-{}-{}",
        std::process::id(),
        arch.name()
    ));
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let stim = dir.join("stimulus.hex");
    let cov = dir.join("coverage.dat");
    let inputs = stream_inputs(&[img, img], t, 0.0, 1);
    std::fs::write(&stim, crate::export::stimulus_hex(&inputs))?;
    let mut cmd = std::process::Command::new(&binary);
    cmd.arg(&stim)
        .arg(t.to_string())
        .arg(sim::DRAIN_CLOCKS.to_string())
        .arg(&cov);
    if let Some(v) = vcd {
        cmd.arg(v)
            .arg(((1e6 / clock_mhz).round() as u64).to_string());
    }
    let out = cmd
        .output()
        .with_context(|| format!("cannot run {}", binary.display()))?;
    let text = std::fs::read_to_string(&cov).unwrap_or_default();
    let _ = std::fs::remove_dir_all(&dir);
    if !out.status.success() || text.is_empty() {
        bail!(
            "the Verilator model failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    let clocks: u64 = stdout
        .lines()
        .find_map(|l| {
            l.strip_prefix("measured ")
                .and_then(|n| n.trim().parse().ok())
        })
        .context("the harness did not say how many clocks it measured")?;
    let stages = activity(&parse_coverage(&text), clocks, clock_mhz);
    let total_mw = stages.values().map(|a| a.mw).sum();
    Ok(PowerReport {
        arch: arch.name(),
        width: img.width,
        height: img.height,
        clock_mhz,
        clocks,
        stages,
        total_mw,
    })
}
