//! Shared test helpers.
#![allow(dead_code)]

use harris_hdl::model::Image;
use std::path::PathBuf;

/// One clock of a stage under test: settle the inputs with the clock low,
/// then raise it and settle; outputs are read after the edge.
#[macro_export]
macro_rules! tick {
    ($uut:expr) => {{
        $uut.clock.next = rust_hdl::prelude::Clock { clk: false };
        assert!(rust_hdl::prelude::simulate(&mut $uut, 1000));
        $uut.clock.next = rust_hdl::prelude::Clock { clk: true };
        assert!(rust_hdl::prelude::simulate(&mut $uut, 1000));
    }};
}

/// The fixtures folder.
pub fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures")
}

/// A fixture image by file name.
pub fn fixture(name: &str) -> Image {
    harris_hdl::io::load_gray(&fixtures_dir().join(name)).expect("fixture")
}

/// The fixtures a test simulates clock by clock in rust-hdl's native
/// simulation (tens of thousands of clocks a second): every fixture of at
/// most 160 x 120, and of the full-HD scene a 96 x 72 crop around the
/// top left corner of its noise patch, on the shaded background (17
/// corners at `T = 1000000`). The whole scene is 2 M clocks a frame, too
/// long to simulate natively in every top and mode; `tests/frame_size.rs`
/// runs it whole on the model and in Verilator.
pub fn sim_fixtures() -> Vec<(String, Image)> {
    all_fixtures()
        .into_iter()
        .map(|(name, img)| match name.as_str() {
            "scene-1920x1080.png" => (
                format!("{name} (96 x 72 at (1652, 20))"),
                Image::from_fn(96, 72, |x, y| img.at(x + 1652, y + 20)),
            ),
            _ => (name, img),
        })
        .filter(|(_, img)| img.width * img.height <= 160 * 120)
        .collect()
}

/// Every image in `fixtures/`, by file name.
pub fn all_fixtures() -> Vec<(String, Image)> {
    let mut names: Vec<String> = std::fs::read_dir(fixtures_dir())
        .expect("fixtures")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png"))
        .collect();
    names.sort();
    names
        .into_iter()
        .map(|n| (n.clone(), fixture(&n)))
        .collect()
}

/// A two's complement bit pattern of `v` in `n` bits.
pub fn twos(v: i64, n: usize) -> u64 {
    (v as u64) & ((1u64 << n) - 1)
}

/// A random `w x h` image of one of four kinds: 0 noise, 1 blocky shapes
/// (corners and plateaus), 2 extremes (0 and 255), 3 flat with a few small
/// blocks (runs of pruned columns longer than the fast model's chunks).
pub fn random_image(w: usize, h: usize, seed: u64, kind: u8) -> Image {
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let blocks: Vec<u8> = (0..64).map(|_| next() as u8).collect();
    let mut pixels = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            pixels.push(match kind {
                // Noise, blocky shapes (corners and plateaus), extremes.
                0 => next() as u8,
                1 => blocks[(x / 3 % 8) + 8 * (y / 3 % 8)],
                // Flat with a few small blocks: runs of pruned columns
                // longer than the fast model's 16-column chunks.
                3 => {
                    let b = blocks[(x / 5 % 8) + 8 * (y / 5 % 8)];
                    if b > 230 { b } else { 90 }
                }
                _ => [0, 255][(next() % 2) as usize],
            });
        }
    }
    Image::new(w, h, pixels).unwrap()
}

/// `harris-hdl ARGS...`: its standard output; the run must succeed.
pub fn harris_stdout(args: &[&str]) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
        .args(args)
        .output()
        .expect("run harris-hdl");
    assert!(
        out.status.success(),
        "harris-hdl {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}
