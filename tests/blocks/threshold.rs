//! `stages::response::Threshold`: `S = R > T ? R : 0` with `R = ac - bb - kk`.

use super::harness::{check, vectors};
use harris_hdl::params::*;
use harris_hdl::stages::response::Threshold;

#[test]
fn threshold_on_the_extremes_and_random_values() {
    check(
        Threshold::default(),
        &["ac", "bb", "kk", "threshold"],
        &["score"],
        None,
        &vectors(&[PROD_BITS, PROD_BITS, KTERM_BITS, SCORE_BITS], 2000, 31),
        |u, v| {
            u.ac.next = v[0].into();
            u.bb.next = v[1].into();
            u.kk.next = v[2].into();
            u.threshold.next = v[3].into();
        },
        |u| vec![u.score.val().to_u64()],
    );
}
