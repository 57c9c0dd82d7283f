//! Repeatability (Schmid, Mohr, Bauckhage 2000) and pruning on the Oxford
//! affine sets: the paper's Tables I and II.
//!
//! For each pair (img1, imgN) the corners of img1 are mapped by the ground
//! truth homography into imgN and kept where they land inside the region
//! where imgN can have corners (its decision domain `3 <= x <= W-4`,
//! `3 <= y <= H-4`), the corners of imgN are mapped back by the inverse and
//! kept likewise; `n1`, `nN` are the kept counts, `repeated` the one-to-one
//! matches closer than `epsilon` (greedy, nearest first) between the kept
//! mapped img1 corners and the kept imgN corners, and
//! `r = repeated / min(n1, nN)`.

use crate::design::{Arch, Design, Fraction, Pruning};
use crate::engine::{self, Engine};
use crate::model::{self, Corner, Image};
use anyhow::{Context, Result, bail};
use serde::Serialize;
use std::path::Path;

/// A 3x3 homography, row-major, mapping `[x, y, 1]` (x = column).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Homography(pub [[f64; 3]; 3]);

impl Homography {
    pub fn identity() -> Self {
        Self([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Parses nine numbers separated by any white space (`e` or `E`
    /// exponents, blank lines and trailing spaces allowed).
    pub fn parse(text: &str) -> Result<Self, String> {
        let v: Vec<f64> = text
            .split_whitespace()
            .map(|t| {
                t.parse::<f64>()
                    .map_err(|_| format!("'{t}' is not a number"))
            })
            .collect::<Result<_, _>>()?;
        if v.len() != 9 {
            return Err(format!("{} numbers instead of 9", v.len()));
        }
        if v.iter().any(|x| !x.is_finite()) {
            return Err("a number is not finite".into());
        }
        let h = Self([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]);
        let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if scale == 0.0 || h.det().abs() <= 1e-12 * scale.powi(3) {
            return Err("the matrix is degenerate (determinant 0)".into());
        }
        Ok(h)
    }

    pub fn det(&self) -> f64 {
        let m = &self.0;
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    }

    pub fn inverse(&self) -> Self {
        let m = &self.0;
        let d = self.det();
        let c = |r0: usize, c0: usize, r1: usize, c1: usize| {
            m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]
        };
        Self([
            [c(1, 1, 2, 2) / d, -c(0, 1, 2, 2) / d, c(0, 1, 1, 2) / d],
            [-c(1, 0, 2, 2) / d, c(0, 0, 2, 2) / d, -c(0, 0, 1, 2) / d],
            [c(1, 0, 2, 1) / d, -c(0, 0, 2, 1) / d, c(0, 0, 1, 1) / d],
        ])
    }

    pub fn mul(&self, o: &Self) -> Self {
        let mut r = [[0.0; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = (0..3).map(|k| self.0[i][k] * o.0[k][j]).sum();
            }
        }
        Self(r)
    }

    /// Maps a point, dividing by the third coordinate (whatever its sign);
    /// `None` where it is 0.
    pub fn map(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        let m = &self.0;
        let w = m[2][0] * x + m[2][1] * y + m[2][2];
        if w == 0.0 {
            return None;
        }
        Some((
            (m[0][0] * x + m[0][1] * y + m[0][2]) / w,
            (m[1][0] * x + m[1][1] * y + m[1][2]) / w,
        ))
    }

    /// The scaling of pixel coordinates (pixel centres) from a `from` image
    /// to a `to` image: `x' = (x + 0.5) * sx - 0.5`.
    pub fn scaling(from: (usize, usize), to: (usize, usize)) -> Self {
        let sx = to.0 as f64 / from.0 as f64;
        let sy = to.1 as f64 / from.1 as f64;
        Self([
            [sx, 0.0, 0.5 * sx - 0.5],
            [0.0, sy, 0.5 * sy - 0.5],
            [0.0, 0.0, 1.0],
        ])
    }

    /// `H' = S_N * H * S_1^-1` for images resized from `(orig1, origN)` to `(new1, newN)`.
    pub fn adapted(
        &self,
        orig1: (usize, usize),
        new1: (usize, usize),
        orig_n: (usize, usize),
        new_n: (usize, usize),
    ) -> Self {
        Self::scaling(orig_n, new_n)
            .mul(self)
            .mul(&Self::scaling(orig1, new1).inverse())
    }
}

/// Whether `(x, y)` lies in the decision domain of a `w x h` image.
fn inside(x: f64, y: f64, w: usize, h: usize) -> bool {
    x >= 3.0 && y >= 3.0 && x <= (w - 4) as f64 && y <= (h - 4) as f64
}

/// Repeatability of one pair.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Repeat {
    pub n1: usize,
    pub n_n: usize,
    pub repeated: usize,
    pub r: f64,
}

/// The repeatability of corners `c1` (image `size1`) and `cn` (image
/// `size_n`) under `h` (img1 to imgN) with tolerance `epsilon` pixels.
pub fn repeatability(
    c1: &[Corner],
    size1: (usize, usize),
    cn: &[Corner],
    size_n: (usize, usize),
    h: &Homography,
    epsilon: f64,
) -> Repeat {
    let inv = h.inverse();
    let mapped: Vec<(f64, f64)> = c1
        .iter()
        .filter_map(|c| h.map(c.x as f64, c.y as f64))
        .filter(|&(x, y)| inside(x, y, size_n.0, size_n.1))
        .collect();
    let kept_n: Vec<(f64, f64)> = cn
        .iter()
        .filter(|c| {
            inv.map(c.x as f64, c.y as f64)
                .is_some_and(|(x, y)| inside(x, y, size1.0, size1.1))
        })
        .map(|c| (c.x as f64, c.y as f64))
        .collect();
    let mut pairs = Vec::new();
    for (i, a) in mapped.iter().enumerate() {
        for (j, b) in kept_n.iter().enumerate() {
            let d = ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
            if d < epsilon {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then((a.1, a.2).cmp(&(b.1, b.2))));
    let (mut used_a, mut used_b) = (vec![false; mapped.len()], vec![false; kept_n.len()]);
    let mut repeated = 0;
    for (_, i, j) in pairs {
        if !used_a[i] && !used_b[j] {
            used_a[i] = true;
            used_b[j] = true;
            repeated += 1;
        }
    }
    let (n1, n_n) = (mapped.len(), kept_n.len());
    let den = n1.min(n_n);
    Repeat {
        n1,
        n_n,
        repeated,
        r: if den == 0 {
            0.0
        } else {
            repeated as f64 / den as f64
        },
    }
}

/// A set of the dataset: six images (resized) and the five homographies
/// img1 -> imgN adapted to the resized coordinates.
pub struct Set {
    pub name: String,
    pub images: Vec<Image>,
    pub homographies: Vec<Homography>,
}

fn find_image(dir: &Path, n: usize) -> Result<std::path::PathBuf> {
    for ext in ["png", "ppm", "pgm", "jpg", "jpeg"] {
        let p = dir.join(format!("img{n}.{ext}"));
        if p.exists() {
            return Ok(p);
        }
    }
    bail!("{}: no img{n} (.png, .ppm, .pgm, .jpg)", dir.display())
}

/// The largest match tolerance: matching is quadratic in it, and beyond a
/// few pixels any detector repeats.
pub const MAX_EPSILON: f64 = 16.0;

/// A set is named by its folder's plain name (letters, digits, `-`, `_`),
/// which also names its report files.
pub fn check_set_name(name: &str) -> Result<()> {
    let plain = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_';
    if name.is_empty() || !name.chars().all(plain) {
        bail!("set '{name}' is not a plain name (letters, digits, - and _: a folder of --dataset)");
    }
    Ok(())
}

/// Loads one set, converted to gray and resized to `size` (`None`: native)
/// with `image`'s triangle (bilinear) filter.
pub fn load_set(root: &Path, name: &str, size: Option<(usize, usize)>) -> Result<Set> {
    check_set_name(name)?;
    let dir = root.join(name);
    if !dir.is_dir() {
        bail!("{}: no such set folder", dir.display());
    }
    let mut images = Vec::new();
    let mut orig = Vec::new();
    for n in 1..=6 {
        let path = find_image(&dir, n)?;
        let source = crate::io::load_source(&path)?;
        let native = (source.width() as usize, source.height() as usize);
        orig.push(native);
        let (w, h) = size.unwrap_or(native);
        crate::params::check_frame_size(w, h)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        images.push(crate::io::resize(&source, w, h)?);
    }
    let mut homographies = Vec::new();
    for n in 2..=6 {
        let path = dir.join(format!("H1to{n}p"));
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let h = Homography::parse(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        let new = |i: usize| (images[i].width, images[i].height);
        homographies.push(h.adapted(orig[0], new(0), orig[n - 1], new(n - 1)));
    }
    Ok(Set {
        name: name.to_string(),
        images,
        homographies,
    })
}

/// How T is chosen for each image.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Policy {
    /// One T for every image.
    Absolute(u32),
    /// T = F times the image's maximum R (conventional model).
    Relative(f64),
}

/// The threshold of one image under a policy.
pub fn threshold_for(img: &Image, policy: Policy) -> u32 {
    match policy {
        Policy::Absolute(t) => t,
        Policy::Relative(f) => {
            let (ix, iy) = model::gradients(img);
            let r = model::responses(&model::smoothing(&model::products(&ix, &iy)));
            let max = r.data.iter().copied().max().unwrap_or(0).max(0);
            (max as f64 * f).floor().min(u32::MAX as f64) as u32
        }
    }
}

/// Corners of `img` through `arch` in steady state (two identical frames),
/// on the model.
pub fn corners(
    img: &Image,
    arch: Arch,
    fraction: Fraction,
    t: u32,
) -> (Vec<Corner>, Option<Pruning>) {
    let design = Design::new(arch, img.width, img.height, fraction).expect("a loaded image");
    let f = engine::detect(Engine::Model, &design, img, t, false, &mut |_| {})
        .expect("the model takes any image of the design's size");
    (f.corners, f.pruning)
}

/// The architectures whose corners differ: the gated one finds exactly
/// the corners of `proposed-exact` (the model is the same), so the accuracy
/// tables leave it out.
pub const ACCURACY: [Arch; 3] = [Arch::Conventional, Arch::Proposed, Arch::ProposedExact];

/// Table I and II figures of one set under one policy.
#[derive(Clone, Debug, Serialize)]
pub struct SetResult {
    pub set: String,
    pub policy: Policy,
    /// Corners of img1: conventional, proposed, proposed-exact.
    pub corners_img1: [usize; 3],
    /// Repeatability of the five pairs, per architecture.
    pub repeatability: [Vec<Repeat>; 3],
    /// Max, min, average of |r_proposed - r_conventional|, and of exact.
    pub delta_proposed: [f64; 3],
    pub delta_exact: [f64; 3],
    /// Share of pruned centres on img1 (proposed, steady state), percent.
    pub pruned_percent: f64,
}

/// One point of the prune-fraction sweep (`eval --prune-fractions`): one
/// set under one fraction, from [`evaluate`] and, when power is measured,
/// the power estimate of img1.
#[derive(Clone, Debug, Serialize)]
pub struct SweepPoint {
    pub set: String,
    /// The fraction the hardware uses, `fraction_num / 4096`.
    pub fraction: f64,
    pub fraction_num: u32,
    /// Share of pruned centres on img1 (proposed, steady state), percent.
    pub pruned_percent: f64,
    /// Mean and maximum over the five pairs of `|r_proposed - r_conventional|`.
    pub delta_mean: f64,
    pub delta_max: f64,
    /// Power saving against the conventional architecture of proposed,
    /// proposed-exact and proposed-gated, percent, at the level in
    /// `power_level`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub saving_percent: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub power_level: Option<&'static str>,
}

impl SweepPoint {
    /// The point of `r`, evaluated under `fraction`, without power yet.
    pub fn new(r: &SetResult, fraction: Fraction) -> Self {
        Self {
            set: r.set.clone(),
            fraction: fraction.value(),
            fraction_num: fraction.num(),
            pruned_percent: r.pruned_percent,
            delta_mean: r.delta_proposed[2],
            delta_max: r.delta_proposed[0],
            saving_percent: None,
            power_level: None,
        }
    }
}

fn stats(d: &[f64]) -> [f64; 3] {
    let max = d.iter().copied().fold(0.0, f64::max);
    let min = d.iter().copied().fold(f64::INFINITY, f64::min);
    [max, min, d.iter().sum::<f64>() / d.len() as f64]
}

/// Evaluates one set; the images run on `threads` threads.
pub fn evaluate(
    set: &Set,
    policy: Policy,
    epsilon: f64,
    fraction: Fraction,
    threads: usize,
) -> SetResult {
    // Corners of every image and architecture, the images split over threads.
    let work: Vec<usize> = (0..set.images.len()).collect();
    let chunks: Vec<&[usize]> = work
        .chunks(set.images.len().div_ceil(threads.max(1)))
        .collect();
    type PerArch = [(Vec<Corner>, Option<Pruning>); 3];
    let mut per_image: Vec<Option<PerArch>> = vec![None; set.images.len()];
    std::thread::scope(|s| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|chunk| {
                s.spawn(move || {
                    chunk
                        .iter()
                        .map(|&i| {
                            let img = &set.images[i];
                            let t = threshold_for(img, policy);
                            (i, ACCURACY.map(|a| corners(img, a, fraction, t)))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            for (i, r) in h.join().expect("worker") {
                per_image[i] = Some(r);
            }
        }
    });
    let per_image: Vec<_> = per_image
        .into_iter()
        .map(|r| r.expect("every image"))
        .collect();
    let size = |i: usize| (set.images[i].width, set.images[i].height);
    let repeatability = [0, 1, 2].map(|a| {
        (1..6)
            .map(|n| {
                repeatability(
                    &per_image[0][a].0,
                    size(0),
                    &per_image[n][a].0,
                    size(n),
                    &set.homographies[n - 1],
                    epsilon,
                )
            })
            .collect::<Vec<_>>()
    });
    let delta = |a: usize| -> Vec<f64> {
        (0..5)
            .map(|i| (repeatability[a][i].r - repeatability[0][i].r).abs())
            .collect()
    };
    let p = per_image[0][1].1.expect("pruning");
    SetResult {
        set: set.name.clone(),
        policy,
        corners_img1: [0, 1, 2].map(|a| per_image[0][a].0.len()),
        delta_proposed: stats(&delta(1)),
        delta_exact: stats(&delta(2)),
        repeatability,
        pruned_percent: 100.0 * p.pruned as f64 / p.centres as f64,
    }
}
