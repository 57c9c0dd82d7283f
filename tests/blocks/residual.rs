//! `stages::response::Residual`: `R = ac - bb - kk` in 34 bits, as its
//! sign and its low 32 bits.

use super::harness::{check, vectors};
use harris_hdl::params::*;
use harris_hdl::stages::response::Residual;

fn drive(u: &mut Residual, v: &[u64]) {
    u.ac.next = v[0].into();
    u.bb.next = v[1].into();
    u.kk.next = v[2].into();
}

fn run(vectors: &[Vec<u64>]) -> Vec<Vec<u64>> {
    check(
        Residual::default(),
        &["ac", "bb", "kk"],
        &["neg", "low"],
        None,
        vectors,
        drive,
        |u| vec![u64::from(u.neg.val()), u.low.val().to_u64()],
    )
}

#[test]
fn residual_on_the_extremes_and_random_values() {
    run(&vectors(&[PROD_BITS, PROD_BITS, KTERM_BITS], 2000, 31));
}

#[test]
fn residual_by_hand_at_zero_and_at_the_ends_of_its_range() {
    let max = (1u64 << PROD_BITS) - 1;
    let kmax = (1u64 << KTERM_BITS) - 1;
    let low = |r: i64| (r as u64) & ((1 << SCORE_BITS) - 1);
    // (ac, bb, kk, R)
    let cases: [(u64, u64, u64, i64); 6] = [
        (1_000_000, 1000, 999, 998_001),
        (1999, 1000, 999, 0),
        (1998, 1000, 999, -1),
        (max, 0, 0, max as i64),
        // The most negative R: below -2^32, which 33 bits would not hold.
        (0, max, kmax, -(max as i64) - kmax as i64),
        (0, max, 0, -(max as i64)),
    ];
    let vectors: Vec<Vec<u64>> = cases.iter().map(|c| vec![c.0, c.1, c.2]).collect();
    for (c, got) in cases.iter().zip(run(&vectors)) {
        assert_eq!(
            got,
            vec![u64::from(c.3 < 0), low(c.3)],
            "ac, bb, kk = {c:?}"
        );
    }
}
