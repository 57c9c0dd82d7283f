//! `R == T` is not a corner (a corner needs `R > T`), on every engine and
//! architecture: for the strongest corner of a fixture with score `S`,
//! `T = S - 1` keeps it, `T = S` and `T = S + 1` drop it.

mod common;

use harris_hdl::design::{Arch, Design};
use harris_hdl::engine::{self, Engine};

#[test]
fn the_strongest_corner_needs_a_threshold_below_its_score() {
    let img = common::fixture("square.png");
    for arch in Arch::ALL {
        let design = Design::with_size(arch, img.width, img.height).unwrap();
        let detect = |engine, t| {
            engine::detect(engine, &design, &img, t, false, &mut |_| {})
                .unwrap()
                .corners
        };
        let all = detect(Engine::Model, 0);
        let strongest = *all.iter().max_by_key(|c| c.score).unwrap();
        let s = strongest.score;
        assert!(s > 1_000_000, "{arch:?}: a real corner, S = {s}");
        let at = |corners: &[harris_hdl::model::Corner]| {
            corners
                .iter()
                .any(|c| (c.x, c.y) == (strongest.x, strongest.y))
        };
        for engine in [Engine::Model, Engine::Rtl, Engine::Verilator] {
            for (t, kept) in [(s - 1, true), (s, false), (s + 1, false)] {
                let corners = detect(engine, t);
                assert_eq!(
                    at(&corners),
                    kept,
                    "{arch:?} on {engine:?}, S = {s}, T = {t}"
                );
                assert!(
                    corners.iter().all(|c| c.score > t),
                    "{arch:?} on {engine:?}: T = {t}"
                );
            }
        }
    }
}
