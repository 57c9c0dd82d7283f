//! The conventional architecture: the five stages in a row.
//!
//! ```text
//! pixel ─► InputRegs ─► RowWindow ─► Gradient ─► Product ─► Smoothing ─► Response ─► Nms ─► EventFifo ─► records
//!          (4 rows)     (3 pairs)    (9 muls)   (3 x 3x3)    (+ T)       (2 rows)  (32)
//! ```
//!
//! The slots carry their tags (valid, position, ends) to the window;
//! from Gradient Computation to Corner Response only five flags
//! ([`crate::stages::tag::Slim`]), and a [`crate::stages::tag::TagCount`]
//! counts the position again for Non-Maximal Suppression.
//!
//! Ports (all synchronous to `clock`):
//! - `reset` in, 1 bit: synchronous, active high; clears the position
//!   counter, every slot in flight and the event FIFO (pixels during
//!   `reset` are ignored).
//! - `pixel` in, 8 bits unsigned, qualified by `pixel_valid` in, 1 bit
//!   (may be low on any clock); `pixel_ready` out, 1 bit: a source may
//!   present a pixel only in one of the two clocks after one with
//!   `pixel_ready` high (ready latency 1 or 2). It is high whenever the
//!   event sink keeps up, so one pixel per clock is then sustained.
//! - `sof` in, 1 bit: high with the first pixel of a frame; resynchronises
//!   the position. Frames may also follow each other without it.
//! - `threshold` in, 32 bits unsigned: `T`; `prune_num` in, 12 bits
//!   unsigned (the proposed tops' prune fraction, of 4096; unused here).
//!   Both are taken with each frame's first pixel, like its size, and hold
//!   for the whole frame.
//! - `width`, `height` in, 13 bits unsigned each: the size of the frame that
//!   starts, 7 ..= the size the core was built for (its maximum), taken with
//!   each frame's first pixel (see [`crate::stages::position`]); frames of
//!   different sizes may follow each other back to back.
//! - Records out, through the event FIFO ([`crate::stages::events`]):
//!   `event_valid` 1 bit, high for one clock per record, with `event_eof`
//!   (0: a corner event with `event_x`, `event_y`, 12 bits each, and
//!   `event_score`, 32 bits, in raster order; 1: the frame's end, after its
//!   last corner); `event_pruned`, `event_frame_max` and
//!   `event_prune_threshold` carry a proposed top's statistics with a
//!   frame-end record (0 here). `event_ready` in, 1 bit: a record stays on
//!   the outputs until a clock with `event_valid` and `event_ready` both
//!   high (valid/ready, ready latency 0, as AXI4-Stream); no record is
//!   ever dropped, however long the sink stalls.
//!
//! Every input port but `event_ready` is registered before the pipeline
//! sees it ([`crate::stages::boundary`]); `event_ready` drives only the
//! load enable of the event FIFO's output register, as its handshake needs.
//! Every output port comes from a register.
//!
//! Latency: the decision for `(x, y)` is completed by the pixel `(x+3, y+3)`
//! (the 5x3 window is centred one column behind the incoming pixel, so that
//! is the column after the last pixel the decision depends on, `(x+2, y+3)`);
//! with the sink ready, its record is on the outputs [`LATENCY`] clocks
//! after that pixel's clock, and the frame-end record `LATENCY + 1` clocks
//! after the frame's last pixel. The pipeline drains by itself: no pixel of
//! the next frame is needed.

use super::{impl_stream_top, member};
use crate::params::check_frame_size;
use crate::stages::{
    boundary::{self, InputRegs, Num},
    events::{self, EventFifo, FrameMax, Pruned},
    gradient::{self, Gradient},
    nms::{self, Nms},
    position::{self, PositionCounter},
    product::{self, Product},
    reg::{ClearDff, ClearEnDff},
    response::{self, Response, Score},
    smoothing::{self, Smoothing},
    tag::{Coord, Size, Slim, TagCount},
    window::{self, Pixel, RowWindow},
};
use rust_hdl::prelude::*;

/// Clocks from the pixel that completes a decision to its record on the
/// outputs (`event_valid`), the sink ready.
pub const LATENCY: usize = boundary::LATENCY
    + window::LATENCY
    + gradient::LATENCY
    + product::LATENCY
    + smoothing::LATENCY
    + response::LATENCY
    + nms::LATENCY
    + events::LATENCY;

/// Every sub-block with its stage, for the power estimate.
pub const STAGES: super::Stages = &[
    member("inputs", "control", &[]),
    member("frame_t", "control", &[]),
    member("position", "row buffers and window", position::PARTS),
    member("window", "row buffers and window", window::PARTS),
    member("tag_slim", "control", &[]),
    member("gradient", "gradient", gradient::PARTS),
    member("product", "product", product::PARTS),
    member("smoothing", "smoothing", smoothing::PARTS),
    member("response", "response", response::PARTS),
    member("tag_count", "control", &[]),
    member("nms", "nms", nms::PARTS),
    member("done", "control", &[]),
    member("events", "control", &[]),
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
    /// The pruning numerator of the frame that starts (`t = (M_prev * num)
    /// >> 12`), taken with its first pixel; unused by the conventional top.
    pub prune_num: Signal<In, Num>,
    /// The event sink takes the record on the outputs in this clock.
    pub event_ready: Signal<In, bool>,
    /// A source may present a pixel in the next clock or the one after
    /// (ready latency 1 or 2).
    pub pixel_ready: Signal<Out, bool>,
    /// A record: a corner event, in raster order, or a frame end.
    pub event_valid: Signal<Out, bool>,
    /// The record is a frame end, after the frame's last corner.
    pub event_eof: Signal<Out, bool>,
    /// Corner: its column.
    pub event_x: Signal<Out, Coord>,
    /// Corner: its row.
    pub event_y: Signal<Out, Coord>,
    /// Corner: its score `S`.
    pub event_score: Signal<Out, Score>,
    /// Frame end: NC centres (0: the conventional top prunes nothing).
    pub event_pruned: Signal<Out, Pruned>,
    /// Frame end: maximum `q` (0 here).
    pub event_frame_max: Signal<Out, FrameMax>,
    /// Frame end: the `t` used (0 here).
    pub event_prune_threshold: Signal<Out, Score>,
    inputs: InputRegs,
    /// The frame's threshold, loaded with its first pixel (a clock enable,
    /// so the register is clocked once a frame).
    frame_t: ClearEnDff<Score>,
    position: PositionCounter,
    window: RowWindow,
    /// The window's tags as the flags that Gradient Computation to Corner
    /// Response carry.
    tag_slim: Slim,
    gradient: Gradient,
    product: Product,
    smoothing: Smoothing,
    response: Response,
    /// The position again, for Non-Maximal Suppression.
    tag_count: TagCount,
    nms: Nms,
    done: ClearDff<bool>,
    events: EventFifo,
    no_pruned: Constant<Pruned>,
    no_max: Constant<FrameMax>,
    no_t: Constant<Score>,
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
            prune_num: Default::default(),
            event_ready: Default::default(),
            pixel_ready: Default::default(),
            event_valid: Default::default(),
            event_eof: Default::default(),
            event_x: Default::default(),
            event_y: Default::default(),
            event_score: Default::default(),
            event_pruned: Default::default(),
            event_frame_max: Default::default(),
            event_prune_threshold: Default::default(),
            inputs: Default::default(),
            frame_t: Default::default(),
            position: Default::default(),
            window: RowWindow::new(width),
            tag_slim: Slim::new(0),
            gradient: Default::default(),
            product: Default::default(),
            smoothing: Default::default(),
            response: Default::default(),
            tag_count: TagCount::new(0),
            nms: Nms::new(width),
            done: Default::default(),
            events: EventFifo::new(LATENCY - events::LATENCY),
            no_pruned: Constant::new(0.into()),
            no_max: Constant::new(0.into()),
            no_t: Constant::new(0.into()),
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
        self.inputs.prune_num.next = self.prune_num.val();
        self.position.clock.next = self.clock.val();
        self.window.clock.next = self.clock.val();
        self.gradient.clock.next = self.clock.val();
        self.product.clock.next = self.clock.val();
        self.smoothing.clock.next = self.clock.val();
        self.response.clock.next = self.clock.val();
        self.tag_count.clock.next = self.clock.val();
        self.nms.clock.next = self.clock.val();
        self.events.clock.next = self.clock.val();
        self.position.reset.next = self.inputs.reset_q.val();
        self.window.reset.next = self.inputs.reset_q.val();
        self.gradient.reset.next = self.inputs.reset_q.val();
        self.product.reset.next = self.inputs.reset_q.val();
        self.smoothing.reset.next = self.inputs.reset_q.val();
        self.response.reset.next = self.inputs.reset_q.val();
        self.tag_count.reset.next = self.inputs.reset_q.val();
        self.nms.reset.next = self.inputs.reset_q.val();
        self.events.reset.next = self.inputs.reset_q.val();
        // Input handshake -> tags.
        self.position.valid.next = self.inputs.pixel_valid_q.val();
        self.position.sof.next = self.inputs.sof_q.val();
        self.position.width.next = self.inputs.width_q.val();
        self.position.height.next = self.inputs.height_q.val();
        // The frame's threshold, taken with its first pixel like its size.
        self.frame_t.clock.next = self.clock.val();
        self.frame_t.d.next = self.inputs.threshold_q.val();
        self.frame_t.en.next = self.position.start.val();
        self.frame_t.clear.next = false;
        // Row buffers and window.
        self.window.pixel.next = self.inputs.pixel_q.val();
        self.window.tag_in.next = self.position.tag.val();
        self.window.flush.next = false;
        // Gradient Computation.
        for i in 0..15 {
            self.gradient.window[i].next = self.window.window[i].val();
        }
        self.tag_slim.tag.next = self.window.tag_out.val();
        self.gradient.tag_in.next = self.tag_slim.flags.val();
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
        // Nothing is held here (the gated architecture's clock enables).
        self.product.hold.next = false;
        self.smoothing.hold_column.next = false;
        self.smoothing.hold_centre.next = false;
        self.smoothing.clear_centre.next = false;
        self.response.hold.next = false;
        // Corner Response and threshold.
        self.response.a.next = self.smoothing.a.val();
        self.response.b.next = self.smoothing.b.val();
        self.response.c.next = self.smoothing.c.val();
        self.response.threshold.next = self.frame_t.q.val();
        self.response.tag_in.next = self.smoothing.tag_out.val();
        // Non-Maximal Suppression.
        self.nms.score.next = self.response.score.val();
        self.nms.score_zero.next = self.response.score_zero.val();
        self.tag_count.flags.next = self.response.tag_out.val();
        self.nms.tag_in.next = self.tag_count.tag.val();
        self.nms.start.next = self.response.tag_out.val().start;
        self.events.corner_valid.next = self.nms.corner_valid.val();
        self.events.corner_x.next = self.nms.corner_x.val();
        self.events.corner_y.next = self.nms.corner_y.val();
        self.events.corner_score.next = self.nms.corner_score.val();
        // End of frame.
        // The decision of the frame's last pixel (valid, end of frame).
        self.done.d.next = self.nms.frame_end.val();
        self.done.clear.next = self.inputs.reset_q.val();
        self.events.frame_done.next = self.done.q.val();
        self.events.pruned.next = self.no_pruned.val();
        self.events.frame_max.next = self.no_max.val();
        self.events.prune_t.next = self.no_t.val();
        // Records leave through the FIFO; it holds the input when it could fill.
        self.events.ready.next = self.event_ready.val();
        self.pixel_ready.next = self.events.space.val();
        self.event_valid.next = self.events.event_valid.val();
        self.event_eof.next = self.events.event_eof.val();
        self.event_x.next = self.events.event_x.val();
        self.event_y.next = self.events.event_y.val();
        self.event_score.next = self.events.event_score.val();
        self.event_pruned.next = self.no_pruned.val();
        self.event_frame_max.next = self.no_max.val();
        self.event_prune_threshold.next = self.no_t.val();
    }
}

impl_stream_top!(HarrisConventional);
