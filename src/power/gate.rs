//! Gate-level power: the Cyclone V netlist that yosys makes of the exported
//! Verilog, simulated with yosys's own cell models, its toggles counted per
//! net and weighted by fanout.
//!
//! The flow: `synth_intel_alm -family cyclonev` of each pipeline stage in a
//! yosys run of its own, from its own Verilog, then of the top around them
//! (`area::synth_apart`; the logic inside a stage is flattened and
//! optimised as usual, nothing across its boundary), so that a stage the
//! tops share is the same netlist in each and a change in one stage moves
//! no other stage's figure; then `write_json` (the netlist, to compute
//! fanout) and `write_verilog` (to simulate), with yosys's net names (the
//! longest shortened, `shorten_names`, since Verilator's coverage would
//! hash them), so that `power --breakdown` can say which register or net of
//! the exported Verilog each toggle belongs to ([`SignalPower`]). A named
//! net without a toggle count stops the estimate. Verilator compiles the netlist with the
//! cell models of `<yosys>/share/yosys/intel_alm/common` and this crate's
//! own memory models (`synth/cells/ram_sim.v`: M10K, since yosys's does not
//! elaborate in Verilator 5.006, and MLAB), with toggle coverage on the
//! netlist's nets only. Memories go where yosys puts them on Cyclone V: the
//! row buffers into M10K, the event FIFO (and the row buffers of builds
//! under about 64 pixels wide) into MLAB. The run is checked against the
//! model: the netlist must find the same corners, or no figure is given.
//!
//! Clock enables. A register's clock pin is counted only on the clocks its
//! clock enable is high. Intel documents this for the 28 nm LAB: "use the
//! LAB-wide clock enable to gate the LAB-wide clock. The Quartus Prime
//! software automatically promotes register-level clock enable signals to
//! the LAB-level. All registers within the LAB that share a common clock and
//! clock enable are controlled by a shared, gated clock" (Stratix V Device
//! Handbook, vol. 1, 1.3 "LAB Power Management Techniques"; Cyclone V's LAB
//! has the same `labclkena` signals, and its own handbook was not found
//! saying it in so many words, so this is the one assumption of the model
//! that a Quartus Power Analyzer run should check). To count those clocks
//! the flow adds to each netlist module, per distinct clock-enable net of
//! its registers, a toggle flop `hh_on_K` that flips on every clock the net
//! is high (`gate_clocks`); registers without an enable are clocked every
//! clock. A held register also saves its data toggles, which are counted as
//! they happen in any case.
//!
//! A net that toggles costs its driver and its routing once and each load
//! pin it reaches once more, for Cyclone V's 28 nm fabric at 1.1 V
//! (`E = C V^2 / 2` per transition):
//!
//! | what | energy | reasoning |
//! |---|---|---|
//! | net toggle (driver and routing) | 5 fJ | a LUT or flip-flop output stage and a local routing wire, about 8 fF |
//! | logic load pin, per toggle | 3 fJ | a LUT or flip-flop input and the routing multiplexer in front of it, about 5 fF; with about 2.3 loads a net costs the RTL estimate's 12 fJ |
//! | clock pin of a flip-flop, M10K or MLAB, per toggle | 3 fJ | as a load pin; two toggles per clock give the RTL estimate's 6 fJ per flip-flop and clock (a flip-flop's only on the clocks it is enabled) |
//! | multiplier input pin, per toggle | 60 fJ | a DSP input bit flips a column of the partial-product array (as in the RTL estimate) |
//! | M10K address, data or enable pin, per toggle | 30 fJ | decoders and bit lines (as in the RTL estimate) |
//! | MLAB pin, per toggle | 3 fJ | an MLAB is a LAB of LUTs used as memory: its pins are logic load pins |
//!
//! I/O buffers are not counted (nor does the RTL estimate count I/O). Nor
//! are the port buffers that yosys adds to each stage it synthesises apart:
//! Quartus compiles the design flat, so a net that crosses a stage
//! boundary is one net, its driver and routing counted once, in the stage
//! that drives it, and its load pins in the stages they are in. (Until
//! 2026-12-22 each crossing also counted the input buffer's output net, 5
//! fJ a toggle more, which weighed most on blocks with wide inputs such as
//! NCDZP's [`crate::stages::ncdzp::HeldColumn`] and its lookahead.)
//! Quartus's Power Analyzer knows the real routing and the clock tree: this
//! is closer to it than the RTL estimate, since each LUT and carry chain
//! yosys made is counted with its real fanout, and it remains an estimate.

use crate::design::{Arch, Design};
use crate::engine::{self, Engine};
use crate::model::Image;
use anyhow::{Context, Result, bail};
use serde::Serialize;
use serde_json::Value;
use std::collections::{BTreeMap, HashMap};
use std::hash::{Hash, Hasher};
use std::path::PathBuf;

/// Energy per net toggle, driver and routing, femtojoules.
pub const FJ_WIRE: u64 = 5;
/// Energy per toggle at a logic or clock load pin, femtojoules.
pub const FJ_PIN: u64 = 3;
/// Energy per toggle at a multiplier input pin, femtojoules.
pub const FJ_DSP_PIN: u64 = 60;
/// Energy per toggle at an M10K address, data or enable pin, femtojoules.
pub const FJ_RAM_PIN: u64 = 30;
/// [`FJ_WIRE`] in joules.
pub const E_WIRE: f64 = FJ_WIRE as f64 * 1e-15;
/// [`FJ_PIN`] in joules.
pub const E_PIN: f64 = FJ_PIN as f64 * 1e-15;
/// [`FJ_DSP_PIN`] in joules.
pub const E_DSP_PIN: f64 = FJ_DSP_PIN as f64 * 1e-15;
/// [`FJ_RAM_PIN`] in joules.
pub const E_RAM_PIN: f64 = FJ_RAM_PIN as f64 * 1e-15;

const RAM_MODEL: &str = include_str!("../../synth/cells/ram_sim.v");
const HARNESS: &str = include_str!("../../synth/harness.cpp");
/// yosys's Cyclone V cell models that the netlist needs.
const CELL_MODELS: [&str; 4] = ["alm_sim.v", "dff_sim.v", "dsp_sim.v", "misc_sim.v"];

/// Activity and energy of one stage in the netlist.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct GateStage {
    /// Primitive cells (LUTs, flip-flops, DSP and M10K blocks).
    pub cells: u64,
    /// Toggles of the nets the stage's cells drive.
    pub net_toggles: u64,
    /// Toggles summed over the logic load pins they reach (net toggles times fanout).
    pub pin_toggles: u64,
    /// Toggles at flip-flop and M10K clock pins.
    pub clock_pin_toggles: u64,
    /// Toggles at multiplier input pins.
    pub dsp_pin_toggles: u64,
    /// Toggles at M10K address, data and enable pins.
    pub ram_pin_toggles: u64,
    /// Estimated dynamic power, milliwatts.
    pub mw: f64,
    /// Where it goes, by signal, most first (`power --breakdown`; empty
    /// otherwise).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub signals: Vec<SignalPower>,
}

/// The energy charged to one signal of a stage: its nets' toggles (driver
/// and routing) and the load pins they reach, or (`name (clock)`) the clock
/// pins of the registers it is the output of.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SignalPower {
    /// `instance: signal`, the instance a child of the top level and the
    /// signal named as yosys names it in the instance's netlist (bit
    /// indices dropped): a register or net of the exported Verilog, `name
    /// (logic)` for logic yosys made for it, `(unnamed logic)` for the rest.
    pub name: String,
    /// Energy over the measured frame, femtojoules (the coefficients are
    /// whole femtojoules, so a stage's signals add up to its energy exactly).
    pub fj: u64,
    /// Estimated dynamic power, milliwatts.
    pub mw: f64,
}

/// The gate-level estimate of one architecture on one image.
#[derive(Clone, Debug, Serialize)]
pub struct GateReport {
    pub arch: &'static str,
    pub width: usize,
    pub height: usize,
    pub clock_mhz: f64,
    /// Clocks of the measured (second) frame.
    pub clocks: u64,
    pub stages: BTreeMap<&'static str, GateStage>,
    pub total_mw: f64,
}

/// Where yosys keeps its Cyclone V cell models: `$YOSYS_DATDIR`, or
/// `share/yosys` beside the `yosys` on the PATH.
fn cell_dir() -> Result<PathBuf> {
    let datdir = match std::env::var_os("YOSYS_DATDIR") {
        Some(d) => PathBuf::from(d),
        None => std::env::var_os("PATH")
            .into_iter()
            .flat_map(|p| std::env::split_paths(&p).collect::<Vec<_>>())
            .find(|d| d.join("yosys").is_file())
            .and_then(|d| d.parent().map(|p| p.join("share").join("yosys")))
            .context("yosys is not installed (Debian: apt-get install yosys)")?,
    };
    let dir = datdir.join("intel_alm").join("common");
    if !dir.join(CELL_MODELS[0]).is_file() {
        bail!(
            "yosys's Cyclone V cell models are not in {} (set YOSYS_DATDIR)",
            dir.display()
        );
    }
    Ok(dir)
}

/// The netlist of `arch` and its coverage simulator, built once and cached
/// beside the Verilator models; returns the simulator and the netlist JSON.
pub fn build(design: &Design) -> Result<(PathBuf, PathBuf)> {
    let cells = cell_dir()?;
    let top = design.module_name();
    let (width, height) = design.max_size();
    let verilog = crate::export::verilog::verilog(design);
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (
        &verilog,
        HARNESS,
        RAM_MODEL,
        crate::verilator::tool_version("yosys")?,
        crate::verilator::tool_version("verilator")?,
        "gate-6",
    )
        .hash(&mut h);
    let name = format!("{top}-{width}x{height}-gate-{:016x}", h.finish());
    let dir = crate::verilator::cached(&name, &["obj/sim", "net.json"], |dir| {
        std::fs::write(dir.join("top.v"), &verilog)?;
        // The stages (the top's direct children) each synthesised apart,
        // then the top around them (`area::synth_apart`); the parts'
        // netlists are joined into one.
        let stages = crate::area::stage_modules(&verilog, top);
        let stems = crate::area::synth_apart(
            dir,
            top,
            &stages,
            "write_json {part}.json; write_verilog -noattr {part}.v",
        )?;
        let mut modules = serde_json::Map::new();
        let mut netlist = String::new();
        for stem in &stems {
            let part: Value =
                serde_json::from_str(&std::fs::read_to_string(dir.join(format!("{stem}.json")))?)?;
            let Some(Value::Object(mut ms)) = part.get("modules").cloned() else {
                bail!("yosys wrote no modules into {stem}.json");
            };
            let verilog = shorten_names(
                &mut ms,
                &std::fs::read_to_string(dir.join(format!("{stem}.v")))?,
            );
            // A part's own module, not the black box of it in the top's run
            // (the stages' runs come first).
            for (name, m) in ms {
                if m["attributes"].get("blackbox").is_none() {
                    modules.insert(name, m);
                } else {
                    modules.entry(name).or_insert(m);
                }
            }
            netlist += &verilog;
        }
        std::fs::write(
            dir.join("net.json"),
            serde_json::to_string(&serde_json::json!({ "modules": modules }))?,
        )?;
        std::fs::write(dir.join("net.v"), netlist)?;
        gate_clocks(dir)?;
        std::fs::write(dir.join("ram_sim.v"), RAM_MODEL)?;
        std::fs::write(dir.join("harness.cpp"), HARNESS)?;
        // Coverage of the netlist's nets, not of the cells' insides.
        let mut vlt = String::from("`verilator_config\nlint_off\n");
        for m in CELL_MODELS {
            vlt += &format!("coverage_off -file \"{}\"\n", cells.join(m).display());
        }
        vlt += "coverage_off -file \"*ram_sim.v\"\n";
        std::fs::write(dir.join("cells.vlt"), vlt)?;
        // -O1 keeps the C++ of the flat netlist quick to compile.
        let out = crate::verilator::harness_build(dir, design, "-O1", "-DCOVERAGE")
            .args(["-Wno-UNOPTFLAT", "-Wno-MULTIDRIVEN", "--coverage-toggle"])
            .args(["cells.vlt", "net.v"])
            .args(CELL_MODELS.map(|m| cells.join(m)))
            .args(["ram_sim.v", "harness.cpp"])
            .output()
            .context("cannot run verilator")?;
        if !out.status.success() || !dir.join("obj/sim").exists() {
            bail!(
                "verilator could not build the netlist of {top}: {}",
                crate::verilator::first_error(&out.stderr)
            );
        }
        Ok(())
    })?;
    Ok((dir.join("obj").join("sim"), dir.join("net.json")))
}

/// Names longer than this are shortened ([`shorten_names`]).
const LONG_NAME: usize = 96;

/// Renames each net of the netlist modules `modules` (yosys JSON) whose
/// name is longer than [`LONG_NAME`] characters, in the JSON and in the
/// Verilog `verilog` of the same netlist (returned): Verilator hashes
/// identifiers longer than about 120 characters (`..._Vhsh...`), so the
/// toggle coverage of such a net could not be found again. yosys makes such
/// names from the ports a net feeds (`sums_MISTRAL_OB_PAD_7_I_MISTRAL_...`);
/// the short name keeps the part before the first `_MISTRAL`, for
/// [`labels`].
fn shorten_names(modules: &mut serde_json::Map<String, Value>, verilog: &str) -> String {
    let mut renames: HashMap<String, HashMap<String, String>> = HashMap::new();
    for (module, m) in modules.iter_mut() {
        let Some(Value::Object(nets)) = m.get_mut("netnames") else {
            continue;
        };
        let long: Vec<String> = nets
            .keys()
            .filter(|k| k.len() > LONG_NAME)
            .cloned()
            .collect();
        let mut map = HashMap::new();
        let mut k = 0;
        for name in long {
            let stem = &name[..name.find("_MISTRAL").unwrap_or(32)];
            let short = loop {
                let s = format!("{stem}_MISTRAL_s{k}");
                k += 1;
                if !nets.contains_key(&s) {
                    break s;
                }
            };
            if let Some(net) = nets.remove(&name) {
                nets.insert(short.clone(), net);
            }
            map.insert(name, short);
        }
        if !map.is_empty() {
            renames.insert(module.clone(), map);
        }
    }
    let mut out = String::with_capacity(verilog.len());
    let mut map = None;
    for line in verilog.lines() {
        if let Some(rest) = line.strip_prefix("module ") {
            let name = rest.trim_start_matches('\\');
            map = renames.get(&name[..name.find(['(', ' ']).unwrap_or(name.len())]);
        }
        let Some(map) = map else {
            out += line;
            out.push('\n');
            continue;
        };
        // Whole identifiers: plain ones, and escaped ones (`\` to the next
        // white space); a new name is written escaped, then a space.
        let b = line.as_bytes();
        let mut i = 0;
        while i < b.len() {
            let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_' || c == b'$';
            let (start, end) = if b[i] == b'\\' {
                let end = line[i..]
                    .find(char::is_whitespace)
                    .map_or(b.len(), |e| i + e);
                (i + 1, end)
            } else if (b[i].is_ascii_alphabetic() || b[i] == b'_') && (i == 0 || !ident(b[i - 1])) {
                let end = line[i..]
                    .find(|c: char| !ident(c as u8))
                    .map_or(b.len(), |e| i + e);
                (i, end)
            } else {
                out.push(b[i] as char);
                i += 1;
                continue;
            };
            match map.get(&line[start..end]) {
                Some(short) => {
                    out += "\\";
                    out += short;
                    out.push(' ');
                }
                None => out += &line[i..end],
            }
            i = end;
        }
        out.push('\n');
    }
    out
}

/// The clock enables of a netlist module: each distinct `ENA` net of its
/// registers (`MISTRAL_FF`) that is not a constant, numbered in the order
/// of its bit, with the register's clock bit.
fn enables(module: &Value) -> BTreeMap<i64, (usize, i64)> {
    let mut out = BTreeMap::new();
    for cell in module["cells"]
        .as_object()
        .into_iter()
        .flat_map(|c| c.values())
    {
        if cell["type"] != "MISTRAL_FF" {
            continue;
        }
        let bit = |port: &str| cell["connections"][port][0].as_i64();
        if let (Some(ena), Some(clk)) = (bit("ENA"), bit("CLK")) {
            out.entry(ena).or_insert((0, clk));
        }
    }
    for (k, v) in out.values_mut().enumerate() {
        v.0 = k;
    }
    out
}

/// The name of a net bit of `module` in the Verilog netlist.
fn bit_name(module: &Value, bit: i64) -> Option<String> {
    let nets = module["netnames"].as_object()?;
    nets.iter().find_map(|(name, net)| {
        let bits = net["bits"].as_array()?;
        let i = bits.iter().position(|b| b.as_i64() == Some(bit))?;
        if bits.len() == 1 {
            Some(format!("\\{name} "))
        } else if net["upto"].as_i64().unwrap_or(0) == 0 {
            Some(format!(
                "\\{name} [{}]",
                i as i64 + net["offset"].as_i64().unwrap_or(0)
            ))
        } else {
            None
        }
    })
}

/// Adds to each module of the netlist `net.v` one toggle flop per clock
/// enable of [`enables`], `hh_on_K`, which flips on every clock that
/// enable is high: its toggle count is the number of clocks the LAB clock
/// of those registers runs (see [`weigh`]).
fn gate_clocks(dir: &std::path::Path) -> Result<()> {
    let json: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("net.json"))?)?;
    let verilog = std::fs::read_to_string(dir.join("net.v"))?;
    let mut out = String::with_capacity(verilog.len());
    let mut extra = String::new();
    for line in verilog.lines() {
        if let Some(rest) = line.strip_prefix("module ") {
            let name = rest.trim_start_matches('\\');
            let name = &name[..name.find(['(', ' ']).unwrap_or(name.len())];
            extra.clear();
            if let Some(module) = json["modules"].get(name) {
                for (ena, (k, clk)) in enables(module) {
                    let (Some(e), Some(c)) = (bit_name(module, ena), bit_name(module, clk)) else {
                        bail!("the netlist names no net for a clock enable of {name}");
                    };
                    extra += &format!(
                        "  reg hh_on_{k} = 1'b0;\n  always @(posedge {c}) if ({e}) hh_on_{k} <= !hh_on_{k};\n"
                    );
                }
            }
        }
        if line == "endmodule" {
            out += &extra;
            extra.clear();
        }
        out += line;
        out.push('\n');
    }
    std::fs::write(dir.join("net.v"), out)?;
    Ok(())
}

/// Runs `img` as two identical frames through the netlist of `arch`,
/// checks the corners against the model and estimates the second frame's
/// power.
/// With `breakdown`, each stage also says where its power goes
/// ([`GateStage::signals`]).
pub fn estimate(
    img: &Image,
    design: &Design,
    t: u32,
    clock_mhz: f64,
    breakdown: bool,
) -> Result<GateReport> {
    super::check_clock(clock_mhz)?;
    let arch = design.arch();
    let (binary, json) = build(design)?;
    let cov = crate::verilator::run_coverage(&binary, design, &[img, img], t, &[])?;
    let want = engine::detect(Engine::Model, design, img, t, false, &mut |_| {})?;
    if cov.frames.len() != 2 || cov.frames[1].corners != want.corners {
        bail!(
            "the gate-level netlist of {} disagrees with the model: not estimating its power",
            arch.name()
        );
    }
    let netlist: Value = serde_json::from_str(
        &std::fs::read_to_string(&json)
            .with_context(|| format!("cannot read {}", json.display()))?,
    )
    .with_context(|| format!("{} is not JSON", json.display()))?;
    let top = design.module_name();
    let points = super::parse_coverage(&cov.text);
    let mut stages = weigh(arch, &netlist, top, &points, cov.measured, clock_mhz)?;
    if !breakdown {
        stages.values_mut().for_each(|s| s.signals.clear());
    }
    Ok(GateReport {
        arch: arch.name(),
        width: img.width,
        height: img.height,
        clock_mhz,
        clocks: cov.measured,
        total_mw: stages.values().map(|s| s.mw).sum(),
        stages,
    })
}

/// Undoes Verilator's escaping of names (`__0HH` is the character 0xHH).
fn unescape(name: &str) -> String {
    let b = name.as_bytes();
    let mut out = String::with_capacity(name.len());
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"__0")
            && let Some(c) = name
                .get(i + 3..i + 5)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
        {
            out.push(c as char);
            i += 5;
            continue;
        }
        out.push(b[i] as char);
        i += 1;
    }
    out
}

/// A readable name for each net bit of a netlist module ([`SignalPower`]):
/// of the names yosys gives the bit, a name of the exported Verilog (a
/// register's `.q` first, then the shortest), else one yosys made from a
/// signal the logic feeds (`name_MISTRAL_...`, shown as `name (logic)`);
/// bits with only yosys's own `$` names have none.
fn labels(module: &Value) -> HashMap<i64, String> {
    let rank = |name: &str| {
        let class = if name.starts_with('$') {
            2
        } else if name.contains("_MISTRAL") {
            1
        } else {
            0
        };
        (class, !name.ends_with(".q"), name.len(), name.to_string())
    };
    let mut best: HashMap<i64, (u8, bool, usize, String)> = HashMap::new();
    for (name, net) in module["netnames"].as_object().into_iter().flatten() {
        let r = rank(name);
        for bit in net["bits"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(Value::as_i64)
        {
            match best.get(&bit) {
                Some(b) if *b <= r => {}
                _ => {
                    best.insert(bit, r.clone());
                }
            }
        }
    }
    best.into_iter()
        .filter_map(|(bit, (class, _, _, name))| match class {
            0 => Some((bit, name)),
            1 => Some((bit, format!("{} (logic)", &name[..name.find("_MISTRAL")?]))),
            _ => None,
        })
        .collect()
}

/// The energy of each stage: toggles of the coverage `points` (Verilator's
/// names, instance paths `TOP.<top>.<stage>`) weighted by the loads each
/// net has in the yosys JSON `netlist`, over `clocks` clocks at `clock_mhz`.
pub fn weigh(
    arch: Arch,
    netlist: &Value,
    top: &str,
    points: &[super::Point],
    clocks: u64,
    clock_mhz: f64,
) -> Result<BTreeMap<&'static str, GateStage>> {
    let modules = netlist["modules"]
        .as_object()
        .context("the netlist has no modules")?;
    let top_module = modules
        .get(top)
        .with_context(|| format!("the netlist has no module {top}"))?;
    // Instance path below the top -> module name.
    let mut instances: Vec<(String, &str)> = vec![(format!("TOP.{top}"), top)];
    if let Some(cells) = top_module["cells"].as_object() {
        for (name, cell) in cells {
            if let Some(ty) = cell["type"].as_str().filter(|t| modules.contains_key(*t))
                && !ty.starts_with("MISTRAL_")
                && ty.starts_with(top)
            {
                instances.push((format!("TOP.{top}.{name}"), ty));
            }
        }
    }
    // Toggles per (instance, bit id), each bit once whatever its aliases.
    let mut toggles: HashMap<&str, HashMap<i64, u64>> = HashMap::new();
    let mut names: HashMap<&str, HashMap<String, i64>> = HashMap::new();
    for (_, module) in &instances {
        let mut map = HashMap::new();
        if let Some(nets) = modules[*module]["netnames"].as_object() {
            for (name, net) in nets {
                // A bit's index counts the constant bits ("0", "1") before it.
                let bits = net["bits"].as_array().map_or(&[][..], Vec::as_slice);
                let offset = net["offset"].as_i64().unwrap_or(0);
                if let [bit] = bits
                    && let Some(bit) = bit.as_i64()
                {
                    map.insert(name.clone(), bit);
                }
                for (i, bit) in bits.iter().enumerate() {
                    if let Some(bit) = bit.as_i64() {
                        map.insert(format!("{name}[{}]", i as i64 + offset), bit);
                    }
                }
            }
        }
        names.insert(module, map);
    }
    // Clocks each clock enable was high (its `hh_on_K` toggle flop), by
    // instance path and K.
    let clocked: HashMap<(&str, &str), u64> = points
        .iter()
        .filter(|p| p.name.starts_with("hh_on_"))
        .map(|p| ((p.hier.as_str(), &p.name["hh_on_".len()..]), p.count))
        .collect();
    for p in points {
        if let Some((_, module)) = instances.iter().find(|(path, _)| *path == p.hier)
            && let Some(&bit) = names[module].get(&unescape(&p.name))
        {
            toggles
                .entry(p.hier.as_str())
                .or_default()
                .entry(bit)
                .or_insert(p.count);
        }
    }
    let seconds = clocks as f64 / (clock_mhz * 1e6);
    let mut out: BTreeMap<&'static str, GateStage> = BTreeMap::new();
    // Femtojoules by stage and signal.
    let mut signals: BTreeMap<&'static str, BTreeMap<String, u64>> = BTreeMap::new();
    for (path, module) in &instances {
        let below: Vec<&str> = path
            .strip_prefix(&format!("TOP.{top}"))
            .unwrap_or("")
            .split('.')
            .filter(|s| !s.is_empty())
            .collect();
        let stage = super::classify(arch, &below)?.0;
        let s = out.entry(stage).or_default();
        let empty = HashMap::new();
        let count = toggles.get(path.as_str()).unwrap_or(&empty);
        let Some(cells) = modules[*module]["cells"].as_object() else {
            continue;
        };
        let enable = enables(&modules[*module]);
        let label = labels(&modules[*module]);
        let inst = if below.is_empty() {
            "top".to_string()
        } else {
            below.join(".")
        };
        let name_of = |bit: Option<i64>| {
            let l = bit.and_then(|b| label.get(&b));
            format!("{inst}: {}", l.map_or("(unnamed logic)", String::as_str))
        };
        let named: std::collections::HashSet<i64> = names[*module].values().copied().collect();
        let by = signals.entry(stage).or_default();
        let mut charge = |name: String, fj: u64| {
            if fj > 0 {
                *by.entry(name).or_default() += fj;
            }
        };
        for cell in cells.values() {
            let ty = cell["type"].as_str().unwrap_or("");
            let Some(kind) = ty.strip_prefix("MISTRAL_") else {
                continue;
            };
            if matches!(kind, "IB" | "OB" | "IO") {
                // I/O buffers. The top's: their output net is the design's
                // input. A stage's own (yosys adds them to a stage it
                // synthesises apart): no wire, its nets counted where they
                // are driven and loaded (see the module doc).
                if *module != top {
                    continue;
                }
                if let Some(o) = cell["connections"]["O"].as_array() {
                    for bit in o.iter().filter_map(Value::as_i64) {
                        let t = count.get(&bit).copied().unwrap_or(0);
                        s.net_toggles += t;
                        charge(name_of(Some(bit)), FJ_WIRE * t);
                    }
                }
                continue;
            }
            s.cells += 1;
            let dirs = &cell["port_directions"];
            let Some(conns) = cell["connections"].as_object() else {
                continue;
            };
            for (port, bits) in conns {
                let dir = dirs[port.as_str()].as_str();
                for bit in bits
                    .as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(Value::as_i64)
                {
                    let t = count.get(&bit).copied().unwrap_or(0);
                    let name = name_of(Some(bit));
                    match dir {
                        Some("output") => {
                            // A named net must have a toggle count (else the
                            // coverage lost its name and the figure is short).
                            if named.contains(&bit) && !count.contains_key(&bit) {
                                bail!("the coverage of {path} has no toggle count for {name}");
                            }
                            s.net_toggles += t;
                            charge(name, FJ_WIRE * t);
                        }
                        // A register's clock runs only while it is enabled.
                        Some("input") if kind == "FF" && port == "CLK" => {
                            let ena = cell["connections"]["ENA"][0].as_i64();
                            let c = match ena.and_then(|e| enable.get(&e)) {
                                Some((k, _)) => {
                                    2 * clocked
                                        .get(&(path.as_str(), &*k.to_string()))
                                        .copied()
                                        .unwrap_or(0)
                                }
                                None => t,
                            };
                            s.clock_pin_toggles += c;
                            let q = cell["connections"]["Q"][0].as_i64();
                            let q = name_of(q);
                            let q = q.strip_suffix(" (logic)").unwrap_or(&q);
                            charge(format!("{q} (clock)"), FJ_PIN * c);
                        }
                        Some("input") if matches!(port.as_str(), "CLK" | "CLK1") => {
                            s.clock_pin_toggles += t;
                            charge(name, FJ_PIN * t);
                        }
                        Some("input") if kind.starts_with("MUL") => {
                            s.dsp_pin_toggles += t;
                            charge(name, FJ_DSP_PIN * t);
                        }
                        Some("input") if kind == "M10K" => {
                            s.ram_pin_toggles += t;
                            charge(name, FJ_RAM_PIN * t);
                        }
                        Some("input") => {
                            s.pin_toggles += t;
                            charge(name, FJ_PIN * t);
                        }
                        _ => {}
                    }
                }
            }
        }
    }
    let mw = |fj: u64| fj as f64 * 1e-15 / seconds * 1e3;
    for (stage, s) in out.iter_mut() {
        let joules = E_WIRE * s.net_toggles as f64
            + E_PIN * (s.pin_toggles + s.clock_pin_toggles) as f64
            + E_DSP_PIN * s.dsp_pin_toggles as f64
            + E_RAM_PIN * s.ram_pin_toggles as f64;
        s.mw = joules / seconds * 1e3;
        if let Some(by) = signals.remove(stage) {
            s.signals = by
                .into_iter()
                .filter(|&(_, fj)| fj > 0)
                .map(|(name, fj)| SignalPower {
                    name,
                    fj,
                    mw: mw(fj),
                })
                .collect();
            s.signals
                .sort_by(|a, b| b.fj.cmp(&a.fj).then_with(|| a.name.cmp(&b.name)));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_names_are_shortened_in_the_json_and_the_verilog() {
        let long = format!("sum_MISTRAL_{}", "ALUT6_Q_D_".repeat(10));
        let dotted = format!("a.q_MISTRAL_{}", "FF_Q_ENA_".repeat(11));
        let mut modules: serde_json::Map<String, Value> = serde_json::from_str(&format!(
            r#"{{"m": {{"netnames": {{"{long}": {{"bits": [2]}}, "{dotted}": {{"bits": [3, 4]}},
                "short": {{"bits": [5]}}}}}},
                "other": {{"netnames": {{"{long}": {{"bits": [2]}}}}}}}}"#
        ))
        .unwrap();
        let verilog = format!(
            "module m(short);\n  wire {long};\n  wire [1:0] \\{dotted} ;\n  \
             assign {long} = \\{dotted} [1];\n  assign short = {long};\nendmodule\n\
             module n();\n  wire {long};\nendmodule\n"
        );
        let out = shorten_names(&mut modules, &verilog);
        let names: Vec<&String> = modules["m"]["netnames"]
            .as_object()
            .unwrap()
            .keys()
            .collect();
        assert_eq!(names.len(), 3);
        assert!(names.iter().all(|n| n.len() <= LONG_NAME), "{names:?}");
        assert!(names.iter().any(|n| n.starts_with("sum_MISTRAL_s")));
        assert!(names.iter().any(|n| n.starts_with("a.q_MISTRAL_s")));
        let m = &out[..out.find("module n").unwrap()];
        assert!(!m.contains(&long) && !m.contains(&dotted), "{m}");
        assert!(m.contains("assign short = \\sum_MISTRAL_s"), "{m}");
        assert!(
            m.contains("\\a.q_MISTRAL_s1  [1]") || m.contains("\\a.q_MISTRAL_s0  [1]"),
            "{m}"
        );
        // Another module's names are its own: `n` is not in the JSON.
        assert!(out[out.find("module n").unwrap()..].contains(&long));
        assert!(
            modules["other"]["netnames"]
                .as_object()
                .unwrap()
                .keys()
                .all(|n| n.len() <= LONG_NAME)
        );
    }
}
