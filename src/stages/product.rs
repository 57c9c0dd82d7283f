//! Product of Gradients.
//!
//! - Formula: `Ixx = Ix*Ix`, `Iyy = Iy*Iy`, `Ixy = Ix*Iy`, for the three
//!   gradient pairs of one column.
//! - Input: `ix[k]`, `iy[k]`, 9-bit two's complement.
//! - Output: `xx[k]`, `yy[k]` 16-bit unsigned (0 ..= 65 025), `xy[k]` 17-bit
//!   two's complement (-65 025 ..= 65 025). Nine [`MulReg`] blocks (DSPs).
//! - Latency 2: the factors (the DSP blocks' input registers), then the
//!   output registers. `hold` (the gated architecture) keeps both as they
//!   are instead, a clock apart: clock enables (the gated architecture's
//!   skipped columns, and the other proposed tops' zero holds, where the
//!   registers hold zeros and take zeros; low on the conventional top).
//! - Flags: the slot's 5-bit [`Flags`] pass through beside the data, with
//!   the same latency (see [`super::tag`]).
//! - Border rule: none (a product of whatever gradients come in).

use super::arith::MulReg;
use super::gradient::Grad;
use super::tag::{FlagPipe, Flags};
use super::{Part, Parts};
use crate::params::{CROSS_BITS, GRAD_BITS, SQ_BITS};
use rust_hdl::prelude::*;

/// A square `Ix*Ix` or `Iy*Iy`, unsigned.
pub type Square = Bits<SQ_BITS>;
/// A cross product `Ix*Iy`, two's complement.
pub type Cross = Bits<CROSS_BITS>;

/// Clocks from gradients to products.
pub const LATENCY: usize = 2;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[
    ("mul_xx", Part::Multiplier),
    ("mul_yy", Part::Multiplier),
    ("mul_xy", Part::Multiplier),
    ("tags", Part::Control),
];

/// Product of Gradients: nine multipliers, three rows per clock.
#[derive(LogicBlock, Default)]
pub struct Product {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// `Ix` of three rows.
    pub ix: [Signal<In, Grad>; 3],
    /// `Iy` of three rows.
    pub iy: [Signal<In, Grad>; 3],
    /// The flags of the input slot.
    pub tag_in: Signal<In, Flags>,
    /// Keep the output registers (the input column is skipped).
    pub hold: Signal<In, bool>,
    /// `Ix^2` of three rows.
    pub xx: [Signal<Out, Square>; 3],
    /// `Iy^2` of three rows.
    pub yy: [Signal<Out, Square>; 3],
    /// `Ix*Iy` of three rows.
    pub xy: [Signal<Out, Cross>; 3],
    /// The flags of the output slot.
    pub tag_out: Signal<Out, Flags>,
    mul_xx: [MulReg<GRAD_BITS, GRAD_BITS, SQ_BITS, 0>; 3],
    mul_yy: [MulReg<GRAD_BITS, GRAD_BITS, SQ_BITS, 0>; 3],
    mul_xy: [MulReg<GRAD_BITS, GRAD_BITS, CROSS_BITS, 0>; 3],
    /// `hold` a clock later, for the output registers.
    hold_r: DFF<bool>,
    en: Signal<Local, bool>,
    xx_r: [DFF<Square>; 3],
    yy_r: [DFF<Square>; 3],
    xy_r: [DFF<Cross>; 3],
    tags: FlagPipe<LATENCY>,
}

impl Logic for Product {
    #[hdl_gen]
    fn update(&mut self) {
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        self.en.next = !self.hold.val();
        self.hold_r.clock.next = self.clock.val();
        self.hold_r.d.next = self.hold.val();
        for k in 0..3 {
            self.mul_xx[k].clock.next = self.clock.val();
            self.mul_yy[k].clock.next = self.clock.val();
            self.mul_xy[k].clock.next = self.clock.val();
            self.mul_xx[k].en.next = self.en.val();
            self.mul_yy[k].en.next = self.en.val();
            self.mul_xy[k].en.next = self.en.val();
            self.mul_xx[k].a.next = self.ix[k].val();
            self.mul_xx[k].b.next = self.ix[k].val();
            self.mul_yy[k].a.next = self.iy[k].val();
            self.mul_yy[k].b.next = self.iy[k].val();
            self.mul_xy[k].a.next = self.ix[k].val();
            self.mul_xy[k].b.next = self.iy[k].val();
            self.xx_r[k].clock.next = self.clock.val();
            self.yy_r[k].clock.next = self.clock.val();
            self.xy_r[k].clock.next = self.clock.val();
            self.xx_r[k].d.next = self.xx_r[k].q.val();
            self.yy_r[k].d.next = self.yy_r[k].q.val();
            self.xy_r[k].d.next = self.xy_r[k].q.val();
            if !self.hold_r.q.val() {
                self.xx_r[k].d.next = self.mul_xx[k].p.val();
                self.yy_r[k].d.next = self.mul_yy[k].p.val();
                self.xy_r[k].d.next = self.mul_xy[k].p.val();
            }
            self.xx[k].next = self.xx_r[k].q.val();
            self.yy[k].next = self.yy_r[k].q.val();
            self.xy[k].next = self.xy_r[k].q.val();
        }
        self.tag_out.next = self.tags.taps[1].val();
    }
}
