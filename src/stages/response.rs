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
//! - Output: `score` = `S`, 32-bit unsigned, and `score_zero` (`S = 0`).
//! - Latency 4: the factors (the DSP blocks' input registers, with `a+c`),
//!   the three products, `R` (as its sign and low 32 bits, [`Residual`]),
//!   then the compare with `T` (a one-bit register, `pass_r`) beside `R`'s
//!   low bits (`score_r`, loaded only where `R >= 0` in the domain): one
//!   carry chain per clock. The score is `score_r` masked by `pass_r`, one
//!   gate from two registers, so that no compare drives the 32 bits' clear
//!   or enable (the next stage registers the score).
//! - `hold` (the gated architecture, and the other proposed tops' zero
//!   holds; low on the conventional top): the input slot's centre is NC or
//!   its inputs are zeros, so the factor, product and `R` registers keep
//!   their value (clock enables, a clock apart) and its score is 0, as `R`
//!   of `a = b = c = 0` would give.
//! - Border rule: the trigger `(x, y)` of the slot belongs to the centre
//!   `(x-2, y-2)`, which is in the centre domain iff `x >= 4` and `y >= 4`
//!   (the upper bounds hold for every pixel of the frame): the slot's
//!   `domain` flag ([`Flags`]).

use super::arith::MulReg;
use super::reg::FrameLatch;
use super::smoothing::{Ac, B};
use super::tag::{FlagPipe, Flags};
use super::{Part, Parts};
use crate::params::{
    AC_BITS, B_BITS, K_SHIFT, KTERM_BITS, PROD_BITS, R_BITS, SCORE_BITS, TRACE_BITS,
};
use rust_hdl::prelude::*;

/// A score `S` or threshold `T`, unsigned.
pub type Score = Bits<SCORE_BITS>;

/// Clocks from smoothed values to score.
pub const LATENCY: usize = 4;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[
    ("mul_ac", Part::Multiplier),
    ("mul_bb", Part::Multiplier),
    ("mul_kk", Part::Multiplier),
    ("tags", Part::Control),
    ("domain_r", Part::Control),
    ("frame_t", Part::Control),
];

/// `R = ac - bb - kk` in 34 bits, combinational, as its sign and its low
/// 32 bits: `S` is 0 where `R < 0`, and a positive `R` is below 2^32
/// (see [`crate::params`]), so no 34-bit register is needed. Native
/// simulation in `i64` (rust-hdl's `Bits` wider than 32 go through BigUint).
#[derive(LogicBlock, Default)]
pub struct Residual {
    /// `a*c`, unsigned.
    pub ac: Signal<In, Bits<PROD_BITS>>,
    /// `b*b`, unsigned.
    pub bb: Signal<In, Bits<PROD_BITS>>,
    /// `(a+c)^2 >> 4`, unsigned.
    pub kk: Signal<In, Bits<KTERM_BITS>>,
    /// `R < 0`.
    pub neg: Signal<Out, bool>,
    /// The low 32 bits of `R`.
    pub low: Signal<Out, Score>,
}

impl Logic for Residual {
    fn update(&mut self) {
        let r = self.ac.val().to_u64() as i64
            - self.bb.val().to_u64() as i64
            - self.kk.val().to_u64() as i64;
        self.neg.next = r < 0;
        self.low.next = (r as u64 & ((1 << SCORE_BITS) - 1)).into();
    }
    fn connect(&mut self) {
        self.neg.connect();
        self.low.connect();
    }
    fn hdl(&self) -> Verilog {
        // No named intermediate: the block's signals are its ports alone,
        // in Verilog as in native simulation.
        // The same 34-bit difference twice: synthesis merges the two.
        let r = format!(
            "({{2'b00, ac}} - {{2'b00, bb}} - {{{pad}'d0, kk}})",
            pad = R_BITS - KTERM_BITS
        );
        Verilog::Custom(format!(
            "always @(*) neg = {r} >> {sign};\nalways @(*) low = {r};",
            sign = R_BITS - 1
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
    /// The flags of the input slot.
    pub tag_in: Signal<In, Flags>,
    /// The input slot's centre is NC: keep the products, score 0.
    pub hold: Signal<In, bool>,
    /// `S` of the centre `(x-2, y-2)` of the trigger in `tag_out`.
    pub score: Signal<Out, Score>,
    /// `score` is 0 (the compare register low), for the zero holds of
    /// Non-Maximal Suppression.
    pub score_zero: Signal<Out, bool>,
    /// The flags of the output slot.
    pub tag_out: Signal<Out, Flags>,
    // Unsigned factors enter the signed multipliers zero-extended by a bit.
    mul_ac: MulReg<{ AC_BITS + 1 }, { AC_BITS + 1 }, PROD_BITS, 0>,
    mul_bb: MulReg<B_BITS, B_BITS, PROD_BITS, 0>,
    mul_kk: MulReg<{ TRACE_BITS + 1 }, { TRACE_BITS + 1 }, KTERM_BITS, K_SHIFT>,
    trace: Signal<Local, Bits<TRACE_BITS>>,
    ac_r: DFF<Bits<PROD_BITS>>,
    bb_r: DFF<Bits<PROD_BITS>>,
    kk_r: DFF<Bits<KTERM_BITS>>,
    residual: Residual,
    /// The slot's centre is in the domain and not held (the mask, from
    /// the tag), and `R < 0` (from the data).
    domain_r: DFF<bool>,
    neg_r: DFF<bool>,
    low_r: DFF<Score>,
    /// `T` of the frame of the slot being compared.
    frame_t: FrameLatch<SCORE_BITS>,
    /// `R`'s low bits, and whether the slot scores (`R > T` in the domain).
    score_r: DFF<Score>,
    pass_r: DFF<bool>,
    /// `hold` one and two clocks later.
    hold_r: [DFF<bool>; 2],
    en: Signal<Local, bool>,
    tags: FlagPipe<LATENCY>,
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
            score_zero: Default::default(),
            tag_out: Default::default(),
            mul_ac: Default::default(),
            mul_bb: Default::default(),
            mul_kk: Default::default(),
            trace: Default::default(),
            ac_r: Default::default(),
            bb_r: Default::default(),
            kk_r: Default::default(),
            residual: Default::default(),
            domain_r: Default::default(),
            neg_r: Default::default(),
            low_r: Default::default(),
            frame_t: Default::default(),
            score_r: Default::default(),
            pass_r: Default::default(),
            hold: Default::default(),
            hold_r: Default::default(),
            en: Default::default(),
            tags: Default::default(),
            zero: Constant::new(0.into()),
        }
    }
}

impl Logic for Response {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, ac_r, bb_r, kk_r, domain_r, neg_r, low_r, score_r, pass_r
        );
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        // Clock 1: the factors of a*c, b*b and (a+c)^2 >> 4, and a+c.
        self.en.next = !self.hold.val();
        self.mul_ac.clock.next = self.clock.val();
        self.mul_bb.clock.next = self.clock.val();
        self.mul_kk.clock.next = self.clock.val();
        self.mul_ac.en.next = self.en.val();
        self.mul_bb.en.next = self.en.val();
        self.mul_kk.en.next = self.en.val();
        self.mul_ac.a.next = bit_cast::<17, 16>(self.a.val());
        self.mul_ac.b.next = bit_cast::<17, 16>(self.c.val());
        self.mul_bb.a.next = self.b.val();
        self.mul_bb.b.next = self.b.val();
        self.trace.next = bit_cast::<17, 16>(self.a.val()) + bit_cast::<17, 16>(self.c.val());
        self.mul_kk.a.next = bit_cast::<18, 17>(self.trace.val());
        self.mul_kk.b.next = bit_cast::<18, 17>(self.trace.val());
        for i in 0..2 {
            self.hold_r[i].clock.next = self.clock.val();
        }
        self.hold_r[0].d.next = self.hold.val();
        self.hold_r[1].d.next = self.hold_r[0].q.val();
        // Clock 2: the products.
        if !self.hold_r[0].q.val() {
            self.ac_r.d.next = self.mul_ac.p.val();
            self.bb_r.d.next = self.mul_bb.p.val();
            self.kk_r.d.next = self.mul_kk.p.val();
        }
        // Clock 3: R, and whether the slot may score (the centre mask).
        self.residual.ac.next = self.ac_r.q.val();
        self.residual.bb.next = self.bb_r.q.val();
        self.residual.kk.next = self.kk_r.q.val();
        self.domain_r.d.next = self.tags.taps[1].val().domain & !self.hold_r[1].q.val();
        if !self.hold_r[1].q.val() {
            self.neg_r.d.next = self.residual.neg.val();
            self.low_r.d.next = self.residual.low.val();
        }
        // Clock 4: threshold (`R > T` iff `R >= 0` and its low bits `> T`).
        self.frame_t.clock.next = self.clock.val();
        self.frame_t.reset.next = self.reset.val();
        // (Taken a clock early, so that the compare reads a register.)
        self.frame_t.tag.next = self.tags.taps[1].val();
        self.frame_t.d.next = self.threshold.val();
        // `R`'s low bits load only where `R >= 0` in the domain (a clock
        // enable of two registers): elsewhere the slot cannot score.
        if self.domain_r.q.val() & !self.neg_r.q.val() {
            self.score_r.d.next = self.low_r.q.val();
        }
        self.pass_r.d.next = self.domain_r.q.val()
            & !self.neg_r.q.val()
            & (self.low_r.q.val() > self.frame_t.q_r.val());
        // The mask, from the two registers.
        self.score.next = self.zero.val();
        self.score_zero.next = !self.pass_r.q.val();
        if self.pass_r.q.val() {
            self.score.next = self.score_r.q.val();
        }
        self.tag_out.next = self.tags.taps[3].val();
    }
}

// hdl_gen needs literal widths in `bit_cast` and `get_bits`; they are these.
const _: () = assert!(
    AC_BITS == 16 && B_BITS == 17 && TRACE_BITS == 17 && PROD_BITS == 32 && KTERM_BITS == 30
);
const _: () = assert!(R_BITS == 34 && SCORE_BITS == 32);
