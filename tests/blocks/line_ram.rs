//! `stages::ram::LineRam`: a row buffer of a depth that is no power of two,
//! registered read (old data when the same word is written) and an output
//! register, against its Verilog.

use super::harness::{check_with, vectors};
use harris_hdl::params::ADDR_BITS;
use harris_hdl::stages::ram::{ECP5_DEPTH, LineRam};
use rust_hdl::prelude::*;

/// Writes every word of an odd depth once (read address one behind, so the
/// outputs are compared from the second pass on), then random traffic within
/// the depth with reads of the word written in the same clock; checks the
/// native block against its Verilog (with `iverilog`'s extra arguments) and
/// both against a memory of its own.
fn check_ram<const W: usize>(iverilog: &[&str], seed: u64) {
    const DEPTH: usize = 13;
    let d = DEPTH as u64;
    let mut v: Vec<Vec<u64>> = (0..d)
        .map(|a| vec![a.saturating_sub(1), a, a * 17 + 3, 1])
        .collect();
    let warmup = v.len();
    v.extend(
        vectors(&[ADDR_BITS, ADDR_BITS, W, 1], 400, seed)
            .into_iter()
            .map(|x| vec![x[0] % d, x[1] % d, x[2], x[3]]),
    );
    let top = (1u64 << W) - 1;
    v.extend((0..d).map(|a| vec![a, a, top - a, 1]));
    let out = check_with(
        iverilog,
        warmup,
        LineRam::<Bits<W>>::new(DEPTH),
        &[
            "read_address",
            "write_address",
            "write_data",
            "write_enable",
        ],
        &["read_data"],
        Some(|u: &mut LineRam<Bits<W>>, high| u.clock.next = Clock { clk: high }),
        &v,
        |u, x| {
            u.read_address.next = x[0].into();
            u.write_address.next = x[1].into();
            u.write_data.next = x[2].into();
            u.write_enable.next = x[3] != 0;
        },
        |u| vec![u.read_data.val().to_u64()],
    );
    // Every read is the word before the clock of its address, out one clock
    // later (the output register).
    let mut mem = [0u64; DEPTH];
    for (i, x) in v.iter().enumerate() {
        if i >= warmup && i + 1 < v.len() {
            assert_eq!(out[i + 1][0], mem[x[0] as usize], "vector {i}");
        }
        if x[3] != 0 {
            mem[x[1] as usize] = x[2];
        }
    }
}

#[test]
fn reads_the_word_written_before_at_every_address_of_an_odd_depth() {
    check_ram::<8>(&[], 71);
    check_ram::<32>(&[], 72);
    let mut ram = LineRam::<Bits<8>>::new(13);
    ram.connect_all();
    let verilog = generate_verilog(&ram);
    assert!(verilog.contains("reg [7:0] mem [0:12];"), "{verilog}");
    assert!(verilog.contains("verilator coverage_off"), "{verilog}");
}

#[test]
fn the_ecp5_branch_reads_as_the_block_ram_with_its_output_register() {
    // The ECP5 flow's branch of the Verilog: DP16KD blocks with their
    // output register, against the primitive's behavioural model; the row
    // buffers' 8-bit words (one block) and NMS's 32-bit scores (four).
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/synth/cells/dp16kd_sim.v");
    check_ram::<8>(&["-DHARRIS_HDL_ECP5", model], 73);
    check_ram::<32>(&["-DHARRIS_HDL_ECP5", model], 74);
    let mut ram = LineRam::<Bits<32>>::new(ECP5_DEPTH + 1);
    ram.connect_all();
    let deeper = generate_verilog(&ram);
    assert!(
        !deeper.contains("DP16KD"),
        "deeper than one block: inferred"
    );
}
