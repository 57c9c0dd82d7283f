//! The conventional architecture: the five stages in a row.
//!
//! ```text
//! pixel ─► InputRegs ─► RowWindow ─► Gradient ─► Product ─► Smoothing ─► Response ─► Nms ─► corner events
//!          (4 rows)     (3 pairs)    (9 muls)   (3 x 3x3)    (+ T)       (2 rows)
//! ```
//!
//! Ports (all synchronous to `clock`):
//! - `reset` in, 1 bit: synchronous, active high; clears the position
//!   counter and every slot in flight (pixels during `reset` are ignored).
//! - `pixel` in, 8 bits unsigned, qualified by `pixel_valid` in, 1 bit
//!   (may be low on any clock; no back-pressure: one pixel per clock is
//!   always accepted).
//! - `sof` in, 1 bit: high with the first pixel of a frame; resynchronises
//!   the position. Frames may also follow each other without it.
//! - `threshold` in, 32 bits unsigned: `T`, sampled each clock.
//! - `width`, `height` in, 13 bits unsigned each: the size of the frame that
//!   starts, 7 ..= the size the core was built for (its maximum), taken with
//!   each frame's first pixel (see [`crate::stages::position`]); frames of
//!   different sizes may follow each other back to back.
//! - `corner_valid` out, 1 bit, with `corner_x`, `corner_y` (12 bits each)
//!   and `corner_score` (32 bits): one corner event per clock at most, in
//!   raster order.
//! - `frame_done` out, 1 bit: a one-clock pulse one clock after the frame's
//!   last decision; no event of the frame comes after it.
//!
//! Every input port is registered before the pipeline sees it
//! ([`crate::stages::boundary`]), and every output port comes from a
//! register of its stage.
//!
//! Latency: the decision for `(x, y)` is completed by the pixel `(x+3, y+3)`
//! (the 5x3 window is centred one column behind the incoming pixel, so that
//! is the column after the last pixel the decision depends on, `(x+2, y+3)`);
//! its `corner_valid` is high [`LATENCY`] clocks after that pixel's clock.
//! `frame_done` follows the frame's last pixel by `LATENCY + 1` clocks. The
//! pipeline drains by itself: no pixel of the next frame is needed.

use super::{impl_stream_top, member};
use crate::params::check_frame_size;
use crate::stages::{
    boundary::{self, InputRegs},
    gradient::{self, Gradient},
    nms::{self, Nms},
    position::{self, PositionCounter},
    product::{self, Product},
    reg::ClearDff,
    response::{self, Response, Score},
    smoothing::{self, Smoothing},
    tag::{Coord, Size},
    window::{self, Pixel, RowWindow},
};
use rust_hdl::prelude::*;

/// Clocks from the pixel that completes a decision to its `corner_valid`.
pub const LATENCY: usize = boundary::LATENCY
    + window::LATENCY
    + gradient::LATENCY
    + product::LATENCY
    + smoothing::LATENCY
    + response::LATENCY
    + nms::LATENCY;

/// Every sub-block with its stage, for the power estimate.
pub const STAGES: super::Stages = &[
    member("inputs", "control", &[]),
    member("position", "row buffers and window", position::PARTS),
    member("window", "row buffers and window", window::PARTS),
    member("gradient", "gradient", gradient::PARTS),
    member("product", "product", product::PARTS),
    member("smoothing", "smoothing", smoothing::PARTS),
    member("response", "response", response::PARTS),
    member("nms", "nms", nms::PARTS),
    member("done", "control", &[]),
];

/// The conventional detector (see the module doc for its ports).
#[derive(LogicBlock)]
pub struct HarrisConventional {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// Gray pixel, raster order.
    pub pixel: Signal<In, Pixel>,
    /// `pixel` is valid (may be low on any clock).
    pub pixel_valid: Signal<In, bool>,
    /// With the first pixel of a frame; resynchronises the position.
    pub sof: Signal<In, bool>,
    /// The threshold `T`, sampled each clock.
    pub threshold: Signal<In, Score>,
    /// Width of the frame that starts, taken with its first pixel.
    pub width: Signal<In, Size>,
    /// Height of the frame that starts, taken with its first pixel.
    pub height: Signal<In, Size>,
    /// A corner event, in raster order.
    pub corner_valid: Signal<Out, bool>,
    /// Its column.
    pub corner_x: Signal<Out, Coord>,
    /// Its row.
    pub corner_y: Signal<Out, Coord>,
    /// Its score `S`.
    pub corner_score: Signal<Out, Score>,
    /// One-clock pulse after the frame's last decision.
    pub frame_done: Signal<Out, bool>,
    inputs: InputRegs,
    position: PositionCounter,
    window: RowWindow,
    gradient: Gradient,
    product: Product,
    smoothing: Smoothing,
    response: Response,
    nms: Nms,
    done: ClearDff<bool>,
    /// The largest frame the core takes (its row buffers' depth).
    _max_size: (usize, usize),
}

impl HarrisConventional {
    /// A detector for frames of up to `width x height` (the depth of its
    /// row buffers); fails with a clear message for sizes beyond 4096 x 4096
    /// or below 7 x 7. Each frame's own size comes on the `width` and
    /// `height` ports.
    pub fn new(width: usize, height: usize) -> Result<Self, String> {
        check_frame_size(width, height)?;
        Ok(Self {
            clock: Default::default(),
            reset: Default::default(),
            pixel: Default::default(),
            pixel_valid: Default::default(),
            sof: Default::default(),
            threshold: Default::default(),
            width: Default::default(),
            height: Default::default(),
            corner_valid: Default::default(),
            corner_x: Default::default(),
            corner_y: Default::default(),
            corner_score: Default::default(),
            frame_done: Default::default(),
            inputs: Default::default(),
            position: Default::default(),
            window: RowWindow::new(width),
            gradient: Default::default(),
            product: Default::default(),
            smoothing: Default::default(),
            response: Default::default(),
            nms: Nms::new(width),
            done: Default::default(),
            _max_size: (width, height),
        })
    }
}

impl Logic for HarrisConventional {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, done);
        // Every input port is registered first (see stages::boundary).
        self.inputs.clock.next = self.clock.val();
        self.inputs.reset.next = self.reset.val();
        self.inputs.pixel.next = self.pixel.val();
        self.inputs.pixel_valid.next = self.pixel_valid.val();
        self.inputs.sof.next = self.sof.val();
        self.inputs.threshold.next = self.threshold.val();
        self.inputs.width.next = self.width.val();
        self.inputs.height.next = self.height.val();
        self.position.clock.next = self.clock.val();
        self.window.clock.next = self.clock.val();
        self.gradient.clock.next = self.clock.val();
        self.product.clock.next = self.clock.val();
        self.smoothing.clock.next = self.clock.val();
        self.response.clock.next = self.clock.val();
        self.nms.clock.next = self.clock.val();
        self.position.reset.next = self.inputs.reset_q.val();
        self.window.reset.next = self.inputs.reset_q.val();
        self.gradient.reset.next = self.inputs.reset_q.val();
        self.product.reset.next = self.inputs.reset_q.val();
        self.smoothing.reset.next = self.inputs.reset_q.val();
        self.response.reset.next = self.inputs.reset_q.val();
        self.nms.reset.next = self.inputs.reset_q.val();
        // Input handshake -> tags.
        self.position.valid.next = self.inputs.pixel_valid_q.val();
        self.position.sof.next = self.inputs.sof_q.val();
        self.position.width.next = self.inputs.width_q.val();
        self.position.height.next = self.inputs.height_q.val();
        // Row buffers and window.
        self.window.pixel.next = self.inputs.pixel_q.val();
        self.window.tag_in.next = self.position.tag.val();
        // Gradient Computation.
        for i in 0..15 {
            self.gradient.window[i].next = self.window.window[i].val();
        }
        self.gradient.tag_in.next = self.window.tag_out.val();
        // Product of Gradients.
        for k in 0..3 {
            self.product.ix[k].next = self.gradient.ix[k].val();
            self.product.iy[k].next = self.gradient.iy[k].val();
        }
        self.product.tag_in.next = self.gradient.tag_out.val();
        // Gaussian Smoothing.
        for k in 0..3 {
            self.smoothing.xx[k].next = self.product.xx[k].val();
            self.smoothing.yy[k].next = self.product.yy[k].val();
            self.smoothing.xy[k].next = self.product.xy[k].val();
        }
        self.smoothing.tag_in.next = self.product.tag_out.val();
        // Corner Response and threshold.
        self.response.a.next = self.smoothing.a.val();
        self.response.b.next = self.smoothing.b.val();
        self.response.c.next = self.smoothing.c.val();
        self.response.threshold.next = self.inputs.threshold_q.val();
        self.response.tag_in.next = self.smoothing.tag_out.val();
        // Non-Maximal Suppression.
        self.nms.score.next = self.response.score.val();
        self.nms.tag_in.next = self.response.tag_out.val();
        self.corner_valid.next = self.nms.corner_valid.val();
        self.corner_x.next = self.nms.corner_x.val();
        self.corner_y.next = self.nms.corner_y.val();
        self.corner_score.next = self.nms.corner_score.val();
        // End of frame.
        // The decision of the frame's last pixel (valid, end of frame).
        self.done.d.next = self.nms.tag_out.val().get_bit(0) & self.nms.tag_out.val().get_bit(26);
        self.done.clear.next = self.inputs.reset_q.val();
        self.frame_done.next = self.done.q.val();
    }
}

impl_stream_top!(HarrisConventional);
