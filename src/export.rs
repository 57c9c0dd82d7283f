//! Verilog export and the Quartus project around it.
//!
//! [`export`] writes, for one architecture and frame size: the top level's
//! Verilog, an SDC timing file, a Quartus project (`.qpf`, `.qsf`) for the
//! paper's Cyclone V 5CGXFC7C7F23C8, and a self-checking testbench with its
//! stimulus and the model's expected events.

use crate::detect::Arch;
use crate::model::proposed::{self, Fraction};
use crate::model::{self, Image};
use crate::sim::{self, Rng};
use crate::top::{HarrisConventional, HarrisProposed, StreamIn};
use anyhow::{Result, bail};
use rust_hdl::prelude::*;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Quartus family and device of the paper.
pub const FAMILY: &str = "Cyclone V";
pub const DEVICE: &str = "5CGXFC7C7F23C8";
/// The default pin map (`synth/pins.toml`).
pub const DEFAULT_PINS: &str = include_str!("../synth/pins.toml");

/// The module name of an architecture's top level.
pub fn top_name(arch: Arch) -> &'static str {
    match arch {
        Arch::Conventional => "harris_conventional",
        Arch::Proposed => "harris_proposed",
        Arch::ProposedExact => "harris_proposed_exact",
    }
}

/// The Verilog of a top level, its module renamed to [`top_name`].
pub fn verilog(arch: Arch, width: usize, height: usize) -> Result<String> {
    let text = match arch.mode() {
        None => {
            let mut t = HarrisConventional::new(width, height).map_err(anyhow::Error::msg)?;
            t.connect_all();
            generate_verilog(&t)
        }
        Some(mode) => {
            let mut t = HarrisProposed::new(width, height, mode, Fraction::default())
                .map_err(anyhow::Error::msg)?;
            t.connect_all();
            generate_verilog(&t)
        }
    };
    let name = top_name(arch);
    Ok(text
        .replace("module top(", &format!("module {name}("))
        .replace("endmodule // top\n", &format!("endmodule // {name}\n"))
        .replace("top$", &format!("{name}$")))
}

/// A port of a top level.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Port {
    pub name: String,
    pub input: bool,
    pub width: usize,
}

impl Port {
    /// The names of its bits as Quartus writes them (`pixel[3]`).
    pub fn bits(&self) -> Vec<String> {
        if self.width == 1 {
            vec![self.name.clone()]
        } else {
            (0..self.width)
                .map(|i| format!("{}[{i}]", self.name))
                .collect()
        }
    }
}

/// The ports of the top module of `verilog`, in declaration order.
pub fn ports(verilog: &str, module: &str) -> Vec<Port> {
    let start = verilog.find(&format!("module {module}(")).unwrap_or(0);
    let body = &verilog[start..];
    let end = body
        .find("// Constant declarations")
        .or_else(|| body.find("// Stub signals"))
        .unwrap_or(body.len());
    body[..end]
        .lines()
        .filter_map(|l| {
            let l = l.trim().strip_suffix(';')?;
            let mut words = l.split_whitespace();
            let dir = words.next()?;
            if dir != "input" && dir != "output" {
                return None;
            }
            let rest: Vec<&str> = words.skip(1).collect();
            let (width, name) = match rest.as_slice() {
                [name] => (1, *name),
                [range, name] => {
                    let msb: usize = range
                        .trim_start_matches('[')
                        .split(':')
                        .next()?
                        .parse()
                        .ok()?;
                    (msb + 1, *name)
                }
                _ => return None,
            };
            Some(Port {
                name: name.to_string(),
                input: dir == "input",
                width,
            })
        })
        .collect()
}

/// The SDC file: the clock, its uncertainty, I/O delays of the stream ports.
pub fn sdc(ports: &[Port], clock_mhz: f64) -> String {
    let period = 1000.0 / clock_mhz;
    let io = period * 0.2;
    let mut s = format!(
        "# harris-hdl timing constraints: {clock_mhz} MHz.\n\
         create_clock -name clock -period {period:.3} [get_ports {{clock}}]\n\
         derive_clock_uncertainty\n\
         # Stream ports: 20 % of the period for the logic outside the core.\n"
    );
    for p in ports.iter().filter(|p| p.name != "clock") {
        let cmd = if p.input {
            "set_input_delay"
        } else {
            "set_output_delay"
        };
        let _ = writeln!(
            s,
            "{cmd} -clock clock {io:.3} [get_ports {{{}{}}}]",
            p.name,
            if p.width > 1 { "[*]" } else { "" }
        );
    }
    s
}

/// Where the ports go: a board's pins, or virtual pins (evaluation).
#[derive(Clone, Debug)]
pub struct PinMap {
    pub io_standard: String,
    pub pins: BTreeMap<String, String>,
    pub io_standards: BTreeMap<String, String>,
}

impl PinMap {
    /// Parses a pin map (see `synth/pins.toml`).
    pub fn parse(text: &str, origin: &str) -> Result<Self> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            io_standard: Option<String>,
            #[serde(default)]
            pins: BTreeMap<String, String>,
            #[serde(default)]
            io_standards: BTreeMap<String, String>,
        }
        let raw: Raw = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{origin}: not a pin map: {}", e.message()))?;
        Ok(Self {
            io_standard: raw.io_standard.unwrap_or_else(|| "3.3-V LVTTL".into()),
            pins: raw.pins,
            io_standards: raw.io_standards,
        })
    }

    /// Checks the map against the ports: every named pin exists and, unless
    /// `evaluation`, every port bit has a location (`clock` always).
    pub fn check(&self, ports: &[Port], evaluation: bool, origin: &str) -> Result<()> {
        let bits: Vec<String> = ports.iter().flat_map(Port::bits).collect();
        for name in self.pins.keys().chain(self.io_standards.keys()) {
            if !bits.contains(name) {
                bail!("{origin}: '{name}' is not a port of the top level");
            }
        }
        let needed: Vec<&String> = if evaluation {
            bits.iter().filter(|b| *b == "clock").collect()
        } else {
            bits.iter().collect()
        };
        let missing: Vec<&str> = needed
            .into_iter()
            .filter(|b| !self.pins.contains_key(*b))
            .map(String::as_str)
            .collect();
        if !missing.is_empty() {
            let shown = missing
                .iter()
                .take(4)
                .copied()
                .collect::<Vec<_>>()
                .join(", ");
            let more = if missing.len() > 4 {
                format!(" and {} more", missing.len() - 4)
            } else {
                String::new()
            };
            bail!("{origin}: no location for {shown}{more} (use --evaluation for virtual pins)");
        }
        Ok(())
    }
}

/// The files of a Quartus project.
pub fn qpf(top: &str) -> String {
    format!("QUARTUS_VERSION = \"20.1\"\nPROJECT_REVISION = \"{top}\"\n")
}

/// The Quartus settings: device, sources, pins, power-analysis input.
pub fn qsf(top: &str, ports: &[Port], pins: &PinMap, evaluation: bool) -> String {
    let mut s = format!(
        "# harris-hdl Quartus settings for {top} ({mode}).\n\
         set_global_assignment -name FAMILY \"{FAMILY}\"\n\
         set_global_assignment -name DEVICE {DEVICE}\n\
         set_global_assignment -name TOP_LEVEL_ENTITY {top}\n\
         set_global_assignment -name VERILOG_FILE {top}.v\n\
         set_global_assignment -name SDC_FILE {top}.sdc\n\
         set_global_assignment -name PROJECT_OUTPUT_DIRECTORY output_files\n\
         set_global_assignment -name NUM_PARALLEL_PROCESSORS ALL\n\
         # Power Analyzer: read the switching activity of a simulation VCD\n\
         # (for example `harris-hdl power --vcd {top}.vcd`).\n\
         set_global_assignment -name POWER_USE_INPUT_FILES ON\n\
         set_global_assignment -name POWER_INPUT_FILE_NAME {top}.vcd -section_id {top}.vcd\n\
         set_instance_assignment -name POWER_READ_INPUT_FILE {top}.vcd -to {top}\n\
         set_global_assignment -name POWER_DEFAULT_INPUT_IO_TOGGLE_RATE \"12.5 %\"\n",
        mode = if evaluation {
            "evaluation: core alone, virtual pins"
        } else {
            "board pins"
        }
    );
    for p in ports {
        for bit in p.bits() {
            // Braces keep Tcl from reading `[0]` as a command.
            let bit = if bit.contains('[') {
                format!("{{{bit}}}")
            } else {
                bit
            };
            if evaluation && p.name != "clock" {
                let _ = writeln!(s, "set_instance_assignment -name VIRTUAL_PIN ON -to {bit}");
                continue;
            }
            let key = bit.trim_matches(|c| c == '{' || c == '}');
            let loc = &pins.pins[key];
            let std = pins.io_standards.get(key).unwrap_or(&pins.io_standard);
            let _ = writeln!(s, "set_location_assignment {loc} -to {bit}");
            let _ = writeln!(
                s,
                "set_instance_assignment -name IO_STANDARD \"{std}\" -to {bit}"
            );
        }
    }
    s
}

/// Stimulus of a testbench: one line per clock, `{reset, sof, pixel_valid, pixel}` in hex.
pub fn stimulus_hex(inputs: &[StreamIn]) -> String {
    let mut s = String::with_capacity(inputs.len() * 4);
    for i in inputs {
        let word = (u32::from(i.reset) << 10)
            | (u32::from(i.sof) << 9)
            | (u32::from(i.pixel_valid) << 8)
            | u32::from(i.pixel);
        let _ = writeln!(s, "{word:03x}");
    }
    s
}

/// An expected event of a testbench.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expected {
    Corner(model::Corner),
    FrameDone(Option<proposed::Pruning>),
}

/// Expected events, 96-bit hex words: kind in bits 95..88 (1 corner, 2
/// frame done); a corner has `x` in 51..42, `y` in 41..32, score in 31..0;
/// a frame done has the pruned count in 74..55, the frame maximum in 54..32
/// and `t` in 31..0.
pub fn expected_hex(events: &[Expected]) -> String {
    let mut s = String::new();
    for e in events {
        let word: u128 = match *e {
            Expected::Corner(c) => {
                (1u128 << 88) | ((c.x as u128) << 42) | ((c.y as u128) << 32) | c.score as u128
            }
            Expected::FrameDone(p) => {
                let p = p.unwrap_or_default();
                (2u128 << 88)
                    | ((p.pruned as u128) << 55)
                    | ((p.frame_max as u128) << 32)
                    | p.prune_threshold as u128
            }
        };
        let _ = writeln!(s, "{word:024x}");
    }
    s
}

/// The model's events for `frames` streamed through `arch` from reset.
pub fn model_events(arch: Arch, frames: &[&Image], t: u32) -> Vec<Expected> {
    let mut out = Vec::new();
    match arch.mode() {
        None => {
            for img in frames {
                out.extend(model::detect(img, t).into_iter().map(Expected::Corner));
                out.push(Expected::FrameDone(None));
            }
        }
        Some(mode) => {
            for f in proposed::detect_stream(frames, t, mode, Fraction::default()) {
                out.extend(f.corners.into_iter().map(Expected::Corner));
                out.push(Expected::FrameDone(Some(f.pruning)));
            }
        }
    }
    out
}

/// Clock inputs for a testbench or a Verilator run: two clocks of reset,
/// then the frames, each pixel after idle clocks with probability `gaps`.
pub fn stream_inputs(frames: &[&Image], t: u32, gaps: f64, seed: u64) -> Vec<StreamIn> {
    let mut inputs = vec![
        StreamIn {
            reset: true,
            threshold: t,
            ..Default::default()
        };
        2
    ];
    let mut rng = Rng::new(seed);
    inputs.extend(sim::frame_inputs(frames, t, || {
        gaps > 0.0 && rng.chance(gaps)
    }));
    inputs
}

/// The self-checking testbench.
pub fn testbench(
    top: &str,
    ports: &[Port],
    stimulus_len: usize,
    expected_len: usize,
    t: u32,
) -> String {
    let has_stats = ports.iter().any(|p| p.name == "stat_pruned");
    let mut decl = String::new();
    let mut conn = Vec::new();
    for p in ports {
        let range = if p.width > 1 {
            format!("[{}:0] ", p.width - 1)
        } else {
            String::new()
        };
        let kind = if p.input { "reg " } else { "wire" };
        let _ = writeln!(decl, "    {kind} {range}{};", p.name);
        conn.push(format!("        .{0}({0})", p.name));
    }
    let stats_check = if has_stats {
        "            if ({stat_pruned, stat_frame_max, stat_prune_threshold} !== want[74:0]) begin\n\
                        errors = errors + 1;\n\
                        $display(\"FAIL: frame %0d statistics %0d %0d %0d, expected %0d %0d %0d\", frames, stat_pruned, stat_frame_max, stat_prune_threshold, want[74:55], want[54:32], want[31:0]);\n\
                    end\n"
    } else {
        ""
    };
    format!(
        r#"// Self-checking testbench for {top}, written by `harris-hdl export`.
// Reads stimulus.hex (one line per clock: {{reset, sof, pixel_valid, pixel}})
// and expected.hex (the model's events, see harris_hdl::export::expected_hex),
// drives the design at 10 ns per clock and compares every event in order.
// Icarus: iverilog -o tb.vvp tb_{top}.v {top}.v && vvp tb.vvp
`timescale 1ns/1ps
module tb_{top};
    localparam N_STIM = {stimulus_len};
    localparam N_EXPECTED = {expected_len};
    localparam DRAIN = {drain};
{decl}
    reg [10:0] stim [0:N_STIM-1];
    reg [95:0] expected [0:N_EXPECTED-1];
    reg [95:0] want;
    integer cycle, e, errors, frames;

    {top} dut (
{conn}
    );

    initial begin
        $readmemh("stimulus.hex", stim);
        $readmemh("expected.hex", expected);
        cycle = 0; e = 0; errors = 0; frames = 0;
        clock = 0; reset = 1; sof = 0; pixel_valid = 0; pixel = 0;
        threshold = 32'd{t};
    end

    always #5 clock = ~clock;

    // Outputs are registered on the rising edge: check them, and drive the
    // next inputs, on the falling edge.
    always @(negedge clock) begin
        if (corner_valid === 1'b1) begin
            want = (e < N_EXPECTED) ? expected[e] : 96'd0;
            if (want[95:88] !== 8'd1 || {{corner_x, corner_y, corner_score}} !== want[51:0]) begin
                errors = errors + 1;
                $display("FAIL: corner (%0d, %0d) score %0d at event %0d, expected kind %0d (%0d, %0d) score %0d",
                         corner_x, corner_y, corner_score, e, want[95:88], want[51:42], want[41:32], want[31:0]);
            end
            e = e + 1;
        end else if (corner_valid !== 1'b0) begin
            errors = errors + 1;
            $display("FAIL: corner_valid is %b at clock %0d", corner_valid, cycle);
        end
        if (frame_done === 1'b1) begin
            want = (e < N_EXPECTED) ? expected[e] : 96'd0;
            if (want[95:88] !== 8'd2) begin
                errors = errors + 1;
                $display("FAIL: frame_done at event %0d, expected kind %0d", e, want[95:88]);
            end
{stats_check}            e = e + 1;
            frames = frames + 1;
        end else if (frame_done !== 1'b0) begin
            errors = errors + 1;
            $display("FAIL: frame_done is %b at clock %0d", frame_done, cycle);
        end
        if (cycle < N_STIM) begin
            {{reset, sof, pixel_valid, pixel}} = stim[cycle];
        end else begin
            {{reset, sof, pixel_valid, pixel}} = 11'd0;
        end
        cycle = cycle + 1;
        if (cycle == N_STIM + DRAIN) begin
            if (e != N_EXPECTED) begin
                errors = errors + 1;
                $display("FAIL: %0d events of %0d came out", e, N_EXPECTED);
            end
            if (errors == 0) $display("PASS: %0d events in %0d frames over %0d clocks", e, frames, cycle);
            else $display("FAIL: %0d errors", errors);
            $finish;
        end
    end
endmodule
"#,
        drain = sim::DRAIN_CLOCKS + 4,
        conn = conn.join(",\n"),
    )
}

/// The first line of every exported file says who wrote it.
const MARK: &str = "Generated by harris-hdl export";

fn made_by_export(path: &Path) -> bool {
    use std::io::BufRead;
    std::fs::File::open(path)
        .ok()
        .and_then(|f| std::io::BufReader::new(f).lines().next())
        .and_then(|l| l.ok())
        .is_some_and(|l| l.contains(MARK))
}

/// What to export.
pub struct ExportOptions {
    pub arch: Arch,
    pub width: usize,
    pub height: usize,
    pub clock_mhz: f64,
    /// The pin map's text and where it came from.
    pub pins: (String, String),
    pub evaluation: bool,
    pub out: PathBuf,
    /// Testbench image (resized to the export size) and stimulus settings.
    pub image: Image,
    pub threshold: u32,
    pub frames: usize,
    pub gaps: f64,
    /// Replace files in `out` that an export did not write.
    pub force: bool,
}

/// Writes the files; returns their paths.
pub fn export(o: &ExportOptions) -> Result<Vec<PathBuf>> {
    if !(o.clock_mhz > 0.0 && o.clock_mhz <= 1000.0) {
        bail!(
            "--clock-mhz {} is not a clock frequency (0 < f <= 1000)",
            o.clock_mhz
        );
    }
    let top = top_name(o.arch);
    let v = verilog(o.arch, o.width, o.height)?;
    let ports = ports(&v, top);
    let pins = PinMap::parse(&o.pins.0, &o.pins.1)?;
    pins.check(&ports, o.evaluation, &o.pins.1)?;
    let frames = vec![&o.image; o.frames];
    let inputs = stream_inputs(&frames, o.threshold, o.gaps, 1);
    let events = model_events(o.arch, &frames, o.threshold);
    let what = format!("{} {}x{}", o.arch.name(), o.width, o.height);
    let files: Vec<(String, String)> = vec![
        (
            format!("{top}.v"),
            format!("// {MARK} ({what})\n`timescale 1ns/1ps\n{v}"),
        ),
        (
            format!("{top}.sdc"),
            format!("# {MARK} ({what})\n{}", sdc(&ports, o.clock_mhz)),
        ),
        (
            format!("{top}.qsf"),
            format!(
                "# {MARK} ({what})\n{}",
                qsf(top, &ports, &pins, o.evaluation)
            ),
        ),
        (
            format!("{top}.qpf"),
            format!("# {MARK} ({what})\n{}", qpf(top)),
        ),
        (
            format!("tb_{top}.v"),
            format!(
                "// {MARK} ({what})\n{}",
                testbench(top, &ports, inputs.len(), events.len(), o.threshold)
            ),
        ),
        (
            "stimulus.hex".into(),
            format!("// {MARK} ({what})\n{}", stimulus_hex(&inputs)),
        ),
        (
            "expected.hex".into(),
            format!("// {MARK} ({what})\n{}", expected_hex(&events)),
        ),
    ];
    // Replace earlier exports, never a file of the user's.
    for (name, _) in &files {
        let path = o.out.join(name);
        if path.exists() && !o.force && !made_by_export(&path) {
            bail!(
                "{} exists and was not written by harris-hdl export; pass --force to replace it",
                path.display()
            );
        }
    }
    std::fs::create_dir_all(&o.out)
        .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", o.out.display()))?;
    let mut written = Vec::new();
    for (name, text) in files {
        let path = o.out.join(name);
        crate::io::write_new(&path, text.as_bytes(), true)?;
        written.push(path);
    }
    Ok(written)
}

/// Where `export` writes by default.
pub fn default_out(arch: Arch, width: usize, height: usize) -> PathBuf {
    Path::new("synth")
        .join("out")
        .join(format!("{}-{width}x{height}", arch.name()))
}
