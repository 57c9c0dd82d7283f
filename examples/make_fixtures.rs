//! Regenerates the images in `fixtures/`.
//!
//! `cargo run --example make_fixtures -- [CAMERA_PNG]`: the synthetic images
//! always; `camera-160x120.png` too when the path of scikit-image's
//! `skimage/data/camera.png` (CC0) is given. `tests/fixtures.rs` checks that
//! the synthetic files on disk are exactly what this program makes.

use harris_hdl::fixtures::synthetic;
use image::imageops::FilterType;

fn main() -> anyhow::Result<()> {
    for (name, img) in synthetic() {
        let path = format!("fixtures/{name}.png");
        image::GrayImage::from_raw(img.width as u32, img.height as u32, img.pixels)
            .expect("size")
            .save(&path)?;
        println!("wrote {path}");
    }
    if let Some(camera) = std::env::args().nth(1) {
        let src = image::open(&camera)?.to_luma8();
        // Centre crop to 4:3, then a Lanczos resize to 160 x 120.
        let (w, h) = src.dimensions();
        let ch = w * 3 / 4;
        let crop = image::imageops::crop_imm(&src, 0, (h - ch) / 2, w, ch).to_image();
        let small = image::imageops::resize(&crop, 160, 120, FilterType::Lanczos3);
        small.save("fixtures/camera-160x120.png")?;
        println!("wrote fixtures/camera-160x120.png");
    }
    Ok(())
}
