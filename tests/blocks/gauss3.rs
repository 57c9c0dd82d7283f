//! `stages::arith::Gauss3`: the `[1, 2, 1]` sum, shifted, in both passes of
//! the smoothing stage (the two together against the model's 3x3 weights:
//! `tests/stages.rs`).

use super::harness::{check, vectors};
use harris_hdl::params::*;
use harris_hdl::stages::arith::Gauss3;

fn gauss<const IN: usize, const N: usize, const OUT: usize, const SH: usize, const SIGNED: bool>(
    seed: u64,
) {
    check(
        Gauss3::<IN, N, OUT, SH, SIGNED>::default(),
        &["w$0", "w$1", "w$2"],
        &["out"],
        None,
        &vectors(&[IN; 3], 600, seed),
        |u, v| {
            for (w, &x) in u.w.iter_mut().zip(v) {
                w.next = x.into();
            }
        },
        |u| vec![u.out.val().to_u64()],
    );
}

#[test]
fn the_six_sums_of_the_smoothing_stage() {
    gauss::<SQ_BITS, COL_SQ_BITS, COL_SQ_BITS, 0, false>(21);
    gauss::<CROSS_BITS, COL_CROSS_BITS, COL_CROSS_BITS, 0, true>(22);
    gauss::<COL_SQ_BITS, SUM_SQ_BITS, AC_BITS, GAUSS_SHIFT, false>(23);
    gauss::<COL_CROSS_BITS, SUM_CROSS_BITS, B_BITS, GAUSS_SHIFT, true>(24);
}
