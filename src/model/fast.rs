//! The fast model: the same integers as the reference model, streamed row by
//! row instead of whole-frame intermediates.
//!
//! - Gradients, products and the vertical Gaussian pass are computed one
//!   row at a time into small reusable buffers; the Gaussian is separable,
//!   `[[1,2,1],[2,4,2],[1,2,1]] = [1,2,1]^T [1,2,1]`, and integer sums are
//!   exact, so `(vertical then horizontal) >> 4` equals the 3x3 sum `>> 4`.
//! - Zero propagation zeroes a column's vertical sum, which is exactly the
//!   column of every window that uses it.
//! - Scores are kept for three rows only; non-maximal suppression runs one
//!   row behind.
//! - Widths: gradients `i32` lanes (9 bits used), products `i32`, sums `i32`
//!   (21 bits), the response `i64`.
//!
//! `tests/fast_model.rs` proves it equal to [`super`] and
//! [`super::proposed`] on random images and sizes.

use super::proposed::{Fraction, Mode, Pruning, prune_threshold};
use super::{Corner, Image};

/// Reusable buffers, so that a stream of frames allocates once.
#[derive(Default)]
pub struct Workspace {
    ix: [Vec<i32>; 3],
    iy: [Vec<i32>; 3],
    vxx: Vec<i32>,
    vyy: Vec<i32>,
    vxy: Vec<i32>,
    sx: Vec<i32>,
    sy: Vec<i32>,
    s: [Vec<u32>; 3],
    /// NC flags of the row's centres, 0 or 1 (1 outside the centre domain).
    nc: Vec<u8>,
}

/// One frame's result.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame {
    pub corners: Vec<Corner>,
    /// Present for the proposed architectures.
    pub pruning: Option<Pruning>,
}

/// Pruning of a proposed architecture: its mode, fraction and `M_prev`.
#[derive(Clone, Copy, Debug)]
pub struct Prune {
    pub mode: Mode,
    pub fraction: Fraction,
    pub m_prev: u32,
}

fn resize(v: &mut Vec<i32>, n: usize) {
    v.clear();
    v.resize(n, 0);
}

/// Gradients of row `y` (`1 <= y <= H-2`), 0 in columns 0 and W-1.
fn gradient_row(img: &Image, y: usize, ix: &mut [i32], iy: &mut [i32]) {
    let w = img.width;
    let up = &img.pixels[(y - 1) * w..y * w];
    let mid = &img.pixels[y * w..(y + 1) * w];
    let down = &img.pixels[(y + 1) * w..(y + 2) * w];
    ix[0] = 0;
    iy[0] = 0;
    ix[w - 1] = 0;
    iy[w - 1] = 0;
    for x in 1..w - 1 {
        ix[x] = i32::from(mid[x + 1]) - i32::from(mid[x - 1]);
        iy[x] = i32::from(down[x]) - i32::from(up[x]);
    }
}

/// Runs one frame: the conventional architecture, or a proposed one.
pub fn detect_frame(img: &Image, t: u32, prune: Option<Prune>, ws: &mut Workspace) -> Frame {
    let (w, h) = (img.width, img.height);
    for v in ws.ix.iter_mut().chain(ws.iy.iter_mut()) {
        resize(v, w);
    }
    for v in [
        &mut ws.vxx,
        &mut ws.vyy,
        &mut ws.vxy,
        &mut ws.sx,
        &mut ws.sy,
    ] {
        resize(v, w);
    }
    for s in &mut ws.s {
        s.clear();
        s.resize(w, 0);
    }
    ws.nc.clear();
    ws.nc.resize(w, 1);
    let prune_t = prune.map(|p| prune_threshold(p.m_prev, p.fraction));
    let (mut pruned, mut frame_max) = (0u64, 0u32);
    let mut corners = Vec::new();
    // Gradient rows cy-1, cy, cy+1 live in slots (cy-1) % 3, cy % 3, (cy+1) % 3.
    gradient_row(img, 1, &mut ws.ix[1], &mut ws.iy[1]);
    gradient_row(img, 2, &mut ws.ix[2], &mut ws.iy[2]);
    for cy in 2..h - 2 {
        let (a, b, c) = ((cy - 1) % 3, cy % 3, (cy + 1) % 3);
        {
            let (ixc, iyc) = (&mut ws.ix[c], &mut ws.iy[c]);
            gradient_row(img, cy + 1, ixc, iyc);
        }
        let (ix0, ix1, ix2) = (&ws.ix[a], &ws.ix[b], &ws.ix[c]);
        let (iy0, iy1, iy2) = (&ws.iy[a], &ws.iy[b], &ws.iy[c]);
        // Vertical [1,2,1] of the three products of column x.
        let vertical = |x: usize| {
            let (x0, x1, x2) = (ix0[x], ix1[x], ix2[x]);
            let (y0, y1, y2) = (iy0[x], iy1[x], iy2[x]);
            (
                x0 * x0 + 2 * x1 * x1 + x2 * x2,
                y0 * y0 + 2 * y1 * y1 + y2 * y2,
                x0 * y0 + 2 * x1 * y1 + x2 * y2,
            )
        };
        if let (Some(p), Some(pt)) = (prune, prune_t) {
            // NCDZP: column sums of |Ix|, |Iy|, box sums, q, NC per centre.
            for x in 1..w - 1 {
                ws.sx[x] = ix0[x].abs() + ix1[x].abs() + ix2[x].abs();
                ws.sy[x] = iy0[x].abs() + iy1[x].abs() + iy2[x].abs();
            }
            let pt = pt.min(i32::MAX as u32) as i32;
            let mut row_pruned = 0u32;
            let mut row_max = 0i32;
            for x in 2..w - 2 {
                // q <= 2295^2 fits i32; NC iff q <= t (`proposed::is_nc`).
                let q = (ws.sx[x - 1] + ws.sx[x] + ws.sx[x + 1])
                    * (ws.sy[x - 1] + ws.sy[x] + ws.sy[x + 1]);
                let nc = u8::from(q <= pt);
                ws.nc[x] = nc;
                row_pruned += u32::from(nc);
                row_max = row_max.max(q);
            }
            pruned += u64::from(row_pruned);
            frame_max = frame_max.max(row_max as u32);
            // Zero propagation (`proposed::zero_column`): a zeroed column's
            // products are never computed, as the hardware's are zeros.
            let paper = u8::from(p.mode == Mode::Paper);
            for x in 1..w - 1 {
                let z = ws.nc[x - 1] & ws.nc[x] & (ws.nc[x + 1] | paper);
                (ws.vxx[x], ws.vyy[x], ws.vxy[x]) = if z == 1 { (0, 0, 0) } else { vertical(x) };
            }
        } else {
            for x in 1..w - 1 {
                (ws.vxx[x], ws.vyy[x], ws.vxy[x]) = vertical(x);
            }
        }
        // Horizontal [1,2,1], >> 4, response, threshold; RPG: an NC centre
        // scores 0 without computing R, as its zeroed a, b, c would give.
        let srow = cy % 3;
        let s = &mut ws.s[srow];
        let score = |x: usize| {
            let a = i64::from((ws.vxx[x - 1] + 2 * ws.vxx[x] + ws.vxx[x + 1]) >> 4);
            let c = i64::from((ws.vyy[x - 1] + 2 * ws.vyy[x] + ws.vyy[x + 1]) >> 4);
            let b = i64::from((ws.vxy[x - 1] + 2 * ws.vxy[x] + ws.vxy[x + 1]) >> 4);
            let r = (a * c - b * b) - (((a + c) * (a + c)) >> 4);
            if r > i64::from(t) { r as u32 } else { 0 }
        };
        if prune.is_some() {
            for x in 2..w - 2 {
                s[x] = if ws.nc[x] == 1 { 0 } else { score(x) };
            }
        } else {
            for x in 2..w - 2 {
                s[x] = score(x);
            }
        }
        // Non-maximal suppression of row cy-1 (scores of rows cy-2 ..= cy).
        let ny = cy - 1;
        if ny >= 3 {
            let (up, mid, down) = (&ws.s[(cy - 2) % 3], &ws.s[(cy - 1) % 3], &ws.s[srow]);
            for x in 3..w - 3 {
                let v = mid[x];
                if v > 0
                    && v >= up[x - 1]
                    && v >= up[x]
                    && v >= up[x + 1]
                    && v >= mid[x - 1]
                    && v > mid[x + 1]
                    && v > down[x - 1]
                    && v > down[x]
                    && v > down[x + 1]
                {
                    corners.push(Corner { x, y: ny, score: v });
                }
            }
        }
    }
    let pruning = prune_t.map(|pt| Pruning {
        centres: ((w - 4) * (h - 4)) as u64,
        pruned,
        frame_max,
        prune_threshold: pt,
    });
    Frame { corners, pruning }
}

/// The conventional corners of one image.
pub fn detect(img: &Image, t: u32) -> Vec<Corner> {
    detect_frame(img, t, None, &mut Workspace::default()).corners
}

/// Frames in sequence from reset through a proposed architecture.
pub fn detect_stream(frames: &[&Image], t: u32, mode: Mode, fraction: Fraction) -> Vec<Frame> {
    let mut ws = Workspace::default();
    let mut m_prev = 0;
    frames
        .iter()
        .map(|img| {
            let f = detect_frame(
                img,
                t,
                Some(Prune {
                    mode,
                    fraction,
                    m_prev,
                }),
                &mut ws,
            );
            m_prev = f.pruning.expect("pruning").frame_max;
            f
        })
        .collect()
}
