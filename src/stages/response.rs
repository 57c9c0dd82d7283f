//! Corner Response and threshold.
//!
//! - Formula: `R = (a*c - b*b) - (((a+c)*(a+c)) >> 4)` (`k = 1/16`), then
//!   `S = R` where `R > T`, else 0; `S = 0` outside the centre domain.
//! - Input: `a`, `c` 16-bit unsigned, `b` 17-bit two's complement, the
//!   threshold `T` 32-bit unsigned (a run-time input, taken for each frame
//!   with the frame's first slot at the compare, see
//!   [`super::reg::FrameLatch`], so the previous frame's last slots keep
//!   their own `T`).
//! - Widths: `a*c`, `b*b` 32 bits unsigned, `a+c` 17 bits unsigned,
//!   `(a+c)^2 >> 4` 30 bits unsigned, `R` 34 bits two's complement (see
//!   [`crate::params`]). A positive `R` is below 2^32.
//! - Output: `score` = `S`, 32-bit unsigned.
//! - Latency 2: the three products (DSPs), then `R`, compare and mask.
//! - `hold` (the gated architecture; low on every other top): the input
//!   slot's centre is NC, so the product registers keep their value (a
//!   clock enable) and, a clock later, its score is 0, as `R` of
//!   `a = b = c = 0` would give.
//!   `R` and its compare live in [`Threshold`], a block that simulates with
//!   native integers (rust-hdl's `Bits` wider than 32 go through BigUint).
//! - Border rule: the trigger `(x, y)` of the slot belongs to the centre
//!   `(x-2, y-2)`, which is in the centre domain iff `x >= 4` and `y >= 4`
//!   (the upper bounds hold for every pixel of the frame).

use super::arith::Mul;
use super::reg::FrameLatch;
use super::smoothing::{Ac, B};
use super::tag::{Coord, Tag, TagFields, TagPipe};
use super::{Part, Parts};
use crate::params::{
    AC_BITS, B_BITS, K_SHIFT, KTERM_BITS, PROD_BITS, R_BITS, SCORE_BITS, TRACE_BITS,
};
use rust_hdl::prelude::*;

/// A score `S` or threshold `T`, unsigned.
pub type Score = Bits<SCORE_BITS>;

/// Clocks from smoothed values to score.
pub const LATENCY: usize = 2;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[
    ("mul_ac", Part::Multiplier),
    ("mul_bb", Part::Multiplier),
    ("mul_kk", Part::Multiplier),
    ("tags", Part::Control),
    ("tap0_xy", Part::Control),
    ("frame_t", Part::Control),
];

/// `score = R` where `R = ac - bb - kk > T`, else 0; combinational. Since
/// `T >= 0`, `R > T` iff `ac > bb + kk + T` in 34 bits without overflow,
/// and then `0 < R < 2^32`: no 34-bit signal is needed.
#[derive(LogicBlock, Default)]
pub struct Threshold {
    /// `a*c`, unsigned.
    pub ac: Signal<In, Bits<PROD_BITS>>,
    /// `b*b`, unsigned.
    pub bb: Signal<In, Bits<PROD_BITS>>,
    /// `(a+c)^2 >> 4`, unsigned.
    pub kk: Signal<In, Bits<KTERM_BITS>>,
    /// The threshold `T`.
    pub threshold: Signal<In, Score>,
    /// `S`: `R` where `R > T`, else 0.
    pub score: Signal<Out, Score>,
}

impl Logic for Threshold {
    fn update(&mut self) {
        let r = self.ac.val().to_u64() as i64
            - self.bb.val().to_u64() as i64
            - self.kk.val().to_u64() as i64;
        let t = self.threshold.val().to_u64() as i64;
        self.score.next = (if r > t { r as u64 } else { 0 }).into();
    }
    fn connect(&mut self) {
        self.score.connect();
    }
    fn hdl(&self) -> Verilog {
        // No named intermediate: the block's signals are its ports alone,
        // in Verilog as in native simulation.
        Verilog::Custom(format!(
            "always @(*) score = ({{2'b00, ac}} > {{2'b00, bb}} + {{{pad}'d0, kk}} + {{2'b00, threshold}}) \
             ? (ac - bb - {{2'b00, kk}}) : {SCORE_BITS}'d0;",
            pad = R_BITS - KTERM_BITS
        ))
    }
}

/// Corner Response and threshold.
#[derive(LogicBlock)]
pub struct Response {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// Smoothed `a`.
    pub a: Signal<In, Ac>,
    /// Smoothed `b`.
    pub b: Signal<In, B>,
    /// Smoothed `c`.
    pub c: Signal<In, Ac>,
    /// The threshold `T`.
    pub threshold: Signal<In, Score>,
    /// The tag (valid, x, y) of the input slot.
    pub tag_in: Signal<In, Tag>,
    /// The input slot's centre is NC: keep the products, score 0.
    pub hold: Signal<In, bool>,
    /// `S` of the centre `(x-2, y-2)` of the trigger in `tag_out`.
    pub score: Signal<Out, Score>,
    /// The tag of the output slot.
    pub tag_out: Signal<Out, Tag>,
    // Unsigned factors enter the signed multipliers zero-extended by a bit.
    mul_ac: Mul<{ AC_BITS + 1 }, { AC_BITS + 1 }, PROD_BITS, 0>,
    mul_bb: Mul<B_BITS, B_BITS, PROD_BITS, 0>,
    mul_kk: Mul<{ TRACE_BITS + 1 }, { TRACE_BITS + 1 }, KTERM_BITS, K_SHIFT>,
    trace: Signal<Local, Bits<TRACE_BITS>>,
    ac_r: DFF<Bits<PROD_BITS>>,
    bb_r: DFF<Bits<PROD_BITS>>,
    kk_r: DFF<Bits<KTERM_BITS>>,
    threshold_r: Threshold,
    /// `T` of the frame of the slot being compared.
    frame_t: FrameLatch<SCORE_BITS>,
    score_r: DFF<Score>,
    hold_r: DFF<bool>,
    tags: TagPipe<LATENCY>,
    tap0_xy: TagFields,
    four: Constant<Coord>,
    zero: Constant<Score>,
}

impl Default for Response {
    fn default() -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            a: Default::default(),
            b: Default::default(),
            c: Default::default(),
            threshold: Default::default(),
            tag_in: Default::default(),
            score: Default::default(),
            tag_out: Default::default(),
            mul_ac: Default::default(),
            mul_bb: Default::default(),
            mul_kk: Default::default(),
            trace: Default::default(),
            ac_r: Default::default(),
            bb_r: Default::default(),
            kk_r: Default::default(),
            threshold_r: Default::default(),
            frame_t: Default::default(),
            score_r: Default::default(),
            hold: Default::default(),
            hold_r: Default::default(),
            tags: Default::default(),
            tap0_xy: Default::default(),
            four: Constant::new(4.into()),
            zero: Constant::new(0.into()),
        }
    }
}

impl Logic for Response {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, ac_r, bb_r, kk_r, score_r, hold_r);
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        self.tap0_xy.tag.next = self.tags.taps[0].val();
        // Clock 1: a*c, b*b and (a+c)^2 >> 4.
        self.mul_ac.a.next = bit_cast::<17, 16>(self.a.val());
        self.mul_ac.b.next = bit_cast::<17, 16>(self.c.val());
        self.mul_bb.a.next = self.b.val();
        self.mul_bb.b.next = self.b.val();
        self.trace.next = bit_cast::<17, 16>(self.a.val()) + bit_cast::<17, 16>(self.c.val());
        self.mul_kk.a.next = bit_cast::<18, 17>(self.trace.val());
        self.mul_kk.b.next = bit_cast::<18, 17>(self.trace.val());
        if !self.hold.val() {
            self.ac_r.d.next = self.mul_ac.p.val();
            self.bb_r.d.next = self.mul_bb.p.val();
            self.kk_r.d.next = self.mul_kk.p.val();
        }
        self.hold_r.d.next = self.hold.val();
        // Clock 2: R, threshold, centre mask.
        self.threshold_r.ac.next = self.ac_r.q.val();
        self.threshold_r.bb.next = self.bb_r.q.val();
        self.threshold_r.kk.next = self.kk_r.q.val();
        self.frame_t.clock.next = self.clock.val();
        self.frame_t.reset.next = self.reset.val();
        self.frame_t.tag.next = self.tags.taps[0].val();
        self.frame_t.d.next = self.threshold.val();
        self.threshold_r.threshold.next = self.frame_t.q.val();
        self.score_r.d.next = self.zero.val();
        if (self.tap0_xy.x.val() >= self.four.val())
            & (self.tap0_xy.y.val() >= self.four.val())
            & !self.hold_r.q.val()
        {
            self.score_r.d.next = self.threshold_r.score.val();
        }
        self.score.next = self.score_r.q.val();
        self.tag_out.next = self.tags.taps[1].val();
    }
}

// hdl_gen needs literal widths in `bit_cast` and `get_bits`; they are these.
const _: () = assert!(
    AC_BITS == 16 && B_BITS == 17 && TRACE_BITS == 17 && PROD_BITS == 32 && KTERM_BITS == 30
);
const _: () = assert!(R_BITS == 34 && SCORE_BITS == 32);
