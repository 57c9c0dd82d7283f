//! Native simulation speed of the conventional top on one 640 x 480 frame.
//!
//! `cargo run --release --example rtl_speed`: the bundled camera fixture,
//! resized to 640 x 480, streamed at one pixel per clock; prints clocks per
//! second and checks the corners against the model.

use harris_hdl::{model, sim, top::HarrisConventional};
use image::imageops::FilterType;
use std::time::Instant;

fn main() -> anyhow::Result<()> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/camera-160x120.png");
    let small = image::open(path)?.to_luma8();
    let big = image::imageops::resize(&small, 640, 480, FilterType::Triangle);
    let img = model::Image::new(640, 480, big.into_raw()).map_err(anyhow::Error::msg)?;
    let t = 1_000_000;
    let top = HarrisConventional::new(640, 480).map_err(anyhow::Error::msg)?;
    let start = Instant::now();
    let got = sim::detect_frames(top, &[&img], t, |_| {})?;
    let seconds = start.elapsed().as_secs_f64();
    let clocks = (640 * 480 + harris_hdl::top::conventional::LATENCY + 1) as f64;
    let want = model::detect(&img, t);
    assert_eq!(got[0], want, "rtl differs from the model");
    println!(
        "conventional top, 640 x 480, native rust-hdl simulation: {:.0} clocks/s ({:.2} s, {} corners, equal to the model)",
        clocks / seconds,
        seconds,
        want.len()
    );
    Ok(())
}
