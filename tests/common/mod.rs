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
