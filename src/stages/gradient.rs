//! Gradient Computation.
//!
//! - Formula: `Ix = p[y][x+1] - p[y][x-1]`, `Iy = p[y+1][x] - p[y-1][x]`.
//! - Input: the 5x3 window of [`super::window`] (8-bit unsigned pixels),
//!   rows `y-4 ..= y`, columns `x-2 ..= x` of the trigger `(x, y)`.
//! - Output: three pairs `ix[k]`, `iy[k]` (9-bit two's complement,
//!   -255 ..= 255) at column `x-1` of rows `y-3+k`, `k = 0..3`: the three
//!   middle rows of the window, as in the paper.
//! - Latency 1 (output registers). The differences alone, without the
//!   registers, are [`Differences`] (NCDZP's `Lookahead` takes the same
//!   differences of the window shifted by its entering column).
//! - Flags: the slot's 5-bit [`Flags`] pass through beside the data, with
//!   the same latency (the position is not needed until Non-Maximal
//!   Suppression, see [`super::tag`]).
//! - Border rule: defined for `1 <= x <= W-2`, `1 <= y <= H-2`; elsewhere
//!   the outputs are whatever the window holds and are never used.

use super::tag::{FlagPipe, Flags};
use super::window::Pixel;
use super::{Part, Parts};
use crate::params::{GRAD_BITS, PIXEL_BITS};
use rust_hdl::prelude::*;

/// A gradient, two's complement.
pub type Grad = Bits<GRAD_BITS>;

/// Clocks from window to gradients.
pub const LATENCY: usize = 1;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[("tags", Part::Control)];

/// The differences of a window's middle column, combinational: Gradient
/// Computation's register inputs.
#[derive(LogicBlock, Default)]
pub struct Differences {
    /// The 5x3 window, `[row * 3 + col]`.
    pub window: [Signal<In, Pixel>; 15],
    /// `Ix` of the window's middle column, window rows 1, 2, 3.
    pub ix: [Signal<Out, Grad>; 3],
    /// `Iy` of the window's middle column, window rows 1, 2, 3.
    pub iy: [Signal<Out, Grad>; 3],
}

impl Logic for Differences {
    #[hdl_gen]
    fn update(&mut self) {
        // Two's complement differences of zero-extended pixels (`bit_cast`
        // cannot take a loop index in hdl_gen, hence written out).
        self.ix[0].next = bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[5].val())
            - bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[3].val());
        self.iy[0].next = bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[7].val())
            - bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[1].val());
        self.ix[1].next = bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[8].val())
            - bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[6].val());
        self.iy[1].next = bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[10].val())
            - bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[4].val());
        self.ix[2].next = bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[11].val())
            - bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[9].val());
        self.iy[2].next = bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[13].val())
            - bit_cast::<GRAD_BITS, PIXEL_BITS>(self.window[7].val());
    }
}

/// Gradient Computation: `Ix`, `Iy` of three rows of the window per clock.
#[derive(LogicBlock, Default)]
pub struct Gradient {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// The 5x3 window, `[row * 3 + col]`.
    pub window: [Signal<In, Pixel>; 15],
    /// The flags of the input slot.
    pub tag_in: Signal<In, Flags>,
    /// `Ix` of the window's middle column, window rows 1, 2, 3.
    pub ix: [Signal<Out, Grad>; 3],
    /// `Iy` of the window's middle column, window rows 1, 2, 3.
    pub iy: [Signal<Out, Grad>; 3],
    /// The flags of the output slot.
    pub tag_out: Signal<Out, Flags>,
    diff: Differences,
    ix_r: [DFF<Grad>; 3],
    iy_r: [DFF<Grad>; 3],
    tags: FlagPipe<LATENCY>,
}

impl Logic for Gradient {
    #[hdl_gen]
    fn update(&mut self) {
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        for i in 0..15 {
            self.diff.window[i].next = self.window[i].val();
        }
        for k in 0..3 {
            self.ix_r[k].clock.next = self.clock.val();
            self.iy_r[k].clock.next = self.clock.val();
            self.ix_r[k].d.next = self.diff.ix[k].val();
            self.iy_r[k].d.next = self.diff.iy[k].val();
            self.ix[k].next = self.ix_r[k].q.val();
            self.iy[k].next = self.iy_r[k].q.val();
        }
        self.tag_out.next = self.tags.taps[0].val();
    }
}
