//! Position counter: turns the input handshake into stream tags.
//!
//! - Inputs: `valid` (`pixel_valid`), `sof` (start of frame, qualified by
//!   `valid`), `width` and `height` (13 bits unsigned, 7 ..= the build's
//!   maximum; taken with each frame's first pixel), synchronous active-high
//!   `reset`.
//! - Output: `tag`, combinational: `valid`, the `(x, y)` of the pixel on the
//!   input in this clock, and its end-of-row (`x == W-1`) and end-of-frame
//!   (`(W-1, H-1)`) bits, set on valid slots only. `sof` forces `(0, 0)`;
//!   otherwise the position follows the previous valid pixel in raster order
//!   and wraps to `(0, 0)` after `(W-1, H-1)`, so back-to-back frames need
//!   no `sof`.
//! - Frame size: at position `(0, 0)` the counter takes `W-1` and `H-1` from
//!   the ports and keeps them (registers `last_x`, `last_y`) for the rest of
//!   the frame, so frames of any size follow each other, and a port that
//!   changes mid-frame changes nothing until the next frame. This is the one
//!   block that knows the frame size: every later stage reads the tags.
//! - `start`: the frame's first pixel is on the input, for the settings the
//!   top level takes with it (threshold, prune fraction).
//! - Latency 0; `reset` returns the count to `(0, 0)`.

use super::tag::{Coord, Size, Tag, TagJoin};
use super::{Part, Parts};
use rust_hdl::prelude::*;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[("tag_join", Part::Control)];

/// The raster position of each valid pixel, as a tag.
#[derive(LogicBlock)]
pub struct PositionCounter {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// A pixel is on the input in this clock.
    pub valid: Signal<In, bool>,
    /// This pixel is the first of a frame (ignored unless `valid`).
    pub sof: Signal<In, bool>,
    /// Width of the frame that starts with this pixel.
    pub width: Signal<In, Size>,
    /// Height of the frame that starts with this pixel.
    pub height: Signal<In, Size>,
    /// Tag of the pixel on the input.
    pub tag: Signal<Out, Tag>,
    /// A frame's first pixel is on the input (`valid` at `(0, 0)`): the top
    /// level takes the frame's other settings with it.
    pub start: Signal<Out, bool>,
    next_x: DFF<Coord>,
    next_y: DFF<Coord>,
    last_x: DFF<Coord>,
    last_y: DFF<Coord>,
    x: Signal<Local, Coord>,
    y: Signal<Local, Coord>,
    lx: Signal<Local, Coord>,
    ly: Signal<Local, Coord>,
    w_m1: Signal<Local, Size>,
    h_m1: Signal<Local, Size>,
    eol: Signal<Local, bool>,
    last_row: Signal<Local, bool>,
    zero: Constant<Coord>,
    one: Constant<Coord>,
    one_size: Constant<Size>,
    tag_join: TagJoin,
}

impl Default for PositionCounter {
    fn default() -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            valid: Default::default(),
            sof: Default::default(),
            width: Default::default(),
            height: Default::default(),
            tag: Default::default(),
            start: Default::default(),
            next_x: Default::default(),
            next_y: Default::default(),
            last_x: Default::default(),
            last_y: Default::default(),
            x: Default::default(),
            y: Default::default(),
            lx: Default::default(),
            ly: Default::default(),
            w_m1: Default::default(),
            h_m1: Default::default(),
            eol: Default::default(),
            last_row: Default::default(),
            zero: Constant::new(0.into()),
            one: Constant::new(1.into()),
            one_size: Constant::new(1.into()),
            tag_join: Default::default(),
        }
    }
}

impl Logic for PositionCounter {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, next_x, next_y, last_x, last_y);
        self.x.next = self.next_x.q.val();
        self.y.next = self.next_y.q.val();
        if self.sof.val() {
            self.x.next = self.zero.val();
            self.y.next = self.zero.val();
        }
        // The frame's size: from the ports at (0, 0), then held.
        self.lx.next = self.last_x.q.val();
        self.ly.next = self.last_y.q.val();
        self.w_m1.next = self.width.val() - self.one_size.val();
        self.h_m1.next = self.height.val() - self.one_size.val();
        if (self.x.val() == self.zero.val()) & (self.y.val() == self.zero.val()) {
            self.lx.next = bit_cast::<12, 13>(self.w_m1.val());
            self.ly.next = bit_cast::<12, 13>(self.h_m1.val());
        }
        // End of row: never at (0, 0) (W >= 7), and elsewhere `x` and the
        // frame's `W-1` are the registers' (no `sof`, no size port): the
        // compare takes registers only.
        self.eol.next = !self.sof.val()
            & !((self.next_x.q.val() == self.zero.val())
                & (self.next_y.q.val() == self.zero.val()))
            & (self.next_x.q.val() == self.last_x.q.val());
        // (With `eol`, `y` and `H-1` are the registers' too.)
        self.last_row.next = self.next_y.q.val() == self.last_y.q.val();
        if self.valid.val() {
            self.last_x.d.next = self.lx.val();
            self.last_y.d.next = self.ly.val();
            if self.eol.val() {
                self.next_x.d.next = self.zero.val();
                if self.last_row.val() {
                    self.next_y.d.next = self.zero.val();
                } else {
                    self.next_y.d.next = self.y.val() + self.one.val();
                }
            } else {
                self.next_x.d.next = self.x.val() + self.one.val();
                self.next_y.d.next = self.y.val();
            }
        }
        if self.reset.val() {
            self.next_x.d.next = self.zero.val();
            self.next_y.d.next = self.zero.val();
        }
        self.tag_join.valid.next = self.valid.val();
        self.tag_join.x.next = self.x.val();
        self.tag_join.y.next = self.y.val();
        self.tag_join.eol.next = self.valid.val() & self.eol.val();
        self.tag_join.eof.next = self.valid.val() & self.eol.val() & self.last_row.val();
        self.tag.next = self.tag_join.tag.val();
        self.start.next = self.valid.val()
            & (self.x.val() == self.zero.val())
            & (self.y.val() == self.zero.val());
    }
}
