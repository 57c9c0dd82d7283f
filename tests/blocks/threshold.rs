//! `stages::response::Threshold`: `S = R > T ? R : 0` with `R = ac - bb - kk`.

use super::harness::{check, vectors};
use harris_hdl::params::*;
use harris_hdl::stages::response::Threshold;

fn drive(u: &mut Threshold, v: &[u64]) {
    u.ac.next = v[0].into();
    u.bb.next = v[1].into();
    u.kk.next = v[2].into();
    u.threshold.next = v[3].into();
}

#[test]
fn threshold_on_the_extremes_and_random_values() {
    check(
        Threshold::default(),
        &["ac", "bb", "kk", "threshold"],
        &["score"],
        None,
        &vectors(&[PROD_BITS, PROD_BITS, KTERM_BITS, SCORE_BITS], 2000, 31),
        drive,
        |u| vec![u.score.val().to_u64()],
    );
}

#[test]
fn a_response_equal_to_the_threshold_is_not_a_corner() {
    // R = ac - bb - kk = 1000000 - 1000 - 999 = 998001 = S.
    let s = 998_001u64;
    let max = (1u64 << SCORE_BITS) - 1;
    let cases: [([u64; 4], u64); 9] = [
        ([1_000_000, 1000, 999, s - 1], s),
        ([1_000_000, 1000, 999, s], 0),
        ([1_000_000, 1000, 999, s + 1], 0),
        ([1_000_000, 1000, 999, 0], s),
        // R = 0 is never a corner, R = 1 is one at T = 0 only.
        ([1999, 1000, 999, 0], 0),
        ([2000, 1000, 999, 0], 1),
        ([2000, 1000, 999, 1], 0),
        // The largest R against the largest T.
        ([max, 0, 0, max], 0),
        ([max, 0, 0, max - 1], max),
    ];
    let vectors: Vec<Vec<u64>> = cases.iter().map(|(v, _)| v.to_vec()).collect();
    let native = check(
        Threshold::default(),
        &["ac", "bb", "kk", "threshold"],
        &["score"],
        None,
        &vectors,
        drive,
        |u| vec![u.score.val().to_u64()],
    );
    for ((v, want), got) in cases.iter().zip(&native) {
        assert_eq!(got, &vec![*want], "ac, bb, kk, T = {v:?}");
    }
}
