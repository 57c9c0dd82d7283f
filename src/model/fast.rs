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
//! - Widths: gradients `i16` lanes (9 bits used), products `i32`, sums `i32`
//!   (21 bits), `a`, `b`, `c` `i32`, the response `i64`; each pass is a
//!   branch-free loop over a row, so that the compiler vectorises it.
//!
//! `tests/fast_model.rs` proves it equal to [`super`] and
//! [`super::proposed`] on random images and sizes.

use super::proposed::prune_threshold;
use super::{Corner, Frame, Image};
use crate::design::{Fraction, FrameSettings, Mode, Pruning};

/// Reusable buffers, so that a stream of frames allocates once.
#[derive(Default)]
pub struct Workspace {
    ix: [Vec<i16>; 3],
    iy: [Vec<i16>; 3],
    vxx: Vec<i32>,
    vyy: Vec<i32>,
    vxy: Vec<i32>,
    sx: Vec<i32>,
    sy: Vec<i32>,
    a: Vec<i32>,
    b: Vec<i32>,
    c: Vec<i32>,
    s: [Vec<u32>; 3],
    /// NC flags of the row's centres, 0 or 1 (1 outside the centre domain).
    nc: Vec<u8>,
}

/// Pruning of a proposed architecture: its mode, fraction and `M_prev`.
#[derive(Clone, Copy, Debug)]
pub struct Prune {
    pub mode: Mode,
    pub fraction: Fraction,
    pub m_prev: u32,
}

fn resize<T: Copy + Default>(v: &mut Vec<T>, n: usize) {
    v.clear();
    v.resize(n, T::default());
}

/// Gradients of row `y` (`1 <= y <= H-2`), 0 in columns 0 and W-1.
fn gradient_row(img: &Image, y: usize, ix: &mut [i16], iy: &mut [i16]) {
    let w = img.width;
    let up = &img.pixels[(y - 1) * w..y * w];
    let mid = &img.pixels[y * w..(y + 1) * w];
    let down = &img.pixels[(y + 1) * w..(y + 2) * w];
    ix[0] = 0;
    iy[0] = 0;
    ix[w - 1] = 0;
    iy[w - 1] = 0;
    for ((o, l), r) in ix[1..w - 1].iter_mut().zip(mid).zip(&mid[2..]) {
        *o = i16::from(*r) - i16::from(*l);
    }
    for ((o, u), d) in iy[1..w - 1].iter_mut().zip(&up[1..]).zip(&down[1..]) {
        *o = i16::from(*d) - i16::from(*u);
    }
}

/// The vertical `[1,2,1]` sums of `Ix^2`, `Iy^2`, `Ix*Iy` of one column.
#[inline(always)]
fn vertical_column(x: [i32; 3], y: [i32; 3]) -> (i32, i32, i32) {
    (
        x[0] * x[0] + 2 * x[1] * x[1] + x[2] * x[2],
        y[0] * y[0] + 2 * y[1] * y[1] + y[2] * y[2],
        x[0] * y[0] + 2 * x[1] * y[1] + x[2] * y[2],
    )
}

/// `out[i] = (v[i] + 2 v[i+1] + v[i+2]) >> 4`: the horizontal `[1,2,1]`.
#[inline(always)]
fn horizontal(v: &[i32], out: &mut [i32]) {
    for (o, w) in out.iter_mut().zip(v.windows(3)) {
        *o = (w[0] + 2 * w[1] + w[2]) >> 4;
    }
}

/// `S` of `a`, `b`, `c` (`R = a*c - b*b - ((a+c)^2 >> 4)`, `S = R` where
/// `R > t`, else 0), in unsigned 64-bit products of 32-bit factors (the
/// products a vector unit has): `a`, `c` and `|b|` are below 2^16, and
/// `R > t >= 0` iff `a*c > b*b + ((a+c)^2 >> 4) + t`.
#[inline(always)]
fn score(a: i32, b: i32, c: i32, t: u32) -> u32 {
    let (a, b, c) = (a as u32, b.unsigned_abs(), c as u32);
    let ac = u64::from(a) * u64::from(c);
    let sum = u64::from(a + c);
    let rest = u64::from(b) * u64::from(b) + ((sum * sum) >> 4);
    if ac > rest + u64::from(t) {
        (ac - rest) as u32
    } else {
        0
    }
}

/// Columns the proposed path skips or computes together.
const CHUNK: usize = 16;

/// Runs one frame: the conventional architecture, or a proposed one.
// Indexed loops over several row buffers at once are what vectorises here.
#[allow(clippy::needless_range_loop)]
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
        &mut ws.a,
        &mut ws.b,
        &mut ws.c,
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
        // Local slices of the row length: no reloads, fewer bounds checks.
        let (ix0, ix1, ix2) = (&ix0[..w], &ix1[..w], &ix2[..w]);
        let (iy0, iy1, iy2) = (&iy0[..w], &iy1[..w], &iy2[..w]);
        let (vxx, vyy, vxy) = (&mut ws.vxx[..w], &mut ws.vyy[..w], &mut ws.vxy[..w]);
        // Vertical [1,2,1] of the three products of column x.
        let vertical = |x: usize| {
            vertical_column(
                [ix0[x], ix1[x], ix2[x]].map(i32::from),
                [iy0[x], iy1[x], iy2[x]].map(i32::from),
            )
        };
        if let (Some(p), Some(pt)) = (prune, prune_t) {
            // NCDZP: column sums of |Ix|, |Iy|, box sums, q, NC per centre
            // (local slices and zipped iterators, so that the loops vectorise).
            let col = |a: &[i16], b: &[i16], c: &[i16], out: &mut [i32]| {
                for (((o, a), b), c) in out.iter_mut().zip(a).zip(b).zip(c) {
                    *o = i32::from(a.abs() + b.abs() + c.abs());
                }
            };
            col(ix0, ix1, ix2, &mut ws.sx[..w]);
            col(iy0, iy1, iy2, &mut ws.sy[..w]);
            let pt = pt.min(i32::MAX as u32) as i32;
            let mut row_pruned = 0u32;
            let mut row_max = 0i32;
            for ((nc, sx), sy) in ws.nc[2..w - 2]
                .iter_mut()
                .zip(ws.sx[1..w - 1].windows(3))
                .zip(ws.sy[1..w - 1].windows(3))
            {
                // q <= 2295^2 fits i32; NC iff q <= t (`proposed::is_nc`).
                let q = (sx[0] + sx[1] + sx[2]) * (sy[0] + sy[1] + sy[2]);
                *nc = u8::from(q <= pt);
                row_pruned += u32::from(*nc);
                row_max = row_max.max(q);
            }
            pruned += u64::from(row_pruned);
            frame_max = frame_max.max(row_max as u32);
            // Zero propagation (`proposed::zero_column`): a zeroed column's
            // products are never computed, as the hardware's are zeros.
            let paper = u8::from(p.mode == Mode::Paper);
            // In runs of CHUNK columns: a run that is zeroed as a whole is
            // filled at once, others are computed and masked (vectorised).
            let mut x = 1;
            while x < w - 1 {
                let end = (x + CHUNK).min(w - 1);
                let zeroed = |x: usize| ws.nc[x - 1] & ws.nc[x] & (ws.nc[x + 1] | paper) == 1;
                if (x..end).all(zeroed) {
                    vxx[x..end].fill(0);
                    vyy[x..end].fill(0);
                    vxy[x..end].fill(0);
                } else {
                    for x in x..end {
                        (vxx[x], vyy[x], vxy[x]) = if zeroed(x) { (0, 0, 0) } else { vertical(x) };
                    }
                }
                x = end;
            }
        } else {
            let cols = vxx[1..w - 1]
                .iter_mut()
                .zip(&mut vyy[1..w - 1])
                .zip(&mut vxy[1..w - 1])
                .zip(ix0[1..].iter().zip(&ix1[1..]).zip(&ix2[1..]))
                .zip(iy0[1..].iter().zip(&iy1[1..]).zip(&iy2[1..]));
            for ((((xx, yy), xy), ((&x0, &x1), &x2)), ((&y0, &y1), &y2)) in cols {
                (*xx, *yy, *xy) =
                    vertical_column([x0, x1, x2].map(i32::from), [y0, y1, y2].map(i32::from));
            }
        }
        // Horizontal [1,2,1], >> 4, of the centres 2 ..= w-3, then the
        // response and threshold; RPG: an NC centre scores 0 without
        // computing R, as its zeroed a, b, c would give.
        let srow = cy % 3;
        let s = &mut ws.s[srow];
        let (ra, rb, rc) = (
            &mut ws.a[2..w - 2],
            &mut ws.b[2..w - 2],
            &mut ws.c[2..w - 2],
        );
        horizontal(&vxx[1..w - 1], ra);
        horizontal(&vyy[1..w - 1], rc);
        horizontal(&vxy[1..w - 1], rb);
        let row = s[2..w - 2].iter_mut().zip(ra.iter().zip(&*rb).zip(&*rc));
        if prune.is_some() {
            for ((s, ((&a, &b), &c)), &nc) in row.zip(&ws.nc[2..w - 2]) {
                *s = if nc == 1 { 0 } else { score(a, b, c, t) };
            }
        } else {
            for (s, ((&a, &b), &c)) in row {
                *s = score(a, b, c, t);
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

/// Frames in sequence from reset through the conventional architecture
/// (`pruning` `None`) or a proposed one (its mode and fraction): each
/// frame's `t` comes from the previous frame's maximum `q`.
pub fn stream(frames: &[&Image], t: u32, pruning: Option<(Mode, Fraction)>) -> Vec<Frame> {
    let settings = FrameSettings {
        threshold: t,
        fraction: pruning.map_or(Fraction::default(), |p| p.1),
    };
    let frames: Vec<_> = frames.iter().map(|&f| (f, settings)).collect();
    stream_with(&frames, pruning.map(|p| p.0))
}

/// [`stream`] with each frame's own threshold and fraction (`mode` `None`:
/// the conventional architecture): frame `k`'s `t` is frame `k-1`'s
/// maximum `q` times frame `k`'s fraction.
pub fn stream_with(frames: &[(&Image, FrameSettings)], mode: Option<Mode>) -> Vec<Frame> {
    let mut ws = Workspace::default();
    let mut m_prev = 0;
    frames
        .iter()
        .map(|&(img, set)| {
            let prune = mode.map(|mode| Prune {
                mode,
                fraction: set.fraction,
                m_prev,
            });
            let f = detect_frame(img, set.threshold, prune, &mut ws);
            m_prev = f.pruning.map_or(0, |p| p.frame_max);
            f
        })
        .collect()
}

/// Frames in sequence from reset through a proposed architecture.
pub fn detect_stream(frames: &[&Image], t: u32, mode: Mode, fraction: Fraction) -> Vec<Frame> {
    stream(frames, t, Some((mode, fraction)))
}
