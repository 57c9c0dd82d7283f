//! Gaussian Smoothing.
//!
//! - Formula: `a = (sum w*Ixx) >> 4`, `c = (sum w*Iyy) >> 4`,
//!   `b = (sum w*Ixy) >> 4` over the 3x3 window around the centre, weights
//!   `[[1,2,1],[2,4,2],[1,2,1]]` (shifts), `>>` arithmetic (floor).
//! - Input: one column of products per valid slot, `xx[k]`, `yy[k]` (16-bit
//!   unsigned), `xy[k]` (17-bit two's complement), rows `y-3+k` of column
//!   `x-1` of the trigger `(x, y)`.
//! - Storage: three sets of 3x3 registers, as in the paper; they shift by one
//!   column per valid slot and hold otherwise.
//! - Output: `a`, `c` 16-bit unsigned (0 ..= 65 025), `b` 17-bit two's
//!   complement (-65 025 ..= 65 025), at the centre `(x-2, y-2)`. The sums are
//!   20 bits unsigned (`16 * 65 025 < 2^20`) and 21 bits two's complement.
//! - Latency 2: the window registers, then the sum registers.
//! - Holds (the gated architecture; low on every other top): `hold_column`,
//!   the input column is skipped, so the window does not shift;
//!   `hold_centre`, the sums are not wanted, so their registers keep their
//!   value. Both are clock enables.
//! - Border rule: defined at the centres `2 <= x <= W-3`, `2 <= y <= H-3`,
//!   whose windows hold gradients of the gradient domain only; elsewhere the
//!   outputs are masked downstream.

use super::arith::Gauss3x3;
use super::product::{Cross, Square};
use super::tag::{Tag, TagPipe};
use super::{Part, Parts};
use crate::params::{
    AC_BITS, B_BITS, CROSS_BITS, GAUSS_SHIFT, SQ_BITS, SUM_CROSS_BITS, SUM_SQ_BITS,
};
use rust_hdl::prelude::*;

/// A smoothed `a` or `c`, unsigned.
pub type Ac = Bits<AC_BITS>;
/// A smoothed `b`, two's complement.
pub type B = Bits<B_BITS>;

/// Clocks from a product column to the smoothed values of its centre.
pub const LATENCY: usize = 2;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[("tags", Part::Control)];

/// Gaussian Smoothing of the three products.
#[derive(LogicBlock, Default)]
pub struct Smoothing {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// `Ix^2` of three rows.
    pub xx: [Signal<In, Square>; 3],
    /// `Iy^2` of three rows.
    pub yy: [Signal<In, Square>; 3],
    /// `Ix*Iy` of three rows.
    pub xy: [Signal<In, Cross>; 3],
    /// The tag (valid, x, y) of the input slot.
    pub tag_in: Signal<In, Tag>,
    /// Do not shift the input column in.
    pub hold_column: Signal<In, bool>,
    /// Keep the sum registers (the centre whose sums they would take is NC).
    pub hold_centre: Signal<In, bool>,
    /// Smoothed `Ix^2`.
    pub a: Signal<Out, Ac>,
    /// Smoothed `Ix*Iy`.
    pub b: Signal<Out, B>,
    /// Smoothed `Iy^2`.
    pub c: Signal<Out, Ac>,
    /// The tag of the output slot.
    pub tag_out: Signal<Out, Tag>,
    /// The three 3x3 windows, `[row * 3 + col]`, oldest column first.
    xx_w: [DFF<Square>; 9],
    yy_w: [DFF<Square>; 9],
    xy_w: [DFF<Cross>; 9],
    /// The weighted sums, `>> 4` (unsigned for a and c, signed for b).
    gauss_xx: Gauss3x3<SQ_BITS, SUM_SQ_BITS, AC_BITS, GAUSS_SHIFT, false>,
    gauss_yy: Gauss3x3<SQ_BITS, SUM_SQ_BITS, AC_BITS, GAUSS_SHIFT, false>,
    gauss_xy: Gauss3x3<CROSS_BITS, SUM_CROSS_BITS, B_BITS, GAUSS_SHIFT, true>,
    a_r: DFF<Ac>,
    b_r: DFF<B>,
    c_r: DFF<Ac>,
    tags: TagPipe<LATENCY>,
}

impl Logic for Smoothing {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, a_r, b_r, c_r);
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        for i in 0..9 {
            self.xx_w[i].clock.next = self.clock.val();
            self.yy_w[i].clock.next = self.clock.val();
            self.xy_w[i].clock.next = self.clock.val();
            self.xx_w[i].d.next = self.xx_w[i].q.val();
            self.yy_w[i].d.next = self.yy_w[i].q.val();
            self.xy_w[i].d.next = self.xy_w[i].q.val();
        }
        if self.tag_in.val().get_bit(0) & !self.hold_column.val() {
            for r in 0..3 {
                self.xx_w[r * 3].d.next = self.xx_w[r * 3 + 1].q.val();
                self.xx_w[r * 3 + 1].d.next = self.xx_w[r * 3 + 2].q.val();
                self.xx_w[r * 3 + 2].d.next = self.xx[r].val();
                self.yy_w[r * 3].d.next = self.yy_w[r * 3 + 1].q.val();
                self.yy_w[r * 3 + 1].d.next = self.yy_w[r * 3 + 2].q.val();
                self.yy_w[r * 3 + 2].d.next = self.yy[r].val();
                self.xy_w[r * 3].d.next = self.xy_w[r * 3 + 1].q.val();
                self.xy_w[r * 3 + 1].d.next = self.xy_w[r * 3 + 2].q.val();
                self.xy_w[r * 3 + 2].d.next = self.xy[r].val();
            }
        }
        for i in 0..9 {
            self.gauss_xx.w[i].next = self.xx_w[i].q.val();
            self.gauss_yy.w[i].next = self.yy_w[i].q.val();
            self.gauss_xy.w[i].next = self.xy_w[i].q.val();
        }
        if !self.hold_centre.val() {
            self.a_r.d.next = self.gauss_xx.out.val();
            self.c_r.d.next = self.gauss_yy.out.val();
            self.b_r.d.next = self.gauss_xy.out.val();
        }
        self.a.next = self.a_r.q.val();
        self.b.next = self.b_r.q.val();
        self.c.next = self.c_r.q.val();
        self.tag_out.next = self.tags.taps[1].val();
    }
}
