//! Compares a block's native `update` with its Verilog, vector by vector.
//!
//! The block alone is written out with `generate_verilog` (its module is
//! `top`), driven by a generated testbench in Icarus Verilog that prints
//! every output after every vector, and simulated natively on the same
//! vectors; the outputs must be equal bit for bit.

use harris_hdl::export::verilog::{Port, ports};
use harris_hdl::sim::Rng;
use rust_hdl::prelude::*;
use std::fmt::Write as _;
use std::process::Command;

/// Values for an input of `bits` bits: the extremes of the width (zero,
/// one, all ones, the sign boundary) and `random` random values.
pub fn values(bits: usize, random: usize, rng: &mut Rng) -> Vec<u64> {
    let mask = if bits >= 64 {
        u64::MAX
    } else {
        (1 << bits) - 1
    };
    let mut v = vec![0, 1, mask, mask >> 1, (mask >> 1) + 1, mask - 1];
    v.extend((0..random).map(|_| rng.next_u64() & mask));
    v.into_iter().map(|x| x & mask).collect()
}

/// Vectors for the inputs of the given widths: every input at each of its
/// extremes with the others at theirs in turn, then random vectors.
pub fn vectors(widths: &[usize], random: usize, seed: u64) -> Vec<Vec<u64>> {
    let mut rng = Rng::new(seed);
    let extremes: Vec<Vec<u64>> = widths.iter().map(|&b| values(b, 0, &mut rng)).collect();
    let mut out = Vec::new();
    for i in 0..extremes[0].len() {
        for j in 0..extremes[0].len() {
            out.push(
                (0..widths.len())
                    .map(|k| extremes[k][if k % 2 == 0 { i } else { j }])
                    .collect(),
            );
        }
    }
    for _ in 0..random {
        out.push(
            widths
                .iter()
                .map(|&b| values(b, 1, &mut rng).pop().unwrap())
                .collect(),
        );
    }
    out
}

fn port<'a>(all: &'a [Port], name: &str) -> &'a Port {
    all.iter()
        .find(|p| p.name == name)
        .unwrap_or_else(|| panic!("no port {name}"))
}

/// Runs `vectors` (values of `inputs`, in that order) through `uut`
/// natively (`set` drives the inputs, `get` reads `outputs`) and through its
/// Verilog in Icarus, and asserts equal outputs after every vector. A
/// clocked block (`clock` drives its `clock` input) samples each vector at
/// one rising edge and is read after it; a combinational one (`None`) is
/// read once its outputs have settled. Returns the outputs, for checks
/// against values worked out by hand.
pub fn check<B: Block>(
    uut: B,
    inputs: &[&str],
    outputs: &[&str],
    clock: Option<fn(&mut B, bool)>,
    vectors: &[Vec<u64>],
    set: impl Fn(&mut B, &[u64]),
    get: impl Fn(&B) -> Vec<u64>,
) -> Vec<Vec<u64>> {
    check_with(&[], 0, uut, inputs, outputs, clock, vectors, set, get)
}

/// [`check`] with more arguments for Icarus (defines, model files),
/// comparing the outputs from vector `warmup` on only: the earlier vectors
/// may fill a memory, whose unwritten words Verilog reads as X (and native
/// simulation as 0).
#[allow(clippy::too_many_arguments)]
pub fn check_with<B: Block>(
    iverilog: &[&str],
    warmup: usize,
    mut uut: B,
    inputs: &[&str],
    outputs: &[&str],
    clock: Option<fn(&mut B, bool)>,
    vectors: &[Vec<u64>],
    set: impl Fn(&mut B, &[u64]),
    get: impl Fn(&B) -> Vec<u64>,
) -> Vec<Vec<u64>> {
    uut.connect_all();
    let verilog = generate_verilog(&uut);
    let all = ports(&verilog, "top");
    let ins: Vec<&Port> = inputs.iter().map(|n| port(&all, n)).collect();
    let outs: Vec<&Port> = outputs.iter().map(|n| port(&all, n)).collect();
    // Native.
    let mut native = Vec::new();
    for v in vectors {
        set(&mut uut, v);
        if let Some(clock) = clock {
            clock(&mut uut, false);
            assert!(simulate(&mut uut, 1000));
            clock(&mut uut, true);
        }
        assert!(simulate(&mut uut, 1000));
        let got = get(&uut);
        let masked: Vec<u64> = got
            .iter()
            .zip(&outs)
            .map(|(&g, p)| g & mask(p.width))
            .collect();
        native.push(masked);
    }
    // Verilog.
    let dir = tempfile::tempdir().unwrap();
    let mut tb = String::from("`timescale 1ns/1ps\nmodule tb;\n");
    let clocked = clock.is_some();
    if clocked {
        tb += "    reg clock = 0;\n";
    }
    for p in ins.iter().chain(&outs) {
        let kind = if p.input { "reg" } else { "wire" };
        let _ = writeln!(tb, "    {kind} [{}:0] {};", p.width - 1, p.name);
    }
    for (k, p) in ins.iter().enumerate() {
        let _ = writeln!(
            tb,
            "    reg [{}:0] v{k} [0:{}];",
            p.width - 1,
            vectors.len() - 1
        );
        let hex: String = vectors.iter().map(|v| format!("{:x}\n", v[k])).collect();
        std::fs::write(dir.path().join(format!("v{k}.hex")), hex).unwrap();
    }
    let mut conn: Vec<String> = ins
        .iter()
        .chain(&outs)
        .map(|p| format!(".{0}({0})", p.name))
        .collect();
    if clocked {
        conn.push(".clock(clock)".into());
    }
    let _ = writeln!(tb, "    top dut({});", conn.join(", "));
    tb += "    integer i;\n    initial begin\n";
    for k in 0..ins.len() {
        let _ = writeln!(tb, "        $readmemh(\"v{k}.hex\", v{k});");
    }
    let _ = writeln!(
        tb,
        "        for (i = 0; i < {}; i = i + 1) begin",
        vectors.len()
    );
    for (k, p) in ins.iter().enumerate() {
        let _ = writeln!(tb, "            {} = v{k}[i];", p.name);
    }
    if clocked {
        tb += "            #1 clock = 1;\n            #1 clock = 0;\n";
    } else {
        tb += "            #1;\n";
    }
    let fmt = vec!["%h"; outs.len()].join(" ");
    let names: Vec<&str> = outs.iter().map(|p| p.name.as_str()).collect();
    let _ = writeln!(tb, "            $display(\"{fmt}\", {});", names.join(", "));
    tb += "        end\n        $finish;\n    end\nendmodule\n";
    std::fs::write(dir.path().join("tb.v"), tb).unwrap();
    std::fs::write(dir.path().join("top.v"), &verilog).unwrap();
    let run = |cmd: &mut Command| {
        let out = cmd
            .current_dir(dir.path())
            .output()
            .expect("Icarus Verilog is installed");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    run(Command::new("iverilog")
        .args(["-o", "tb.vvp", "tb.v", "top.v"])
        .args(iverilog));
    let text = run(Command::new("vvp").args(["-n", "tb.vvp"]));
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| !l.is_empty() && !l.starts_with("VCD"))
        .collect();
    assert_eq!(lines.len(), vectors.len(), "one line per vector");
    let verilog_out: Vec<Vec<u64>> = lines[warmup..]
        .iter()
        .map(|l| {
            l.split_whitespace()
                .map(|w| u64::from_str_radix(w, 16).unwrap_or_else(|_| panic!("output {l:?}")))
                .collect()
        })
        .collect();
    for (i, v) in vectors.iter().enumerate().skip(warmup) {
        assert_eq!(
            native[i],
            verilog_out[i - warmup],
            "inputs {inputs:?} = {v:?}: native {:?}, Verilog {:?}",
            native[i],
            verilog_out[i - warmup]
        );
    }
    native
}

fn mask(bits: usize) -> u64 {
    if bits >= 64 {
        u64::MAX
    } else {
        (1 << bits) - 1
    }
}
