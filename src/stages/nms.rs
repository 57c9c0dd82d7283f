//! Non-Maximal Suppression.
//!
//! - Rule: the centre of a 3x3 window of scores is a corner iff `S > 0`,
//!   `S >=` its four neighbours earlier in raster order (up-left, up,
//!   up-right, left) and `S >` the four later ones (right, down-left, down,
//!   down-right): a plateau gives exactly one corner, its last pixel.
//! - Input: `score` (`S`, 32-bit unsigned) of the centre `(x-2, y-2)` of the
//!   trigger `(x, y)` in `tag_in`.
//! - Storage: two row buffers of scores ([`LineRam`], 32 bits, as deep as
//!   the build's maximum width), addressed by the trigger column; a 3x3
//!   window of registers.
//! - Output: `corner_valid` with `corner_x = x-3`, `corner_y = y-3` (12 bits
//!   each) and `corner_score` (32 bits), registered.
//! - Latency 5: row-buffer read (two clocks: the RAM's read and output
//!   registers), window shift, the compares (each registered on its own),
//!   decision register.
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

/// Non-maximal suppression over a 3x3 window of scores.
#[derive(LogicBlock)]
pub struct Nms {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// The score `S` of the input slot's centre.
    pub score: Signal<In, Score>,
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
    rows: [LineRam<Score>; 2],
    /// The score one and two clocks later (beside its column's read).
    score_d: [DFF<Score>; 2],
    /// `[row * 3 + col]`, rows `y-2 ..= y`, oldest column first.
    win: [DFF<Score>; 9],
    /// The centre against `0` and its eight neighbours, in window order
    /// (`>=` the earlier, `>` the later ones; `[4]` is `S > 0`).
    cmp: [DFF<bool>; 9],
    decide: ClearDff<bool>,
    centre: DFF<Score>,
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
}

impl Nms {
    /// The stage for rows of up to `max_width` pixels (the depth of its
    /// row buffers).
    pub fn new(max_width: usize) -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            score: Default::default(),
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
        }
    }
}

impl Logic for Nms {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, valid_r, x_r, y_r, score_r, decide, centre);
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        self.in_xy.tag.next = self.tag_in.val();
        self.tap0_xy.tag.next = self.tags.taps[0].val();
        self.tap1_xy.tag.next = self.tags.taps[1].val();
        self.tap2_xy.tag.next = self.tags.taps[2].val();
        self.tap3_xy.tag.next = self.tags.taps[3].val();
        for i in 0..2 {
            self.score_d[i].clock.next = self.clock.val();
        }
        self.score_d[0].d.next = self.score.val();
        self.score_d[1].d.next = self.score_d[0].q.val();
        // Clocks 1 and 2: read the scores of the two rows above; the score
        // goes to buffer 0 in clock 1, buffer 0's word to buffer 1 in clock 2.
        for k in 0..2 {
            self.rows[k].clock.next = self.clock.val();
            self.rows[k].read_address.next = self.in_xy.x.val();
        }
        self.rows[0].write_address.next = self.tap0_xy.x.val();
        self.rows[0].write_enable.next = self.tags.taps[0].val().get_bit(0);
        self.rows[0].write_data.next = self.score_d[0].q.val();
        self.rows[1].write_address.next = self.tap1_xy.x.val();
        self.rows[1].write_enable.next = self.tags.taps[1].val().get_bit(0);
        self.rows[1].write_data.next = self.rows[0].read_data.val();
        // Clock 3: shift the column into the window.
        for i in 0..9 {
            self.win[i].clock.next = self.clock.val();
            self.win[i].d.next = self.win[i].q.val();
        }
        if self.tags.taps[1].val().get_bit(0) {
            for r in 0..3 {
                self.win[r * 3].d.next = self.win[r * 3 + 1].q.val();
                self.win[r * 3 + 1].d.next = self.win[r * 3 + 2].q.val();
            }
            self.win[2].d.next = self.rows[1].read_data.val();
            self.win[5].d.next = self.rows[0].read_data.val();
            self.win[8].d.next = self.score_d[1].q.val();
        }
        // Clock 4: the compares, each in a register of its own.
        for i in 0..9 {
            self.cmp[i].clock.next = self.clock.val();
        }
        self.cmp[0].d.next = self.win[4].q.val() >= self.win[0].q.val();
        self.cmp[1].d.next = self.win[4].q.val() >= self.win[1].q.val();
        self.cmp[2].d.next = self.win[4].q.val() >= self.win[2].q.val();
        self.cmp[3].d.next = self.win[4].q.val() >= self.win[3].q.val();
        self.cmp[4].d.next = self.win[4].q.val() > self.zero.val();
        self.cmp[5].d.next = self.win[4].q.val() > self.win[5].q.val();
        self.cmp[6].d.next = self.win[4].q.val() > self.win[6].q.val();
        self.cmp[7].d.next = self.win[4].q.val() > self.win[7].q.val();
        self.cmp[8].d.next = self.win[4].q.val() > self.win[8].q.val();
        self.decide.d.next = self.tags.taps[2].val().get_bit(0)
            & (self.tap2_xy.x.val() >= self.six.val())
            & (self.tap2_xy.y.val() >= self.six.val());
        self.decide.clear.next = self.reset.val();
        self.centre.d.next = self.win[4].q.val();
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
        self.score_r.d.next = self.centre.q.val();
        self.corner_valid.next = self.valid_r.q.val();
        self.corner_x.next = self.x_r.q.val();
        self.corner_y.next = self.y_r.q.val();
        self.corner_score.next = self.score_r.q.val();
        self.tag_out.next = self.tags.taps[4].val();
    }
}
