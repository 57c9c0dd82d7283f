//! `stages::arith::Gauss3x3`: the weighted 3x3 sum, shifted.

use super::harness::{check, vectors};
use harris_hdl::params::*;
use harris_hdl::stages::arith::Gauss3x3;

fn gauss<const IN: usize, const N: usize, const OUT: usize, const SH: usize, const SIGNED: bool>(
    seed: u64,
) {
    let names: Vec<String> = (0..9).map(|i| format!("w${i}")).collect();
    let inputs: Vec<&str> = names.iter().map(String::as_str).collect();
    check(
        Gauss3x3::<IN, N, OUT, SH, SIGNED>::default(),
        &inputs,
        &["out"],
        None,
        &vectors(&[IN; 9], 600, seed),
        |u, v| {
            for (w, &x) in u.w.iter_mut().zip(v) {
                w.next = x.into();
            }
        },
        |u| vec![u.out.val().to_u64()],
    );
}

#[test]
fn the_three_sums_of_the_smoothing_stage() {
    gauss::<SQ_BITS, SUM_SQ_BITS, AC_BITS, GAUSS_SHIFT, false>(21);
    gauss::<CROSS_BITS, SUM_CROSS_BITS, B_BITS, GAUSS_SHIFT, true>(22);
}
