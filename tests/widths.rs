//! Every intermediate fits the width `params` gives it, on the worst cases.

mod common;

use harris_hdl::design::{Arch, Design};
use harris_hdl::engine::{self, Engine};
use harris_hdl::model::{self, Frame, Image};
use harris_hdl::params::*;
use harris_hdl::sim;
use harris_hdl::top::HarrisConventional;
use proptest::prelude::*;

fn signed_fits(v: i64, bits: usize) -> bool {
    v >= -(1i64 << (bits - 1)) && v < (1i64 << (bits - 1))
}

fn unsigned_fits(v: i64, bits: usize) -> bool {
    v >= 0 && v < (1i64 << bits)
}

/// The images that drive each quantity to its extremes.
fn worst_cases() -> Vec<(&'static str, Image)> {
    vec![
        // 2x2 blocks: |Ix| = |Iy| = 255 at every pixel, so a = c = 65 025.
        (
            "checkerboard 2x2",
            Image::from_fn(
                16,
                16,
                |x, y| if (x / 2 + y / 2) % 2 == 0 { 0 } else { 255 },
            ),
        ),
        // Diagonal stripes: Ix = Iy = +-255 with one sign, so b = +-65 025.
        (
            "diagonal stripes",
            Image::from_fn(16, 16, |x, y| if ((x + y) / 2) % 2 == 0 { 0 } else { 255 }),
        ),
        (
            "anti-diagonal stripes",
            Image::from_fn(
                16,
                16,
                |x, y| if ((x + 16 - y) / 2) % 2 == 0 { 0 } else { 255 },
            ),
        ),
        (
            "checkerboard 1x1",
            Image::from_fn(16, 16, |x, y| if (x + y) % 2 == 0 { 0 } else { 255 }),
        ),
        (
            "single bright pixel",
            Image::from_fn(15, 15, |x, y| if (x, y) == (7, 7) { 255 } else { 0 }),
        ),
        (
            "vertical step",
            Image::from_fn(16, 16, |x, _| if x < 8 { 0 } else { 255 }),
        ),
        (
            "bright square",
            Image::from_fn(16, 16, |x, y| {
                if (5..11).contains(&x) && (5..11).contains(&y) {
                    255
                } else {
                    0
                }
            }),
        ),
    ]
}

#[test]
fn worst_case_images_stay_inside_every_width() {
    let (mut a_max, mut b_min, mut b_max, mut r_min, mut r_max) = (0, 0, 0, 0i64, 0i64);
    for (name, img) in worst_cases() {
        let t = model::trace(&img, 0);
        for &v in t.ix.data.iter().chain(&t.iy.data) {
            assert!(signed_fits(v as i64, GRAD_BITS), "{name}: gradient {v}");
        }
        for &v in t.products[0].data.iter().chain(&t.products[1].data) {
            assert!(unsigned_fits(v as i64, SQ_BITS), "{name}: square {v}");
        }
        for &v in &t.products[2].data {
            assert!(signed_fits(v as i64, CROSS_BITS), "{name}: cross {v}");
        }
        for &v in t.smoothed[0].data.iter().chain(&t.smoothed[1].data) {
            assert!(unsigned_fits(v as i64, AC_BITS), "{name}: a/c {v}");
            a_max = a_max.max(v);
        }
        for &v in &t.smoothed[2].data {
            assert!(signed_fits(v as i64, B_BITS), "{name}: b {v}");
            b_min = b_min.min(v);
            b_max = b_max.max(v);
        }
        for &v in &t.r.data {
            assert!(signed_fits(v, R_BITS), "{name}: R {v}");
            if v > 0 {
                assert!(unsigned_fits(v, SCORE_BITS), "{name}: positive R {v}");
            }
            r_min = r_min.min(v);
            r_max = r_max.max(v);
        }
    }
    // The cases really reach the extremes the widths are derived from.
    assert_eq!(a_max, 65025);
    assert_eq!((b_min, b_max), (-65025, 65025));
    assert!(
        r_min < -1_000_000_000 && r_max > 1_000_000_000,
        "R in {r_min} ..= {r_max}"
    );
}

#[test]
fn worst_case_images_are_exact_in_hardware() {
    for (name, img) in worst_cases() {
        for t in [0, 1_000_000] {
            let want = model::detect(&img, t);
            let top = HarrisConventional::new(img.width, img.height).unwrap();
            let got = sim::detect_frames(top, &[&img], t, |_| {}).unwrap();
            assert_eq!(got[0], want, "{name}, T = {t}");
        }
    }
}

/// The frames of `frames` through `design` on the native simulation and on
/// the exported Verilog in Verilator, against the model; returns the
/// model's frames.
fn exact_on_every_engine(design: &Design, frames: &[&Image], t: u32, what: &str) -> Vec<Frame> {
    let want = engine::run(Engine::Model, design, frames, t, &mut |_| {}).unwrap();
    for e in [Engine::Rtl, Engine::Verilator] {
        let got = engine::run(e, design, frames, t, &mut |_| {}).unwrap();
        assert_eq!(
            got.frames,
            want.frames,
            "{what}, {:?}, {e:?}, T = {t}",
            design.arch()
        );
    }
    want.frames
}

#[test]
fn worst_case_images_are_exact_in_the_exported_verilog_of_every_architecture() {
    // Two frames, so that the proposed architectures prune in the second.
    for (name, img) in worst_cases() {
        for arch in Arch::ALL {
            let design = Design::with_size(arch, img.width, img.height).unwrap();
            for t in [0, 1_000_000] {
                let _ = exact_on_every_engine(&design, &[&img, &img], t, name);
            }
        }
    }
}

#[test]
fn the_widest_frame_is_exact_in_verilator() {
    // 4096 wide: the row buffers' last address, 4095, and the widest x.
    // A flat background with a bright block every 64 columns, the last one
    // against the right border.
    let img = Image::from_fn(MAX_SIDE, 9, |x, y| {
        if (x % 64 >= 56 || x >= MAX_SIDE - 12) && (3..6).contains(&y) {
            230
        } else {
            40 + (x % 3) as u8
        }
    });
    for arch in [Arch::Conventional, Arch::ProposedExact] {
        let design = Design::with_size(arch, img.width, img.height).unwrap();
        let frames = exact_on_every_engine(&design, &[&img, &img], 100_000, "4096 x 9");
        // Corners out to the last columns, and (proposed) pruning at work.
        let last = frames.last().unwrap();
        assert!(last.corners.iter().any(|c| c.x > 4000), "{arch:?}");
        if let Some(p) = last.pruning {
            assert!(p.pruned > 0 && p.pruned < p.centres, "{p:?}");
        }
    }
}

#[test]
fn response_extremes_fit() {
    let edge = [0, 1, 65024, 65025];
    for a in edge {
        for c in edge {
            for b in [-65025, -65024, -1, 0, 1, 65024, 65025] {
                let r = model::response(a, b, c);
                assert!(signed_fits(r, R_BITS), "R({a}, {b}, {c}) = {r}");
                assert!(r <= 0 || unsigned_fits(r, SCORE_BITS));
                let kterm = ((a as i64 + c as i64).pow(2)) >> K_SHIFT;
                assert!(unsigned_fits(kterm, KTERM_BITS));
                assert!(unsigned_fits(a as i64 * c as i64, PROD_BITS));
                assert!(unsigned_fits(b as i64 * b as i64, PROD_BITS));
            }
        }
    }
}

proptest! {
    #[test]
    fn response_fits_for_any_smoothed_values(a in 0i32..=65025, b in -65025i32..=65025, c in 0i32..=65025) {
        let r = model::response(a, b, c);
        prop_assert!(signed_fits(r, R_BITS));
        prop_assert!(r <= 0 || unsigned_fits(r, SCORE_BITS));
    }

    #[test]
    fn smoothing_of_any_products_fits(v in proptest::collection::vec((-255i32..=255, -255i32..=255), 9)) {
        let w: [[(i32, i32, i32); 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| {
            let (ix, iy) = v[r * 3 + c];
            model::product(ix, iy)
        }));
        let a = model::smooth(&w.map(|row| row.map(|p| p.0)));
        let b = model::smooth(&w.map(|row| row.map(|p| p.2)));
        prop_assert!(unsigned_fits(a as i64, AC_BITS));
        prop_assert!(signed_fits(b as i64, B_BITS));
    }
}
