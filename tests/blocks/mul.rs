//! `stages::arith::Mul`, `MulPipe` and `MulReg`: `p = (a * b) >> SHIFT`,
//! unsigned and two's complement.

use super::harness::{check, check_with, vectors};
use harris_hdl::params::*;
use harris_hdl::stages::arith::{Mul, MulPipe, MulReg};
use rust_hdl::prelude::*;

fn mul<const A: usize, const B: usize, const P: usize, const S: usize>(seed: u64) {
    check(
        Mul::<A, B, P, S>::default(),
        &["a", "b"],
        &["p"],
        None,
        &vectors(&[A, B], 400, seed),
        |u, v| {
            u.a.next = v[0].into();
            u.b.next = v[1].into();
        },
        |u| vec![u.p.val().to_u64()],
    );
}

#[test]
fn every_combinational_multiplier_of_the_stages() {
    // NCDZP's q (the stages' other multipliers are registered: below).
    mul::<ABSSUM_BITS, ABSSUM_BITS, Q_BITS, 0>(6);
}

/// Drives a clocked multiplier (`MulReg`, `MulPipe`: the same ports `a`,
/// `b`, `en`, `clock`, `p`) on random factors, its clock enable low on
/// every third vector so that the registers hold, with `iverilog`'s extra
/// arguments.
macro_rules! clocked_check {
    ($block:ty, $a:expr, $b:expr, $seed:expr, $iverilog:expr) => {{
        let mut v = vectors(&[$a, $b], 400, $seed);
        for (i, x) in v.iter_mut().enumerate() {
            x.push(u64::from(i % 3 != 2));
        }
        check_with(
            $iverilog,
            0,
            <$block>::default(),
            &["a", "b", "en"],
            &["p"],
            Some(|u: &mut $block, high| u.clock.next = Clock { clk: high }),
            &v,
            |u, v| {
                u.a.next = v[0].into();
                u.b.next = v[1].into();
                u.en.next = v[2] == 1;
            },
            |u| vec![u.p.val().to_u64()],
        )
    }};
}

/// A [`MulReg`] on random factors.
fn reg_check<const A: usize, const B: usize, const P: usize, const S: usize>(
    seed: u64,
    iverilog: &[&str],
) {
    clocked_check!(MulReg<A, B, P, S>, A, B, seed, iverilog);
}

/// The registered multipliers of the stages, each checked with `iverilog`'s extra arguments.
fn every_registered_multiplier(iverilog: &[&str]) {
    // Product of gradients.
    reg_check::<GRAD_BITS, GRAD_BITS, SQ_BITS, 0>(11, iverilog);
    reg_check::<GRAD_BITS, GRAD_BITS, CROSS_BITS, 0>(12, iverilog);
    // Corner response.
    reg_check::<{ AC_BITS + 1 }, { AC_BITS + 1 }, PROD_BITS, 0>(13, iverilog);
    reg_check::<B_BITS, B_BITS, PROD_BITS, 0>(14, iverilog);
    reg_check::<{ TRACE_BITS + 1 }, { TRACE_BITS + 1 }, KTERM_BITS, K_SHIFT>(15, iverilog);
}

#[test]
fn every_registered_multiplier_of_the_stages() {
    every_registered_multiplier(&[]);
}

#[test]
fn every_registered_multiplier_as_the_ecp5_dsp_primitive() {
    // The ECP5 flow's branch of the Verilog: a MULT18X18D with its input
    // registers, against the primitive's behavioural model.
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/synth/cells/mult18x18d_sim.v");
    every_registered_multiplier(&["-DHARRIS_HDL_ECP5", model]);
}

#[test]
fn the_pipelined_multiplier_of_ncdzps_threshold() {
    // `t = (M_prev * num) >> 12`, as Quartus and as the ECP5 flow build it
    // (two MULT18X18D with input and output registers there, against the
    // primitive's behavioural model).
    type T = MulPipe<Q_BITS, FRAC_NUM_BITS, Q_BITS, FRAC_SHIFT>;
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/synth/cells/mult18x18d_sim.v");
    clocked_check!(T, Q_BITS, FRAC_NUM_BITS, 16, &[]);
    clocked_check!(T, Q_BITS, FRAC_NUM_BITS, 17, &["-DHARRIS_HDL_ECP5", model]);
}
