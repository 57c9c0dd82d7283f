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
//! - Border rule: defined at the centres `2 <= x <= W-3`, `2 <= y <= H-3`,
//!   whose windows hold gradients of the gradient domain only; elsewhere the
//!   outputs are masked downstream.

use super::arith::SignExtend;
use super::product::{Cross, Square};
use super::tag::{Tag, TagPipe};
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

#[derive(LogicBlock, Default)]
pub struct Smoothing {
    pub clock: Signal<In, Clock>,
    pub reset: Signal<In, bool>,
    pub xx: [Signal<In, Square>; 3],
    pub yy: [Signal<In, Square>; 3],
    pub xy: [Signal<In, Cross>; 3],
    pub tag_in: Signal<In, Tag>,
    pub a: Signal<Out, Ac>,
    pub b: Signal<Out, B>,
    pub c: Signal<Out, Ac>,
    pub tag_out: Signal<Out, Tag>,
    /// The three 3x3 windows, `[row * 3 + col]`, oldest column first.
    xx_w: [DFF<Square>; 9],
    yy_w: [DFF<Square>; 9],
    xy_w: [DFF<Cross>; 9],
    xx_z: [Signal<Local, Bits<SUM_SQ_BITS>>; 9],
    yy_z: [Signal<Local, Bits<SUM_SQ_BITS>>; 9],
    xy_ext: [SignExtend<CROSS_BITS, SUM_CROSS_BITS>; 9],
    xy_z: [Signal<Local, Bits<SUM_CROSS_BITS>>; 9],
    sum_xx: Signal<Local, Bits<SUM_SQ_BITS>>,
    sum_yy: Signal<Local, Bits<SUM_SQ_BITS>>,
    sum_xy: Signal<Local, Bits<SUM_CROSS_BITS>>,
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
        if self.tag_in.val().get_bit(0) {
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
            self.xy_ext[i].x.next = self.xy_w[i].q.val();
            self.xy_z[i].next = self.xy_ext[i].y.val();
        }
        // Widen to the sum widths (`bit_cast` zero-extends; it cannot take a
        // loop index in hdl_gen, hence written out), then weight by shifts.
        self.xx_z[0].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[0].q.val());
        self.xx_z[1].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[1].q.val());
        self.xx_z[2].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[2].q.val());
        self.xx_z[3].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[3].q.val());
        self.xx_z[4].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[4].q.val());
        self.xx_z[5].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[5].q.val());
        self.xx_z[6].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[6].q.val());
        self.xx_z[7].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[7].q.val());
        self.xx_z[8].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.xx_w[8].q.val());
        self.yy_z[0].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[0].q.val());
        self.yy_z[1].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[1].q.val());
        self.yy_z[2].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[2].q.val());
        self.yy_z[3].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[3].q.val());
        self.yy_z[4].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[4].q.val());
        self.yy_z[5].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[5].q.val());
        self.yy_z[6].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[6].q.val());
        self.yy_z[7].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[7].q.val());
        self.yy_z[8].next = bit_cast::<SUM_SQ_BITS, SQ_BITS>(self.yy_w[8].q.val());
        self.sum_xx.next = self.xx_z[0].val()
            + (self.xx_z[1].val() << 1)
            + self.xx_z[2].val()
            + (self.xx_z[3].val() << 1)
            + (self.xx_z[4].val() << 2)
            + (self.xx_z[5].val() << 1)
            + self.xx_z[6].val()
            + (self.xx_z[7].val() << 1)
            + self.xx_z[8].val();
        self.sum_yy.next = self.yy_z[0].val()
            + (self.yy_z[1].val() << 1)
            + self.yy_z[2].val()
            + (self.yy_z[3].val() << 1)
            + (self.yy_z[4].val() << 2)
            + (self.yy_z[5].val() << 1)
            + self.yy_z[6].val()
            + (self.yy_z[7].val() << 1)
            + self.yy_z[8].val();
        self.sum_xy.next = self.xy_z[0].val()
            + (self.xy_z[1].val() << 1)
            + self.xy_z[2].val()
            + (self.xy_z[3].val() << 1)
            + (self.xy_z[4].val() << 2)
            + (self.xy_z[5].val() << 1)
            + self.xy_z[6].val()
            + (self.xy_z[7].val() << 1)
            + self.xy_z[8].val();
        self.a_r.d.next = self.sum_xx.val().get_bits::<AC_BITS>(4);
        self.c_r.d.next = self.sum_yy.val().get_bits::<AC_BITS>(4);
        self.b_r.d.next = self.sum_xy.val().get_bits::<B_BITS>(4);
        self.a.next = self.a_r.q.val();
        self.b.next = self.b_r.q.val();
        self.c.next = self.c_r.q.val();
        self.tag_out.next = self.tags.taps[1].val();
    }
}

// hdl_gen needs literal bit offsets: the `4` above is `GAUSS_SHIFT`.
const _: () = assert!(GAUSS_SHIFT == 4);
