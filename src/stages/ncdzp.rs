//! NCDZP: non-corner detection and zero propagation (proposed architecture),
//! between Gradient Computation and Product of Gradients.
//!
//! - Formula: for the centre `(x-2, y-2)` of each trigger `(x, y)`:
//!   `a' = sum |Ix|`, `c' = sum |Iy|` over the unweighted 3x3 gradient window,
//!   `q = a' * c'`; NC iff `q <= t` or the centre is outside the centre domain
//!   (`x < 4` or `y < 4`), with `t = (M_prev * num) >> 12` from the previous
//!   frame's maximum `q` (0 after `reset`), which one comparator and register
//!   keep (cleared a clock before the frame's first centre) and hand on a
//!   clock after its last, and `num` from the
//!   `prune_num` input, taken with the frame's first slot at the decision
//!   (as [`super::reg::FrameLatch`] takes a setting). `t` is loaded on the
//!   slots of a frame's first four rows, from a product whose factors and
//!   result are registered ([`super::arith::MulPipe`]: no multiply on the
//!   paths into it or into `t`).
//! - Zero propagation: each gradient column (three pairs, 9-bit two's
//!   complement) is passed on after the NC flags of the centres using it are
//!   known, replaced by zeros when `NC(left) & NC(here)` (paper mode) or
//!   `NC(left) & NC(here) & NC(right)` (exact mode). The decision needs the
//!   NC flags of one (paper) or two (exact) later columns, so the stage holds
//!   that many columns; at the end of each row the columns it still holds are
//!   flushed on the next clocks (their right neighbours lie outside the
//!   centre domain: NC), in the slots of the next row's first two pixels,
//!   which start no column of any centre: nothing waits for the next row.
//! - Held columns: the newest held column waits as pixels, before Gradient
//!   Computation: with [`HeldColumn`]'s pixels, Gradient Computation takes
//!   the row-buffer window one shift older (24 bits held, not 54 bits of
//!   gradients), so the column on `col` at a step is the one that leaves in
//!   paper mode; in exact mode one more waits as gradients (`older`). For
//!   the row-end flush the window shifts once more on the clock after a
//!   row's last pixel entered it (`window_flush`, [`super::window::RowWindow::flush`]):
//!   a next row's first pixel on that clock is the same shift, and any
//!   later one enters after it, so the next row's windows are untouched.
//! - A frame cut short (`sof` resynchronised the position inside a frame,
//!   so a slot at `(0, 0)` comes without its predecessor's end): its held
//!   columns and any flush are dropped at that slot, the next column passed
//!   on is `(2, 0)`'s, and it reports no statistics (`M_prev` stays the last
//!   finished frame's).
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
//!   eight flags, not their 27-bit tags, and so does the output: the
//!   flags of a column passed on follow from the last one's (the next
//!   column of its row; after a row's last column, column 2 of the next
//!   row; after a frame's last, column 2 of row 0), since every pixel at
//!   `x >= 2` starts a column and the columns leave in order, and a few
//!   saturating counts say whether it is in the centre domain (`x >= 4`:
//!   two columns of its row before it; `y >= 4`: four rows before it). A
//!   row's last column leaves at its flush's last step.
//! - Widths (unsigned): `|Ix|` 8 bits, column sums 10, the sum of the two
//!   before a slot's 11 (so `a'`, `c'` are one addition from registers),
//!   `a'`, `c'` 12, `q` and `t` 23 (`num` 12, the `>> 12` is wiring), pruned
//!   count 24.
//! - Output: the column with its [`tag::Flags`] (of its trigger, as
//!   Gradient Computation's output tag would give them; the frame's first
//!   column is `(2, 0)`), `nc_out` (the NC flag of that slot's centre, for
//!   RPG) and the frame statistics `stat_*`, set a clock after each frame's
//!   last centre. A slot without a column has its flags all low.
//! - Lookahead: the stage runs a clock ahead of the column on `col`. Its
//!   slots are Gradient Computation's input slots (`tag_in`, the column on
//!   `col` in the next clock), and the NC path takes its column sums from
//!   the gradients of the row-buffer window shifted by its entering column
//!   (`sums`, which the top's [`Lookahead`] block makes of the pixels they
//!   need; the column that Gradient Computation's register inputs show in
//!   the next clock, if that clock's slot is valid; the sums of any other
//!   clock are never read). So `q` of the centre whose right column is the
//!   slot's is registered when the column after it would reach `col` in the
//!   conventional top. The absolute values are taken as `d ^ sign`, and the
//!   signs added into the column sums.
//! - Latency: the held columns (one in paper mode, two in exact mode) and
//!   the output register: [`latency`] clocks more than the conventional
//!   top's from a column's window to its Product stage at one pixel per
//!   clock (the first held column is the pixel held in [`HeldColumn`]).

use super::arith::{Mul, MulPipe};
use super::gradient::Grad;
use super::quiet::{Inputs, pending};
use super::reg::{ClearDff, ClearEnDff};
use super::tag::{self, Coord, Tag, TagFields};
use super::window::Pixel;
use super::{Part, Parts};
use crate::design::Mode;
use crate::params::{
    ABSSUM_BITS, COORD_BITS, COUNT_BITS, FRAC_NUM_BITS, FRAC_SHIFT, PRUNE_T_BITS, Q_BITS,
};
use rust_hdl::prelude::*;

/// Clocks NCDZP adds between a column's window and the Product stage at one
/// pixel per clock: its held columns and its output register.
pub const fn latency(mode: Mode) -> usize {
    1 + if let Mode::Exact = mode { 2 } else { 1 }
}

/// The first column of each row that NCDZP passes on: every pixel at
/// `x >= 2` starts a column.
pub const FIRST_COLUMN: usize = 2;

/// The prune threshold `t` on the statistics port.
pub type PruneT = Bits<PRUNE_T_BITS>;
/// A value of `q`.
pub type Q = Bits<Q_BITS>;

/// The sub-blocks that are not plain data path (see [`Part`]).
#[rustfmt::skip]
pub const PARTS: Parts = &[("in_xy", Part::Control), ("mul_q", Part::Multiplier), ("mul_t", Part::Multiplier)];

pub use ports::{Ahead, Grads, Sums};

/// NCDZP's struct-valued input ports (`LogicStruct` writes undocumented
/// methods for them).
#[allow(missing_docs)]
mod ports {
    use super::{Grad, Pixel};
    use rust_hdl::prelude::*;

    /// A gradient column: `Ix` and `Iy` of its three rows (`col`).
    #[derive(Clone, Copy, Debug, Default, LogicStruct)]
    pub struct Grads {
        /// `Ix` of the column's first row.
        pub ix0: Grad,
        /// `Ix` of its second row.
        pub ix1: Grad,
        /// `Ix` of its third row.
        pub ix2: Grad,
        /// `Iy` of its first row.
        pub iy0: Grad,
        /// `Iy` of its second row.
        pub iy1: Grad,
        /// `Iy` of its third row.
        pub iy2: Grad,
    }
    crate::stages::fields_eq!(Grads: ix0, ix1, ix2, iy0, iy1, iy2);

    /// The column sums `sum |Ix|`, `sum |Iy|` of the lookahead column
    /// (`sums`, from [`super::Lookahead`]).
    #[derive(Clone, Copy, Debug, Default, LogicStruct)]
    pub struct Sums {
        /// `sum |Ix|` over its three rows.
        pub x: Bits<10>,
        /// `sum |Iy|` over its three rows.
        pub y: Bits<10>,
    }
    crate::stages::fields_eq!(Sums: x, y);

    /// The lookahead's pixels ([`super::Lookahead`]'s `ahead`): of the
    /// row-buffer window shifted by its entering column, those that the
    /// differences of its middle column need (`Ix` of window rows 1 to 3,
    /// `Iy` of window rows 1 to 3, as
    /// [`crate::stages::gradient::Differences`] takes them).
    #[derive(Clone, Copy, Debug, Default, LogicStruct)]
    pub struct Ahead {
        /// The left column (column 1 of the window, counting from 0), row 1.
        pub left1: Pixel,
        /// The left column, row 2.
        pub left2: Pixel,
        /// The left column, row 3.
        pub left3: Pixel,
        /// The right column (the column entering the window), row 1.
        pub right1: Pixel,
        /// The right column, row 2.
        pub right2: Pixel,
        /// The right column, row 3.
        pub right3: Pixel,
        /// The middle column (column 2 of the window), row 0.
        pub mid0: Pixel,
        /// The middle column, row 1.
        pub mid1: Pixel,
        /// The middle column, row 2.
        pub mid2: Pixel,
        /// The middle column, row 3.
        pub mid3: Pixel,
        /// The middle column, row 4.
        pub mid4: Pixel,
    }
    crate::stages::fields_eq!(Ahead: left1, left2, left3, right1, right2, right3, mid0, mid1, mid2, mid3, mid4);
}

/// The NC flags that go with the held columns (newest first): the flag of
/// the centre each was decided with.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct HeldNc {
    nc0: bool,
    nc1: bool,
}
crate::stages::fields_eq!(HeldNc: nc0, nc1);

/// The flags of a slot, carried to the decision in place of its tag.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Flags {
    valid: bool,
    /// `x >= 2`: it starts a column.
    starts: bool,
    /// `x >= 3` (paper) or `x >= 4` (exact): its arrival lets a held column leave.
    emits: bool,
    centre: bool,
    /// `y < 4`.
    top: bool,
    eol: bool,
    eof: bool,
    /// `(0, 0)`: a frame starts (after its predecessor's end, or cutting
    /// it short when `sof` resynchronised the position).
    start: bool,
}
crate::stages::fields_eq!(Flags: valid, starts, emits, centre, top, eol, eof, start);

/// The lookahead column's sums `sum |Ix|`, `sum |Iy|` over its three rows,
/// from the pixels of [`Ahead`] (combinational), for NCDZP's `sums`: part
/// of the NCDZP stage, a child of the top level beside it (so the pixels
/// are one signal, not two). A block of its own, in plain integers
/// natively and plain Verilog when exported: rust-hdl would otherwise
/// settle its intermediate values as signals in every pass. Its wires are
/// of its Verilog alone, outside toggle coverage, as the multiplier's full
/// product is: the RTL estimate counts its ports, the gate-level one its
/// gates.
///
/// The Verilog of each sum `|d0| + |d1| + |d2|` (9-bit differences `dk`,
/// signs `sk`): `|dk| = (dk ^ sk) + sk`, so with `tk = dk[7:0] ^ {8{sk}}`
/// and `|d2|` made whole (an 8-bit increment), one row of full adders
/// (`t0 + t1 + |d2| = sum + 2 * carry`, one 5-input function per bit) and
/// one carry chain `sum + 2 * carry + s0 + s1` (`s1` as its carry-in, an
/// operand one bit wider) add them. Left to yosys, the six-term sum is a
/// tree of 6-input functions: NCDZP maps to 25 ALMs more by stage
/// (`harris-hdl area --by-stage`).
#[derive(LogicBlock, Default)]
pub struct Lookahead {
    /// The lookahead column's pixels.
    pub ahead: Signal<In, Ahead>,
    /// Its column sums.
    pub sums: Signal<Out, Sums>,
}

impl Logic for Lookahead {
    fn update(&mut self) {
        let a = self.ahead.val();
        let d = |p: Pixel, m: Pixel| p.to_u64().abs_diff(m.to_u64());
        self.sums.next = Sums {
            x: (d(a.right1, a.left1) + d(a.right2, a.left2) + d(a.right3, a.left3)).into(),
            y: (d(a.mid2, a.mid0) + d(a.mid3, a.mid1) + d(a.mid4, a.mid2)).into(),
        };
    }
    fn connect(&mut self) {
        self.sums.connect();
    }
    fn hdl(&self) -> Verilog {
        // `Ahead`'s fields, first at bit 0; the differences as Gradient
        // Computation takes them (zero-extended pixels, 9-bit two's complement).
        let px = |k: usize| format!("ahead[{}:{}]", 8 * k + 7, 8 * k);
        let pairs = [(3, 0), (4, 1), (5, 2), (8, 6), (9, 7), (10, 8)];
        let mut v = String::from("/*verilator coverage_off*/\n");
        for (i, (p, m)) in pairs.iter().enumerate() {
            v += &format!(
                "wire [8:0] d{i} = {{1'b0, {}}} - {{1'b0, {}}};\n",
                px(*p),
                px(*m)
            );
        }
        for (s, k) in [("x", 0), ("y", 3)] {
            let (i, j, l) = (k, k + 1, k + 2);
            v += &format!(
                "wire [7:0] {s}0 = d{i}[7:0] ^ {{8{{d{i}[8]}}}};\n\
                 wire [7:0] {s}1 = d{j}[7:0] ^ {{8{{d{j}[8]}}}};\n\
                 wire [7:0] {s}2 = (d{l}[7:0] ^ {{8{{d{l}[8]}}}}) + {{7'b0, d{l}[8]}};\n\
                 wire [7:0] {s}s = {s}0 ^ {s}1 ^ {s}2;\n\
                 wire [7:0] {s}c = ({s}0 & {s}1) | ({s}0 & {s}2) | ({s}1 & {s}2);\n\
                 wire [10:0] {s}f = {{2'b0, {s}s, 1'b1}} + {{1'b0, {s}c, d{i}[8], d{j}[8]}};\n"
            );
        }
        v += "/*verilator coverage_on*/\n";
        v += "always @(*) begin\n    sums[9:0] = xf[10:1];\n    sums[19:10] = yf[10:1];\nend";
        Verilog::Custom(v)
    }
}

/// The held pixel column: rows 1 to 3 of the column that left the window.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct HeldPixels {
    a1: Pixel,
    a2: Pixel,
    a3: Pixel,
}
crate::stages::fields_eq!(HeldPixels: a1, a2, a3);

/// The column NCDZP holds as pixels (part of the NCDZP stage, a child of
/// the top level beside it), for Gradient Computation, which takes the
/// row-buffer window one shift older: its left column is this one, its
/// middle and right columns the window's two oldest. So a gradient column
/// that waits for its decision is computed a pixel later, and waits as
/// the 24 bits of pixels it needs (rows 1 to 3 of the column that left
/// the window: Gradient Computation reads only rows 1 to 3 of its left
/// column) rather than as 54 bits of gradients. The register shifts with
/// the window (`shift`, from [`super::window::RowWindow::shift`]), whose
/// row-end flush shift ([`Ncdzp::window_flush`]) brings a row's last
/// column to Gradient Computation after its last pixel.
///
/// - Input: rows 1 to 3 of the window's oldest column (`window[3]`,
///   `window[6]`, `window[9]` as `RowWindow` gives it).
/// - Output: `held`, those rows as they were before the window's last
///   shift. The top level wires Gradient Computation's window of them and
///   of the window (only 3 ports each way: in native simulation every
///   port is a signal settled in every pass).
/// - Latency: none of its own; a column reaches Gradient Computation one
///   shift later than in the conventional top.
#[derive(LogicBlock, Default)]
pub struct HeldColumn {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// The window shifts in this clock.
    pub shift: Signal<In, bool>,
    /// Rows 1 to 3 of the window's oldest column.
    pub oldest: [Signal<In, Pixel>; 3],
    /// The same rows, one shift older.
    pub held: [Signal<Out, Pixel>; 3],
    regs: DFF<HeldPixels>,
}

impl Logic for HeldColumn {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, regs);
        if self.shift.val() {
            self.regs.d.next.a1 = self.oldest[0].val();
            self.regs.d.next.a2 = self.oldest[1].val();
            self.regs.d.next.a3 = self.oldest[2].val();
        }
        self.held[0].next = self.regs.q.val().a1;
        self.held[1].next = self.regs.q.val().a2;
        self.held[2].next = self.regs.q.val().a3;
    }
}

/// The NC path's registers loaded on every clock: the input slot's column
/// sums (`x`, `y`, from the lookahead a clock before) and `q` of clock 1's
/// centre. (A wider register would be several words in Verilator's C++,
/// each field's load a masked write across them: see [`Ncdzp`].)
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct NcPath {
    x: Bits<10>,
    y: Bits<10>,
    q: Q,
}
crate::stages::fields_eq!(NcPath: x, y, q);

/// The NC path's registers loaded on starts: the column sums of the
/// previous arrival (`wx`, `wy`) and those of the previous two added (`px`,
/// `py`, so `a'` and `c'` are each one addition from the registers).
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct NcPair {
    wx: Bits<10>,
    wy: Bits<10>,
    px: Bits<11>,
    py: Bits<11>,
}
crate::stages::fields_eq!(NcPair: wx, wy, px, py);

/// What the later stages know of the position of the last column passed
/// on (its [`tag::Flags`]), the output slot's skip flag, and two flags of
/// the zeros and the flush.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct OutTag {
    /// A column of its row was passed on before it (`x >= 3`).
    c1: bool,
    /// Two were (`x >= 4`).
    x4: bool,
    /// The rows of its frame before its own, up to 3, and `y >= 4`.
    ry: Bits<2>,
    y4: bool,
    /// It is its frame's first column, `(2, 0)`.
    start: bool,
    eol: bool,
    eof: bool,
    /// The output slot's column is pruned (`skip_out`).
    skip: bool,
    /// The output column holds zeros that zero propagation put there.
    zeros: bool,
    /// The NC flag of the output slot's centre (`nc_out`).
    nc: bool,
    /// The row being flushed is its frame's last.
    row_eof: bool,
}
crate::stages::fields_eq!(OutTag: c1, x4, ry, y4, start, eol, eof, skip, zeros, nc, row_eof);

/// The output slot's valid bit, "a column has been passed on since
/// `reset`", the flush steps still to make, the held columns' "a pixel's
/// (not a flush step's)" bits, newest first, "the slot at the decision
/// is inside a frame" (a frame start there cuts it short) and "the last
/// clock decided a frame's last centre" (its statistics land now); `reset`
/// clears them.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Ctl {
    out_v: bool,
    started: bool,
    flush: Bits<2>,
    v0: bool,
    v1: bool,
    in_frame: bool,
    stat_load: bool,
}
crate::stages::fields_eq!(Ctl: out_v, started, flush, v0, v1, in_frame, stat_load);

/// The frame statistics in progress: maximum `q` of this frame and the
/// pruned count in two parts (the high part loads only when the low four
/// bits carry).
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Count {
    m_cur: Q,
    count_lo: Bits<4>,
    count_hi: Bits<{ COUNT_BITS - 4 }>,
}
crate::stages::fields_eq!(Count: m_cur, count_lo, count_hi);

/// The threshold: maximum `q` of the last finished frame, `num` of the
/// frame at the decision, and `t` made of them.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Thr {
    m_prev: Q,
    num: Bits<FRAC_NUM_BITS>,
    t: Q,
}
crate::stages::fields_eq!(Thr: m_prev, num, t);

/// The statistics of the last finished frame besides its maximum `q`
/// (`Thr::m_prev`): its pruned count and the `t` it used.
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Stat {
    pruned: Bits<COUNT_BITS>,
    t_done: Q,
}
crate::stages::fields_eq!(Stat: pruned, t_done);

/// Non-corner detection and zero propagation (see the module doc).
///
/// The registers are a few struct-valued registers (`Grads`, `HeldNc`, `Flags`,
/// `NcPath`, `NcPair`, `OutTag`, `Ctl`, `Count`, `Thr`, `Stat`), each field
/// with its own load condition: rust-hdl evaluates every block and signal
/// in every settle pass, so fewer registers simulate faster natively, and
/// none is wider than 64 bits, so that each is one word in Verilator's C++
/// (the Verilog is the same logic either way).
#[derive(LogicBlock)]
pub struct Ncdzp {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// The gradient column on Gradient Computation's output registers,
    /// from the window one shift older ([`HeldColumn`]): at a step, the
    /// column that leaves (paper mode) or the next one (exact mode).
    pub col: Signal<In, Grads>,
    /// The column sums ([`Lookahead`]) of the column on Gradient
    /// Computation's register inputs in the next clock, when that clock's
    /// slot is valid (of the row-buffer window shifted by its entering
    /// column): the NC path starts from them, two clocks ahead of `col`.
    pub sums: Signal<In, Sums>,
    /// The tag (valid, x, y) of the input slot: of the column on Gradient
    /// Computation's register inputs, on `col` in the next clock.
    pub tag_in: Signal<In, Tag>,
    /// The pruning numerator `num` (`t = (M_prev * num) >> 12`), taken for
    /// each frame with its first slot at the decision.
    pub prune_num: Signal<In, Bits<FRAC_NUM_BITS>>,
    /// The column passed on, zeroed or not.
    pub ix_out: [Signal<Out, Grad>; 3],
    /// The `Iy` of the column passed on, zeroed or not.
    pub iy_out: [Signal<Out, Grad>; 3],
    /// The flags of the output slot (its column's trigger, as Gradient
    /// Computation's output tag would give them).
    pub tag_out: Signal<Out, tag::Flags>,
    /// The NC flag of the centre of `tag_out`'s slot.
    pub nc_out: Signal<Out, bool>,
    /// The slot's column is pruned (zeros, or held when holding).
    pub skip_out: Signal<Out, bool>,
    /// The output column is zeros that zero propagation loaded (never when
    /// holding): the later stages' zero holds start from it.
    pub zeros_out: Signal<Out, bool>,
    /// NC centres of the last finished frame.
    pub stat_pruned: Signal<Out, Bits<COUNT_BITS>>,
    /// Maximum `q` of the last finished frame.
    pub stat_frame_max: Signal<Out, Q>,
    /// The `t` that frame used.
    pub stat_prune_threshold: Signal<Out, PruneT>,
    /// The row-buffer window shifts without a pixel in this clock, so the
    /// held pixel columns move on for the row-end flush (`RowWindow::flush`).
    pub window_flush: Signal<Out, bool>,
    /// The arriving slot's tag, and its flags for the later clocks.
    in_xy: TagFields,
    in_f: Signal<Local, Flags>,
    /// The column sums and `q` (see [`NcPath`], [`NcPair`]).
    nc: DFF<NcPath>,
    pair: DFF<NcPair>,
    /// Clock 1: the flags of the slot whose column is on `col`.
    s2_f: ClearDff<Flags>,
    mul_q: Mul<ABSSUM_BITS, ABSSUM_BITS, Q_BITS, 0>,
    /// `t = (M_prev * num) >> FRAC_SHIFT`: the shift is wiring of the product,
    /// which is registered (loaded on the clocks that load `t`).
    mul_t: MulPipe<Q_BITS, FRAC_NUM_BITS, Q_BITS, FRAC_SHIFT>,
    /// This clock moves the column buffer: an arrival at x >= 2 or a flush.
    step: Signal<Local, bool>,
    arrival: Signal<Local, bool>,
    nc_cur: Signal<Local, bool>,
    emit: Signal<Local, bool>,
    zero: Signal<Local, bool>,
    /// The NC flags of the held columns, newest first (the newest column
    /// waits as pixels, in [`HeldColumn`]).
    held: DFF<HeldNc>,
    /// Exact mode: the older held column.
    older: DFF<Grads>,
    /// The output column.
    out: ClearEnDff<Grads>,
    /// The position flags of the last column passed on (the next one's is
    /// its successor in the stream, see the module doc), and flags.
    ot: DFF<OutTag>,
    ctl: ClearDff<Ctl>,
    /// The next column passed on is its row's first, its frame's first.
    new_row: Signal<Local, bool>,
    new_frame: Signal<Local, bool>,
    /// A pixel's column leaves in this clock.
    pass: Signal<Local, bool>,
    count: ClearDff<Count>,
    thr: ClearDff<Thr>,
    stat: ClearDff<Stat>,
    /// The arriving slot is the frame's first centre's, `(4, 4)`: the
    /// statistics in progress clear (`count`), a clock before it decides.
    first: Signal<Local, bool>,
    lo_carry: Signal<Local, bool>,
    /// Exact mode (read by the top level for its latency).
    pub(crate) exact: Constant<bool>,
    /// Pruned columns are held, not zeroed.
    hold: Constant<bool>,
    flush_len: Constant<Bits<2>>,
    c3: Constant<Coord>,
    c4: Constant<Coord>,
    /// The bits of a coordinate above bit 0 (`x >= 2` iff one is set), and
    /// above bit 1 (`x >= 4`).
    above0: Constant<Coord>,
    above1: Constant<Coord>,
    c0: Constant<Coord>,
    one4: Constant<Bits<4>>,
    ones4: Constant<Bits<4>>,
    one_hi: Constant<Bits<{ COUNT_BITS - 4 }>>,
    one2: Constant<Bits<2>>,
    three2: Constant<Bits<2>>,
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
            col: Default::default(),
            sums: Default::default(),
            tag_in: Default::default(),
            prune_num: Default::default(),
            ix_out: Default::default(),
            iy_out: Default::default(),
            tag_out: Default::default(),
            nc_out: Default::default(),
            skip_out: Default::default(),
            zeros_out: Default::default(),
            stat_pruned: Default::default(),
            stat_frame_max: Default::default(),
            stat_prune_threshold: Default::default(),
            window_flush: Default::default(),
            in_xy: Default::default(),
            in_f: Default::default(),
            nc: Default::default(),
            pair: Default::default(),
            s2_f: Default::default(),
            mul_q: Default::default(),
            mul_t: Default::default(),
            step: Default::default(),
            arrival: Default::default(),
            nc_cur: Default::default(),
            emit: Default::default(),
            zero: Default::default(),
            held: Default::default(),
            older: Default::default(),
            out: Default::default(),
            ot: Default::default(),
            ctl: Default::default(),
            new_row: Default::default(),
            new_frame: Default::default(),
            pass: Default::default(),
            count: Default::default(),
            thr: Default::default(),
            stat: Default::default(),
            first: Default::default(),
            lo_carry: Default::default(),
            exact: Constant::new(exact),
            hold: Constant::new(false),
            flush_len: Constant::new(if exact { 2 } else { 1 }.into()),
            c3: Constant::new(3.into()),
            c4: Constant::new(4.into()),
            above0: Constant::new((((1u64 << COORD_BITS) - 1) & !1).into()),
            above1: Constant::new((((1u64 << COORD_BITS) - 1) & !3).into()),
            c0: Constant::new(0.into()),
            one4: Constant::new(1.into()),
            ones4: Constant::new(15.into()),
            one_hi: Constant::new(1.into()),
            one2: Constant::new(1.into()),
            three2: Constant::new(3.into()),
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

impl Inputs for Lookahead {
    fn pending(&self) -> bool {
        pending(&self.ahead)
    }
}

impl Inputs for Ncdzp {
    fn pending(&self) -> bool {
        pending(&self.clock)
            || pending(&self.reset)
            || pending(&self.col)
            || pending(&self.sums)
            || pending(&self.tag_in)
            || pending(&self.prune_num)
    }
}

impl Logic for Ncdzp {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, nc, pair, held, older, ot, s2_f, ctl, count, thr, stat
        );
        // `reset` clears the slots in flight, the flush, the statistics, t.
        self.s2_f.clear.next = self.reset.val();
        self.ctl.clear.next = self.reset.val();
        self.thr.clear.next = self.reset.val();
        self.stat.clear.next = self.reset.val();
        // The arriving slot's flags: the later clocks need only these.
        self.in_xy.tag.next = self.tag_in.val();
        self.in_f.next.valid = self.tag_in.val().get_bit(0);
        // The bounds as bit tests (`x >= 4` iff a bit above bit 1 is set):
        // synthesis makes a compare with a constant a carry chain.
        self.in_f.next.starts = self.tag_in.val().get_bit(0)
            & ((self.in_xy.x.val() & self.above0.val()) != self.c0.val());
        self.in_f.next.emits = ((self.in_xy.x.val() & self.above1.val()) != self.c0.val())
            | (!self.exact.val() & ((self.in_xy.x.val() & self.c3.val()) == self.c3.val()));
        self.in_f.next.centre = ((self.in_xy.x.val() & self.above1.val()) != self.c0.val())
            & ((self.in_xy.y.val() & self.above1.val()) != self.c0.val());
        self.in_f.next.top = (self.in_xy.y.val() & self.above1.val()) == self.c0.val();
        self.in_f.next.eol = self.in_xy.eol.val();
        self.in_f.next.eof = self.in_xy.eof.val();
        self.in_f.next.start =
            (self.in_xy.x.val() == self.c0.val()) & (self.in_xy.y.val() == self.c0.val());
        self.first.next = self.tag_in.val().get_bit(0)
            & (self.in_xy.x.val() == self.c4.val())
            & (self.in_xy.y.val() == self.c4.val())
            & !self.in_xy.eol.val();
        // The statistics restart on the clock before the frame's first centre.
        self.count.clear.next = self.reset.val() | self.first.val();
        // (Read after it is written.)
        self.s2_f.d.next = self.in_f.val();
        // The sums of the next clock's slot (its q is of the centre (x-2, y-2)).
        self.nc.d.next.x = self.sums.val().x;
        self.nc.d.next.y = self.sums.val().y;
        // Clock 1: a', c' over the last three columns of the row, and q.
        self.mul_q.a.next =
            bit_cast::<12, 11>(self.pair.q.val().px) + bit_cast::<12, 10>(self.nc.q.val().x);
        self.mul_q.b.next =
            bit_cast::<12, 11>(self.pair.q.val().py) + bit_cast::<12, 10>(self.nc.q.val().y);
        if self.in_f.val().starts {
            self.pair.d.next.px =
                bit_cast::<11, 10>(self.pair.q.val().wx) + bit_cast::<11, 10>(self.nc.q.val().x);
            self.pair.d.next.py =
                bit_cast::<11, 10>(self.pair.q.val().wy) + bit_cast::<11, 10>(self.nc.q.val().y);
            self.pair.d.next.wx = self.nc.q.val().x;
            self.pair.d.next.wy = self.nc.q.val().y;
        }
        self.nc.d.next.q = self.mul_q.p.val();
        // Clock 2: NC, zero propagation, the held columns, statistics.
        self.mul_t.a.next = self.thr.q.val().m_prev;
        // `num` is taken with each frame's first slot at the decision (as
        // `FrameLatch` does, here in two fields of registers cleared by reset).
        if self.s2_f.q.val().valid {
            if self.s2_f.q.val().start {
                self.thr.d.next.num = self.prune_num.val();
            }
            self.ctl.d.next.in_frame = !self.s2_f.q.val().eof;
        }
        // t changes only when a frame ends; it is loaded on every slot of the
        // first four rows of each frame, long before the first centre needs
        // it, from the product of the factors registered two slots before
        // (`MulPipe`), of the registered `num` (its frame's from the frame's
        // first slot on, in the factor registers from the second, in the
        // product from the third and in `t` from the fourth: a frame's first
        // four rows hold at least 4 x `MIN_SIDE` = 28 slots).
        self.mul_t.b.next = self.thr.q.val().num;
        self.mul_t.clock.next = self.clock.val();
        self.mul_t.en.next = self.s2_f.q.val().valid & self.s2_f.q.val().top;
        if self.s2_f.q.val().valid & self.s2_f.q.val().top {
            self.thr.d.next.t = self.mul_t.p.val();
        }
        self.nc_cur.next = !self.s2_f.q.val().centre | (self.nc.q.val().q <= self.thr.q.val().t);
        // An arrival step: a pixel that starts a column of some centre (x >= 2).
        self.arrival.next = self.s2_f.q.val().starts & (self.ctl.q.val().flush == self.zero2.val());
        self.step.next = self.arrival.val() | (self.ctl.q.val().flush != self.zero2.val());
        if !self.arrival.val() {
            // Flush steps: the centre beyond the row's end is NC.
            self.nc_cur.next = true;
        }
        // Emit the oldest held column once its right neighbours are known.
        self.emit.next = self.step.val() & !self.arrival.val();
        if self.arrival.val() {
            self.emit.next = self.s2_f.q.val().emits;
        }
        if self.exact.val() {
            self.zero.next = self.held.q.val().nc1 & self.held.q.val().nc0 & self.nc_cur.val();
        } else {
            self.zero.next = self.held.q.val().nc0 & self.nc_cur.val();
        }
        self.ot.d.next.skip = false;
        // The column, unless it is zeroed or held: the oldest held column
        // (in paper mode the one Gradient Computation's output register
        // shows on a step).
        self.out.clock.next = self.clock.val();
        if self.exact.val() {
            self.out.d.next = self.older.q.val();
        } else {
            self.out.d.next = self.col.val();
        }
        self.out.en.next = self.emit.val() & !self.zero.val();
        self.out.clear.next = false;
        if self.emit.val() & !self.zero.val() {
            self.ot.d.next.zeros = false;
        }
        // The column passed on is the successor of the last one (the next
        // column of its row, or the first of the next row or frame).
        self.new_row.next = !self.ctl.q.val().started | self.ot.q.val().eol;
        self.new_frame.next = !self.ctl.q.val().started | self.ot.q.val().eof;
        self.pass.next = false;
        if self.emit.val() {
            self.ot.d.next.skip = self.zero.val();
            // Zeros are loaded once per run of zeroed columns.
            // (A synchronous clear of the output register, not a multiplexer.)
            if self.zero.val() & !self.hold.val() & !self.ot.q.val().zeros {
                self.out.clear.next = true;
                self.ot.d.next.zeros = true;
            }
            // The slot's NC flag goes with it, zeroed, held or not.
            if self.exact.val() {
                self.pass.next = self.ctl.q.val().v1;
                self.ot.d.next.nc = self.held.q.val().nc1;
            } else {
                self.pass.next = self.ctl.q.val().v0;
                self.ot.d.next.nc = self.held.q.val().nc0;
            }
        }
        self.ctl.d.next.out_v = self.pass.val();
        if self.pass.val() {
            // A row's last column leaves at its flush's last step.
            self.ctl.d.next.started = true;
            self.ot.d.next.c1 = !self.new_row.val();
            self.ot.d.next.x4 = !self.new_row.val() & self.ot.q.val().c1;
            if self.new_row.val() {
                if self.ot.q.val().ry == self.three2.val() {
                    self.ot.d.next.y4 = true;
                } else {
                    self.ot.d.next.ry = self.ot.q.val().ry + self.one2.val();
                }
            }
            if self.new_frame.val() {
                self.ot.d.next.ry = self.zero2.val();
                self.ot.d.next.y4 = false;
            }
            self.ot.d.next.start = self.new_frame.val();
            self.ot.d.next.eol = self.ctl.q.val().flush == self.one2.val();
            self.ot.d.next.eof =
                (self.ctl.q.val().flush == self.one2.val()) & self.ot.q.val().row_eof;
        }
        // Shift the held columns.
        if self.step.val() {
            self.held.d.next.nc1 = self.held.q.val().nc0;
            self.ctl.d.next.v1 = self.ctl.q.val().v0;
            if self.exact.val() {
                self.older.d.next = self.col.val();
            }
            self.held.d.next.nc0 = self.nc_cur.val();
            self.ctl.d.next.v0 = self.arrival.val();
        }
        // The row's last pixel starts the flush.
        if self.ctl.q.val().flush != self.zero2.val() {
            self.ctl.d.next.flush = self.ctl.q.val().flush - self.one2.val();
        }
        if self.arrival.val() & self.s2_f.q.val().eol {
            self.ctl.d.next.flush = self.flush_len.val();
            self.ot.d.next.row_eof = self.s2_f.q.val().eof;
        }
        // A frame that starts inside another (`sof` cut it short): the cut
        // frame's held columns and its row's flush are dropped, and the next
        // column passed on is the new frame's first, `(2, 0)`.
        if self.s2_f.q.val().valid & self.s2_f.q.val().start & self.ctl.q.val().in_frame {
            self.ctl.d.next.flush = self.zero2.val();
            self.ctl.d.next.v0 = false;
            self.ctl.d.next.v1 = false;
            self.ctl.d.next.started = false;
        }
        // Frame statistics: maximum q and pruned count over the centres,
        // cleared on the clock before the frame's first centre (so its own
        // values need no multiplexer: `q > 0`, or `q` is 0 as the maximum).
        self.lo_carry.next = self.count.q.val().count_lo == self.ones4.val();
        self.ctl.d.next.stat_load = false;
        if self.arrival.val() & self.s2_f.q.val().centre {
            // Each loads only when it changes.
            if self.nc.q.val().q > self.count.q.val().m_cur {
                self.count.d.next.m_cur = self.nc.q.val().q;
            }
            if self.nc_cur.val() {
                self.count.d.next.count_lo = self.count.q.val().count_lo + self.one4.val();
            }
            if self.nc_cur.val() & self.lo_carry.val() {
                self.count.d.next.count_hi = self.count.q.val().count_hi + self.one_hi.val();
            }
            self.ctl.d.next.stat_load = self.s2_f.q.val().eof;
        }
        // A clock after the frame's last centre, its statistics are the
        // running ones (so no multiplexer chooses `M_prev`); `t` is still
        // the frame's, since it loads only in the first four rows.
        if self.ctl.q.val().stat_load {
            self.thr.d.next.m_prev = self.count.q.val().m_cur;
            self.stat.d.next.pruned = (bit_cast::<24, 20>(self.count.q.val().count_hi) << 4)
                | bit_cast::<24, 4>(self.count.q.val().count_lo);
            self.stat.d.next.t_done = self.thr.q.val().t;
        }
        // The window's flush shift: on the clock after a row's last pixel
        // entered it (the next row's first pixel, if it comes then, is the
        // same shift; any later one enters after it).
        self.window_flush.next = self.in_f.val().valid & self.in_f.val().eol;
        self.ix_out[0].next = self.out.q.val().ix0;
        self.ix_out[1].next = self.out.q.val().ix1;
        self.ix_out[2].next = self.out.q.val().ix2;
        self.iy_out[0].next = self.out.q.val().iy0;
        self.iy_out[1].next = self.out.q.val().iy1;
        self.iy_out[2].next = self.out.q.val().iy2;
        self.tag_out.next.valid = self.ctl.q.val().out_v;
        self.tag_out.next.eol = self.ctl.q.val().out_v & self.ot.q.val().eol;
        self.tag_out.next.eof = self.ctl.q.val().out_v & self.ot.q.val().eof;
        self.tag_out.next.start = self.ctl.q.val().out_v & self.ot.q.val().start;
        self.tag_out.next.domain = self.ctl.q.val().out_v & self.ot.q.val().x4 & self.ot.q.val().y4;
        self.nc_out.next = self.ot.q.val().nc;
        self.skip_out.next = self.ot.q.val().skip;
        self.zeros_out.next = self.ot.q.val().zeros;
        self.stat_pruned.next = self.stat.q.val().pruned;
        self.stat_frame_max.next = self.thr.q.val().m_prev;
        self.stat_prune_threshold.next = bit_cast::<32, 23>(self.stat.q.val().t_done);
    }
}

// hdl_gen needs literal widths; they are these.
const _: () = assert!(
    ABSSUM_BITS == 12
        && Q_BITS == 23
        && PRUNE_T_BITS == 32
        && FRAC_NUM_BITS == 12
        && COUNT_BITS == 24
);
