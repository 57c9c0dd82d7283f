//! The Verilator engine: the exported Verilog compiled with Verilator and
//! driven by `synth/harness.cpp`, cached per design.

use crate::design::{Design, Pruning};
use crate::export::{self, testbench::stimulus_hex};
use crate::model::{Corner, Frame};
use crate::top::StreamIn;
use anyhow::{Context, Result, bail};
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};
use std::process::Command;

const HARNESS: &str = include_str!("../synth/harness.cpp");

/// Where built simulators are kept: `$HARRIS_HDL_CACHE`, by default
/// `$TMPDIR/harris-hdl-verilator`.
pub fn cache_root() -> PathBuf {
    std::env::var_os("HARRIS_HDL_CACHE")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("harris-hdl-verilator"))
}

/// Builds (or finds in the cache) the Verilator model of a design's top
/// level; returns the simulator binary.
pub fn build(design: &Design) -> Result<PathBuf> {
    build_flavour(design, Flavour::Plain)
}

/// What a Verilator build records besides the events.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Flavour {
    /// Events only.
    Plain,
    /// Toggle coverage of the frames after the first.
    Coverage,
    /// Toggle coverage and a VCD of the same clocks.
    CoverageTrace,
}

/// [`build`] in a flavour (see `synth/harness.cpp`).
pub fn build_flavour(design: &Design, flavour: Flavour) -> Result<PathBuf> {
    let version = Command::new("verilator")
        .arg("--version")
        .output()
        .map_err(|_| {
            anyhow::anyhow!("verilator is not installed (Debian: apt-get install verilator)")
        })?;
    let top = design.module_name();
    let (width, height) = design.size();
    let verilog = export::verilog::verilog(design);
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (&verilog, HARNESS, &version.stdout, flavour).hash(&mut h);
    let dir = cache_root().join(format!("{top}-{width}x{height}-{:016x}", h.finish()));
    let binary = dir.join("obj").join("sim");
    if binary.exists() {
        return Ok(binary);
    }
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    // The export's time scale, so that a VCD's times are in picoseconds.
    std::fs::write(
        dir.join(format!("{top}.v")),
        format!("`timescale 1ns/1ps\n{verilog}"),
    )?;
    std::fs::write(dir.join("harness.cpp"), HARNESS)?;
    let (cov_flag, cov_define): (&[&str], &str) = match flavour {
        Flavour::Plain => (&[], ""),
        Flavour::Coverage => (&["--coverage-toggle"], " -DCOVERAGE"),
        Flavour::CoverageTrace => (&["--coverage-toggle", "--trace"], " -DCOVERAGE -DTRACE"),
    };
    let out = harness_build(&dir, design, &format!("-O2{cov_define}"))
        .args(cov_flag)
        .arg(format!("{top}.v"))
        .arg("harness.cpp")
        .output()
        .context("cannot run verilator")?;
    if !out.status.success() || !binary.exists() {
        bail!(
            "verilator could not build {top}: {}",
            first_error(&out.stderr)
        );
    }
    Ok(binary)
}

/// A `verilator` command that builds `obj/sim` in `dir` around
/// `synth/harness.cpp` for the top level of `design`, with the flags every
/// build here shares and `cflags` for the C++ compiler; the caller adds its
/// own flags and sources.
pub(crate) fn harness_build(dir: &Path, design: &Design, cflags: &str) -> Command {
    let top = design.module_name();
    let stats = if design.mode().is_some() {
        " -DHAS_STATS"
    } else {
        ""
    };
    let mut cmd = Command::new("verilator");
    cmd.current_dir(dir)
        .args([
            "--cc",
            "--exe",
            "--build",
            "-O3",
            "-j",
            "2",
            "--top-module",
            top,
        ])
        .args([
            "-Wno-fatal",
            "-Wno-lint",
            "-Wno-style",
            "--Mdir",
            "obj",
            "-o",
            "sim",
        ])
        .arg("-CFLAGS")
        .arg(format!(
            "{cflags} -DTOP_HEADER='\"V{top}.h\"' -DTOP_CLASS=V{top}{stats}"
        ));
    cmd
}

/// The first line of a tool's error output that names an error.
pub(crate) fn first_error(stderr: &[u8]) -> String {
    String::from_utf8_lossy(stderr)
        .lines()
        .find(|l| l.contains("Error") || l.contains("error"))
        .unwrap_or("no message")
        .to_string()
}

/// What a Verilator run returned.
pub struct Output {
    /// The finished frames.
    pub frames: Vec<Frame>,
    /// Clocks run, the drain included.
    pub clocks: u64,
    /// Seconds the clock loop took.
    pub seconds: f64,
}

/// Runs `inputs` (one per clock, constant threshold `t`) through the
/// Verilator model of `design` and drains it.
pub fn run(binary: &Path, design: &Design, inputs: &[StreamIn], t: u32) -> Result<Output> {
    let dir = tempfile_dir()?;
    let stim = dir.join("stimulus.hex");
    std::fs::write(&stim, stimulus_hex(inputs))?;
    let out = Command::new(binary)
        .arg(&stim)
        .arg(t.to_string())
        .arg(design.drain_clocks().to_string())
        .output()
        .with_context(|| format!("cannot run {}", binary.display()))?;
    let _ = std::fs::remove_dir_all(&dir);
    if !out.status.success() {
        bail!(
            "the Verilator model failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    parse_events(&String::from_utf8_lossy(&out.stdout), design)
}

/// What a coverage build measured: the toggle coverage file's text, the
/// clocks it covers (those after the first `frame_done`) and the frames.
pub struct Coverage {
    /// The coverage file's text.
    pub text: String,
    /// Clocks the counts cover.
    pub measured: u64,
    /// The finished frames.
    pub frames: Vec<Frame>,
}

/// Streams `frames` back to back (threshold `t`) through a coverage build
/// (`extra`: the harness's VCD arguments, or none) and reads the coverage.
pub fn run_coverage(
    binary: &Path,
    design: &Design,
    frames: &[&crate::model::Image],
    t: u32,
    extra: &[std::ffi::OsString],
) -> Result<Coverage> {
    let dir = tempfile_dir()?;
    let stim = dir.join("stimulus.hex");
    let cov = dir.join("coverage.dat");
    let inputs = crate::sim::frame_inputs(frames, t, || false);
    std::fs::write(&stim, stimulus_hex(&inputs))?;
    let out = Command::new(binary)
        .arg(&stim)
        .arg(t.to_string())
        .arg(design.drain_clocks().to_string())
        .arg(&cov)
        .args(extra)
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
    let measured = stdout
        .lines()
        .find_map(|l| {
            l.strip_prefix("measured ")
                .and_then(|n| n.trim().parse().ok())
        })
        .context("the harness did not say how many clocks it measured")?;
    let frames = parse_events(&stdout, design)?.frames;
    Ok(Coverage {
        text,
        measured,
        frames,
    })
}

fn tempfile_dir() -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!(
        "harris-hdl-run-{}-{:?}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default()
            .as_nanos()
    ));
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    Ok(dir)
}

fn parse_events(text: &str, design: &Design) -> Result<Output> {
    let stats = design.mode().is_some();
    let mut frames = Vec::new();
    let mut corners = Vec::new();
    let (mut clocks, mut seconds) = (0, 0.0);
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let n = |i: usize| -> Result<u64> {
            f.get(i)
                .and_then(|s| s.parse().ok())
                .with_context(|| format!("bad harness line {line:?}"))
        };
        match f.first() {
            Some(&"C") => corners.push(Corner {
                x: n(1)? as usize,
                y: n(2)? as usize,
                score: n(3)? as u32,
            }),
            Some(&"F") => frames.push(Frame {
                corners: std::mem::take(&mut corners),
                pruning: if stats {
                    Some(Pruning {
                        centres: design.centres(),
                        pruned: n(1)?,
                        frame_max: n(2)? as u32,
                        prune_threshold: n(3)? as u32,
                    })
                } else {
                    None
                },
            }),
            Some(&"clocks") => clocks = n(1)?,
            Some(&"measured") => {}
            Some(&"seconds") => {
                seconds = f
                    .get(1)
                    .and_then(|s| s.parse().ok())
                    .with_context(|| format!("bad harness line {line:?}"))?
            }
            _ => bail!("bad harness line {line:?}"),
        }
    }
    Ok(Output {
        frames,
        clocks,
        seconds,
    })
}
