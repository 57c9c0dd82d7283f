//! The paper's Table II (share of pruned centres) and the corner counts of
//! the three architectures, on `img1` of each Oxford set resized to 640 x 480.
//!
//! `cargo run --release --example pruning_table -- [DATASET_DIR] [T]`
//! (default `../shared/data/oxford-affine`, `T = 1000000`). Images are
//! converted to gray with `image`'s luma conversion and resized with its
//! triangle (bilinear) filter; the proposed architectures report the second
//! of two identical frames (steady state), computed by the model.

use harris_hdl::detect::{Arch, Engine, detect};
use harris_hdl::model::Image;
use image::imageops::FilterType;

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let dir = args
        .next()
        .unwrap_or_else(|| "../shared/data/oxford-affine".into());
    let t: u32 = args
        .next()
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1_000_000);
    println!("| set | pruned (proposed) | corners conventional | proposed | proposed-exact |");
    println!("|---|---|---|---|---|");
    for set in ["bikes", "leuven", "trees", "ubc"] {
        let path = format!("{dir}/{set}/img1.png");
        let gray = image::open(&path)?.to_luma8();
        let small = image::imageops::resize(&gray, 640, 480, FilterType::Triangle);
        let img = Image::new(640, 480, small.into_raw()).map_err(anyhow::Error::msg)?;
        let runs: Vec<_> = Arch::ALL
            .iter()
            .map(|&a| detect(&img, a, Engine::Model, t, false, |_| {}))
            .collect::<Result<_, _>>()?;
        let p = runs[1].pruning.expect("pruning");
        println!(
            "| {set} | {:.2} % | {} | {} | {} |",
            100.0 * p.pruned as f64 / p.centres as f64,
            runs[0].corners.len(),
            runs[1].corners.len(),
            runs[2].corners.len()
        );
    }
    Ok(())
}
