//! Gaussian Smoothing.
//!
//! - Formula: `a = (sum w*Ixx) >> 4`, `c = (sum w*Iyy) >> 4`,
//!   `b = (sum w*Ixy) >> 4` over the 3x3 window around the centre, weights
//!   `[[1,2,1],[2,4,2],[1,2,1]]` (shifts), `>>` arithmetic (floor).
//! - Input: one column of products per valid slot, `xx[k]`, `yy[k]` (16-bit
//!   unsigned), `xy[k]` (17-bit two's complement), rows `y-3+k` of column
//!   `x-1` of the trigger `(x, y)`.
//! - Separable: the weights are `[1,2,1]` down each column times `[1,2,1]`
//!   across, so each column entering is summed once (`[1,2,1]` of its three
//!   rows) and the window keeps three column sums per product, not the
//!   paper's three sets of 3x3 products: nine registers instead of 27, and
//!   two short adds in a clock instead of one of nine terms. The sums are
//!   the same integers.
//! - Storage: the column sums of the last three columns (18 bits unsigned
//!   for `xx`, `yy`, 19 bits two's complement for `xy`); they shift by one
//!   column per valid slot and hold otherwise.
//! - Output: `a`, `c` 16-bit unsigned (0 ..= 65 025), `b` 17-bit two's
//!   complement (-65 025 ..= 65 025), at the centre `(x-2, y-2)`. The sums are
//!   20 bits unsigned (`16 * 65 025 < 2^20`) and 21 bits two's complement.
//! - Latency 2: the column-sum registers, then the sum registers.
//! - Flags: the slot's 5-bit [`Flags`] pass through beside the data, with
//!   the same latency; a valid slot shifts its column in (see
//!   [`super::tag`]).
//! - Holds (the gated architecture, and the other proposed tops' zero holds
//!   where the registers would take the zeros they hold; low on the
//!   conventional top): `hold_column`,
//!   the input column is skipped, so the column sums do not shift;
//!   `hold_centre`, the sums are not wanted, so their registers keep their
//!   value. Both are clock enables.
//! - Clear (RPG of the proposed architectures; low on the conventional
//!   top): `clear_centre`, the centre is NC, so the sum registers take
//!   zeros, by their synchronous clear (the register's `SCLR` pin, not a
//!   multiplexer).
//! - Border rule: defined at the centres `2 <= x <= W-3`, `2 <= y <= H-3`,
//!   whose windows hold gradients of the gradient domain only; elsewhere the
//!   outputs are masked downstream.

use super::arith::Gauss3;
use super::product::{Cross, Square};
use super::reg::ClearEnDff;
use super::tag::{FlagPipe, Flags};
use super::{Part, Parts};
use crate::params::{
    AC_BITS, B_BITS, COL_CROSS_BITS, COL_SQ_BITS, CROSS_BITS, GAUSS_SHIFT, SQ_BITS, SUM_CROSS_BITS,
    SUM_SQ_BITS,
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
    /// The flags of the input slot.
    pub tag_in: Signal<In, Flags>,
    /// Do not shift the input column in.
    pub hold_column: Signal<In, bool>,
    /// Keep the sum registers (the centre whose sums they would take is NC).
    pub hold_centre: Signal<In, bool>,
    /// Load zeros into the sum registers (before `hold_centre`).
    pub clear_centre: Signal<In, bool>,
    /// Smoothed `Ix^2`.
    pub a: Signal<Out, Ac>,
    /// Smoothed `Ix*Iy`.
    pub b: Signal<Out, B>,
    /// Smoothed `Iy^2`.
    pub c: Signal<Out, Ac>,
    /// The flags of the output slot.
    pub tag_out: Signal<Out, Flags>,
    /// The entering column's `[1,2,1]` sums.
    col_xx: Gauss3<SQ_BITS, COL_SQ_BITS, COL_SQ_BITS, 0, false>,
    col_yy: Gauss3<SQ_BITS, COL_SQ_BITS, COL_SQ_BITS, 0, false>,
    col_xy: Gauss3<CROSS_BITS, COL_CROSS_BITS, COL_CROSS_BITS, 0, true>,
    /// The column sums of the window, oldest column first.
    xx_w: [DFF<Bits<COL_SQ_BITS>>; 3],
    yy_w: [DFF<Bits<COL_SQ_BITS>>; 3],
    xy_w: [DFF<Bits<COL_CROSS_BITS>>; 3],
    /// The `[1,2,1]` sums across, `>> 4` (unsigned for a and c, signed for b).
    gauss_xx: Gauss3<COL_SQ_BITS, SUM_SQ_BITS, AC_BITS, GAUSS_SHIFT, false>,
    gauss_yy: Gauss3<COL_SQ_BITS, SUM_SQ_BITS, AC_BITS, GAUSS_SHIFT, false>,
    gauss_xy: Gauss3<COL_CROSS_BITS, SUM_CROSS_BITS, B_BITS, GAUSS_SHIFT, true>,
    a_r: ClearEnDff<Ac>,
    b_r: ClearEnDff<B>,
    c_r: ClearEnDff<Ac>,
    tags: FlagPipe<LATENCY>,
}

impl Logic for Smoothing {
    #[hdl_gen]
    fn update(&mut self) {
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        for k in 0..3 {
            self.col_xx.w[k].next = self.xx[k].val();
            self.col_yy.w[k].next = self.yy[k].val();
            self.col_xy.w[k].next = self.xy[k].val();
        }
        for i in 0..3 {
            self.xx_w[i].clock.next = self.clock.val();
            self.yy_w[i].clock.next = self.clock.val();
            self.xy_w[i].clock.next = self.clock.val();
            self.xx_w[i].d.next = self.xx_w[i].q.val();
            self.yy_w[i].d.next = self.yy_w[i].q.val();
            self.xy_w[i].d.next = self.xy_w[i].q.val();
        }
        if self.tag_in.val().valid & !self.hold_column.val() {
            self.xx_w[0].d.next = self.xx_w[1].q.val();
            self.xx_w[1].d.next = self.xx_w[2].q.val();
            self.xx_w[2].d.next = self.col_xx.out.val();
            self.yy_w[0].d.next = self.yy_w[1].q.val();
            self.yy_w[1].d.next = self.yy_w[2].q.val();
            self.yy_w[2].d.next = self.col_yy.out.val();
            self.xy_w[0].d.next = self.xy_w[1].q.val();
            self.xy_w[1].d.next = self.xy_w[2].q.val();
            self.xy_w[2].d.next = self.col_xy.out.val();
        }
        for i in 0..3 {
            self.gauss_xx.w[i].next = self.xx_w[i].q.val();
            self.gauss_yy.w[i].next = self.yy_w[i].q.val();
            self.gauss_xy.w[i].next = self.xy_w[i].q.val();
        }
        self.a_r.clock.next = self.clock.val();
        self.b_r.clock.next = self.clock.val();
        self.c_r.clock.next = self.clock.val();
        self.a_r.d.next = self.gauss_xx.out.val();
        self.c_r.d.next = self.gauss_yy.out.val();
        self.b_r.d.next = self.gauss_xy.out.val();
        self.a_r.en.next = !self.hold_centre.val();
        self.b_r.en.next = !self.hold_centre.val();
        self.c_r.en.next = !self.hold_centre.val();
        self.a_r.clear.next = self.clear_centre.val();
        self.b_r.clear.next = self.clear_centre.val();
        self.c_r.clear.next = self.clear_centre.val();
        self.a.next = self.a_r.q.val();
        self.b.next = self.b_r.q.val();
        self.c.next = self.c_r.q.val();
        self.tag_out.next = self.tags.taps[1].val();
    }
}
