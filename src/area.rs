//! Area from open synthesis: yosys `synth_intel_alm -family cyclonev` on the
//! exported Verilog, its cells counted and an ALM estimate derived.
//!
//! The estimate follows the packing rules of yosys's Cyclone V cell models
//! (`intel_alm/common/alm_sim.v`): an ALM holds one 6-input LUT, or two
//! smaller LUTs or arithmetic cells, and four flip-flops:
//! `ALMs ~= max(ALUT6 + ceil((ALUT2..5 + ALUT_ARITH) / 2), ceil(FF / 4))`.
//! It is a lower bound of what Quartus reports; Quartus packs differently
//! and is the authority.
//!
//! By stage ([`by_stage`], `area --by-stage`): each of the top's direct
//! children synthesised in a yosys run of its own, from its own Verilog,
//! then the top around them (`synth_apart`; the gate-level power flow
//! builds its netlist the same way), each part's cells estimated alone and
//! summed by the stage the top's `STAGES` table gives it; the top's own
//! cells are `top`. Nothing is optimised across a part's boundary, so the
//! sum is above the flat figure. It says what NCDZP and RPG cost: a stage
//! the tops share is the same Verilog in each and now maps to the same
//! cells in each. In one run of the whole design yosys maps the same
//! module to other cells whenever another module changes (its hash tables
//! follow the order in which it met every name in the file): the flat
//! estimate still moves so (at 640 x 480 the exact top's took 958, 1010,
//! 1011, 970 and 1024 ALMs in five builds whose changes kept its logic and
//! its 2503 flip-flops), and a difference between flat estimates below
//! that spread is not a difference in the design.

use crate::design::Design;
use anyhow::{Context, Result, bail};
use serde::Serialize;
use std::collections::BTreeMap;
use std::process::Command;

/// The cells of one synthesised top level.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Area {
    pub arch: &'static str,
    /// The ports, for a wrapped top (absent for the raw core).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface: Option<&'static str>,
    pub alm_estimate: u64,
    /// LUT cells of every kind (ALUT2..6 and ALUT_ARITH).
    pub luts: u64,
    pub ffs: u64,
    pub m10k: u64,
    /// DSP blocks: three 9x9, two 18x18 or one 27x27 multiplier each.
    pub dsp: u64,
    /// Every MISTRAL cell kind yosys reported, with its count.
    pub cells: BTreeMap<String, u64>,
    /// By stage ([`by_stage`]): each stage's estimate, and the top's own
    /// cells as `top`; the fields above are then their sums.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stages: Option<BTreeMap<&'static str, StageArea>>,
}

/// The cells of one stage of a top synthesised by stage.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct StageArea {
    /// The sum of its modules' estimates, each estimated alone.
    pub alm_estimate: u64,
    pub luts: u64,
    pub ffs: u64,
    pub m10k: u64,
    pub dsp: u64,
}

/// Parses yosys's `stat` of the top module.
pub fn parse_stat(arch: &'static str, stat: &str) -> Area {
    let mut cells = BTreeMap::new();
    for line in stat.lines() {
        let mut w = line.split_whitespace();
        if let (Some(name), Some(n), None) = (w.next(), w.next(), w.next())
            && let (Some(kind), Ok(n)) = (name.strip_prefix("MISTRAL_"), n.parse::<u64>())
        {
            *cells.entry(kind.to_string()).or_insert(0) += n;
        }
    }
    let get = |k: &str| cells.get(k).copied().unwrap_or(0);
    let small = get("ALUT2") + get("ALUT3") + get("ALUT4") + get("ALUT5") + get("ALUT_ARITH");
    let luts = small + get("ALUT6");
    let ffs = get("FF");
    Area {
        arch,
        interface: None,
        alm_estimate: (get("ALUT6") + small.div_ceil(2)).max(ffs.div_ceil(4)),
        luts,
        ffs,
        m10k: get("M10K"),
        dsp: get("MUL9X9").div_ceil(3) + get("MUL18X18").div_ceil(2) + get("MUL27X27"),
        cells,
        stages: None,
    }
}

/// Splits yosys's `stat` of a design with hierarchy into its modules'
/// sections (`=== name ===`), the `design hierarchy` summary left out.
pub fn stat_modules(stat: &str) -> Vec<(&str, String)> {
    let mut out: Vec<(&str, String)> = Vec::new();
    for line in stat.lines() {
        let t = line.trim();
        if let Some(name) = t.strip_prefix("=== ").and_then(|r| r.strip_suffix(" ===")) {
            out.push((name, String::new()));
        } else if let Some((_, text)) = out.last_mut() {
            text.push_str(line);
            text.push('\n');
        }
    }
    out.retain(|(name, _)| *name != "design hierarchy");
    out
}

/// Synthesises one architecture at one frame size.
pub fn synthesise(design: &Design) -> Result<Area> {
    let stat = run_yosys(design, false)?;
    let interface = design.interface();
    Ok(Area {
        interface: (interface != crate::design::Interface::Raw).then(|| interface.name()),
        ..parse_stat(design.arch().name(), &stat)
    })
}

/// Synthesises one raw top with its direct children kept apart, and
/// estimates each stage (see the module doc).
pub fn by_stage(design: &Design) -> Result<Area> {
    if design.interface() != crate::design::Interface::Raw {
        bail!("the area by stage is of the core's own ports (--interface raw)");
    }
    let arch = design.arch();
    let top = design.module_name();
    let stat = run_yosys(design, true)?;
    let mut stages: BTreeMap<&'static str, StageArea> = BTreeMap::new();
    let mut cells = BTreeMap::new();
    for (module, text) in stat_modules(&stat) {
        let a = parse_stat(arch.name(), &text);
        let stage = match module.strip_prefix(&format!("{top}$")) {
            None => "top",
            Some(child) => crate::power::classify(arch, &[child])?.0,
        };
        let s = stages.entry(stage).or_default();
        s.alm_estimate += a.alm_estimate;
        s.luts += a.luts;
        s.ffs += a.ffs;
        s.m10k += a.m10k;
        s.dsp += a.dsp;
        for (k, n) in a.cells {
            *cells.entry(k).or_insert(0) += n;
        }
    }
    let sum = |f: fn(&StageArea) -> u64| stages.values().map(f).sum();
    Ok(Area {
        arch: arch.name(),
        interface: None,
        alm_estimate: sum(|s| s.alm_estimate),
        luts: sum(|s| s.luts),
        ffs: sum(|s| s.ffs),
        m10k: sum(|s| s.m10k),
        dsp: sum(|s| s.dsp),
        cells,
        stages: Some(stages),
    })
}

/// The modules of the top's direct children in its exported Verilog (the
/// stages, and the small blocks beside them).
pub(crate) fn stage_modules(verilog: &str, top: &str) -> Vec<String> {
    let prefix = format!("module {top}$");
    verilog
        .lines()
        .filter_map(|l| l.strip_prefix(&prefix))
        .filter_map(|l| l.split_once('(').map(|(m, _)| m))
        .filter(|m| !m.contains('$'))
        .map(|m| format!("{top}${m}"))
        .collect()
}

/// Synthesises the top `top` of `dir/top.v` part by part: each module of
/// `stages` in a yosys run of its own, then the top with those modules as
/// black boxes, each run ending with `tail` (yosys commands that write the
/// part's files, `{part}` in them replaced by a file-name stem of the
/// part). A part's netlist so depends on its own Verilog alone: in one run
/// of the whole design yosys visits each module's cells in an order that
/// follows the names made in every module before it, so the same stage
/// maps to other cells when another changes. Returns the stems, the
/// stages' first, the top's last.
///
/// Each part's files are cached ([`crate::verilator::cached`], beside the
/// Verilator models) under the hash of what decides them: its Verilog with
/// the top's name taken out of its modules' names, `tail`, and the yosys
/// binary. yosys's netlist of a module does not depend on the names of the
/// modules it is in (the same stage of two tops maps to the same cells,
/// names apart), so a stage that several tops share, or two commands, is
/// synthesised once: `area --all`, `power --all --level gate` and the
/// register build's row buffers and score rows (the same in every top)
/// reuse it. The parts not yet cached run side by side, one yosys per core.
pub(crate) fn synth_apart(
    dir: &std::path::Path,
    top: &str,
    stages: &[String],
    tail: &str,
) -> Result<Vec<String>> {
    let verilog = std::fs::read_to_string(dir.join("top.v"))
        .with_context(|| format!("cannot read {}", dir.join("top.v").display()))?;
    let version = crate::verilator::tool_version("yosys")?;
    // The files `tail` writes, as `part.EXT` in a cache entry.
    let files: Vec<String> = tail
        .split([' ', ';'])
        .filter(|w| w.contains("{part}"))
        .map(|w| w.replace("{part}", "part"))
        .collect();
    let parts: Vec<&str> = stages.iter().map(String::as_str).chain([top]).collect();
    let stems: Vec<String> = (0..parts.len()).map(|i| format!("part{i}")).collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(parts.len());
    let failures: Vec<anyhow::Error> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut failed = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(part) = parts.get(i) else { break };
                        let run = synth_part(&verilog, top, stages, part, tail, &files, &version)
                            .and_then(|entry| {
                                for f in &files {
                                    let text = std::fs::read_to_string(entry.join(f))?;
                                    let own = f.replacen("part", &stems[i], 1);
                                    std::fs::write(dir.join(own), text.replace(ANON, top))?;
                                }
                                Ok(())
                            });
                        failed.extend(run.err());
                    }
                    failed
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap_or_default())
            .collect()
    });
    match failures.into_iter().next() {
        Some(e) => Err(e),
        None => Ok(stems),
    }
}

/// The top's name in a stage's cached synthesis (see [`synth_apart`]).
const ANON: &str = "harris_part_of";

/// One part's yosys run of [`synth_apart`] into a cache entry, whose folder
/// it returns: a stage from its own modules (`part` and those below it),
/// the top's name in them replaced by [`ANON`]; the top from the whole
/// Verilog, the stages as black boxes.
fn synth_part(
    verilog: &str,
    top: &str,
    stages: &[String],
    part: &str,
    tail: &str,
    files: &[String],
    version: &[u8],
) -> Result<std::path::PathBuf> {
    // A stage's run reads only its own modules (its children are named
    // below it), since yosys's hash tables follow the order in which it
    // first met each name; the top's reads everything, the stages as black
    // boxes.
    let (source, name, boxes) = if part == top {
        (
            verilog.to_string(),
            top.to_string(),
            format!("blackbox {}; ", stages.join(" ")),
        )
    } else {
        let own = modules_below(verilog, part).replace(&format!("{top}$"), &format!("{ANON}$"));
        (own, part.replacen(top, ANON, 1), String::new())
    };
    let script = format!(
        "read_verilog part_in.v; hierarchy -top {name}; {boxes}\
         synth_intel_alm -family cyclonev -top {name}; {}",
        tail.replace("{part}", "part")
    );
    let mut h = std::collections::hash_map::DefaultHasher::new();
    std::hash::Hash::hash(&(&source, &script, version, "yosys-part-1"), &mut h);
    let key = format!("yosys-{:016x}", std::hash::Hasher::finish(&h));
    let files: Vec<&str> = files.iter().map(String::as_str).collect();
    crate::verilator::cached(&key, &files, |work| {
        std::fs::write(work.join("part_in.v"), &source)?;
        let out = Command::new("yosys")
            .current_dir(work)
            .args(["-q", "-p", &script])
            .output()
            .context("cannot run yosys")?;
        if !out.status.success() {
            bail!("yosys failed on {part}: {}", yosys_error(&out.stderr));
        }
        Ok(())
    })
}

/// The Verilog of module `name` and of the modules named below it
/// (`name$...`, its children in rust-hdl's naming), in the order of `verilog`,
/// with the defines written before them (the register build's).
fn modules_below(verilog: &str, name: &str) -> String {
    let mut out = String::new();
    let mut inside = false;
    for line in verilog.lines() {
        if let Some(rest) = line.strip_prefix("module ") {
            let m = &rest[..rest.find(['(', ' ', ';']).unwrap_or(rest.len())];
            inside = m == name || m.strip_prefix(name).is_some_and(|r| r.starts_with('$'));
        }
        // A module's lines, and the export's defines before them.
        if inside || line.starts_with("`define ") {
            out += line;
            out.push('\n');
        }
        if line.starts_with("endmodule") {
            inside = false;
        }
    }
    out
}

/// yosys's `stat` of `design`, flattened or with the top's direct children
/// synthesised apart (a section per part).
fn run_yosys(design: &Design, keep_stages: bool) -> Result<String> {
    if Command::new("yosys").arg("-V").output().is_err() {
        bail!("yosys is not installed (Debian: apt-get install yosys)");
    }
    let top = design.module_name();
    let (width, height) = design.max_size();
    let dir = std::env::temp_dir().join(format!(
        "harris-hdl-area-{}-{top}-{width}x{height}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let verilog = crate::export::verilog::verilog(design);
    std::fs::write(dir.join("top.v"), &verilog)?;
    let stat = if keep_stages {
        let stages = stage_modules(&verilog, top);
        synth_apart(&dir, top, &stages, "tee -q -o {part}.stat stat").map(|stems| {
            stems
                .iter()
                .map(|s| std::fs::read_to_string(dir.join(format!("{s}.stat"))).unwrap_or_default())
                .collect::<String>()
        })
    } else {
        let script = format!(
            "read_verilog top.v; synth_intel_alm -family cyclonev -top {top}; tee -q -o stat.txt stat"
        );
        Command::new("yosys")
            .current_dir(&dir)
            .args(["-q", "-p", &script])
            .output()
            .context("cannot run yosys")
            .and_then(|out| {
                let stat = std::fs::read_to_string(dir.join("stat.txt")).unwrap_or_default();
                if !out.status.success() || stat.is_empty() {
                    bail!("yosys failed on {top}: {}", yosys_error(&out.stderr));
                }
                Ok(stat)
            })
    };
    let _ = std::fs::remove_dir_all(&dir);
    stat
}

/// The first line of yosys's error output that names an error.
pub(crate) fn yosys_error(stderr: &[u8]) -> String {
    String::from_utf8_lossy(stderr)
        .lines()
        .find(|l| l.contains("ERROR"))
        .unwrap_or("no message")
        .to_string()
}
