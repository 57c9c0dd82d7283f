//! Non-Maximal Suppression.
//!
//! - Rule: the centre of a 3x3 window of scores is a corner iff `S > 0`,
//!   `S >=` its four neighbours earlier in raster order (up-left, up,
//!   up-right, left) and `S >` the four later ones (right, down-left, down,
//!   down-right): a plateau gives exactly one corner, its last pixel.
//! - Input: `score` (`S`, 32-bit unsigned) of the centre `(x-2, y-2)` of the
//!   trigger `(x, y)` in `tag_in`.
//! - Input: `score_zero`, `S = 0` (Response's compare register).
//! - Storage: two row buffers of scores ([`LineRam`], 33 bits: the score
//!   and its zero flag, as deep as the build's maximum width: up to 2048
//!   words, as many M10K and DP16KD blocks as 32 bits would take, one more
//!   beyond), addressed by the trigger column; a 3x3 window of registers.
//! - Output: `corner_valid` with `corner_x = x-3`, `corner_y = y-3` (12 bits
//!   each) and `corner_score` (32 bits), registered.
//! - Latency 5: row-buffer read (two clocks: the RAM's read and output
//!   registers), window shift, the compares (each registered on its own),
//!   decision register.
//! - Zero holds (every top): nearly every score is 0 (`S = 0` wherever
//!   `R <= T`), so the registers that would take the zeros they hold keep
//!   them (clock enables, which Quartus promotes to the LAB clock enable):
//!   the score's delay registers when a 0 follows a 0 (`score_zero`,
//!   Response's compare register, says the score is 0; the row buffers keep
//!   that flag as a 33rd bit beside each score), a window row when a 0
//!   enters three zeros (a count per row of the zeros shifted in since its
//!   last other score, up to 3), the compares and the centre when the
//!   window did not change in the clock before, the output score when the
//!   centre did not. Every register keeps exactly the value it would have
//!   taken. An unwritten row-buffer word (X in Verilog) never makes a
//!   register hold: each hold is taken only where its flags are known.
//! - Border rule: decisions at `3 <= x-3 <= W-4`, `3 <= y-3 <= H-4`, that is
//!   for triggers with `x >= 6` and `y >= 6`; their windows hold scores of
//!   the centre domain only, written in this frame.

use super::ram::{self, LineRam};
use super::reg::ClearDff;
use super::response::Score;
use super::tag::{Coord, Tag, TagFields, TagPipe};
use super::{Part, Parts};
use rust_hdl::prelude::*;

/// Clocks from a score to the decision it completes.
pub const LATENCY: usize = 3 + ram::LATENCY;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[
    ("rows", Part::Ram),
    ("tags", Part::Control),
    ("in_xy", Part::Control),
    ("tap0_xy", Part::Control),
    ("tap1_xy", Part::Control),
    ("tap2_xy", Part::Control),
    ("tap3_xy", Part::Control),
];

/// A score as the row buffers keep it, with its zero flag.
#[derive(Clone, Copy, Debug, PartialEq, Default, LogicStruct)]
struct Word {
    score: Score,
    /// `score == 0`.
    zero: bool,
}

/// The zero holds' flags: the score is 0 one and two clocks later (beside
/// `score_d`), per window row the zeros shifted in since its last other
/// score (up to 3: the row is zeros), and the window and the centre changed
/// at the last clock edge.
#[derive(Clone, Copy, Debug, PartialEq, Default, LogicStruct)]
struct Zeros {
    z0: bool,
    z1: bool,
    zc0: Bits<2>,
    zc1: Bits<2>,
    zc2: Bits<2>,
    moved: bool,
    moved2: bool,
}

/// Non-maximal suppression over a 3x3 window of scores.
#[derive(LogicBlock)]
pub struct Nms {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// The score `S` of the input slot's centre.
    pub score: Signal<In, Score>,
    /// `score` is 0 (for the zero holds).
    pub score_zero: Signal<In, bool>,
    /// The tag (valid, x, y) of the input slot.
    pub tag_in: Signal<In, Tag>,
    /// A corner event, registered.
    pub corner_valid: Signal<Out, bool>,
    /// Its column.
    pub corner_x: Signal<Out, Coord>,
    /// Its row.
    pub corner_y: Signal<Out, Coord>,
    /// Its score.
    pub corner_score: Signal<Out, Score>,
    /// The tag of the output slot.
    pub tag_out: Signal<Out, Tag>,
    rows: [LineRam<Word>; 2],
    /// The score one and two clocks later (beside its column's read).
    score_d: [DFF<Score>; 2],
    /// `[row * 3 + col]`, rows `y-2 ..= y`, oldest column first.
    win: [DFF<Score>; 9],
    /// The centre against `0` and its eight neighbours, in window order
    /// (`>=` the earlier, `>` the later ones; `[4]` is `S > 0`).
    cmp: [DFF<bool>; 9],
    decide: ClearDff<bool>,
    centre: DFF<Score>,
    /// The zero holds' flags; `reset` clears them.
    zh: ClearDff<Zeros>,
    /// The window shifts in this clock.
    shift: Signal<Local, bool>,
    /// Window row `r` holds (a 0 enters a row of zeros).
    hold0: Signal<Local, bool>,
    hold1: Signal<Local, bool>,
    hold2: Signal<Local, bool>,
    valid_r: ClearDff<bool>,
    x_r: DFF<Coord>,
    y_r: DFF<Coord>,
    score_r: DFF<Score>,
    tags: TagPipe<LATENCY>,
    /// Fields of the entering slot's tag and of taps 0 to 3.
    in_xy: TagFields,
    tap0_xy: TagFields,
    tap1_xy: TagFields,
    tap2_xy: TagFields,
    tap3_xy: TagFields,
    three: Constant<Coord>,
    six: Constant<Coord>,
    zero: Constant<Score>,
    zc_full: Constant<Bits<2>>,
    zc_zero: Constant<Bits<2>>,
    zc_one: Constant<Bits<2>>,
}

impl Nms {
    /// The stage for rows of up to `max_width` pixels (the depth of its
    /// row buffers).
    pub fn new(max_width: usize) -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            score: Default::default(),
            score_zero: Default::default(),
            tag_in: Default::default(),
            corner_valid: Default::default(),
            corner_x: Default::default(),
            corner_y: Default::default(),
            corner_score: Default::default(),
            tag_out: Default::default(),
            rows: std::array::from_fn(|_| LineRam::new(max_width)),
            score_d: Default::default(),
            win: std::array::from_fn(|_| Default::default()),
            cmp: Default::default(),
            decide: Default::default(),
            centre: Default::default(),
            zh: Default::default(),
            shift: Default::default(),
            hold0: Default::default(),
            hold1: Default::default(),
            hold2: Default::default(),
            valid_r: Default::default(),
            x_r: Default::default(),
            y_r: Default::default(),
            score_r: Default::default(),
            tags: Default::default(),
            in_xy: Default::default(),
            tap0_xy: Default::default(),
            tap1_xy: Default::default(),
            tap2_xy: Default::default(),
            tap3_xy: Default::default(),
            three: Constant::new(3.into()),
            six: Constant::new(6.into()),
            zero: Constant::new(0.into()),
            zc_full: Constant::new(3.into()),
            zc_zero: Constant::new(0.into()),
            zc_one: Constant::new(1.into()),
        }
    }
}

impl Nms {
    /// The zero holds taken in this clock (for tests): for each register
    /// group held, its name and whether it already holds what it would
    /// have taken. (The compares are checked from the window's first shift
    /// on: until then no register follows the window.)
    pub fn zero_holds(&self) -> Vec<(&'static str, bool)> {
        let zh = self.zh.q.val();
        let win: Vec<Score> = self.win.iter().map(|r| r.q.val()).collect();
        let mut held = Vec::new();
        if self.score_zero.val() & zh.z0 {
            held.push(("score_d[0]", self.score_d[0].q.val() == self.score.val()));
        }
        if zh.z0 & zh.z1 {
            held.push((
                "score_d[1]",
                self.score_d[1].q.val() == self.score_d[0].q.val(),
            ));
        }
        if self.shift.val() {
            let entering = [
                self.rows[1].read_data.val().score,
                self.rows[0].read_data.val().score,
                self.score_d[1].q.val(),
            ];
            let holds = [self.hold0.val(), self.hold1.val(), self.hold2.val()];
            for r in 0..3 {
                if holds[r] {
                    let row = &win[r * 3..r * 3 + 3];
                    held.push(("window row", row.iter().all(|v| *v == entering[r])));
                }
            }
        }
        if !zh.moved {
            let c = win[4];
            let want = [
                c >= win[0],
                c >= win[1],
                c >= win[2],
                c >= win[3],
                c > self.zero.val(),
                c > win[5],
                c > win[6],
                c > win[7],
                c > win[8],
            ];
            let same = self.cmp.iter().zip(want).all(|(r, w)| r.q.val() == w);
            held.push(("compares", same && self.centre.q.val() == c));
        }
        if !zh.moved2 {
            held.push(("score_r", self.score_r.q.val() == self.centre.q.val()));
        }
        held
    }
}

impl Logic for Nms {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, valid_r, x_r, y_r, score_r, decide, centre, zh);
        self.zh.clear.next = self.reset.val();
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        self.in_xy.tag.next = self.tag_in.val();
        self.tap0_xy.tag.next = self.tags.taps[0].val();
        self.tap1_xy.tag.next = self.tags.taps[1].val();
        self.tap2_xy.tag.next = self.tags.taps[2].val();
        self.tap3_xy.tag.next = self.tags.taps[3].val();
        // The score one and two clocks later; a 0 after a 0 is held.
        // (Each hold is written as an `if` that keeps the register, so that
        // an unknown flag in Verilog loads it, as without the holds.)
        for i in 0..2 {
            self.score_d[i].clock.next = self.clock.val();
        }
        self.zh.d.next.z0 = self.score_zero.val();
        self.zh.d.next.z1 = self.zh.q.val().z0;
        self.score_d[0].d.next = self.score.val();
        if self.score_zero.val() & self.zh.q.val().z0 {
            self.score_d[0].d.next = self.score_d[0].q.val();
        }
        self.score_d[1].d.next = self.score_d[0].q.val();
        if self.zh.q.val().z0 & self.zh.q.val().z1 {
            self.score_d[1].d.next = self.score_d[1].q.val();
        }
        // Clocks 1 and 2: read the scores of the two rows above; the score
        // goes to buffer 0 in clock 1, buffer 0's word to buffer 1 in clock 2.
        for k in 0..2 {
            self.rows[k].clock.next = self.clock.val();
            self.rows[k].read_address.next = self.in_xy.x.val();
        }
        self.rows[0].write_address.next = self.tap0_xy.x.val();
        self.rows[0].write_enable.next = self.tags.taps[0].val().get_bit(0);
        self.rows[0].write_data.next.score = self.score_d[0].q.val();
        self.rows[0].write_data.next.zero = self.zh.q.val().z0;
        self.rows[1].write_address.next = self.tap1_xy.x.val();
        self.rows[1].write_enable.next = self.tags.taps[1].val().get_bit(0);
        self.rows[1].write_data.next = self.rows[0].read_data.val();
        // Clock 3: shift the column into the window; a row of zeros that a 0
        // enters holds.
        for i in 0..9 {
            self.win[i].clock.next = self.clock.val();
            self.win[i].d.next = self.win[i].q.val();
        }
        self.shift.next = self.tags.taps[1].val().get_bit(0);
        self.hold0.next =
            self.rows[1].read_data.val().zero & (self.zh.q.val().zc0 == self.zc_full.val());
        self.hold1.next =
            self.rows[0].read_data.val().zero & (self.zh.q.val().zc1 == self.zc_full.val());
        self.hold2.next = self.zh.q.val().z1 & (self.zh.q.val().zc2 == self.zc_full.val());
        self.zh.d.next.moved = false;
        if self.shift.val() {
            for r in 0..3 {
                self.win[r * 3].d.next = self.win[r * 3 + 1].q.val();
                self.win[r * 3 + 1].d.next = self.win[r * 3 + 2].q.val();
            }
            self.win[2].d.next = self.rows[1].read_data.val().score;
            self.win[5].d.next = self.rows[0].read_data.val().score;
            self.win[8].d.next = self.score_d[1].q.val();
            // The zeros shifted in since each row's last other score.
            self.zh.d.next.zc0 = self.zc_zero.val();
            self.zh.d.next.zc1 = self.zc_zero.val();
            self.zh.d.next.zc2 = self.zc_zero.val();
            if self.rows[1].read_data.val().zero {
                self.zh.d.next.zc0 = self.zh.q.val().zc0 + self.zc_one.val();
            }
            if self.rows[0].read_data.val().zero {
                self.zh.d.next.zc1 = self.zh.q.val().zc1 + self.zc_one.val();
            }
            if self.zh.q.val().z1 {
                self.zh.d.next.zc2 = self.zh.q.val().zc2 + self.zc_one.val();
            }
            if self.hold0.val() {
                self.win[0].d.next = self.win[0].q.val();
                self.win[1].d.next = self.win[1].q.val();
                self.win[2].d.next = self.win[2].q.val();
                self.zh.d.next.zc0 = self.zh.q.val().zc0;
            }
            if self.hold1.val() {
                self.win[3].d.next = self.win[3].q.val();
                self.win[4].d.next = self.win[4].q.val();
                self.win[5].d.next = self.win[5].q.val();
                self.zh.d.next.zc1 = self.zh.q.val().zc1;
            }
            if self.hold2.val() {
                self.win[6].d.next = self.win[6].q.val();
                self.win[7].d.next = self.win[7].q.val();
                self.win[8].d.next = self.win[8].q.val();
                self.zh.d.next.zc2 = self.zh.q.val().zc2;
            }
            self.zh.d.next.moved = true;
            if self.hold0.val() & self.hold1.val() & self.hold2.val() {
                self.zh.d.next.moved = false;
            }
        }
        self.zh.d.next.moved2 = self.zh.q.val().moved;
        // Clock 4: the compares, each in a register of its own, and the
        // centre, loaded when the window changed at the last edge.
        for i in 0..9 {
            self.cmp[i].clock.next = self.clock.val();
            self.cmp[i].d.next = self.cmp[i].q.val();
        }
        if self.zh.q.val().moved {
            self.cmp[0].d.next = self.win[4].q.val() >= self.win[0].q.val();
            self.cmp[1].d.next = self.win[4].q.val() >= self.win[1].q.val();
            self.cmp[2].d.next = self.win[4].q.val() >= self.win[2].q.val();
            self.cmp[3].d.next = self.win[4].q.val() >= self.win[3].q.val();
            self.cmp[4].d.next = self.win[4].q.val() > self.zero.val();
            self.cmp[5].d.next = self.win[4].q.val() > self.win[5].q.val();
            self.cmp[6].d.next = self.win[4].q.val() > self.win[6].q.val();
            self.cmp[7].d.next = self.win[4].q.val() > self.win[7].q.val();
            self.cmp[8].d.next = self.win[4].q.val() > self.win[8].q.val();
            self.centre.d.next = self.win[4].q.val();
        }
        self.decide.d.next = self.tags.taps[2].val().get_bit(0)
            & (self.tap2_xy.x.val() >= self.six.val())
            & (self.tap2_xy.y.val() >= self.six.val());
        self.decide.clear.next = self.reset.val();
        // Clock 5: the decision.
        self.valid_r.d.next = self.decide.q.val()
            & self.cmp[0].q.val()
            & self.cmp[1].q.val()
            & self.cmp[2].q.val()
            & self.cmp[3].q.val()
            & self.cmp[4].q.val()
            & self.cmp[5].q.val()
            & self.cmp[6].q.val()
            & self.cmp[7].q.val()
            & self.cmp[8].q.val();
        self.valid_r.clear.next = self.reset.val();
        self.x_r.d.next = self.tap3_xy.x.val() - self.three.val();
        self.y_r.d.next = self.tap3_xy.y.val() - self.three.val();
        if self.zh.q.val().moved2 {
            self.score_r.d.next = self.centre.q.val();
        }
        self.corner_valid.next = self.valid_r.q.val();
        self.corner_x.next = self.x_r.q.val();
        self.corner_y.next = self.y_r.q.val();
        self.corner_score.next = self.score_r.q.val();
        self.tag_out.next = self.tags.taps[4].val();
    }
}
