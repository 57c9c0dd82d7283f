//! `stages::arith::Mul`: `p = (a * b) >> SHIFT`, two's complement.

use super::harness::{check, vectors};
use harris_hdl::params::*;
use harris_hdl::stages::arith::Mul;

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
fn every_multiplier_of_the_stages() {
    // Product of gradients.
    mul::<GRAD_BITS, GRAD_BITS, SQ_BITS, 0>(1);
    mul::<GRAD_BITS, GRAD_BITS, CROSS_BITS, 0>(2);
    // Corner response.
    mul::<{ AC_BITS + 1 }, { AC_BITS + 1 }, PROD_BITS, 0>(3);
    mul::<B_BITS, B_BITS, PROD_BITS, 0>(4);
    mul::<{ TRACE_BITS + 1 }, { TRACE_BITS + 1 }, KTERM_BITS, K_SHIFT>(5);
    // NCDZP: q and t.
    mul::<{ ABSSUM_BITS + 1 }, { ABSSUM_BITS + 1 }, Q_BITS, 0>(6);
    mul::<{ Q_BITS + 1 }, { FRAC_NUM_BITS + 1 }, Q_BITS, FRAC_SHIFT>(7);
}
