//! The event FIFO: corner events and end-of-frame records leave the core
//! through a FIFO with back-pressure, and the core holds its input when the
//! FIFO could fill.
//!
//! - Inputs: a corner event (`corner_valid`, `corner_x`, `corner_y` 12 bits,
//!   `corner_score` 32 bits) or a frame end (`frame_done`, with the frame's
//!   `pruned` 24 bits, `frame_max` 23 bits and `prune_t` 32 bits, 0 for the
//!   conventional top), at most one record per clock; `ready`, the sink's
//!   `event_ready` port.
//! - Outputs, registered: `event_valid` with `event_eof` (an end-of-frame
//!   record) and the record's fields; `space`, the core's `pixel_ready`.
//! - Handshake, valid/ready with ready latency 0 (AXI4-Stream, and
//!   Avalon-ST with `readyLatency` 0): a record stays on the outputs, still,
//!   until a clock with `event_valid` and `event_ready` both high; it is
//!   taken at the end of that clock. `event_ready` is the one input port
//!   that is not registered: the handshake needs it in its own clock, and it
//!   drives only the load enable of the output register and the read
//!   pointer.
//! - Lossless: `space` (the `pixel_ready` port) is high while at most
//!   `limit` records are stored. A source honours it with ready latency 1
//!   or 2 (a pixel in clock `k + 1` or `k + 2` only after `pixel_ready` in
//!   clock `k`; the video input registers it, so latency 2), so after
//!   `space` falls at most the pixels of three more clocks enter, and
//!   each pixel in the pipeline makes at most one record: with `limit` =
//!   [`DEPTH`] minus the pipeline's latency before the FIFO minus
//!   [`MARGIN`], no record is ever dropped, however long the sink stalls
//!   (`tests/backpressure.rs`).
//! - Storage: [`EventMem`], [`DEPTH`] records of 7 columns with a
//!   combinational read (MLAB on Cyclone V: 32 x 136 bits).
//! - Latency [`LATENCY`] when the sink is ready (the record is written, then
//!   loaded into the output register in the next clock; the output
//!   registers load only then, so they hold still between records); reset
//!   empties the FIFO. The output register holds one record more than
//!   [`DEPTH`].

use super::reg::ClearDff;
use super::response::Score;
use super::tag::Coord;
use crate::params::COUNT_BITS;
use rust_hdl::prelude::*;

/// Records the FIFO holds.
pub const DEPTH: usize = 32;
/// Records beyond the pipeline's latency that may still arrive after
/// `space` falls: the pixels of the clock `pixel_ready` is read in, of the
/// clock it is registered in and of the clock the video input registers it
/// in (the wrapped tops' ready latency 2, [`super::video_in`]), the
/// frame-end record, NCDZP's end-of-row flush (two columns decided without
/// a pixel) and one spare.
pub const MARGIN: usize = 7;
/// Bits of a FIFO pointer and of the record count.
const PTR_BITS: usize = 5;

/// A FIFO pointer.
type Ptr = Bits<PTR_BITS>;
/// A count of stored records, `0 ..= DEPTH`.
type Count = Bits<{ PTR_BITS + 1 }>;
/// The pruned count of a frame.
pub type Pruned = Bits<COUNT_BITS>;
/// The maximum `q` of a frame.
pub type FrameMax = Bits<23>;

/// Clocks from a record on the input to `event_valid`, sink ready: it is
/// written at the first edge and loaded into the output register at the
/// second.
pub const LATENCY: usize = 2;

/// The event FIFO (see the module doc).
#[derive(LogicBlock)]
pub struct EventFifo {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high: empties the FIFO.
    pub reset: Signal<In, bool>,
    /// A corner event.
    pub corner_valid: Signal<In, bool>,
    /// Its column.
    pub corner_x: Signal<In, Coord>,
    /// Its row.
    pub corner_y: Signal<In, Coord>,
    /// Its score.
    pub corner_score: Signal<In, Score>,
    /// A frame ended.
    pub frame_done: Signal<In, bool>,
    /// Its NC centres.
    pub pruned: Signal<In, Pruned>,
    /// Its maximum `q`.
    pub frame_max: Signal<In, FrameMax>,
    /// The `t` it used.
    pub prune_t: Signal<In, Score>,
    /// The sink takes the record on the outputs in this clock (`event_ready`).
    pub ready: Signal<In, bool>,
    /// A record is on the outputs, until taken.
    pub event_valid: Signal<Out, bool>,
    /// The record is a frame end.
    pub event_eof: Signal<Out, bool>,
    /// Corner column.
    pub event_x: Signal<Out, Coord>,
    /// Corner row.
    pub event_y: Signal<Out, Coord>,
    /// Corner score.
    pub event_score: Signal<Out, Score>,
    /// Frame end: NC centres.
    pub event_pruned: Signal<Out, Pruned>,
    /// Frame end: maximum `q`.
    pub event_frame_max: Signal<Out, FrameMax>,
    /// Frame end: the `t` used.
    pub event_prune_t: Signal<Out, Score>,
    /// Room for the records of a pixel accepted now (`pixel_ready`).
    pub space: Signal<Out, bool>,
    mem: EventMem,
    wr: ClearDff<Ptr>,
    rd: ClearDff<Ptr>,
    count: ClearDff<Count>,
    count_next: Signal<Local, Count>,
    /// A record is stored (`count != 0`, registered): the read enable is
    /// one LUT of three registers and `ready`.
    nonempty: ClearDff<bool>,
    push: Signal<Local, bool>,
    pop: Signal<Local, bool>,
    o_valid: ClearDff<bool>,
    o_eof: DFF<bool>,
    o_x: DFF<Coord>,
    o_y: DFF<Coord>,
    o_score: DFF<Score>,
    o_pruned: DFF<Pruned>,
    o_max: DFF<FrameMax>,
    o_t: DFF<Score>,
    space_r: DFF<bool>,
    one_ptr: Constant<Ptr>,
    one_count: Constant<Count>,
    limit: Constant<Count>,
    /// `limit + 1`: `space` is decided from the stored count and the
    /// clock's push and pop, not from the next count (a shorter path).
    limit_p1: Constant<Count>,
}

impl EventFifo {
    /// The FIFO of a top level whose pipeline takes `latency` clocks from a
    /// pixel to the record it completes on the FIFO's input (see the module
    /// doc for the limit).
    pub fn new(latency: usize) -> Self {
        assert!(latency + MARGIN < DEPTH, "the FIFO is too shallow");
        Self {
            clock: Default::default(),
            reset: Default::default(),
            corner_valid: Default::default(),
            corner_x: Default::default(),
            corner_y: Default::default(),
            corner_score: Default::default(),
            frame_done: Default::default(),
            pruned: Default::default(),
            frame_max: Default::default(),
            prune_t: Default::default(),
            ready: Default::default(),
            event_valid: Default::default(),
            event_eof: Default::default(),
            event_x: Default::default(),
            event_y: Default::default(),
            event_score: Default::default(),
            event_pruned: Default::default(),
            event_frame_max: Default::default(),
            event_prune_t: Default::default(),
            space: Default::default(),
            mem: Default::default(),
            wr: Default::default(),
            rd: Default::default(),
            count: Default::default(),
            count_next: Default::default(),
            nonempty: Default::default(),
            push: Default::default(),
            pop: Default::default(),
            o_valid: Default::default(),
            o_eof: Default::default(),
            o_x: Default::default(),
            o_y: Default::default(),
            o_score: Default::default(),
            o_pruned: Default::default(),
            o_max: Default::default(),
            o_t: Default::default(),
            space_r: Default::default(),
            one_ptr: Constant::new(1.into()),
            one_count: Constant::new(1.into()),
            limit: Constant::new(((DEPTH - latency - MARGIN) as u64).into()),
            limit_p1: Constant::new(((DEPTH - latency - MARGIN + 1) as u64).into()),
        }
    }
}

impl Logic for EventFifo {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, wr, rd, count, o_valid, o_eof, o_x, o_y, o_score, o_pruned, o_max, o_t,
            space_r, nonempty
        );
        self.wr.clear.next = self.reset.val();
        self.rd.clear.next = self.reset.val();
        self.count.clear.next = self.reset.val();
        self.nonempty.clear.next = self.reset.val();
        self.o_valid.clear.next = self.reset.val();
        // Write: one record per clock at most.
        self.push.next = self.corner_valid.val() | self.frame_done.val();
        self.mem.clock.next = self.clock.val();
        self.mem.write_enable.next = self.push.val();
        self.mem.write_address.next = self.wr.q.val();
        self.mem.w_eof.next = self.frame_done.val();
        self.mem.w_x.next = self.corner_x.val();
        self.mem.w_y.next = self.corner_y.val();
        self.mem.w_score.next = self.corner_score.val();
        self.mem.w_pruned.next = self.pruned.val();
        self.mem.w_max.next = self.frame_max.val();
        self.mem.w_t.next = self.prune_t.val();
        if self.push.val() {
            self.wr.d.next = self.wr.q.val() + self.one_ptr.val();
        }
        // Read: the oldest record into the output register, when that is
        // empty or the sink takes its record in this clock.
        self.mem.read_address.next = self.rd.q.val();
        self.pop.next = (!self.o_valid.q.val() | self.ready.val()) & self.nonempty.q.val();
        self.o_valid.d.next = self.pop.val() | (self.o_valid.q.val() & !self.ready.val());
        if self.pop.val() {
            self.o_eof.d.next = self.mem.r_eof.val();
            self.o_x.d.next = self.mem.r_x.val();
            self.o_y.d.next = self.mem.r_y.val();
            self.o_score.d.next = self.mem.r_score.val();
            self.o_pruned.d.next = self.mem.r_pruned.val();
            self.o_max.d.next = self.mem.r_max.val();
            self.o_t.d.next = self.mem.r_t.val();
            self.rd.d.next = self.rd.q.val() + self.one_ptr.val();
        }
        self.count_next.next = self.count.q.val();
        if self.push.val() & !self.pop.val() {
            self.count_next.next = self.count.q.val() + self.one_count.val();
        }
        if !self.push.val() & self.pop.val() {
            self.count_next.next = self.count.q.val() - self.one_count.val();
        }
        self.count.d.next = self.count_next.val();
        // `count_next != 0`, from `count` itself.
        self.nonempty.d.next = self.push.val()
            | (self.count.q.val() > self.one_count.val())
            | ((self.count.q.val() == self.one_count.val()) & !self.pop.val());
        // `count_next <= limit`, compared on `count` itself.
        self.space_r.d.next = self.count.q.val() <= self.limit.val();
        if self.push.val() & !self.pop.val() {
            self.space_r.d.next = self.count.q.val() < self.limit.val();
        }
        if !self.push.val() & self.pop.val() {
            self.space_r.d.next = self.count.q.val() <= self.limit_p1.val();
        }
        if self.reset.val() {
            self.space_r.d.next = true;
        }
        self.event_valid.next = self.o_valid.q.val();
        self.event_eof.next = self.o_eof.q.val();
        self.event_x.next = self.o_x.q.val();
        self.event_y.next = self.o_y.q.val();
        self.event_score.next = self.o_score.q.val();
        self.event_pruned.next = self.o_pruned.q.val();
        self.event_frame_max.next = self.o_max.q.val();
        self.event_prune_t.next = self.o_t.q.val();
        self.space.next = self.space_r.q.val();
    }
}

/// One stored record, column by column.
type Record = (bool, Coord, Coord, Score, Pruned, FrameMax, Score);

/// [`DEPTH`] records in seven columns: registered write, combinational
/// read (the shape that becomes MLAB memory on Cyclone V).
#[derive(LogicBlock)]
pub struct EventMem {
    /// The write clock.
    pub clock: Signal<In, Clock>,
    /// Write the record in this clock.
    pub write_enable: Signal<In, bool>,
    /// Where.
    pub write_address: Signal<In, Ptr>,
    /// Which record to read (combinationally).
    pub read_address: Signal<In, Ptr>,
    /// Record to write: eof.
    pub w_eof: Signal<In, bool>,
    /// Record to write: x.
    pub w_x: Signal<In, Coord>,
    /// Record to write: y.
    pub w_y: Signal<In, Coord>,
    /// Record to write: score.
    pub w_score: Signal<In, Score>,
    /// Record to write: pruned.
    pub w_pruned: Signal<In, Pruned>,
    /// Record to write: max.
    pub w_max: Signal<In, FrameMax>,
    /// Record to write: t.
    pub w_t: Signal<In, Score>,
    /// Record read: eof.
    pub r_eof: Signal<Out, bool>,
    /// Record read: x.
    pub r_x: Signal<Out, Coord>,
    /// Record read: y.
    pub r_y: Signal<Out, Coord>,
    /// Record read: score.
    pub r_score: Signal<Out, Score>,
    /// Record read: pruned.
    pub r_pruned: Signal<Out, Pruned>,
    /// Record read: max.
    pub r_max: Signal<Out, FrameMax>,
    /// Record read: t.
    pub r_t: Signal<Out, Score>,
    _mem: Vec<Record>,
}

impl Default for EventMem {
    fn default() -> Self {
        Self {
            clock: Default::default(),
            write_enable: Default::default(),
            write_address: Default::default(),
            read_address: Default::default(),
            w_eof: Default::default(),
            w_x: Default::default(),
            w_y: Default::default(),
            w_score: Default::default(),
            w_pruned: Default::default(),
            w_max: Default::default(),
            w_t: Default::default(),
            r_eof: Default::default(),
            r_x: Default::default(),
            r_y: Default::default(),
            r_score: Default::default(),
            r_pruned: Default::default(),
            r_max: Default::default(),
            r_t: Default::default(),
            _mem: vec![Default::default(); DEPTH],
        }
    }
}

impl Logic for EventMem {
    fn update(&mut self) {
        if self.clock.pos_edge() && self.write_enable.val() {
            self._mem[self.write_address.val().index()] = (
                self.w_eof.val(),
                self.w_x.val(),
                self.w_y.val(),
                self.w_score.val(),
                self.w_pruned.val(),
                self.w_max.val(),
                self.w_t.val(),
            );
        }
        let r = self._mem[self.read_address.val().index()];
        self.r_eof.next = r.0;
        self.r_x.next = r.1;
        self.r_y.next = r.2;
        self.r_score.next = r.3;
        self.r_pruned.next = r.4;
        self.r_max.next = r.5;
        self.r_t.next = r.6;
    }

    fn connect(&mut self) {
        self.r_eof.connect();
        self.r_x.connect();
        self.r_y.connect();
        self.r_score.connect();
        self.r_pruned.connect();
        self.r_max.connect();
        self.r_t.connect();
    }

    fn hdl(&self) -> Verilog {
        let cols = [
            ("eof", 1),
            ("x", 12),
            ("y", 12),
            ("score", 32),
            ("pruned", COUNT_BITS),
            ("max", 23),
            ("t", 32),
        ];
        // The words and the read wires are not counted by Verilator's
        // toggle coverage: the native probe sees only the ports.
        let mut v = String::from("/*verilator coverage_off*/\n");
        for (c, w) in cols {
            v += &format!("reg [{}:0] mem_{c} [0:{}];\n", w - 1, DEPTH - 1);
            v += &format!("wire [{}:0] read_{c} = mem_{c}[read_address];\n", w - 1);
        }
        v += "/*verilator coverage_on*/\nalways @(posedge clock) begin\n   if (write_enable) begin\n";
        for (c, _) in cols {
            v += &format!("      mem_{c}[write_address] <= w_{c};\n");
        }
        v += "   end\nend\nalways @(*) begin\n";
        for (c, _) in cols {
            v += &format!("   r_{c} = read_{c};\n");
        }
        v += "end\n";
        Verilog::Custom(v)
    }
}
