//! Non-Maximal Suppression.
//!
//! - Rule: the centre of a 3x3 window of scores is a corner iff `S > 0`,
//!   `S >=` its four neighbours earlier in raster order (up-left, up,
//!   up-right, left) and `S >` the four later ones (right, down-left, down,
//!   down-right): a plateau gives exactly one corner, its last pixel.
//! - Input: `score` (`S`, 32-bit unsigned) of the centre `(x-2, y-2)` of the
//!   trigger `(x, y)` in `tag_in`.
//! - Input: `score_zero`, `S = 0` (Response's compare register).
//! - Input: `tag_in`, the slot's tag, in raster order with its row- and
//!   frame-end bits, and `start`, it is its frame's first slot, as
//!   [`TagCount`] gives and takes them.
//! - Storage: two row buffers of scores ([`LineRam`], 33 bits: the score
//!   and its zero flag, as deep as the build's maximum width: up to 2048
//!   words, as many M10K and DP16KD blocks as 32 bits would take, one more
//!   beyond), addressed by the trigger column; a 3x3 window of registers.
//! - Output: `corner_valid` with `corner_x = x-3`, `corner_y = y-3` (12 bits
//!   each) and `corner_score` (32 bits), registered (the coordinates load
//!   only with a corner and hold otherwise); `frame_end`, the output slot
//!   is its frame's last.
//! - Tags: the slots in flight carry their flags, their column (the row
//!   buffers' write addresses, the corner's column) and whether they
//!   trigger a decision, not their 27-bit tags; the decision's row is
//!   counted again from the flags ([`TagCount`], as the position counter
//!   counted it), so that no row number passes through the registers.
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
use super::tag::{Coord, Tag, TagCount, TagFields, TagPipe};
use super::{Part, Parts};
use rust_hdl::prelude::*;

/// Clocks from a score to the decision it completes.
pub const LATENCY: usize = 3 + ram::LATENCY;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[
    ("rows", Part::Ram),
    ("tags", Part::Control),
    ("start_r", Part::Control),
    ("starts", Part::Control),
    ("in_xy", Part::Control),
    ("out_pos", Part::Control),
    ("out_xy", Part::Control),
];

/// A score as the row buffers keep it, with its zero flag.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Word {
    score: Score,
    /// `score == 0`.
    zero: bool,
}
crate::stages::fields_eq!(Word: score, zero);

/// What the registers in flight keep of a slot: its flags (those
/// [`TagCount`] reads but `start`, which has registers of its own), its
/// column (the row buffers' write address, and the corner's), and whether
/// it triggers a decision (`x >= 6` and `y >= 6`, see the border rule).
/// Synthesis drops the bits that no later clock reads from the later
/// registers.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Slot {
    valid: bool,
    eol: bool,
    eof: bool,
    decides: bool,
    x: Coord,
}
crate::stages::fields_eq!(Slot: valid, eol, eof, decides, x);

/// The zero holds' flags: the score is 0 one and two clocks later (beside
/// `score_d`), per window row the zeros shifted in since its last other
/// score (up to 3: the row is zeros), and the window and the centre changed
/// at the last clock edge.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Zeros {
    z0: bool,
    z1: bool,
    zc0: Bits<2>,
    zc1: Bits<2>,
    zc2: Bits<2>,
    moved: bool,
    moved2: bool,
}
crate::stages::fields_eq!(Zeros: z0, z1, zc0, zc1, zc2, moved, moved2);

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
    /// The input slot is its frame's first.
    pub start: Signal<In, bool>,
    /// A corner event, registered.
    pub corner_valid: Signal<Out, bool>,
    /// Its column.
    pub corner_x: Signal<Out, Coord>,
    /// Its row.
    pub corner_y: Signal<Out, Coord>,
    /// Its score.
    pub corner_score: Signal<Out, Score>,
    /// The output slot is its frame's last.
    pub frame_end: Signal<Out, bool>,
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
    /// The slots in flight.
    tags: TagPipe<LATENCY, Slot>,
    /// `start` a clock later (a register beside the input, so that no
    /// logic is on its way from Corner Response), and its slot's `start`
    /// flag in the clocks after (beside `tags`' taps 1 to 3).
    start_r: DFF<bool>,
    starts: TagPipe<3, bool>,
    /// The fields of the entering slot's tag.
    in_xy: TagFields,
    /// The row of the slot deciding in this clock, counted again (its
    /// column is not read: synthesis drops the count).
    out_pos: TagCount,
    out_xy: TagFields,
    /// The decision finds a corner.
    corner: Signal<Local, bool>,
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
            start: Default::default(),
            corner_valid: Default::default(),
            corner_x: Default::default(),
            corner_y: Default::default(),
            corner_score: Default::default(),
            frame_end: Default::default(),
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
            start_r: Default::default(),
            starts: Default::default(),
            in_xy: Default::default(),
            out_pos: TagCount::new(0),
            out_xy: Default::default(),
            corner: Default::default(),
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
        self.in_xy.tag.next = self.tag_in.val();
        self.tags.tag_in.next.valid = self.tag_in.val().get_bit(0);
        self.tags.tag_in.next.eol = self.in_xy.eol.val();
        self.tags.tag_in.next.eof = self.in_xy.eof.val();
        self.start_r.clock.next = self.clock.val();
        self.start_r.d.next = self.start.val();
        self.starts.clock.next = self.clock.val();
        self.starts.reset.next = self.reset.val();
        self.starts.tag_in.next = self.start_r.q.val() & self.tags.taps[0].val().valid;
        self.tags.tag_in.next.decides = self.tag_in.val().get_bit(0)
            & (self.in_xy.x.val() >= self.six.val())
            & (self.in_xy.y.val() >= self.six.val());
        self.tags.tag_in.next.x = self.in_xy.x.val();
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
        self.rows[0].write_address.next = self.tags.taps[0].val().x;
        self.rows[0].write_enable.next = self.tags.taps[0].val().valid;
        self.rows[0].write_data.next.score = self.score_d[0].q.val();
        self.rows[0].write_data.next.zero = self.zh.q.val().z0;
        self.rows[1].write_address.next = self.tags.taps[1].val().x;
        self.rows[1].write_enable.next = self.tags.taps[1].val().valid;
        self.rows[1].write_data.next = self.rows[0].read_data.val();
        // Clock 3: shift the column into the window; a row of zeros that a 0
        // enters holds.
        for i in 0..9 {
            self.win[i].clock.next = self.clock.val();
            self.win[i].d.next = self.win[i].q.val();
        }
        self.shift.next = self.tags.taps[1].val().valid;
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
        self.decide.d.next = self.tags.taps[2].val().decides;
        self.decide.clear.next = self.reset.val();
        // Clock 5: the decision, and its slot's position counted again.
        self.out_pos.clock.next = self.clock.val();
        self.out_pos.reset.next = self.reset.val();
        self.out_pos.flags.next.valid = self.tags.taps[3].val().valid;
        self.out_pos.flags.next.eol = self.tags.taps[3].val().eol;
        self.out_pos.flags.next.eof = self.tags.taps[3].val().eof;
        self.out_pos.flags.next.start = self.starts.taps[2].val();
        self.out_pos.flags.next.domain = false;
        self.out_xy.tag.next = self.out_pos.tag.val();
        self.corner.next = self.decide.q.val()
            & self.cmp[0].q.val()
            & self.cmp[1].q.val()
            & self.cmp[2].q.val()
            & self.cmp[3].q.val()
            & self.cmp[4].q.val()
            & self.cmp[5].q.val()
            & self.cmp[6].q.val()
            & self.cmp[7].q.val()
            & self.cmp[8].q.val();
        self.valid_r.d.next = self.corner.val();
        self.valid_r.clear.next = self.reset.val();
        if self.corner.val() {
            self.x_r.d.next = self.tags.taps[3].val().x - self.three.val();
            self.y_r.d.next = self.out_xy.y.val() - self.three.val();
        }
        if self.zh.q.val().moved2 {
            self.score_r.d.next = self.centre.q.val();
        }
        self.corner_valid.next = self.valid_r.q.val();
        self.corner_x.next = self.x_r.q.val();
        self.corner_y.next = self.y_r.q.val();
        self.corner_score.next = self.score_r.q.val();
        self.frame_end.next = self.tags.taps[4].val().valid & self.tags.taps[4].val().eof;
    }
}
