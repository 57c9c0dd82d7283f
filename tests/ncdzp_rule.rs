//! The NCDZP rule itself, worked out by hand, and the exact mode's promise
//! as a property: the hardware and the fast model are checked against this
//! rule, so it is checked here against arithmetic, not against itself.

use harris_hdl::design::{Fraction, Mode};
use harris_hdl::model::proposed::{
    abs_sum, detect_frame, is_nc, prune_threshold, q_value, zero_column,
};
use harris_hdl::model::{self, Image};
use proptest::prelude::*;

mod common;

fn frac(num: u32) -> Fraction {
    Fraction::new(num).unwrap()
}

#[test]
fn kernels_by_hand() {
    assert_eq!(abs_sum(&[[1, -2, 3], [-4, 5, -6], [7, -8, 9]]), 45);
    assert_eq!(q_value(&[[1; 3]; 3], &[[-2; 3]; 3]), 9 * 18);
    // t = (M_prev * num) >> 12: 1000 * 205 / 4096 = 50.05.
    assert_eq!(prune_threshold(1000, frac(205)), 50);
    assert_eq!(prune_threshold(4096, frac(205)), 205);
    assert_eq!(prune_threshold(4095, frac(1)), 0);
    assert_eq!(prune_threshold(4096, frac(1)), 1);
    // (2^32 - 1) * 4095 / 4096, no overflow.
    assert_eq!(prune_threshold(u32::MAX, frac(4095)), 4_293_918_719);
    assert_eq!(prune_threshold(0, frac(4095)), 0);
    // NC iff q <= t: equality prunes.
    assert!(is_nc(50, 50));
    assert!(!is_nc(51, 50));
    assert!(is_nc(0, 0));
    assert!(!is_nc(1, 0));
}

#[test]
fn zero_column_truth_table_of_both_modes() {
    for bits in 0..8u8 {
        let (l, h, r) = (bits & 4 != 0, bits & 2 != 0, bits & 1 != 0);
        assert_eq!(zero_column(l, h, r, Mode::Paper), l && h, "{l} {h} {r}");
        assert_eq!(
            zero_column(l, h, r, Mode::Exact),
            l && h && r,
            "{l} {h} {r}"
        );
    }
}

/// 7 x 7, one pixel of value 10 at (3, 3): `Ix = +-10` at (2, 3) and
/// (4, 3), `Iy = +-10` at (3, 2) and (3, 4). Over the 3 x 3 centres, `q` is
/// 100 at the corners of that square, 200 at its edges, 400 at (3, 3).
fn dot() -> Image {
    Image::from_fn(7, 7, |x, y| if (x, y) == (3, 3) { 10 } else { 0 })
}

#[test]
fn one_frame_by_hand() {
    let img = dot();
    // M_prev = 400, F = 1/2: t = 200; the edges (q = 200) are pruned.
    let f = detect_frame(&img, 0, 400, Mode::Paper, frac(2048));
    let q: Vec<u32> = (2..5)
        .flat_map(|y| (2..5).map(move |x| (x, y)))
        .map(|(x, y)| f.q.at(x, y))
        .collect();
    assert_eq!(q, [100, 200, 100, 200, 400, 200, 100, 200, 100]);
    assert_eq!(f.pruning.prune_threshold, 200);
    assert_eq!(f.pruning.frame_max, 400);
    assert_eq!((f.pruning.pruned, f.pruning.centres), (8, 9));
    assert!(!f.nc.at(3, 3) && f.nc.at(2, 3) && f.nc.at(0, 0));
    // M_prev = 399: t = 199 and the edges are candidates.
    let g = detect_frame(&img, 0, 399, Mode::Paper, frac(2048));
    assert_eq!((g.pruning.prune_threshold, g.pruning.pruned), (199, 4));
    // Row 3: NC = T T T F T T T (columns 0..6, outside the centres NC).
    // Paper zeroes column x iff NC(x-1) & NC(x); exact also needs NC(x+1).
    let row = |m: Mode| {
        let z = detect_frame(&img, 0, 400, m, frac(2048)).zeroed;
        (1..6).map(|x| z.at(x, 3)).collect::<Vec<bool>>()
    };
    assert_eq!(row(Mode::Paper), [true, true, false, false, true]);
    assert_eq!(row(Mode::Exact), [true, false, false, false, true]);
    // RPG: R = 0 at every pruned centre; (3, 3) keeps its R in exact mode.
    let exact = detect_frame(&img, 0, 400, Mode::Exact, frac(2048));
    let conventional = model::trace(&img, 0);
    for y in 2..5 {
        for x in 2..5 {
            let want = if (x, y) == (3, 3) {
                conventional.r.at(3, 3)
            } else {
                0
            };
            assert_eq!(exact.r.at(x, y), want, "({x}, {y})");
        }
    }
}

fn image() -> impl Strategy<Value = Image> {
    (7usize..48, 7usize..32, any::<u64>(), 0u8..4)
        .prop_map(|(w, h, seed, kind)| common::random_image(w, h, seed, kind))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]
    #[test]
    fn exact_mode_leaves_r_unchanged_at_every_candidate(
        img in image(),
        m_prev in prop_oneof![Just(0u32), 0u32..20_000_000, Just(u32::MAX)],
        num in 1u32..4096,
    ) {
        let conventional = model::trace(&img, 0);
        for mode in [Mode::Paper, Mode::Exact] {
            let f = detect_frame(&img, 0, m_prev, mode, frac(num));
            for y in 2..img.height - 2 {
                for x in 2..img.width - 2 {
                    let nc = f.nc.at(x, y);
                    prop_assert_eq!(nc, f.q.at(x, y) <= prune_threshold(m_prev, frac(num)));
                    if nc {
                        prop_assert_eq!(f.r.at(x, y), 0, "RPG at ({}, {})", x, y);
                    } else if mode == Mode::Exact {
                        prop_assert_eq!(f.r.at(x, y), conventional.r.at(x, y), "({}, {})", x, y);
                    }
                }
            }
        }
    }
}
