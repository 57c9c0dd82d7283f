//! Reading images and writing results without losing anything the user had.
//!
//! Every command reads its images through [`load_gray`] (an image streamed
//! as it is) or [`load_source`] (an image resized first), which check the
//! size in the file's header before decoding and decode with allocation
//! limits. Every command writes through an [`Outputs`] plan: all its output
//! paths are checked before anything is computed (folder present, not a
//! special file, not one of the command's inputs, not replaced without
//! `--force`), and each file is written to a temporary file in the same
//! folder and moved into place, or removed if the write fails.

use crate::model::{Corner, Image};
use anyhow::{Context, Result, bail};
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// The largest side of an image that is resized before it is simulated.
pub const MAX_SOURCE_SIDE: usize = 8192;

/// The most memory one image's decoder may allocate.
pub const MAX_DECODE_BYTES: u64 = 512 << 20;

/// Reads an image that is streamed as it is (PNG, JPEG, PGM/PPM, TIFF,
/// anything `image` decodes) as 8-bit gray with `image`'s own luma
/// conversion; its size is checked against the hardware from the header,
/// before anything is decoded.
pub fn load_gray(path: &Path) -> Result<Image> {
    let gray = decode(path, crate::params::check_frame_size)?;
    let (w, h) = (gray.width() as usize, gray.height() as usize);
    Image::new(w, h, gray.into_raw()).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

/// Reads an image that is [`resize`]d before it is simulated, as 8-bit gray:
/// any size up to [`MAX_SOURCE_SIDE`] a side (the hardware's limits apply
/// to the size it is resized to).
pub fn load_source(path: &Path) -> Result<image::GrayImage> {
    decode(path, |w, h| {
        if w.max(h) > MAX_SOURCE_SIDE {
            return Err(format!(
                "image is {w} x {h}; images to be resized may be at most {MAX_SOURCE_SIDE} pixels a side"
            ));
        }
        if w == 0 || h == 0 {
            return Err(format!("image is {w} x {h}"));
        }
        Ok(())
    })
}

fn decode(
    path: &Path,
    check: impl Fn(usize, usize) -> Result<(), String>,
) -> Result<image::GrayImage> {
    let shown = path.display();
    if path.is_dir() {
        bail!("{shown} is a folder, not an image");
    }
    let open = || -> Result<image::ImageReader<std::io::BufReader<std::fs::File>>> {
        let reader = image::ImageReader::open(path)
            .with_context(|| format!("cannot read {shown}"))?
            .with_guessed_format()
            .with_context(|| format!("cannot read {shown}"))?;
        if reader.format().is_none() {
            bail!("{shown} is not an image (PNG, JPEG, PGM/PPM, TIFF, ...)");
        }
        Ok(reader)
    };
    let (w, h) = open()?
        .into_dimensions()
        .map_err(|e| decode_error(path, e))?;
    check(w as usize, h as usize).map_err(|e| anyhow::anyhow!("{shown}: {e}"))?;
    let mut reader = open()?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(w);
    limits.max_image_height = Some(h);
    limits.max_alloc = Some(MAX_DECODE_BYTES);
    reader.limits(limits);
    Ok(reader
        .decode()
        .map_err(|e| decode_error(path, e))?
        .to_luma8())
}

/// One line that names the file and what is wrong with it.
fn decode_error(path: &Path, e: image::ImageError) -> anyhow::Error {
    use image::error::{ImageError, LimitErrorKind, UnsupportedErrorKind};
    let shown = path.display();
    match e {
        ImageError::Unsupported(u) => match u.kind() {
            UnsupportedErrorKind::Color(_) => anyhow::anyhow!(
                "{shown}: its colour type is not supported (save it as 8- or 16-bit gray, RGB or RGBA)"
            ),
            _ => anyhow::anyhow!("{shown}: not supported: {u}"),
        },
        ImageError::Limits(l) if matches!(l.kind(), LimitErrorKind::InsufficientMemory) => {
            anyhow::anyhow!(
                "{shown}: decoding it would take more than {} MiB",
                MAX_DECODE_BYTES >> 20
            )
        }
        e => anyhow::anyhow!("{shown} cannot be decoded: {e}"),
    }
}

/// The output paths of one command and the inputs they must not replace,
/// checked together before the command computes anything.
pub struct Outputs {
    inputs: Vec<(PathBuf, (u64, u64))>,
    planned: Vec<PathBuf>,
}

impl Outputs {
    /// A plan that must not replace any of `inputs` (paths that do not
    /// exist are ignored).
    pub fn new<'a>(inputs: impl IntoIterator<Item = &'a Path>) -> Self {
        let inputs = inputs
            .into_iter()
            .filter_map(|p| {
                std::fs::metadata(p)
                    .ok()
                    .map(|m| (p.to_path_buf(), (m.dev(), m.ino())))
            })
            .collect();
        Self {
            inputs,
            planned: Vec::new(),
        }
    }

    /// Checks that `path` (given as `what`, e.g. `--overlay`) can be
    /// written: its folder exists, it is not planned twice, it is not a
    /// special file, a folder or an input of the command (also through a
    /// link), and it exists only if `force`.
    pub fn check(&mut self, what: &str, path: &Path, force: bool) -> Result<()> {
        let shown = path.display();
        if path.file_name().is_none() {
            bail!("{what} {shown} is not a file name");
        }
        let dir = folder(path);
        if !dir.is_dir() {
            bail!("cannot write {shown}: no folder {}", dir.display());
        }
        if self.planned.iter().any(|p| same_path(p, path)) {
            bail!("{what} {shown} is written twice by this command");
        }
        if let Ok(m) = std::fs::metadata(path) {
            if let Some((input, _)) = self.inputs.iter().find(|(_, id)| *id == (m.dev(), m.ino())) {
                bail!("{what} {shown} would replace the input {}", input.display());
            }
            if !m.is_file() {
                bail!("{what} {shown} is not a regular file; it is never replaced");
            }
        }
        if std::fs::symlink_metadata(path).is_ok() && !force {
            bail!("{shown} exists already; pass --force to replace it");
        }
        self.planned.push(path.to_path_buf());
        Ok(())
    }
}

/// The folder a path's file goes into.
fn folder(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Two paths that name the same place (the same file, if it exists).
fn same_path(a: &Path, b: &Path) -> bool {
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        (Ok(x), Ok(y)) => (x.dev(), x.ino()) == (y.dev(), y.ino()),
        _ => a == b,
    }
}

/// A temporary file beside `path` that becomes `path` on [`Staged::commit`]
/// and is removed if it is dropped before.
pub struct Staged {
    tmp: PathBuf,
    path: PathBuf,
}

impl Staged {
    /// Reserves the temporary name for `path` (nothing is created yet).
    pub fn new(path: &Path) -> Result<Self> {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let name = path
            .file_name()
            .with_context(|| format!("{} is not a file name", path.display()))?;
        let tmp = folder(path).join(format!(
            ".{}.tmp{}-{}",
            name.to_string_lossy(),
            std::process::id(),
            NEXT.fetch_add(1, Ordering::Relaxed)
        ));
        Ok(Self {
            tmp,
            path: path.to_path_buf(),
        })
    }

    /// Where to write: the temporary file.
    pub fn tmp(&self) -> &Path {
        &self.tmp
    }

    /// Moves the written file into place; refuses a special file, a folder
    /// or (without `force`) an existing file found there meanwhile.
    pub fn commit(self, force: bool) -> Result<()> {
        let shown = self.path.display();
        if let Ok(m) = std::fs::metadata(&self.path)
            && !m.is_file()
        {
            bail!("{shown} is not a regular file; it is never replaced");
        }
        if std::fs::symlink_metadata(&self.path).is_ok() && !force {
            bail!("{shown} exists already; pass --force to replace it");
        }
        std::fs::rename(&self.tmp, &self.path)
            .map_err(|e| anyhow::anyhow!("cannot write {shown}: {e}"))
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.tmp);
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder, so a
/// failed write leaves nothing behind; refuses to replace an existing file
/// unless `force`, and never replaces a special file.
pub fn write_new(path: &Path, bytes: &[u8], force: bool) -> Result<()> {
    let staged = Staged::new(path)?;
    std::fs::write(staged.tmp(), bytes)
        .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", path.display()))?;
    staged.commit(force)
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

/// `img` resized to `width x height` (a size the hardware supports) with
/// the triangle (bilinear) filter; the same pixels when it has that size.
pub fn resize(img: &image::GrayImage, width: usize, height: usize) -> Result<Image> {
    let same = (img.width() as usize, img.height() as usize) == (width, height);
    let pixels = if same {
        img.as_raw().clone()
    } else {
        image::imageops::resize(
            img,
            width as u32,
            height as u32,
            image::imageops::FilterType::Triangle,
        )
        .into_raw()
    };
    Image::new(width, height, pixels).map_err(anyhow::Error::msg)
}
