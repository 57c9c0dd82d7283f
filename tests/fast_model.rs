//! The fast model equals the reference model, bit for bit.

mod common;

use harris_hdl::design::{Fraction, Mode};
use harris_hdl::model::proposed;
use harris_hdl::model::{self, Image, fast};
use proptest::prelude::*;

fn check(a: &Image, b: &Image, t: u32) {
    assert_eq!(fast::detect(a, t), model::detect(a, t));
    for mode in [Mode::Paper, Mode::Exact] {
        for f in [
            Fraction::default(),
            Fraction::new(4095).unwrap(),
            Fraction::new(1).unwrap(),
        ] {
            let want = proposed::detect_stream(&[a, b, a], t, mode, f);
            let got = fast::detect_stream(&[a, b, a], t, mode, f);
            assert_eq!(got.len(), want.len());
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(g.corners, w.corners, "{mode:?}");
                assert_eq!(g.pruning, Some(w.pruning), "{mode:?}");
            }
        }
    }
}

#[test]
fn equal_on_every_fixture() {
    for (_, img) in common::all_fixtures() {
        for t in [0, 1_000_000] {
            check(&img, &img, t);
        }
    }
}

fn image() -> impl Strategy<Value = Image> {
    (7usize..100, 7usize..30, any::<u64>(), 0u8..4)
        .prop_map(|(w, h, seed, kind)| common::random_image(w, h, seed, kind))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]
    #[test]
    fn equal_on_random_images_and_sizes(a in image(), seed in any::<u64>(), t in prop_oneof![Just(0u32), 0u32..5_000_000, Just(u32::MAX)]) {
        // A second frame of the same size, for the proposed streams.
        let b = Image::from_fn(a.width, a.height, |x, y| a.at(a.width - 1 - x, y).wrapping_add(seed as u8));
        check(&a, &b, t);
    }
}
