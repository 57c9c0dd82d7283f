//! Area from open synthesis: yosys `synth_intel_alm -family cyclonev` on the
//! exported Verilog, its cells counted and an ALM estimate derived.
//!
//! The estimate follows the packing rules of yosys's Cyclone V cell models
//! (`intel_alm/common/alm_sim.v`): an ALM holds one 6-input LUT, or two
//! smaller LUTs or arithmetic cells, and four flip-flops:
//! `ALMs ~= max(ALUT6 + ceil((ALUT2..5 + ALUT_ARITH) / 2), ceil(FF / 4))`.
//! It is a lower bound of what Quartus reports; Quartus packs differently
//! and is the authority.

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
    }
}

/// Synthesises one architecture at one frame size.
pub fn synthesise(design: &Design) -> Result<Area> {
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
    std::fs::write(dir.join("top.v"), crate::export::verilog::verilog(design))?;
    let script = format!(
        "read_verilog top.v; synth_intel_alm -family cyclonev -top {top}; tee -q -o stat.txt stat"
    );
    let out = Command::new("yosys")
        .current_dir(&dir)
        .args(["-q", "-p", &script])
        .output()
        .context("cannot run yosys")?;
    let stat = std::fs::read_to_string(dir.join("stat.txt")).unwrap_or_default();
    let _ = std::fs::remove_dir_all(&dir);
    if !out.status.success() || stat.is_empty() {
        bail!("yosys failed on {top}: {}", yosys_error(&out.stderr));
    }
    let interface = design.interface();
    Ok(Area {
        interface: (interface != crate::design::Interface::Raw).then(|| interface.name()),
        ..parse_stat(design.arch().name(), &stat)
    })
}

/// The first line of yosys's error output that names an error.
pub(crate) fn yosys_error(stderr: &[u8]) -> String {
    String::from_utf8_lossy(stderr)
        .lines()
        .find(|l| l.contains("ERROR"))
        .unwrap_or("no message")
        .to_string()
}
