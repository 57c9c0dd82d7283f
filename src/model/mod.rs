//! The golden model: the integer specification of the detector.
//!
//! One kernel function per pipeline stage, each mirrored by one hardware
//! stage in [`crate::stages`], and one frame-level function per stage that
//! maps the kernel over a whole image. [`detect`] chains them. Every hardware
//! test compares with this model exactly.
//!
//! Coordinates: `x` is the column, `y` the row, raster order. Domains:
//! gradients at `1 <= x <= W-2, 1 <= y <= H-2`; smoothing, response and
//! threshold at the centres `2 <= x <= W-3, 2 <= y <= H-3`; non-maximal
//! suppression at `3 <= x <= W-4, 3 <= y <= H-4`. Frame-level arrays hold 0
//! outside their domain.

pub mod fast;
pub mod proposed;

use crate::design::Pruning;
use crate::params::{GAUSS, GAUSS_SHIFT, K_SHIFT, check_frame_size};
use serde::Serialize;

/// One finished frame, whatever computed it (the model, the native
/// simulation, Verilator): its corners in raster order, and its pruning
/// statistics where the architecture has them.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Frame {
    pub corners: Vec<Corner>,
    pub pruning: Option<Pruning>,
}

/// An 8-bit gray image in raster order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub pixels: Vec<u8>,
}

impl Image {
    /// An image from raster-order pixels; the size must be one the hardware supports.
    pub fn new(width: usize, height: usize, pixels: Vec<u8>) -> Result<Self, String> {
        check_frame_size(width, height)?;
        if pixels.len() != width * height {
            return Err(format!(
                "{} pixels given for a {width} x {height} image",
                pixels.len()
            ));
        }
        Ok(Self {
            width,
            height,
            pixels,
        })
    }

    /// An image whose pixel `(x, y)` is `f(x, y)`.
    pub fn from_fn(width: usize, height: usize, f: impl Fn(usize, usize) -> u8) -> Self {
        let pixels = (0..height)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .map(|(x, y)| f(x, y))
            .collect();
        Self::new(width, height, pixels).expect("image size")
    }

    /// Pixel at column `x`, row `y`.
    pub fn at(&self, x: usize, y: usize) -> u8 {
        self.pixels[y * self.width + x]
    }
}

/// A detected corner: position and score `S`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Corner {
    pub x: usize,
    pub y: usize,
    pub score: u32,
}

// ---------------------------------------------------------------- kernels

/// Gradient Computation: `Ix = right - left`, `Iy = down - up` (9-bit signed).
pub fn gradient(left: u8, right: u8, up: u8, down: u8) -> (i32, i32) {
    (
        i32::from(right) - i32::from(left),
        i32::from(down) - i32::from(up),
    )
}

/// The three products of one gradient pair, `(Ix*Ix, Iy*Iy, Ix*Iy)`.
pub fn product(ix: i32, iy: i32) -> (i32, i32, i32) {
    (ix * ix, iy * iy, ix * iy)
}

/// Gaussian Smoothing of one 3x3 window (`window[row][col]`):
/// `(sum w * v) >> 4`, an arithmetic shift (floor for negative sums).
pub fn smooth(window: &[[i32; 3]; 3]) -> i32 {
    let mut sum = 0i64;
    for (wrow, vrow) in GAUSS.iter().zip(window) {
        for (w, v) in wrow.iter().zip(vrow) {
            sum += w * i64::from(*v);
        }
    }
    (sum >> GAUSS_SHIFT) as i32
}

/// Corner Response with `k = 1/16`: `R = (a*c - b*b) - (((a+c)*(a+c)) >> 4)`.
pub fn response(a: i32, b: i32, c: i32) -> i64 {
    let (a, b, c) = (i64::from(a), i64::from(b), i64::from(c));
    (a * c - b * b) - (((a + c) * (a + c)) >> K_SHIFT)
}

/// Threshold: `S = R` where `R > T`, else 0.
pub fn threshold(r: i64, t: u32) -> u32 {
    if r > i64::from(t) { r as u32 } else { 0 }
}

/// Non-maximal suppression of the centre of a 3x3 window of scores
/// (`window[row][col]`): a corner iff `S > 0`, `S >=` the four neighbours
/// earlier in raster order and `S >` the four later ones.
pub fn nms(window: &[[u32; 3]; 3]) -> bool {
    let s = window[1][1];
    let earlier = [window[0][0], window[0][1], window[0][2], window[1][0]];
    let later = [window[1][2], window[2][0], window[2][1], window[2][2]];
    s > 0 && earlier.iter().all(|&n| s >= n) && later.iter().all(|&n| s > n)
}

// ------------------------------------------------------------ frame level

/// A whole-frame array of one quantity, 0 outside its domain.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Plane<T> {
    pub width: usize,
    pub height: usize,
    pub data: Vec<T>,
}

impl<T: Copy + Default> Plane<T> {
    fn new(width: usize, height: usize) -> Self {
        Self::filled(width, height, T::default())
    }
    fn filled(width: usize, height: usize, v: T) -> Self {
        Self {
            width,
            height,
            data: vec![v; width * height],
        }
    }
    /// Value at column `x`, row `y`.
    pub fn at(&self, x: usize, y: usize) -> T {
        self.data[y * self.width + x]
    }
    fn set(&mut self, x: usize, y: usize, v: T) {
        self.data[y * self.width + x] = v;
    }
    /// The 3x3 window centred on `(x, y)`, `[row][col]`.
    pub fn window(&self, x: usize, y: usize) -> [[T; 3]; 3] {
        std::array::from_fn(|r| std::array::from_fn(|c| self.at(x + c - 1, y + r - 1)))
    }
}

/// `Ix`, `Iy` over the gradient domain.
pub fn gradients(img: &Image) -> (Plane<i32>, Plane<i32>) {
    let (w, h) = (img.width, img.height);
    let (mut ix, mut iy) = (Plane::new(w, h), Plane::new(w, h));
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let (gx, gy) = gradient(
                img.at(x - 1, y),
                img.at(x + 1, y),
                img.at(x, y - 1),
                img.at(x, y + 1),
            );
            ix.set(x, y, gx);
            iy.set(x, y, gy);
        }
    }
    (ix, iy)
}

/// The three product planes `(Ixx, Iyy, Ixy)`.
pub fn products(ix: &Plane<i32>, iy: &Plane<i32>) -> [Plane<i32>; 3] {
    let mut out = [0, 1, 2].map(|_| Plane::new(ix.width, ix.height));
    for i in 0..ix.data.len() {
        let (xx, yy, xy) = product(ix.data[i], iy.data[i]);
        out[0].data[i] = xx;
        out[1].data[i] = yy;
        out[2].data[i] = xy;
    }
    out
}

/// The smoothed planes `(a, c, b)` over the centre domain, from `(Ixx, Iyy, Ixy)`.
pub fn smoothing(products: &[Plane<i32>; 3]) -> [Plane<i32>; 3] {
    let (w, h) = (products[0].width, products[0].height);
    let mut out = [0, 1, 2].map(|_| Plane::new(w, h));
    for y in 2..h - 2 {
        for x in 2..w - 2 {
            for (o, p) in out.iter_mut().zip(products) {
                o.set(x, y, smooth(&p.window(x, y)));
            }
        }
    }
    out
}

/// `R` over the centre domain, from the smoothed `(a, c, b)`.
pub fn responses(abc: &[Plane<i32>; 3]) -> Plane<i64> {
    let [a, c, b] = abc;
    let mut r = Plane::new(a.width, a.height);
    for y in 2..a.height - 2 {
        for x in 2..a.width - 2 {
            r.set(x, y, response(a.at(x, y), b.at(x, y), c.at(x, y)));
        }
    }
    r
}

/// `S` over the centre domain (0 elsewhere).
pub fn scores(r: &Plane<i64>, t: u32) -> Plane<u32> {
    Plane {
        width: r.width,
        height: r.height,
        data: r.data.iter().map(|&v| threshold(v, t)).collect(),
    }
}

/// Corners in raster order.
pub fn suppress(s: &Plane<u32>) -> Vec<Corner> {
    let mut out = Vec::new();
    for y in 3..s.height - 3 {
        for x in 3..s.width - 3 {
            if nms(&s.window(x, y)) {
                out.push(Corner {
                    x,
                    y,
                    score: s.at(x, y),
                });
            }
        }
    }
    out
}

/// Every intermediate of one frame, stage by stage.
pub struct Trace {
    pub ix: Plane<i32>,
    pub iy: Plane<i32>,
    /// `Ixx`, `Iyy`, `Ixy`.
    pub products: [Plane<i32>; 3],
    /// `a`, `c`, `b`.
    pub smoothed: [Plane<i32>; 3],
    pub r: Plane<i64>,
    pub s: Plane<u32>,
    pub corners: Vec<Corner>,
}

/// Runs the conventional pipeline and keeps every intermediate.
pub fn trace(img: &Image, t: u32) -> Trace {
    let (ix, iy) = gradients(img);
    let products = products(&ix, &iy);
    let smoothed = smoothing(&products);
    let r = responses(&smoothed);
    let s = scores(&r, t);
    let corners = suppress(&s);
    Trace {
        ix,
        iy,
        products,
        smoothed,
        r,
        s,
        corners,
    }
}

/// The corners of the conventional architecture, in raster order.
pub fn detect(img: &Image, t: u32) -> Vec<Corner> {
    trace(img, t).corners
}
