//! Row buffers and the 5x3 pixel window (feeds Gradient Computation).
//!
//! - Input: `pixel` (8-bit unsigned) with its `tag_in` (trigger `(x, y)`).
//! - Storage: four row buffers ([`LineRam`], 8 bits, as deep as the build's
//!   maximum width: one M10K each up to 1024 pixels, two up to 2048). Row buffer
//!   `k` holds row `y-1-k`; a pixel read from buffer `k` is written to buffer
//!   `k+1` at the same address when it comes out of the RAM's output
//!   register, the incoming pixel to buffer 0 one clock after it enters.
//! - Output: `window[r * 3 + c]`, rows `r = 0..5` are image rows `y-4 ..= y`,
//!   columns `c = 0..3` are image columns `x-2 ..= x`, of the trigger
//!   `(x, y)` in `tag_out`. The window shifts by one column per valid pixel
//!   and on a clock with `flush` high (the proposed tops' row-end flush of
//!   NCDZP's held pixel column: the column that enters then is meaningless
//!   and older than the next row's first pixel; the conventional top ties
//!   it low), and holds otherwise; `shift` says it shifts in this clock. `column_in` is the column that
//!   enters it in the next clock (NCDZP's lookahead in the proposed tops).
//! - Latency 3: clocks 1 and 2 read the row buffers (registered read and
//!   output register), clock 3 shifts the column into the window registers.
//! - Border rule: none here. Near the left edge the window still holds
//!   columns of the previous row, in the first four rows older rows or
//!   unwritten words; every result computed from those lies outside the
//!   centre domain and is masked downstream, so no decision reads them.

use super::ram::{self, LineRam};
use super::tag::{Tag, TagFields, TagPipe};
use super::{Part, Parts};
use crate::params::PIXEL_BITS;
use rust_hdl::prelude::*;

/// A gray pixel.
pub type Pixel = Bits<PIXEL_BITS>;

/// Clocks from a pixel on the input to its window on the output.
pub const LATENCY: usize = 1 + ram::LATENCY;

/// The sub-blocks that are not plain data path (see [`Part`]).
pub const PARTS: Parts = &[
    ("rows", Part::Ram),
    ("tags", Part::Control),
    ("in_xy", Part::Control),
    ("tap0_xy", Part::Control),
    ("tap1_xy", Part::Control),
];

/// Row buffers and the 5x3 pixel window.
#[derive(LogicBlock)]
pub struct RowWindow {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high.
    pub reset: Signal<In, bool>,
    /// The incoming pixel.
    pub pixel: Signal<In, Pixel>,
    /// Its tag (valid, x, y).
    pub tag_in: Signal<In, Tag>,
    /// The 5x3 window, `[row * 3 + col]`, oldest row and column first.
    pub window: [Signal<Out, Pixel>; 15],
    /// Tag of the trigger pixel of `window`.
    pub tag_out: Signal<Out, Tag>,
    /// The column that shifts into the window (rows `y-4 ..= y`, as
    /// column 2) when `tag_out` is valid in the next clock: NCDZP's
    /// lookahead. Otherwise meaningless.
    pub column_in: [Signal<Out, Pixel>; 5],
    /// Shift the window in this clock without a pixel (NCDZP's row-end
    /// flush, see the module doc).
    pub flush: Signal<In, bool>,
    /// The window shifts in this clock (a valid pixel, or `flush`).
    pub shift: Signal<Out, bool>,
    rows: [LineRam<Pixel>; 4],
    /// The pixel one and two clocks later (beside its column's read).
    pixel_d: [DFF<Pixel>; 2],
    win: [DFF<Pixel>; 15],
    tags: TagPipe<LATENCY>,
    /// Columns of the entering slot and of the slots written to row
    /// buffer 0 and to the others.
    in_xy: TagFields,
    tap0_xy: TagFields,
    tap1_xy: TagFields,
}

impl RowWindow {
    /// The stage for rows of up to `max_width` pixels (the depth of its
    /// row buffers).
    pub fn new(max_width: usize) -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            pixel: Default::default(),
            tag_in: Default::default(),
            window: std::array::from_fn(|_| Default::default()),
            column_in: Default::default(),
            tag_out: Default::default(),
            flush: Default::default(),
            shift: Default::default(),
            rows: std::array::from_fn(|_| LineRam::new(max_width)),
            pixel_d: Default::default(),
            win: std::array::from_fn(|_| Default::default()),
            tags: Default::default(),
            in_xy: Default::default(),
            tap0_xy: Default::default(),
            tap1_xy: Default::default(),
        }
    }
}

impl Logic for RowWindow {
    #[hdl_gen]
    fn update(&mut self) {
        self.tags.clock.next = self.clock.val();
        self.tags.reset.next = self.reset.val();
        self.tags.tag_in.next = self.tag_in.val();
        self.in_xy.tag.next = self.tag_in.val();
        self.tap0_xy.tag.next = self.tags.taps[0].val();
        self.tap1_xy.tag.next = self.tags.taps[1].val();
        for i in 0..2 {
            self.pixel_d[i].clock.next = self.clock.val();
        }
        self.pixel_d[0].d.next = self.pixel.val();
        self.pixel_d[1].d.next = self.pixel_d[0].q.val();
        // Clocks 1 and 2: read column x of the rows above; the pixel goes
        // to buffer 0 in clock 1, each buffer's word to the next in clock 2.
        for k in 0..4 {
            self.rows[k].clock.next = self.clock.val();
            self.rows[k].read_address.next = self.in_xy.x.val();
        }
        self.rows[0].write_address.next = self.tap0_xy.x.val();
        self.rows[0].write_enable.next = self.tags.taps[0].val().get_bit(0);
        self.rows[0].write_data.next = self.pixel_d[0].q.val();
        for k in 1..4 {
            self.rows[k].write_address.next = self.tap1_xy.x.val();
            self.rows[k].write_enable.next = self.tags.taps[1].val().get_bit(0);
            self.rows[k].write_data.next = self.rows[k - 1].read_data.val();
        }
        // Clock 3: shift the column (rows y-4 ..= y) into the window.
        for i in 0..15 {
            self.win[i].clock.next = self.clock.val();
            self.win[i].d.next = self.win[i].q.val();
        }
        self.shift.next = self.tags.taps[1].val().get_bit(0) | self.flush.val();
        if self.shift.val() {
            for r in 0..5 {
                self.win[r * 3].d.next = self.win[r * 3 + 1].q.val();
                self.win[r * 3 + 1].d.next = self.win[r * 3 + 2].q.val();
            }
            self.win[2].d.next = self.rows[3].read_data.val();
            self.win[5].d.next = self.rows[2].read_data.val();
            self.win[8].d.next = self.rows[1].read_data.val();
            self.win[11].d.next = self.rows[0].read_data.val();
            self.win[14].d.next = self.pixel_d[1].q.val();
        }
        for i in 0..15 {
            self.window[i].next = self.win[i].q.val();
        }
        self.column_in[0].next = self.rows[3].read_data.val();
        self.column_in[1].next = self.rows[2].read_data.val();
        self.column_in[2].next = self.rows[1].read_data.val();
        self.column_in[3].next = self.rows[0].read_data.val();
        self.column_in[4].next = self.pixel_d[1].q.val();
        self.tag_out.next = self.tags.taps[2].val();
    }
}
