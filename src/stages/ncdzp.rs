//! NCDZP: non-corner detection and zero propagation (proposed architecture),
//! between Gradient Computation and Product of Gradients.
//!
//! - Formula: for the centre `(x-2, y-2)` of each trigger `(x, y)`:
//!   `a' = sum |Ix|`, `c' = sum |Iy|` over the unweighted 3x3 gradient window,
//!   `q = a' * c'`; NC iff `q <= t` or the centre is outside the centre domain
//!   (`x < 4` or `y < 4`), with `t = (M_prev * num) >> 12` from the previous
//!   frame's maximum `q` (0 after `reset`), which one comparator and register
//!   keep and hand on at the frame's last centre, and `num` from the
//!   `prune_num` input, taken with the frame's first slot at the decision
//!   ([`super::reg::FrameLatch`]).
//! - Zero propagation: each gradient column (three pairs, 9-bit two's
//!   complement) is passed on after the NC flags of the centres using it are
//!   known, replaced by zeros when `NC(left) & NC(here)` (paper mode) or
//!   `NC(left) & NC(here) & NC(right)` (exact mode). The decision needs the
//!   NC flags of one (paper) or two (exact) later columns, so the stage holds
//!   that many columns; at the end of each row the columns it still holds are
//!   flushed on the next clocks (their right neighbours lie outside the
//!   centre domain: NC), in the slots of the next row's first two pixels,
//!   which start no column of any centre: nothing waits for the next row.
//! - Holding (the gated architecture, [`Ncdzp::holding`]): a column that
//!   would be replaced by zeros is not passed on at all: the output
//!   registers keep the last column passed on, and `skip_out` says so, for
//!   the clock enables of the later stages.
//! - Low power: the output registers load zeros once per run of zeroed
//!   columns, the frame maximum loads only when it grows and the pruned
//!   count only on NC centres (its high 20 bits only when the low four
//!   carry), `t` only in the first four rows of a frame, the output row
//!   only at a row's end; a register that does not load holds, and Quartus
//!   gates the LAB clock of a held register. The slots in flight carry
//!   eight flags, not their 27-bit tags: the tag of a column passed on is made from the last one
//!   passed on (the next column of its row; after a row's last column,
//!   column 2 of the next row; after a frame's last, column 2 of row 0),
//!   since every pixel at `x >= 2` starts a column and the columns leave in
//!   order. A row's last column leaves at its flush's last step.
//! - Widths (unsigned): `|Ix|` 8 bits, column sums 10, the sum of the two
//!   before a slot's 11 (so `a'`, `c'` are one addition from registers),
//!   `a'`, `c'` 12, `q` and `t` 23 (`num` 12, the `>> 12` is wiring), pruned
//!   count 24.
//! - Output: the column with its tag (its trigger, as from Gradient
//!   Computation), `nc_out` (the NC flag of that slot's centre, for RPG) and
//!   the frame statistics `stat_*`, set at each frame's last centre. A
//!   slot without a column has its tag's valid bit low; its other bits are
//!   the last column's.
//! - Lookahead: the stage runs a clock ahead of the column on `ix`. Its
//!   slots are Gradient Computation's input slots (`tag_in`, the column on
//!   `ix` in the next clock), and the NC path takes its column sums from
//!   `ix_ahead`, `iy_ahead`, the gradients of the row-buffer window
//!   shifted by its entering column (the column that Gradient
//!   Computation's register inputs show in the next clock, if that clock's
//!   slot is valid; the sums of any other clock are never read). So `q` of
//!   the centre whose right column is the slot's is registered when that
//!   column reaches `ix`, and the gradient column itself waits in no
//!   register of its own before the held columns: Gradient Computation's
//!   output register is its first. The absolute values are taken as
//!   `d ^ sign`, and the signs added into the column sums.
//! - Latency: the held columns (one in paper mode, two in exact mode) and
//!   the output register: [`latency`] clocks from a column on `ix` to its
//!   departure at one pixel per clock.

use super::arith::Mul;
use super::gradient::Grad;
use super::reg::{ClearDff, FrameLatch};
use super::tag::{Coord, Tag, TagFields, TagJoin};
use super::{Part, Parts};
use crate::design::Mode;
use crate::params::{ABSSUM_BITS, COUNT_BITS, FRAC_NUM_BITS, FRAC_SHIFT, PRUNE_T_BITS, Q_BITS};
use rust_hdl::prelude::*;

/// Clocks from a column on `ix` to its departure at one pixel per clock.
pub const fn latency(mode: Mode) -> usize {
    1 + if let Mode::Exact = mode { 2 } else { 1 }
}

/// Flags of a slot, carried to the decision in place of its tag: valid,
/// `x >= 2` (it starts a column), `x >= 3` (paper) or `x >= 4` (exact: its
/// arrival lets a held column leave), a centre, `y < 4`, end of row, end of
/// frame, the frame's first centre `(4, 4)`.
const FLAGS: usize = 8;

/// The prune threshold `t` on the statistics port.
pub type PruneT = Bits<PRUNE_T_BITS>;
/// A value of `q`.
pub type Q = Bits<Q_BITS>;

/// The sub-blocks that are not plain data path (see [`Part`]).
#[rustfmt::skip]
pub const PARTS: Parts = &[("in_xy", Part::Control), ("s2_join", Part::Control), ("out_join", Part::Control), ("mul_q", Part::Multiplier), ("mul_t", Part::Multiplier), ("frame_num", Part::Control)];

/// Non-corner detection and zero propagation (see the module doc).
#[derive(LogicBlock)]
pub struct Ncdzp {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// The gradient column on Gradient Computation's output registers:
    /// `Ix` of three rows (the column of the slot before `tag_in`'s).
    pub ix: [Signal<In, Grad>; 3],
    /// The `Iy` of that column.
    pub iy: [Signal<In, Grad>; 3],
    /// The column on Gradient Computation's register inputs in the next
    /// clock, when that clock's slot is valid (the gradients of the
    /// row-buffer window shifted by its entering column): the NC path's
    /// sums start from it, two clocks ahead of `ix`.
    pub ix_ahead: [Signal<In, Grad>; 3],
    /// The `Iy` of that column.
    pub iy_ahead: [Signal<In, Grad>; 3],
    /// The tag (valid, x, y) of the input slot: of the column on Gradient
    /// Computation's register inputs, on `ix` in the next clock.
    pub tag_in: Signal<In, Tag>,
    /// The pruning numerator `num` (`t = (M_prev * num) >> 12`), taken for
    /// each frame with its first slot at the decision.
    pub prune_num: Signal<In, Bits<FRAC_NUM_BITS>>,
    /// The column passed on, zeroed or not.
    pub ix_out: [Signal<Out, Grad>; 3],
    /// The `Iy` of the column passed on, zeroed or not.
    pub iy_out: [Signal<Out, Grad>; 3],
    /// The tag of the output slot.
    pub tag_out: Signal<Out, Tag>,
    /// The NC flag of the centre of `tag_out`'s slot.
    pub nc_out: Signal<Out, bool>,
    /// The slot's column is pruned (zeros, or held when holding).
    pub skip_out: Signal<Out, bool>,
    /// NC centres of the last finished frame.
    pub stat_pruned: Signal<Out, Bits<COUNT_BITS>>,
    /// Maximum `q` of the last finished frame.
    pub stat_frame_max: Signal<Out, Q>,
    /// The `t` that frame used.
    pub stat_prune_threshold: Signal<Out, PruneT>,
    // |Ix|, |Iy| less their signs (`d ^ sign`) of the `ix_ahead` column, and
    // the column sums.
    abs_ix: [Signal<Local, Bits<8>>; 3],
    abs_iy: [Signal<Local, Bits<8>>; 3],
    /// Their signs, as numbers (not `get_bits`: rust-hdl shifts through BigUint).
    sgn_ix: [Signal<Local, Bits<10>>; 3],
    sgn_iy: [Signal<Local, Bits<10>>; 3],
    sum_x: Signal<Local, Bits<10>>,
    sum_y: Signal<Local, Bits<10>>,
    /// The arriving slot's tag, and its eight flags (see `FLAGS`) for the later clocks.
    in_xy: TagFields,
    in_f: [Signal<Local, bool>; FLAGS],
    /// The input slot's column sums (from `ix_ahead` a clock before).
    s1_sx: DFF<Bits<10>>,
    s1_sy: DFF<Bits<10>>,
    /// Clock 1: the flags of the slot whose column is on `ix`, and its
    /// centre's q.
    s2_f: [ClearDff<bool>; FLAGS],
    /// The valid and end-of-frame bits of the slot at clock 2, as a tag.
    s2_join: TagJoin,
    q2: DFF<Q>,
    /// The column sums of the previous arrival, and those of the previous
    /// two added (so `a'` and `c'` are each one addition from the registers).
    sum_x_w: DFF<Bits<10>>,
    sum_y_w: DFF<Bits<10>>,
    pair_x: DFF<Bits<11>>,
    pair_y: DFF<Bits<11>>,
    a1: Signal<Local, Bits<ABSSUM_BITS>>,
    c1: Signal<Local, Bits<ABSSUM_BITS>>,
    mul_q: Mul<{ ABSSUM_BITS + 1 }, { ABSSUM_BITS + 1 }, Q_BITS, 0>,
    /// `t = (M_prev * num) >> FRAC_SHIFT`: the shift is wiring of the product.
    mul_t: Mul<{ Q_BITS + 1 }, { FRAC_NUM_BITS + 1 }, Q_BITS, FRAC_SHIFT>,
    t: Signal<Local, Q>,
    t_r: ClearDff<Q>,
    /// This clock moves the column buffer: an arrival at x >= 2 or a flush.
    step: Signal<Local, bool>,
    arrival: Signal<Local, bool>,
    centre: Signal<Local, bool>,
    nc_cur: Signal<Local, bool>,
    emit: Signal<Local, bool>,
    zero: Signal<Local, bool>,
    /// The held columns, newest first.
    buf_ix0: [DFF<Grad>; 2],
    buf_ix1: [DFF<Grad>; 2],
    buf_ix2: [DFF<Grad>; 2],
    buf_iy0: [DFF<Grad>; 2],
    buf_iy1: [DFF<Grad>; 2],
    buf_iy2: [DFF<Grad>; 2],
    /// The held column is a pixel's (not a flush step's).
    buf_v: [ClearDff<bool>; 2],
    buf_nc: [DFF<bool>; 2],
    /// Flush steps still to make at the end of a row.
    flush: ClearDff<Bits<2>>,
    out_ix: [DFF<Grad>; 3],
    out_iy: [DFF<Grad>; 3],
    /// The output slot holds a column; the tag of the last column passed
    /// on (the next one's is its successor in the stream, see the module doc).
    out_v: ClearDff<bool>,
    ot_x: DFF<Coord>,
    ot_y: DFF<Coord>,
    ot_eol: DFF<bool>,
    ot_eof: DFF<bool>,
    /// A column has been passed on since `reset`.
    started: ClearDff<bool>,
    /// The row being flushed is its frame's last.
    row_eof: DFF<bool>,
    next_x: Signal<Local, Coord>,
    next_y: Signal<Local, Coord>,
    /// A pixel's column leaves in this clock.
    pass: Signal<Local, bool>,
    out_join: TagJoin,
    out_nc: DFF<bool>,
    out_skip: DFF<bool>,
    /// The output column holds zeros that zero propagation put there.
    out_zeros: DFF<bool>,
    m_cur: ClearDff<Q>,
    m_prev: ClearDff<Q>,
    m_next: Signal<Local, Q>,
    /// The pruned count, its low four bits and the rest: the rest loads
    /// only when the low bits carry (its own clock enable).
    count_lo: ClearDff<Bits<4>>,
    count_hi: ClearDff<Bits<{ COUNT_BITS - 4 }>>,
    lo_next: Signal<Local, Bits<4>>,
    hi_next: Signal<Local, Bits<{ COUNT_BITS - 4 }>>,
    lo_carry: Signal<Local, bool>,
    stat_pruned_r: ClearDff<Bits<COUNT_BITS>>,
    stat_max_r: ClearDff<Q>,
    stat_t_r: ClearDff<PruneT>,
    /// Exact mode (read by the top level for its latency).
    pub(crate) exact: Constant<bool>,
    /// Pruned columns are held, not zeroed.
    hold: Constant<bool>,
    flush_len: Constant<Bits<2>>,
    /// `num` of the frame of the slot being decided.
    frame_num: FrameLatch<FRAC_NUM_BITS>,
    one: Constant<Coord>,
    c2: Constant<Coord>,
    c4: Constant<Coord>,
    c_emit: Constant<Coord>,
    c0: Constant<Coord>,
    zero_grad: Constant<Grad>,
    one4: Constant<Bits<4>>,
    zero4: Constant<Bits<4>>,
    ones4: Constant<Bits<4>>,
    one_hi: Constant<Bits<{ COUNT_BITS - 4 }>>,
    zero_hi: Constant<Bits<{ COUNT_BITS - 4 }>>,
    one2: Constant<Bits<2>>,
    zero10: Constant<Bits<10>>,
    one10: Constant<Bits<10>>,
    zero2: Constant<Bits<2>>,
}

impl Ncdzp {
    /// The stage in `mode` (frames of any size: the ends of rows and frames
    /// come in the tags; the fraction of each frame on `prune_num`).
    pub fn new(mode: Mode) -> Self {
        let exact = mode == Mode::Exact;
        Self {
            clock: Default::default(),
            reset: Default::default(),
            ix: Default::default(),
            iy: Default::default(),
            ix_ahead: Default::default(),
            iy_ahead: Default::default(),
            tag_in: Default::default(),
            prune_num: Default::default(),
            ix_out: Default::default(),
            iy_out: Default::default(),
            tag_out: Default::default(),
            nc_out: Default::default(),
            skip_out: Default::default(),
            stat_pruned: Default::default(),
            stat_frame_max: Default::default(),
            stat_prune_threshold: Default::default(),
            abs_ix: Default::default(),
            abs_iy: Default::default(),
            sgn_ix: Default::default(),
            sgn_iy: Default::default(),
            sum_x: Default::default(),
            sum_y: Default::default(),
            in_xy: Default::default(),
            in_f: Default::default(),
            s1_sx: Default::default(),
            s1_sy: Default::default(),
            s2_f: Default::default(),
            s2_join: Default::default(),
            q2: Default::default(),
            sum_x_w: Default::default(),
            sum_y_w: Default::default(),
            pair_x: Default::default(),
            pair_y: Default::default(),
            a1: Default::default(),
            c1: Default::default(),
            mul_q: Default::default(),
            mul_t: Default::default(),
            t: Default::default(),
            t_r: Default::default(),
            step: Default::default(),
            arrival: Default::default(),
            centre: Default::default(),
            nc_cur: Default::default(),
            emit: Default::default(),
            zero: Default::default(),
            buf_ix0: Default::default(),
            buf_ix1: Default::default(),
            buf_ix2: Default::default(),
            buf_iy0: Default::default(),
            buf_iy1: Default::default(),
            buf_iy2: Default::default(),
            buf_v: Default::default(),
            buf_nc: Default::default(),
            flush: Default::default(),
            out_ix: Default::default(),
            out_iy: Default::default(),
            out_v: Default::default(),
            ot_x: Default::default(),
            ot_y: Default::default(),
            ot_eol: Default::default(),
            ot_eof: Default::default(),
            started: Default::default(),
            row_eof: Default::default(),
            next_x: Default::default(),
            next_y: Default::default(),
            pass: Default::default(),
            out_join: Default::default(),
            out_nc: Default::default(),
            out_skip: Default::default(),
            out_zeros: Default::default(),
            m_cur: Default::default(),
            m_prev: Default::default(),
            m_next: Default::default(),
            count_lo: Default::default(),
            count_hi: Default::default(),
            lo_next: Default::default(),
            hi_next: Default::default(),
            lo_carry: Default::default(),
            stat_pruned_r: Default::default(),
            stat_max_r: Default::default(),
            stat_t_r: Default::default(),
            exact: Constant::new(exact),
            hold: Constant::new(false),
            flush_len: Constant::new(if exact { 2 } else { 1 }.into()),
            frame_num: Default::default(),
            one: Constant::new(1.into()),
            c2: Constant::new(2.into()),
            c4: Constant::new(4.into()),
            c_emit: Constant::new(if exact { 4 } else { 3 }.into()),
            c0: Constant::new(0.into()),
            zero_grad: Constant::new(0.into()),
            one4: Constant::new(1.into()),
            zero4: Constant::new(0.into()),
            ones4: Constant::new(15.into()),
            one_hi: Constant::new(1.into()),
            zero_hi: Constant::new(0.into()),
            one2: Constant::new(1.into()),
            zero10: Constant::new(0.into()),
            one10: Constant::new(1.into()),
            zero2: Constant::new(0.into()),
        }
    }

    /// The same stage holding pruned columns instead of zeroing them.
    pub fn holding(self) -> Self {
        Self {
            hold: Constant::new(true),
            ..self
        }
    }
}

impl Logic for Ncdzp {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, s1_sx, s1_sy, sum_x_w, sum_y_w, pair_x, pair_y, q2, t_r, flush, out_v,
            ot_x, ot_y, ot_eol, ot_eof
        );
        dff_setup!(
            self,
            clock,
            out_nc,
            out_skip,
            out_zeros,
            started,
            row_eof,
            m_cur,
            m_prev,
            count_lo,
            count_hi,
            stat_pruned_r,
            stat_max_r,
            stat_t_r
        );
        // `reset` clears the slots in flight, the flush, the statistics, t.
        self.t_r.clear.next = self.reset.val();
        self.flush.clear.next = self.reset.val();
        self.out_v.clear.next = self.reset.val();
        self.started.clear.next = self.reset.val();
        self.m_cur.clear.next = self.reset.val();
        self.m_prev.clear.next = self.reset.val();
        self.count_lo.clear.next = self.reset.val();
        self.count_hi.clear.next = self.reset.val();
        self.stat_pruned_r.clear.next = self.reset.val();
        self.stat_max_r.clear.next = self.reset.val();
        self.stat_t_r.clear.next = self.reset.val();
        for i in 0..2 {
            self.buf_ix0[i].clock.next = self.clock.val();
            self.buf_ix1[i].clock.next = self.clock.val();
            self.buf_ix2[i].clock.next = self.clock.val();
            self.buf_iy0[i].clock.next = self.clock.val();
            self.buf_iy1[i].clock.next = self.clock.val();
            self.buf_iy2[i].clock.next = self.clock.val();
            self.buf_v[i].clock.next = self.clock.val();
            self.buf_v[i].clear.next = self.reset.val();
            self.buf_nc[i].clock.next = self.clock.val();
            self.buf_ix0[i].d.next = self.buf_ix0[i].q.val();
            self.buf_ix1[i].d.next = self.buf_ix1[i].q.val();
            self.buf_ix2[i].d.next = self.buf_ix2[i].q.val();
            self.buf_iy0[i].d.next = self.buf_iy0[i].q.val();
            self.buf_iy1[i].d.next = self.buf_iy1[i].q.val();
            self.buf_iy2[i].d.next = self.buf_iy2[i].q.val();
            self.buf_v[i].d.next = self.buf_v[i].q.val();
            self.buf_nc[i].d.next = self.buf_nc[i].q.val();
        }
        for k in 0..3 {
            self.out_ix[k].clock.next = self.clock.val();
            self.out_iy[k].clock.next = self.clock.val();
            self.out_ix[k].d.next = self.out_ix[k].q.val();
            self.out_iy[k].d.next = self.out_iy[k].q.val();
        }
        // The arriving slot's flags (see `FLAGS`): the later clocks need only these.
        self.in_xy.tag.next = self.tag_in.val();
        self.in_f[0].next = self.tag_in.val().get_bit(0);
        self.in_f[1].next = self.tag_in.val().get_bit(0) & (self.in_xy.x.val() >= self.c2.val());
        self.in_f[2].next = self.in_xy.x.val() >= self.c_emit.val();
        self.in_f[3].next =
            (self.in_xy.x.val() >= self.c4.val()) & (self.in_xy.y.val() >= self.c4.val());
        self.in_f[4].next = self.in_xy.y.val() < self.c4.val();
        self.in_f[5].next = self.in_xy.eol.val();
        self.in_f[6].next = self.in_xy.eof.val();
        self.in_f[7].next = self.tag_in.val().get_bit(0)
            & (self.in_xy.x.val() == self.c4.val())
            & (self.in_xy.y.val() == self.c4.val())
            & !self.in_xy.eol.val();
        // (Read after they are written: one `always @(*)` without a loop.)
        for i in 0..8 {
            self.s2_f[i].clock.next = self.clock.val();
            self.s2_f[i].clear.next = self.reset.val();
            self.s2_f[i].d.next = self.in_f[i].val();
        }
        // |Ix|, |Iy| less their sign bit, in 8 bits: `d`, or `!d` where `d < 0`
        // (-255 ..= 255), written out: `bit_cast` takes no loop index.
        self.abs_ix[0].next = bit_cast::<8, 9>(self.ix_ahead[0].val());
        self.sgn_ix[0].next = self.zero10.val();
        if self.ix_ahead[0].val().get_bit(8) {
            self.abs_ix[0].next = bit_cast::<8, 9>(!self.ix_ahead[0].val());
            self.sgn_ix[0].next = self.one10.val();
        }
        self.abs_iy[0].next = bit_cast::<8, 9>(self.iy_ahead[0].val());
        self.sgn_iy[0].next = self.zero10.val();
        if self.iy_ahead[0].val().get_bit(8) {
            self.abs_iy[0].next = bit_cast::<8, 9>(!self.iy_ahead[0].val());
            self.sgn_iy[0].next = self.one10.val();
        }
        self.abs_ix[1].next = bit_cast::<8, 9>(self.ix_ahead[1].val());
        self.sgn_ix[1].next = self.zero10.val();
        if self.ix_ahead[1].val().get_bit(8) {
            self.abs_ix[1].next = bit_cast::<8, 9>(!self.ix_ahead[1].val());
            self.sgn_ix[1].next = self.one10.val();
        }
        self.abs_iy[1].next = bit_cast::<8, 9>(self.iy_ahead[1].val());
        self.sgn_iy[1].next = self.zero10.val();
        if self.iy_ahead[1].val().get_bit(8) {
            self.abs_iy[1].next = bit_cast::<8, 9>(!self.iy_ahead[1].val());
            self.sgn_iy[1].next = self.one10.val();
        }
        self.abs_ix[2].next = bit_cast::<8, 9>(self.ix_ahead[2].val());
        self.sgn_ix[2].next = self.zero10.val();
        if self.ix_ahead[2].val().get_bit(8) {
            self.abs_ix[2].next = bit_cast::<8, 9>(!self.ix_ahead[2].val());
            self.sgn_ix[2].next = self.one10.val();
        }
        self.abs_iy[2].next = bit_cast::<8, 9>(self.iy_ahead[2].val());
        self.sgn_iy[2].next = self.zero10.val();
        if self.iy_ahead[2].val().get_bit(8) {
            self.abs_iy[2].next = bit_cast::<8, 9>(!self.iy_ahead[2].val());
            self.sgn_iy[2].next = self.one10.val();
        }
        // |d| = (d ^ sign) + sign: the signs are added into the column sums.
        self.sum_x.next = bit_cast::<10, 8>(self.abs_ix[0].val())
            + bit_cast::<10, 8>(self.abs_ix[1].val())
            + bit_cast::<10, 8>(self.abs_ix[2].val())
            + self.sgn_ix[0].val()
            + self.sgn_ix[1].val()
            + self.sgn_ix[2].val();
        self.sum_y.next = bit_cast::<10, 8>(self.abs_iy[0].val())
            + bit_cast::<10, 8>(self.abs_iy[1].val())
            + bit_cast::<10, 8>(self.abs_iy[2].val())
            + self.sgn_iy[0].val()
            + self.sgn_iy[1].val()
            + self.sgn_iy[2].val();
        // The sums of the next clock's slot (its q is of the centre (x-2, y-2)).
        self.s1_sx.d.next = self.sum_x.val();
        self.s1_sy.d.next = self.sum_y.val();
        // Clock 1: a', c' over the last three columns of the row, and q.
        self.a1.next =
            bit_cast::<12, 11>(self.pair_x.q.val()) + bit_cast::<12, 10>(self.s1_sx.q.val());
        self.c1.next =
            bit_cast::<12, 11>(self.pair_y.q.val()) + bit_cast::<12, 10>(self.s1_sy.q.val());
        self.mul_q.a.next = bit_cast::<13, 12>(self.a1.val());
        self.mul_q.b.next = bit_cast::<13, 12>(self.c1.val());
        if self.in_f[1].val() {
            self.pair_x.d.next =
                bit_cast::<11, 10>(self.sum_x_w.q.val()) + bit_cast::<11, 10>(self.s1_sx.q.val());
            self.pair_y.d.next =
                bit_cast::<11, 10>(self.sum_y_w.q.val()) + bit_cast::<11, 10>(self.s1_sy.q.val());
            self.sum_x_w.d.next = self.s1_sx.q.val();
            self.sum_y_w.d.next = self.s1_sy.q.val();
        }
        self.q2.d.next = self.mul_q.p.val();
        // Clock 2: NC, zero propagation, the held columns, statistics.
        self.mul_t.a.next = bit_cast::<24, 23>(self.m_prev.q.val());
        self.s2_join.valid.next = self.s2_f[0].q.val();
        self.s2_join.x.next = self.c0.val();
        self.s2_join.y.next = self.c0.val();
        self.s2_join.eol.next = self.s2_f[5].q.val();
        self.s2_join.eof.next = self.s2_f[6].q.val();
        self.frame_num.clock.next = self.clock.val();
        self.frame_num.reset.next = self.reset.val();
        self.frame_num.tag.next = self.s2_join.tag.val();
        self.frame_num.d.next = self.prune_num.val();
        // t changes only when a frame ends; it is loaded on every slot of the
        // first four rows of each frame, long before the first centre needs
        // it, from the registered `num` (the slot's a clock before: the last
        // load has this frame's).
        self.mul_t.b.next = bit_cast::<13, 12>(self.frame_num.q_r.val());
        self.t_r.d.next = self.t_r.q.val();
        if self.s2_f[0].q.val() & self.s2_f[4].q.val() {
            self.t_r.d.next = self.mul_t.p.val();
        }
        self.t.next = self.t_r.q.val();
        self.centre.next = self.s2_f[3].q.val();
        self.nc_cur.next = !self.centre.val() | (self.q2.q.val() <= self.t.val());
        // An arrival step: a pixel that starts a column of some centre (x >= 2).
        self.arrival.next = self.s2_f[1].q.val() & (self.flush.q.val() == self.zero2.val());
        self.step.next = self.arrival.val() | (self.flush.q.val() != self.zero2.val());
        if !self.arrival.val() {
            // Flush steps: the centre beyond the row's end is NC.
            self.nc_cur.next = true;
        }
        // Emit the oldest held column once its right neighbours are known.
        self.emit.next = self.step.val() & !self.arrival.val();
        if self.arrival.val() {
            self.emit.next = self.s2_f[2].q.val();
        }
        if self.exact.val() {
            self.zero.next = self.buf_nc[1].q.val() & self.buf_nc[0].q.val() & self.nc_cur.val();
        } else {
            self.zero.next = self.buf_nc[0].q.val() & self.nc_cur.val();
        }
        self.out_skip.d.next = false;
        // The column, unless it is zeroed or held.
        if self.emit.val() & !self.zero.val() {
            self.out_zeros.d.next = false;
            if self.exact.val() {
                self.out_ix[0].d.next = self.buf_ix0[1].q.val();
                self.out_ix[1].d.next = self.buf_ix1[1].q.val();
                self.out_ix[2].d.next = self.buf_ix2[1].q.val();
                self.out_iy[0].d.next = self.buf_iy0[1].q.val();
                self.out_iy[1].d.next = self.buf_iy1[1].q.val();
                self.out_iy[2].d.next = self.buf_iy2[1].q.val();
            } else {
                self.out_ix[0].d.next = self.buf_ix0[0].q.val();
                self.out_ix[1].d.next = self.buf_ix1[0].q.val();
                self.out_ix[2].d.next = self.buf_ix2[0].q.val();
                self.out_iy[0].d.next = self.buf_iy0[0].q.val();
                self.out_iy[1].d.next = self.buf_iy1[0].q.val();
                self.out_iy[2].d.next = self.buf_iy2[0].q.val();
            }
        }
        // The tag of the column passed on: the successor of the last one
        // (the next column of its row, or the first of the next row or frame).
        self.next_x.next = self.ot_x.q.val() + self.one.val();
        self.next_y.next = self.ot_y.q.val();
        if !self.started.q.val() | self.ot_eol.q.val() {
            self.next_x.next = self.c2.val();
            self.next_y.next = self.ot_y.q.val() + self.one.val();
            if !self.started.q.val() | self.ot_eof.q.val() {
                self.next_y.next = self.c0.val();
            }
        }
        self.pass.next = false;
        if self.emit.val() {
            if self.exact.val() {
                self.pass.next = self.buf_v[1].q.val();
                self.out_nc.d.next = self.buf_nc[1].q.val();
            } else {
                self.pass.next = self.buf_v[0].q.val();
                self.out_nc.d.next = self.buf_nc[0].q.val();
            }
            self.out_skip.d.next = self.zero.val();
            // Zeros are loaded once per run of zeroed columns.
            if self.zero.val() & !self.hold.val() & !self.out_zeros.q.val() {
                for k in 0..3 {
                    self.out_ix[k].d.next = self.zero_grad.val();
                    self.out_iy[k].d.next = self.zero_grad.val();
                }
                self.out_zeros.d.next = true;
            }
        }
        self.out_v.d.next = self.pass.val();
        if self.pass.val() {
            // A row's last column leaves at its flush's last step.
            self.started.d.next = true;
            self.ot_x.d.next = self.next_x.val();
            if !self.started.q.val() | self.ot_eol.q.val() {
                self.ot_y.d.next = self.next_y.val();
            }
            self.ot_eol.d.next = self.flush.q.val() == self.one2.val();
            self.ot_eof.d.next = (self.flush.q.val() == self.one2.val()) & self.row_eof.q.val();
        }
        // Shift the held columns.
        if self.step.val() {
            self.buf_ix0[1].d.next = self.buf_ix0[0].q.val();
            self.buf_ix1[1].d.next = self.buf_ix1[0].q.val();
            self.buf_ix2[1].d.next = self.buf_ix2[0].q.val();
            self.buf_iy0[1].d.next = self.buf_iy0[0].q.val();
            self.buf_iy1[1].d.next = self.buf_iy1[0].q.val();
            self.buf_iy2[1].d.next = self.buf_iy2[0].q.val();
            self.buf_v[1].d.next = self.buf_v[0].q.val();
            self.buf_nc[1].d.next = self.buf_nc[0].q.val();
            self.buf_ix0[0].d.next = self.ix[0].val();
            self.buf_ix1[0].d.next = self.ix[1].val();
            self.buf_ix2[0].d.next = self.ix[2].val();
            self.buf_iy0[0].d.next = self.iy[0].val();
            self.buf_iy1[0].d.next = self.iy[1].val();
            self.buf_iy2[0].d.next = self.iy[2].val();
            self.buf_v[0].d.next = self.arrival.val();
            self.buf_nc[0].d.next = self.nc_cur.val();
        }
        // The row's last pixel starts the flush.
        if self.flush.q.val() != self.zero2.val() {
            self.flush.d.next = self.flush.q.val() - self.one2.val();
        }
        if self.arrival.val() & self.s2_f[5].q.val() {
            self.flush.d.next = self.flush_len.val();
            self.row_eof.d.next = self.s2_f[6].q.val();
        }
        // Frame statistics: maximum q and pruned count over the centres.
        self.m_next.next = self.m_cur.q.val();
        if self.q2.q.val() > self.m_cur.q.val() {
            self.m_next.next = self.q2.q.val();
        }
        self.lo_carry.next = self.count_lo.q.val() == self.ones4.val();
        self.lo_next.next = self.count_lo.q.val();
        self.hi_next.next = self.count_hi.q.val();
        if self.nc_cur.val() {
            self.lo_next.next = self.count_lo.q.val() + self.one4.val();
            if self.lo_carry.val() {
                self.hi_next.next = self.count_hi.q.val() + self.one_hi.val();
            }
        }
        if self.s2_f[7].q.val() {
            // The frame's first centre restarts both.
            self.m_next.next = self.q2.q.val();
            self.hi_next.next = self.zero_hi.val();
            self.lo_next.next = self.zero4.val();
            if self.nc_cur.val() {
                self.lo_next.next = self.one4.val();
            }
        }
        if self.arrival.val() & self.centre.val() {
            // Each loads only when it changes (or at the frame's first centre).
            if self.s2_f[7].q.val() | (self.q2.q.val() > self.m_cur.q.val()) {
                self.m_cur.d.next = self.m_next.val();
            }
            if self.s2_f[7].q.val() | self.nc_cur.val() {
                self.count_lo.d.next = self.lo_next.val();
            }
            if self.s2_f[7].q.val() | (self.nc_cur.val() & self.lo_carry.val()) {
                self.count_hi.d.next = self.hi_next.val();
            }
            if self.s2_f[6].q.val() {
                self.m_prev.d.next = self.m_next.val();
                self.stat_max_r.d.next = self.m_next.val();
                self.stat_pruned_r.d.next = (bit_cast::<24, 20>(self.hi_next.val()) << 4)
                    | bit_cast::<24, 4>(self.lo_next.val());
                self.stat_t_r.d.next = bit_cast::<32, 23>(self.t.val());
            }
        }
        self.out_join.valid.next = self.out_v.q.val();
        self.out_join.x.next = self.ot_x.q.val();
        self.out_join.y.next = self.ot_y.q.val();
        self.out_join.eol.next = self.ot_eol.q.val();
        self.out_join.eof.next = self.ot_eof.q.val();
        for k in 0..3 {
            self.ix_out[k].next = self.out_ix[k].q.val();
            self.iy_out[k].next = self.out_iy[k].q.val();
        }
        self.tag_out.next = self.out_join.tag.val();
        self.nc_out.next = self.out_nc.q.val();
        self.skip_out.next = self.out_skip.q.val();
        self.stat_pruned.next = self.stat_pruned_r.q.val();
        self.stat_frame_max.next = self.stat_max_r.q.val();
        self.stat_prune_threshold.next = self.stat_t_r.q.val();
    }
}

// hdl_gen needs literal widths and flag indices; they are these.
const _: () = assert!(
    ABSSUM_BITS == 12
        && Q_BITS == 23
        && PRUNE_T_BITS == 32
        && FRAC_NUM_BITS == 12
        && FLAGS == 8
        && COUNT_BITS == 24
);
