//! The proposed low-power architecture: early non-corner detection and zero
//! propagation (NCDZP), reset of pruned smoothed products (RPG).
//!
//! Same stages as the conventional model, plus:
//! 1. For each centre `2 <= x <= W-3, 2 <= y <= H-3`: `a' = sum |Ix|`,
//!    `c' = sum |Iy|` over the unweighted 3x3 gradient window, `q = a' * c'`.
//! 2. `t = (M_prev * num) >> 12` (default 205/4096, about 0.05), where
//!    `M_prev` is the maximum `q` of the previous frame (0 after reset).
//! 3. A centre is a non-corner (NC) iff `q <= t`; positions outside the
//!    centre domain count as NC.
//! 4. Zero propagation: the gradient column `x` that the row-`y` smoothing
//!    windows use is replaced by zeros when `NC(x-1, y) & NC(x, y)` (paper
//!    mode) or `NC(x-1, y) & NC(x, y) & NC(x+1, y)` (exact mode).
//! 5. RPG: `a = b = c = 0` at NC centres, so `R = 0` there.
//! 6. Threshold and NMS as in the conventional model.

use super::{Corner, Image, Plane, gradients, products, response, scores, smooth, suppress};
use crate::design::{Fraction, Mode, Pruning};
use crate::params::FRAC_SHIFT;

// ---------------------------------------------------------------- kernels

/// `a'` or `c'`: the sum of absolute gradients over a 3x3 window.
pub fn abs_sum(window: &[[i32; 3]; 3]) -> u32 {
    window.iter().flatten().map(|v| v.unsigned_abs()).sum()
}

/// `q = a' * c'`.
pub fn q_value(ix: &[[i32; 3]; 3], iy: &[[i32; 3]; 3]) -> u32 {
    abs_sum(ix) * abs_sum(iy)
}

/// `t = (M_prev * num) >> shift`.
pub fn prune_threshold(m_prev: u32, f: Fraction) -> u32 {
    ((u64::from(m_prev) * u64::from(f.num())) >> FRAC_SHIFT) as u32
}

/// A centre is a non-corner iff `q <= t`.
pub fn is_nc(q: u32, t: u32) -> bool {
    q <= t
}

/// Whether the gradient column used by the centres `left`, `here`, `right`
/// (their NC flags) is replaced by zeros.
pub fn zero_column(nc_left: bool, nc_here: bool, nc_right: bool, mode: Mode) -> bool {
    match mode {
        Mode::Paper => nc_left && nc_here,
        Mode::Exact => nc_left && nc_here && nc_right,
    }
}

// ------------------------------------------------------------ frame level

/// `q` at the centres (0 elsewhere) and the NC flags (true outside the centre domain).
pub fn nc_detection(ix: &Plane<i32>, iy: &Plane<i32>, t: u32) -> (Plane<u32>, Plane<bool>) {
    let (w, h) = (ix.width, ix.height);
    let mut q = Plane::new(w, h);
    let mut nc = Plane::filled(w, h, true);
    for y in 2..h - 2 {
        for x in 2..w - 2 {
            let v = q_value(&ix.window(x, y), &iy.window(x, y));
            q.set(x, y, v);
            nc.set(x, y, is_nc(v, t));
        }
    }
    (q, nc)
}

/// `Z(x, y)`: the gradient column `x` of the row-`y` smoothing windows is
/// zeroed (true outside `1 <= x <= W-2`, `2 <= y <= H-3`).
pub fn zeroed_columns(nc: &Plane<bool>, mode: Mode) -> Plane<bool> {
    let (w, h) = (nc.width, nc.height);
    let mut z = Plane::filled(w, h, true);
    for y in 2..h - 2 {
        for x in 1..w - 1 {
            z.set(
                x,
                y,
                zero_column(nc.at(x - 1, y), nc.at(x, y), nc.at(x + 1, y), mode),
            );
        }
    }
    z
}

/// Smoothing of the pruned products, with RPG: `(a, c, b)`.
pub fn smoothing_pruned(
    products: &[Plane<i32>; 3],
    z: &Plane<bool>,
    nc: &Plane<bool>,
) -> [Plane<i32>; 3] {
    let (w, h) = (products[0].width, products[0].height);
    let mut out = [0, 1, 2].map(|_| Plane::new(w, h));
    for y in 2..h - 2 {
        for x in 2..w - 2 {
            if nc.at(x, y) {
                continue; // RPG: a = b = c = 0.
            }
            for (o, p) in out.iter_mut().zip(products) {
                let mut win = p.window(x, y);
                for (c, col) in (x - 1..=x + 1).enumerate() {
                    if z.at(col, y) {
                        for row in &mut win {
                            row[c] = 0;
                        }
                    }
                }
                o.set(x, y, smooth(&win));
            }
        }
    }
    out
}

/// One frame of the proposed architecture with its intermediate planes
/// (the proposed counterpart of [`super::Trace`]).
pub struct ProposedTrace {
    pub corners: Vec<Corner>,
    pub pruning: Pruning,
    pub q: Plane<u32>,
    pub nc: Plane<bool>,
    pub zeroed: Plane<bool>,
    pub r: Plane<i64>,
}

/// Runs one frame, given the previous frame's maximum `q`.
pub fn detect_frame(img: &Image, t: u32, m_prev: u32, mode: Mode, f: Fraction) -> ProposedTrace {
    let prune_t = prune_threshold(m_prev, f);
    let (ix, iy) = gradients(img);
    let (q, nc) = nc_detection(&ix, &iy, prune_t);
    let zeroed = zeroed_columns(&nc, mode);
    let smoothed = smoothing_pruned(&products(&ix, &iy), &zeroed, &nc);
    let [a, c, b] = &smoothed;
    let mut r = Plane::new(img.width, img.height);
    for y in 2..img.height - 2 {
        for x in 2..img.width - 2 {
            r.set(x, y, response(a.at(x, y), b.at(x, y), c.at(x, y)));
        }
    }
    let corners = suppress(&scores(&r, t));
    let (mut pruned, mut frame_max) = (0, 0);
    for y in 2..img.height - 2 {
        for x in 2..img.width - 2 {
            pruned += u64::from(nc.at(x, y));
            frame_max = frame_max.max(q.at(x, y));
        }
    }
    let pruning = Pruning {
        centres: ((img.width - 4) * (img.height - 4)) as u64,
        pruned,
        frame_max,
        prune_threshold: prune_t,
    };
    ProposedTrace {
        corners,
        pruning,
        q,
        nc,
        zeroed,
        r,
    }
}

/// Runs frames in sequence from reset: each frame's `t` comes from the
/// previous frame's maximum.
pub fn detect_stream(frames: &[&Image], t: u32, mode: Mode, f: Fraction) -> Vec<ProposedTrace> {
    let mut m_prev = 0;
    frames
        .iter()
        .map(|img| {
            let frame = detect_frame(img, t, m_prev, mode, f);
            m_prev = frame.pruning.frame_max;
            frame
        })
        .collect()
}
