//! Reading images and writing results without losing anything the user had.

use crate::model::{Corner, Image};
use anyhow::{Context, Result, bail};
use std::path::Path;

/// Reads PNG, JPEG, PGM/PPM (anything `image` decodes) as 8-bit gray with
/// `image`'s own luma conversion, and checks the size against the hardware.
pub fn load_gray(path: &Path) -> Result<Image> {
    let shown = path.display();
    let reader = image::ImageReader::open(path)
        .with_context(|| format!("cannot read {shown}"))?
        .with_guessed_format()
        .with_context(|| format!("cannot read {shown}"))?;
    if reader.format().is_none() {
        bail!("{shown} is not an image (PNG, JPEG, PGM/PPM, ...)");
    }
    let decoded = reader
        .decode()
        .map_err(|e| anyhow::anyhow!("{shown} cannot be decoded: {e}"))?;
    let gray = decoded.to_luma8();
    let (w, h) = (gray.width() as usize, gray.height() as usize);
    Image::new(w, h, gray.into_raw()).map_err(|e| anyhow::anyhow!("{shown}: {e}"))
}

/// Writes `bytes` to `path` through a temporary file in the same folder, so a
/// failed write leaves nothing half-written; refuses to replace an existing
/// file unless `force`.
pub fn write_new(path: &Path, bytes: &[u8], force: bool) -> Result<()> {
    let shown = path.display();
    if path.exists() && !force {
        bail!("{shown} exists already; pass --force to replace it");
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .with_context(|| format!("{shown} is not a file name"))?;
    let tmp = dir.join(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    std::fs::write(&tmp, bytes).with_context(|| format!("cannot write {shown}"))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        anyhow::anyhow!("cannot write {shown}: {e}")
    })
}

/// The image in color with each corner marked by a red ring of radius 2.
pub fn overlay_png(img: &Image, corners: &[Corner]) -> Result<Vec<u8>> {
    let mut rgb = image::RgbImage::from_fn(img.width as u32, img.height as u32, |x, y| {
        let v = img.at(x as usize, y as usize);
        image::Rgb([v, v, v])
    });
    for c in corners {
        for dy in -2i64..=2 {
            for dx in -2i64..=2 {
                if dx.abs().max(dy.abs()) != 2 {
                    continue;
                }
                let (x, y) = (c.x as i64 + dx, c.y as i64 + dy);
                if x >= 0 && y >= 0 && (x as usize) < img.width && (y as usize) < img.height {
                    rgb.put_pixel(x as u32, y as u32, image::Rgb([255, 32, 32]));
                }
            }
        }
    }
    let mut out = Vec::new();
    rgb.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)?;
    Ok(out)
}

/// `img` resized to `width x height` with the triangle (bilinear) filter;
/// the same image when it has that size already.
pub fn resize(img: &Image, width: usize, height: usize) -> Result<Image> {
    if (img.width, img.height) == (width, height) {
        return Ok(img.clone());
    }
    let g = image::GrayImage::from_raw(img.width as u32, img.height as u32, img.pixels.clone())
        .context("image buffer")?;
    let r = image::imageops::resize(
        &g,
        width as u32,
        height as u32,
        image::imageops::FilterType::Triangle,
    );
    Image::new(width, height, r.into_raw()).map_err(anyhow::Error::msg)
}
