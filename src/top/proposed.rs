//! The proposed low-power architecture (paper mode and exact mode).
//!
//! The conventional stages, unchanged, with two additions where the paper
//! puts them (marked `PROPOSED` in `update`); RPG's reset is the
//! synchronous clear of Smoothing's sum registers, an input the
//! conventional top ties low, and NCDZP's newest held column is a pixel
//! column between the row-buffer window and Gradient Computation, with a
//! flush shift of the window at each row's end (`RowWindow::flush`, which
//! the conventional top ties low too):
//!
//! ```text
//! pixel ─► InputRegs ─► RowWindow ─► Gradient ─► NCDZP ─► Product ─► Smoothing ─► Response ─► Nms ─► corner events
//!                                    │ zeros for pruned columns          ▲ RPG: a=b=c=0 at NC centres
//!                                    └─────────── NC flag ───────► RPG ──┘ (the sum registers' clear)
//! ```
//!
//! The gated variant ([`HarrisProposed::gated`], `--arch proposed-gated`),
//! the paper's alternative ("clock gating to switch these stages to
//! idle"), takes exact mode's rule and, where that would feed zeros, holds
//! instead (marked `GATED`): NCDZP keeps its output column, Product keeps
//! its registers for a skipped column, Smoothing does not shift it in and
//! keeps its sums at an NC centre, Response keeps its products there and
//! gives the score 0; RPG is not used. Every held register has a clock
//! enable, which Quartus promotes to the LAB clock enable. A centre that is
//! not NC uses three columns none of which is skipped, so its window and its
//! score are exact mode's; an NC centre's score is 0 in both.
//!
//! Zero holds (paper and exact mode, marked `ZERO HOLDS`): the same clock
//! enables keep the registers that would take the zeros they already hold
//! (Product's factors and outputs, Smoothing's window and sums) and
//! Response's registers wherever its inputs are zeros, so zero propagation
//! stops their clocks too; the corners are unchanged.
//!
//! Ports: those of [`super::conventional`]; here `prune_num` sets each
//! frame's prune threshold `t = (M_prev * prune_num) >> 12`, and the
//! pruning statistics of each frame are valid with its frame-end record
//! (`event_valid` and `event_eof`): `event_pruned` (24 bits, NC centres),
//! `event_frame_max` (23 bits, maximum `q`), `event_prune_threshold` (32
//! bits, the `t` used).
//!
//! Tags: NCDZP's output carries the flags of its columns (the first of
//! each row is column 2), which a [`crate::stages::tag::TagCount`] counts
//! back into positions for Non-Maximal Suppression; Gradient
//! Computation's flags are unused here.
//!
//! Latency: NCDZP adds two clocks (paper) or three (exact) between a
//! column's window and Product of Gradients: a column waits for the NC
//! flags of the centres one (paper) or two (exact) pixels to its right, or
//! for the flush after the row's last pixel, the first of those clocks as
//! pixels before Gradient Computation (NCDZP's `HeldColumn`: Gradient
//! Computation takes the window one shift older); from there on the
//! conventional latencies apply. Every decision still comes out without any pixel of the
//! next row or frame.

use super::{impl_stream_top, member};
use crate::design::Mode;
use crate::params::check_frame_size;
use crate::stages::{
    boundary::{InputRegs, Num},
    events::{self, EventFifo, FrameMax, Pruned},
    gradient::{self, Gradient},
    ncdzp::{self, HeldColumn, Lookahead, Ncdzp},
    nms::{self, Nms},
    position::{self, PositionCounter},
    product::{self, Product},
    quiet::Quiet,
    reg::{ClearDff, ClearEnDff},
    response::{self, Response, Score},
    rpg::{self, Rpg},
    smoothing::{self, Smoothing},
    tag::{Coord, Flags, Size, TagCount},
    window::{self, Pixel, RowWindow},
};
use rust_hdl::prelude::*;

/// Every sub-block with its stage, for the power estimate.
pub const STAGES: super::Stages = &[
    member("inputs", "control", &[]),
    member("frame_t", "control", &[]),
    member("frame_num", "control", &[]),
    member("position", "row buffers and window", position::PARTS),
    member("window", "row buffers and window", window::PARTS),
    member("gradient", "gradient", gradient::PARTS),
    member("lookahead", "ncdzp", &[]),
    member("held", "ncdzp", &[]),
    member("ncdzp", "ncdzp", ncdzp::PARTS),
    member("product", "product", product::PARTS),
    member("smoothing", "smoothing", smoothing::PARTS),
    member("rpg", "rpg", rpg::PARTS),
    member("holds", "rpg", &[]),
    member("response", "response", response::PARTS),
    member("tag_count", "control", &[]),
    member("nms", "nms", nms::PARTS),
    member("done", "control", &[]),
    member("events", "control", &[]),
];

/// The holds' flags, in one register.
///
/// GATED: `skip_out` one and two clocks later (the second with the
/// column's products) and `nc_out` one to four clocks later; all 0 on the
/// other proposed tops.
///
/// ZERO HOLDS (paper and exact mode; all 0 on the gated top): `zeros_out`
/// one and two clocks later (`z2`: Product's output registers hold zeros),
/// the zero columns shifted into Smoothing's window since its last other
/// column (`zc`, up to 3: the window is all zeros), Smoothing's sum
/// registers hold zeros (`sz`).
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Holds {
    skip1: bool,
    skip2: bool,
    nc1: bool,
    nc2: bool,
    nc3: bool,
    nc4: bool,
    z1: bool,
    z2: bool,
    zc: Bits<2>,
    sz: bool,
}
crate::stages::fields_eq!(Holds: skip1, skip2, nc1, nc2, nc3, nc4, z1, z2, zc, sz);

/// The proposed detector, in paper or exact mode (see the module doc).
#[derive(LogicBlock)]
pub struct HarrisProposed {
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
    /// Frame end: NC centres of the frame.
    pub event_pruned: Signal<Out, Pruned>,
    /// Frame end: maximum `q` of the frame.
    pub event_frame_max: Signal<Out, FrameMax>,
    /// Frame end: the `t` the frame used.
    pub event_prune_threshold: Signal<Out, Score>,
    inputs: InputRegs,
    /// The frame's settings, loaded with its first pixel (clock enables,
    /// so the registers are clocked once a frame).
    frame_t: ClearEnDff<Score>,
    frame_num: ClearEnDff<Num>,
    position: PositionCounter,
    window: RowWindow,
    gradient: Gradient,
    /// NCDZP's column sums (part of the NCDZP stage).
    lookahead: Quiet<Lookahead>,
    /// NCDZP's held column, as pixels (part of the NCDZP stage).
    held: HeldColumn,
    /// Public for probing (tests, activity counts).
    pub ncdzp: Quiet<Ncdzp>,
    /// Public for probing (tests, activity counts).
    pub product: Product,
    /// Public for probing (tests, activity counts).
    pub smoothing: Smoothing,
    rpg: Rpg,
    /// Public for probing (tests, activity counts).
    pub response: Response,
    /// The position again, for Non-Maximal Suppression.
    tag_count: TagCount,
    nms: Nms,
    done: ClearDff<bool>,
    events: EventFifo,
    /// Gradient Computation's flags (unused: NCDZP's output tags are the
    /// columns').
    no_flags: Constant<Flags>,
    /// Gradient Computation's unread window pixels.
    no_pixel: Constant<Pixel>,
    /// GATED: the stages hold pruned columns and centres.
    gated: Constant<bool>,
    /// The delayed flags of the holds (see [`Holds`]).
    holds: DFF<Holds>,
    /// ZERO HOLDS: NCDZP's output column is zeros (not on the gated top).
    zeros: Signal<Local, bool>,
    /// ZERO HOLDS: Smoothing's window holds zeros only.
    window_zero: Signal<Local, bool>,
    /// ZERO HOLDS: Smoothing's sum registers take zeros in this clock.
    sums_zero: Signal<Local, bool>,
    /// Smoothing's window does not shift in this clock.
    hold_column: Signal<Local, bool>,
    zc_full: Constant<Bits<2>>,
    zc_one: Constant<Bits<2>>,
    zc_zero: Constant<Bits<2>>,
    /// The largest frame the core takes (its row buffers' depth).
    _max_size: (usize, usize),
}

impl HarrisProposed {
    /// A detector for frames of up to `width x height` in the given mode
    /// (see [`super::HarrisConventional::new`]).
    pub fn new(width: usize, height: usize, mode: Mode) -> Result<Self, String> {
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
            frame_num: Default::default(),
            position: Default::default(),
            window: RowWindow::new(width),
            gradient: Default::default(),
            lookahead: Default::default(),
            held: Default::default(),
            ncdzp: Quiet::new(Ncdzp::new(mode)),
            product: Default::default(),
            smoothing: Default::default(),
            rpg: Default::default(),
            response: Default::default(),
            tag_count: TagCount::new(ncdzp::FIRST_COLUMN),
            nms: Nms::new(width),
            done: Default::default(),
            events: EventFifo::new(super::latency(Some(mode)) - events::LATENCY),
            no_flags: Constant::new(Flags::default()),
            no_pixel: Constant::new(0.into()),
            gated: Constant::new(false),
            holds: Default::default(),
            zeros: Default::default(),
            window_zero: Default::default(),
            sums_zero: Default::default(),
            hold_column: Default::default(),
            zc_full: Constant::new(3.into()),
            zc_one: Constant::new(1.into()),
            zc_zero: Constant::new(0.into()),
            _max_size: (width, height),
        })
    }

    /// The gated variant (exact mode's rule): Product, Smoothing and
    /// Response hold their registers (clock enables) where zero
    /// propagation would feed them zeros, and NCDZP holds its output.
    pub fn gated(width: usize, height: usize) -> Result<Self, String> {
        let top = Self::new(width, height, Mode::Exact)?;
        Ok(Self {
            ncdzp: Quiet::new(top.ncdzp.into_inner().holding()),
            gated: Constant::new(true),
            ..top
        })
    }

    /// Native simulation: the settle passes in which NCDZP and its
    /// lookahead were left alone, having nothing to change ([`Quiet`]).
    pub fn skipped_passes(&self) -> (u64, u64) {
        (self.ncdzp.skipped(), self.lookahead.skipped())
    }

    /// Whether this is the gated variant.
    pub fn is_gated(&self) -> bool {
        self.gated.val()
    }

    /// The zero-propagation mode the top level was built for.
    pub fn mode(&self) -> Mode {
        if self.ncdzp.exact.val() {
            Mode::Exact
        } else {
            Mode::Paper
        }
    }

    /// Whether every input of the Product of Gradients stage is zero now.
    pub fn product_inputs_zero(&self) -> bool {
        self.product
            .ix
            .iter()
            .chain(&self.product.iy)
            .all(|s| s.val().to_u64() == 0)
    }

    /// The flags on the input of the Product of Gradients stage.
    pub fn product_flags(&self) -> Flags {
        self.product.tag_in.val()
    }
}

// The gated holds' delays above are written for these latencies.
const _: () = assert!(product::LATENCY == 2 && smoothing::LATENCY == 2);

impl Logic for HarrisProposed {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, done, holds);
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
        self.ncdzp.clock.next = self.clock.val();
        self.product.clock.next = self.clock.val();
        self.smoothing.clock.next = self.clock.val();
        self.rpg.clock.next = self.clock.val();
        self.response.clock.next = self.clock.val();
        self.nms.clock.next = self.clock.val();
        self.events.clock.next = self.clock.val();
        self.position.reset.next = self.inputs.reset_q.val();
        self.window.reset.next = self.inputs.reset_q.val();
        self.gradient.reset.next = self.inputs.reset_q.val();
        self.ncdzp.reset.next = self.inputs.reset_q.val();
        self.product.reset.next = self.inputs.reset_q.val();
        self.smoothing.reset.next = self.inputs.reset_q.val();
        self.response.reset.next = self.inputs.reset_q.val();
        self.tag_count.clock.next = self.clock.val();
        self.tag_count.reset.next = self.inputs.reset_q.val();
        self.nms.reset.next = self.inputs.reset_q.val();
        self.events.reset.next = self.inputs.reset_q.val();
        // Input handshake -> tags.
        self.position.valid.next = self.inputs.pixel_valid_q.val();
        self.position.sof.next = self.inputs.sof_q.val();
        self.position.width.next = self.inputs.width_q.val();
        self.position.height.next = self.inputs.height_q.val();
        // The frame's settings, taken with its first pixel like its size.
        self.frame_t.clock.next = self.clock.val();
        self.frame_t.d.next = self.inputs.threshold_q.val();
        self.frame_t.en.next = self.position.start.val();
        self.frame_t.clear.next = false;
        self.frame_num.clock.next = self.clock.val();
        self.frame_num.d.next = self.inputs.prune_num_q.val();
        self.frame_num.en.next = self.position.start.val();
        self.frame_num.clear.next = false;
        // Row buffers and window.
        self.window.pixel.next = self.inputs.pixel_q.val();
        self.window.tag_in.next = self.position.tag.val();
        // PROPOSED: Gradient Computation takes the window one shift older,
        // from NCDZP's held pixel column, so a column waits for its decision
        // as pixels; NCDZP's row-end flush shifts the window (its tags are
        // Gradient Computation's input tags).
        self.held.clock.next = self.clock.val();
        self.held.shift.next = self.window.shift.val();
        self.window.flush.next = self.ncdzp.window_flush.val();
        // Gradient Computation's left column is the held one, its middle
        // and right columns the window's two oldest (rows 0 and 4 of the
        // left and right columns, which it does not read, are 0).
        for r in 0..3 {
            self.held.oldest[r].next = self.window.window[3 * r + 3].val();
            self.gradient.window[3 * r + 3].next = self.held.held[r].val();
            self.gradient.window[3 * r + 5].next = self.window.window[3 * r + 4].val();
        }
        for r in 0..5 {
            self.gradient.window[3 * r + 1].next = self.window.window[3 * r].val();
        }
        self.gradient.window[0].next = self.no_pixel.val();
        self.gradient.window[2].next = self.no_pixel.val();
        self.gradient.window[12].next = self.no_pixel.val();
        self.gradient.window[14].next = self.no_pixel.val();
        self.gradient.tag_in.next = self.no_flags.val();
        // PROPOSED: NCDZP between Gradient Computation and Product of Gradients.
        // Its sums look ahead: the pixels of the window shifted by the
        // column entering it (which it is when the next slot is valid); its
        // tag is Gradient Computation's input tag.
        self.lookahead.ahead.next.left1 = self.window.window[4].val();
        self.lookahead.ahead.next.left2 = self.window.window[7].val();
        self.lookahead.ahead.next.left3 = self.window.window[10].val();
        self.lookahead.ahead.next.right1 = self.window.column_in[1].val();
        self.lookahead.ahead.next.right2 = self.window.column_in[2].val();
        self.lookahead.ahead.next.right3 = self.window.column_in[3].val();
        self.lookahead.ahead.next.mid0 = self.window.window[2].val();
        self.lookahead.ahead.next.mid1 = self.window.window[5].val();
        self.lookahead.ahead.next.mid2 = self.window.window[8].val();
        self.lookahead.ahead.next.mid3 = self.window.window[11].val();
        self.lookahead.ahead.next.mid4 = self.window.window[14].val();
        self.ncdzp.sums.next = self.lookahead.sums.val();
        self.ncdzp.col.next.ix0 = self.gradient.ix[0].val();
        self.ncdzp.col.next.ix1 = self.gradient.ix[1].val();
        self.ncdzp.col.next.ix2 = self.gradient.ix[2].val();
        self.ncdzp.col.next.iy0 = self.gradient.iy[0].val();
        self.ncdzp.col.next.iy1 = self.gradient.iy[1].val();
        self.ncdzp.col.next.iy2 = self.gradient.iy[2].val();
        self.ncdzp.tag_in.next = self.window.tag_out.val();
        self.ncdzp.prune_num.next = self.frame_num.q.val();
        // Product of Gradients, fed by NCDZP.
        for k in 0..3 {
            self.product.ix[k].next = self.ncdzp.ix_out[k].val();
            self.product.iy[k].next = self.ncdzp.iy_out[k].val();
        }
        self.product.tag_in.next = self.ncdzp.tag_out.val();
        // GATED: what zero propagation feeds zeros is held instead.
        // (Delays of Product's latency, and of one and two clocks more.)
        // ZERO HOLDS (paper and exact mode): a register that would take the
        // zeros it already holds keeps them instead (the same clock enables),
        // so that zero propagation also stops its clock. Product's factors
        // hold when NCDZP's output column was zeros a clock before too (they
        // are zeros), its outputs a clock later (theirs are); Smoothing's
        // window does not shift a zero column into zeros, its sums keep the
        // zeros they would take (from a window of zeros, or RPG's clear):
        // each of these registers keeps the value it would have taken.
        // Response holds wherever its inputs are zeros, as the gated top
        // holds at NC centres: its score is 0, as R of zeros is.
        self.zeros.next = !self.gated.val() & self.ncdzp.zeros_out.val();
        self.holds.d.next.skip1 = self.gated.val() & self.ncdzp.skip_out.val();
        self.holds.d.next.skip2 = self.holds.q.val().skip1;
        self.holds.d.next.nc1 = self.gated.val() & self.ncdzp.nc_out.val();
        self.holds.d.next.nc2 = self.holds.q.val().nc1;
        self.holds.d.next.nc3 = self.holds.q.val().nc2;
        self.holds.d.next.nc4 = self.holds.q.val().nc3;
        self.holds.d.next.z1 = self.zeros.val();
        self.holds.d.next.z2 = self.holds.q.val().z1;
        self.product.hold.next = (self.gated.val() & self.ncdzp.skip_out.val())
            | (self.zeros.val() & self.holds.q.val().z1);
        self.window_zero.next = self.holds.q.val().zc == self.zc_full.val();
        self.hold_column.next =
            self.holds.q.val().skip2 | (self.holds.q.val().z2 & self.window_zero.val());
        self.smoothing.hold_column.next = self.hold_column.val();
        // (A zero column never shifts into a window of zeros: zc stops at 3.)
        if self.product.tag_out.val().valid & !self.hold_column.val() {
            self.holds.d.next.zc = self.holds.q.val().zc + self.zc_one.val();
            if !self.holds.q.val().z2 {
                self.holds.d.next.zc = self.zc_zero.val();
            }
        }
        // PROPOSED: RPG resets a, b, c of NC centres (Smoothing's sum registers,
        // by their synchronous clear), unless they hold zeros already.
        self.rpg.nc_in.next = !self.gated.val() & self.ncdzp.nc_out.val();
        self.sums_zero.next = self.rpg.clear.val() | self.window_zero.val();
        self.smoothing.clear_centre.next = self.rpg.clear.val() & !self.holds.q.val().sz;
        self.smoothing.hold_centre.next =
            self.holds.q.val().nc3 | (self.holds.q.val().sz & self.sums_zero.val());
        self.holds.d.next.sz = !self.gated.val() & self.sums_zero.val();
        self.response.hold.next = self.holds.q.val().nc4 | self.holds.q.val().sz;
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
        // End of frame, and (PROPOSED) its pruning statistics.
        // The decision of the frame's last pixel (valid, end of frame).
        self.done.d.next = self.nms.frame_end.val();
        self.done.clear.next = self.inputs.reset_q.val();
        self.events.frame_done.next = self.done.q.val();
        self.events.pruned.next = self.ncdzp.stat_pruned.val();
        self.events.frame_max.next = self.ncdzp.stat_frame_max.val();
        self.events.prune_t.next = self.ncdzp.stat_prune_threshold.val();
        // Records leave through the FIFO; it holds the input when it could fill.
        self.events.ready.next = self.event_ready.val();
        self.pixel_ready.next = self.events.space.val();
        self.event_valid.next = self.events.event_valid.val();
        self.event_eof.next = self.events.event_eof.val();
        self.event_x.next = self.events.event_x.val();
        self.event_y.next = self.events.event_y.val();
        self.event_score.next = self.events.event_score.val();
        self.event_pruned.next = self.events.event_pruned.val();
        self.event_frame_max.next = self.events.event_frame_max.val();
        self.event_prune_threshold.next = self.events.event_prune_t.val();
    }
}

impl_stream_top!(HarrisProposed, pruning);
