//! The Verilator engine: the exported Verilog compiled with Verilator and
//! driven by `synth/harness.cpp`, cached per design.

use crate::design::{Design, Interface, Pruning};
use crate::export::{self, testbench::stimulus_hex};
use crate::model::{Corner, Frame};
use crate::sim::Traffic;
use crate::top::StreamIn;
use anyhow::{Context, Result, bail};
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};
use std::process::Command;

const HARNESS: &str = include_str!("../synth/harness.cpp");
const HARNESS_VIDEO: &str = include_str!("../synth/harness_video.cpp");

/// The harness of a design: `synth/harness.cpp` for a raw top,
/// `synth/harness_video.cpp` for a wrapped one.
fn harness(design: &Design) -> &'static str {
    match design.interface() {
        Interface::Raw => HARNESS,
        _ => HARNESS_VIDEO,
    }
}

/// Where built simulators are kept: `$HARRIS_HDL_CACHE`, by default
/// `$TMPDIR/harris-hdl-verilator`.
pub fn cache_root() -> PathBuf {
    std::env::var_os("HARRIS_HDL_CACHE")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("harris-hdl-verilator"))
}

/// What `tool` says of its version (`yosys -V`, `TOOL --version`), for
/// the cache keys of what it builds.
pub(crate) fn tool_version(tool: &str) -> Result<Vec<u8>> {
    let flag = if tool == "yosys" { "-V" } else { "--version" };
    Command::new(tool)
        .arg(flag)
        .output()
        .map(|o| o.stdout)
        .map_err(|_| anyhow::anyhow!("{tool} is not installed (Debian: apt-get install {tool})"))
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
    let (width, height) = design.max_size();
    let verilog = export::verilog::verilog(design);
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (&verilog, harness(design), &version.stdout, flavour).hash(&mut h);
    let name = format!("{top}-{width}x{height}-{:016x}", h.finish());
    let dir = cached(&name, &["obj/sim"], |dir| {
        // The export's time scale, so that a VCD's times are in picoseconds.
        std::fs::write(
            dir.join(format!("{top}.v")),
            format!("`timescale 1ns/1ps\n{verilog}"),
        )?;
        std::fs::write(dir.join("harness.cpp"), harness(design))?;
        let (cov_flag, cov_define): (&[&str], &str) = match flavour {
            Flavour::Plain => (&[], ""),
            Flavour::Coverage => (&["--coverage-toggle"], "-DCOVERAGE"),
            Flavour::CoverageTrace => (&["--coverage-toggle", "--trace"], "-DCOVERAGE -DTRACE"),
        };
        let out = harness_build(dir, design, "-O2", cov_define)
            .args(cov_flag)
            .arg(format!("{top}.v"))
            .arg("harness.cpp")
            .output()
            .context("cannot run verilator")?;
        if !out.status.success() || !dir.join("obj/sim").exists() {
            bail!(
                "verilator could not build {top}: {}",
                first_error(&out.stderr)
            );
        }
        Ok(())
    })?;
    Ok(dir.join("obj").join("sim"))
}

/// The cache entry `name` under [`cache_root`], built by `build` into an
/// empty folder when it is missing or incomplete. An entry is complete once
/// its stamp, written last, records the size and hash of each of `files`
/// and they still match; it is built in a private folder under a lock and
/// moved into place whole, so concurrent runs never see half an entry and
/// never write over a simulator that another run executes.
pub(crate) fn cached(
    name: &str,
    files: &[&str],
    build: impl FnOnce(&Path) -> Result<()>,
) -> Result<PathBuf> {
    cached_in(&cache_root(), name, files, build)
}

fn cached_in(
    root: &Path,
    name: &str,
    files: &[&str],
    build: impl FnOnce(&Path) -> Result<()>,
) -> Result<PathBuf> {
    let dir = root.join(name);
    if complete(&dir, files) {
        return Ok(dir);
    }
    std::fs::create_dir_all(root).with_context(|| format!("cannot create {}", root.display()))?;
    let lock_path = root.join(format!(".{name}.lock"));
    let lock = std::fs::File::create(&lock_path)
        .with_context(|| format!("cannot create {}", lock_path.display()))?;
    lock.lock()
        .with_context(|| format!("cannot lock {}", lock_path.display()))?;
    if complete(&dir, files) {
        return Ok(dir);
    }
    let work = Scratch(root.join(format!(".{name}.build{}", std::process::id())));
    let _ = std::fs::remove_dir_all(&work.0);
    std::fs::create_dir_all(&work.0)
        .with_context(|| format!("cannot create {}", work.0.display()))?;
    build(&work.0)?;
    let mut stamp = String::new();
    for f in files {
        let (size, hash) = fingerprint(&work.0.join(f))
            .with_context(|| format!("the build of {name} made no {f}"))?;
        stamp += &format!("{f} {size} {hash:016x}\n");
    }
    std::fs::write(work.0.join(STAMP), stamp)?;
    if std::fs::symlink_metadata(&dir).is_ok() {
        let old = Scratch(root.join(format!(".{name}.old{}", std::process::id())));
        std::fs::rename(&dir, &old.0)
            .with_context(|| format!("cannot move {} aside", dir.display()))?;
    }
    std::fs::rename(&work.0, &dir).with_context(|| format!("cannot create {}", dir.display()))?;
    Ok(dir)
}

/// The file a cache entry is complete with, written last.
const STAMP: &str = "complete";

/// A folder removed when dropped (or already moved away).
struct Scratch(PathBuf);

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Whether the stamp of `dir` lists exactly `files` with their current size and hash.
fn complete(dir: &Path, files: &[&str]) -> bool {
    let Ok(stamp) = std::fs::read_to_string(dir.join(STAMP)) else {
        return false;
    };
    let lines: Vec<&str> = stamp.lines().collect();
    lines.len() == files.len()
        && files.iter().zip(&lines).all(|(f, line)| {
            fingerprint(&dir.join(f))
                .is_ok_and(|(size, hash)| *line == format!("{f} {size} {hash:016x}"))
        })
}

/// A file's size and 64-bit FNV-1a hash.
fn fingerprint(path: &Path) -> Result<(u64, u64)> {
    let bytes = std::fs::read(path)?;
    let hash = bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    Ok((bytes.len() as u64, hash))
}

/// A `verilator` command that builds `obj/sim` in `dir` around
/// `synth/harness.cpp` for the top level of `design`, with the flags every
/// build here shares, `fast` the C++ optimisation of the model's evaluation
/// code and `cflags` further compiler flags; the caller adds its own flags
/// and sources. The constructors and coverage declarations ("slow" code,
/// run once) are compiled without optimisation: with toggle coverage they
/// are most of the C++, and at -O2 most of the build time.
pub(crate) fn harness_build(dir: &Path, design: &Design, fast: &str, cflags: &str) -> Command {
    let top = design.module_name();
    let define = match design.interface() {
        Interface::Raw => "",
        Interface::Avalon => " -DAVALON",
        Interface::Axis => " -DAXIS",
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
        .arg("-MAKEFLAGS")
        .arg(format!("OPT_FAST={fast} OPT_SLOW=-O0 OPT_GLOBAL={fast}"))
        .arg("-CFLAGS")
        .arg(format!(
            "{cflags} -DTOP_HEADER='\"V{top}.h\"' -DTOP_CLASS=V{top}{define}"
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
    run_with_traffic(binary, design, inputs, t, Traffic::default())
}

/// [`run`] with a sink that stalls with probability `traffic.backpressure`
/// in each clock (the harness draws its own stalls from `traffic.seed`; the
/// source honours `pixel_ready`, see [`crate::sim::run_with_sink`]).
pub fn run_with_traffic(
    binary: &Path,
    design: &Design,
    inputs: &[StreamIn],
    t: u32,
    traffic: Traffic,
) -> Result<Output> {
    let dir = run_dir()?;
    let stim = dir.0.join("stimulus.hex");
    std::fs::write(&stim, stimulus_hex(inputs))?;
    let out = Command::new(binary)
        .arg(&stim)
        .arg(t.to_string())
        .arg(traffic.idle_limit(design).to_string())
        .arg(((traffic.backpressure * 1e6).round() as u64).to_string())
        .arg(traffic.seed.to_string())
        .output()
        .with_context(|| format!("cannot run {}", binary.display()))?;
    if !out.status.success() {
        bail!("{}", failure(binary, &out));
    }
    parse_events(&String::from_utf8_lossy(&out.stdout), design, inputs)
}

/// Plays `items` through the Verilator model of a wrapped design (see
/// [`crate::stream`]: the same rules and the same sink, clock for clock),
/// then idles until `frames` frame ends were taken or `drain` clocks passed.
pub fn run_items(
    binary: &Path,
    items: &[crate::stream::Item],
    stall: f64,
    seed: u64,
    frames: usize,
    drain: usize,
) -> Result<(crate::stream::VideoRun, f64)> {
    use crate::top::video::Decoded;
    let dir = run_dir()?;
    let path = dir.0.join("items.txt");
    std::fs::write(&path, crate::stream::items_text(items))?;
    let out = Command::new(binary)
        .arg(&path)
        .arg(format!("{stall:?}"))
        .arg(seed.to_string())
        .arg(frames.to_string())
        .arg(drain.to_string())
        .output()
        .with_context(|| format!("cannot run {}", binary.display()))?;
    if !out.status.success() {
        bail!("{}", failure(binary, &out));
    }
    let mut run = crate::stream::VideoRun::default();
    let mut seconds = 0.0;
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let n = |i: usize| field::<u64>(&f, i, line);
        match f.first() {
            Some(&"C") => run.records.push(Decoded::Corner(
                n(1)? as usize,
                n(2)? as usize,
                n(3)? as u32,
            )),
            Some(&"F") => run
                .records
                .push(Decoded::End(n(1)?, n(2)? as u32, n(3)? as u32)),
            Some(&"R") => run.reads.push(n(1)? as u32),
            Some(&"clocks") => run.clocks = n(1)?,
            Some(&"irq") => run.irq_clocks = n(1)?,
            Some(&"seconds") => seconds = field(&f, 1, line)?,
            _ => bail!("bad harness line {line:?}"),
        }
    }
    Ok((run, seconds))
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
    let dir = run_dir()?;
    let stim = dir.0.join("stimulus.hex");
    let cov = dir.0.join("coverage.dat");
    let inputs = crate::sim::frame_inputs_with(&design.settings(frames, t), || false);
    std::fs::write(&stim, stimulus_hex(&inputs))?;
    let out = Command::new(binary)
        .arg(&stim)
        .arg(t.to_string())
        .arg(design.drain_clocks().to_string())
        .args(["0", "0"])
        .arg(&cov)
        .args(extra)
        .output()
        .with_context(|| format!("cannot run {}", binary.display()))?;
    let text = std::fs::read_to_string(&cov).unwrap_or_default();
    if !out.status.success() || text.is_empty() {
        bail!("{}", failure(binary, &out));
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    let measured = stdout
        .lines()
        .find_map(|l| {
            l.strip_prefix("measured ")
                .and_then(|n| n.trim().parse().ok())
        })
        .context("the harness did not say how many clocks it measured")?;
    let frames = parse_events(&stdout, design, &inputs)?.frames;
    Ok(Coverage {
        text,
        measured,
        frames,
    })
}

/// What went wrong in a simulator run: its error output, else its exit.
fn failure(binary: &Path, out: &std::process::Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr);
    let why = match stderr.trim() {
        "" => out.status.to_string(),
        s => s.lines().next().unwrap_or(s).to_string(),
    };
    format!("the Verilator model {} failed: {why}", binary.display())
}

/// A private folder for one simulator run, removed afterwards, whatever happens.
fn run_dir() -> Result<Scratch> {
    let dir = std::env::temp_dir().join(format!(
        "harris-hdl-run-{}-{:?}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default()
            .as_nanos()
    ));
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    Ok(Scratch(dir))
}

/// Word `i` of a harness output line, parsed.
fn field<T: std::str::FromStr>(words: &[&str], i: usize, line: &str) -> Result<T> {
    words
        .get(i)
        .and_then(|s| s.parse().ok())
        .with_context(|| format!("bad harness line {line:?}"))
}

fn parse_events(text: &str, design: &Design, inputs: &[StreamIn]) -> Result<Output> {
    let stats = design.mode().is_some();
    let mut sizes = crate::sim::FrameSizes::default();
    let mut offered = 0;
    let mut frames = Vec::new();
    let mut corners = Vec::new();
    let (mut clocks, mut seconds) = (0, 0.0);
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let n = |i: usize| field::<u64>(&f, i, line);
        match f.first() {
            Some(&"C") => corners.push(Corner {
                x: n(1)? as usize,
                y: n(2)? as usize,
                score: n(3)? as u32,
            }),
            Some(&"F") => {
                // `F consumed [pruned frame_max t]`: the record came out
                // when `consumed` inputs had been taken.
                let clock = (n(1)? as usize).min(inputs.len());
                for inp in &inputs[offered.min(clock)..clock] {
                    sizes.offer(inp);
                }
                offered = offered.max(clock);
                let centres = sizes.finished();
                frames.push(Frame {
                    corners: std::mem::take(&mut corners),
                    pruning: if stats {
                        Some(Pruning {
                            centres,
                            pruned: n(2)?,
                            frame_max: n(3)? as u32,
                            prune_threshold: n(4)? as u32,
                        })
                    } else {
                        None
                    },
                })
            }
            Some(&"clocks") => clocks = n(1)?,
            Some(&"measured") => {}
            Some(&"seconds") => seconds = field(&f, 1, line)?,
            _ => bail!("bad harness line {line:?}"),
        }
    }
    Ok(Output {
        frames,
        clocks,
        seconds,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    /// Builds entry `e` of `root` with files `a` and `obj/b`; says whether
    /// it had to build.
    fn build_or_find(root: &Path) -> bool {
        let built = Cell::new(false);
        let dir = cached_in(root, "e", &["a", "obj/b"], |d| {
            built.set(true);
            std::fs::write(d.join("a"), b"first file")?;
            std::fs::create_dir(d.join("obj"))?;
            std::fs::write(d.join("obj/b"), b"second")?;
            Ok(())
        })
        .unwrap();
        assert_eq!(std::fs::read(dir.join("a")).unwrap(), b"first file");
        assert_eq!(std::fs::read(dir.join("obj/b")).unwrap(), b"second");
        built.get()
    }

    #[test]
    fn an_entry_cut_at_any_point_is_rebuilt() {
        let root = tempfile::tempdir().unwrap();
        let e = root.path().join("e");
        assert!(build_or_find(root.path()));
        assert!(!build_or_find(root.path()), "a complete entry is kept");
        let cuts: [&dyn Fn(); 8] = [
            &|| std::fs::remove_file(e.join(STAMP)).unwrap(),
            &|| std::fs::write(e.join(STAMP), "").unwrap(),
            &|| {
                let stamp = std::fs::read_to_string(e.join(STAMP)).unwrap();
                std::fs::write(e.join(STAMP), stamp.lines().next().unwrap()).unwrap()
            },
            &|| std::fs::write(e.join("a"), b"first").unwrap(),
            &|| std::fs::write(e.join("a"), b"").unwrap(),
            &|| std::fs::write(e.join("a"), b"first fil3").unwrap(),
            &|| std::fs::remove_file(e.join("obj/b")).unwrap(),
            &|| std::fs::remove_dir_all(e.join("obj")).unwrap(),
        ];
        for (i, cut) in cuts.iter().enumerate() {
            cut();
            assert!(build_or_find(root.path()), "cut {i} is rebuilt");
            assert!(!build_or_find(root.path()), "cut {i}: then kept");
        }
        // A failed build leaves the old entry's place and no scratch folder.
        std::fs::remove_file(e.join(STAMP)).unwrap();
        let failed = cached_in(root.path(), "e", &["a"], |_| bail!("no compiler"));
        assert!(failed.is_err());
        let names: Vec<String> = std::fs::read_dir(root.path())
            .unwrap()
            .map(|d| d.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert!(
            names.iter().all(|n| n == "e" || n.ends_with(".lock")),
            "{names:?}"
        );
    }
}
