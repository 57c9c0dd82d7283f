//! Position counter: turns the input handshake into stream tags.
//!
//! - Inputs: `valid` (`pixel_valid`), `sof` (start of frame, qualified by
//!   `valid`), synchronous active-high `reset`.
//! - Output: `tag`, combinational: `valid` and the `(x, y)` of the pixel on
//!   the input in this clock. `sof` forces `(0, 0)`; otherwise the position
//!   follows the previous valid pixel in raster order and wraps to `(0, 0)`
//!   after `(W-1, H-1)`, so back-to-back frames need no `sof`.
//! - Latency 0; `reset` returns the count to `(0, 0)`.

use super::tag::{Coord, Tag, TagJoin};
use super::{Part, Parts};
use crate::params::COORD_BITS;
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
    /// Tag of the pixel on the input.
    pub tag: Signal<Out, Tag>,
    next_x: DFF<Coord>,
    next_y: DFF<Coord>,
    x: Signal<Local, Coord>,
    y: Signal<Local, Coord>,
    last_x: Constant<Coord>,
    last_y: Constant<Coord>,
    zero: Constant<Coord>,
    one: Constant<Coord>,
    tag_join: TagJoin,
}

impl PositionCounter {
    /// A counter for `width x height` frames (sizes checked by the top level).
    pub fn new(width: usize, height: usize) -> Self {
        Self {
            clock: Default::default(),
            tag_join: Default::default(),
            reset: Default::default(),
            valid: Default::default(),
            sof: Default::default(),
            tag: Default::default(),
            next_x: Default::default(),
            next_y: Default::default(),
            x: Default::default(),
            y: Default::default(),
            last_x: Constant::new((width as u64 - 1).into()),
            last_y: Constant::new((height as u64 - 1).into()),
            zero: Constant::new(0.into()),
            one: Constant::new(1.into()),
        }
    }
}

impl Logic for PositionCounter {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, next_x, next_y);
        self.x.next = self.next_x.q.val();
        self.y.next = self.next_y.q.val();
        if self.sof.val() {
            self.x.next = self.zero.val();
            self.y.next = self.zero.val();
        }
        if self.valid.val() {
            if self.x.val() == self.last_x.val() {
                self.next_x.d.next = self.zero.val();
                if self.y.val() == self.last_y.val() {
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
        self.tag.next = self.tag_join.tag.val();
    }
}

const _: () = assert!(COORD_BITS == 10);
