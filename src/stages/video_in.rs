//! Video input: an Avalon-ST Video or AXI4-Stream video sink in front of a
//! core, turning packets and lines into the core's pixels, sizes and
//! settings, and keeping the core in step when the input breaks the rules.
//!
//! - Input beats: `data` 8 bits (one gray pixel, or in an Avalon packet's
//!   first beat the packet type in bits 3..0), `valid`, `first` and `last`
//!   (Avalon: `startofpacket`, `endofpacket`; AXI4-Stream: `TUSER[0]` start
//!   of frame, `TLAST` end of line), all registered on entry. `ready` out
//!   comes from a register.
//!   - Avalon-ST (ready latency 1): a source presents a beat only in a
//!     clock after one with `ready` high; every beat with `valid` is taken.
//!   - AXI4-Stream (ready latency 0): a beat is taken in a clock with
//!     `valid` and `ready` both high.
//! - The taken beats enter a FIFO of [`DEPTH`] beats (a shift register,
//!   its head always the first entry, so the state machine reads
//!   registers); `ready` is high while
//!   at most `DEPTH - 2` are stored, which leaves room for the two beats
//!   that can still arrive after it falls (the one in the input register
//!   and the one in flight), so no beat is ever lost.
//! - Avalon-ST Video packets: type 0 is a video packet, its beats after the
//!   header are the frame's pixels in raster order; type 0xF a control
//!   packet, whose nine beats after the header carry the width (four
//!   nibbles, most significant first), the height (four) and the
//!   interlacing nibble (ignored) in bits 3..0; it sets the size of the
//!   frames that follow, if each side lies in `7 ..=` the core's maximum
//!   (else, or if the packet is cut short, it counts in `err_control` and
//!   changes nothing). Other packet types are skipped to their end.
//! - AXI4-Stream video: a frame starts with the beat with `TUSER`; its size
//!   comes from the `set_width` and `set_height` inputs (the registers).
//! - Frame start: the first beat of a frame (Avalon: a video header;
//!   AXI4-Stream: a `TUSER` beat) takes the size and the settings
//!   (`set_threshold`, `set_num`, `set_enable`), held to the frame's end:
//!   a register write takes effect at the next frame start. A frame that
//!   starts while `set_enable` is low is consumed and dropped.
//! - Broken input, counted with a one-clock pulse and recovered from at the
//!   next start of frame:
//!   - `err_short`: a line ends early (`TLAST` before the row's last
//!     pixel), a video packet ends early, or a new frame or packet starts
//!     inside a frame;
//!   - `err_long`: a line does not end at the row's last pixel (no `TLAST`),
//!     or a video packet goes on past the frame's last pixel.
//! - After a broken line or packet, the rest of the frame goes to the core as zero pixels,
//!   so the core finishes it (its frame-end record and statistics keep
//!   their order); beats up to the next start of frame are dropped.
//! - Output to the core, registered: `pixel`, `pixel_valid`, `sof` (at
//!   `(0, 0)`), the frame's `width`, `height`, `threshold` and `prune_num`.
//!   `core_ready` (the core's `pixel_ready`) is registered on entry like
//!   the beats, so a pixel goes out two clocks after a clock with it high
//!   at the earliest (ready latency 2: the event FIFO's [`MARGIN`] counts
//!   the clock of that register).
//! - Latency: 3 clocks from a beat on the ports to its pixel on the core's
//!   inputs when the core is ready (input register, FIFO, output register).
//! - Reset (synchronous, active high): empties the FIFO, waits for a start
//!   of frame, and sets the Avalon size to the core's maximum.

use super::boundary::Num;
#[cfg(doc)]
use super::events::MARGIN;
use super::response::Score;
use super::tag::{Coord, Size};
use super::window::Pixel;
use crate::params::{COORD_BITS, SIZE_BITS};
use rust_hdl::prelude::*;

/// Beats the input FIFO holds.
pub const DEPTH: usize = 4;
/// Clocks from a beat on the ports to its pixel on the core's inputs.
pub const LATENCY: usize = 3;

/// A count of stored beats, `0 ..= DEPTH`.
type Count = Bits<3>;
/// A size field of a control packet.
type Field = Bits<16>;

/// Where the parser is.
#[derive(Copy, Clone, PartialEq, Eq, Debug, LogicState)]
pub enum State {
    /// Between frames: beats are dropped until a start of frame.
    Idle,
    /// In a frame: beats are pixels.
    Video,
    /// In an Avalon control packet.
    Control,
    /// Dropping an Avalon packet to its end.
    Skip,
    /// Finishing a broken frame with zero pixels.
    Pad,
}

/// The video input (see the module doc).
#[derive(LogicBlock)]
pub struct VideoIn {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high (already registered).
    pub reset: Signal<In, bool>,
    /// Beat: pixel, or packet type in bits 3..0.
    pub data: Signal<In, Pixel>,
    /// Beat: valid.
    pub valid: Signal<In, bool>,
    /// Beat: start of packet (Avalon) or frame (`TUSER`).
    pub first: Signal<In, bool>,
    /// Beat: end of packet (Avalon) or line (`TLAST`).
    pub last: Signal<In, bool>,
    /// The sink takes beats (see the module doc for the ready latency).
    pub ready: Signal<Out, bool>,
    /// Frames are processed (else dropped), from the next frame start.
    pub set_enable: Signal<In, bool>,
    /// AXI4-Stream: the size of the frames from the next frame start.
    pub set_width: Signal<In, Size>,
    /// AXI4-Stream: the size of the frames from the next frame start.
    pub set_height: Signal<In, Size>,
    /// The threshold from the next frame start.
    pub set_threshold: Signal<In, Score>,
    /// The pruning numerator from the next frame start.
    pub set_num: Signal<In, Num>,
    /// The core's `pixel_ready`.
    pub core_ready: Signal<In, bool>,
    /// To the core: pixel.
    pub pixel: Signal<Out, Pixel>,
    /// To the core: pixel valid.
    pub pixel_valid: Signal<Out, bool>,
    /// To the core: start of frame.
    pub sof: Signal<Out, bool>,
    /// To the core: the frame's width.
    pub width: Signal<Out, Size>,
    /// To the core: the frame's height.
    pub height: Signal<Out, Size>,
    /// To the core: the frame's threshold.
    pub threshold: Signal<Out, Score>,
    /// To the core: the frame's pruning numerator.
    pub prune_num: Signal<Out, Num>,
    /// Avalon: the size the last valid control packet set.
    pub packet_width: Signal<Out, Size>,
    /// Avalon: the size the last valid control packet set.
    pub packet_height: Signal<Out, Size>,
    /// A frame started (one clock).
    pub started: Signal<Out, bool>,
    /// A short line or packet (one clock).
    pub err_short: Signal<Out, bool>,
    /// A long line or packet (one clock).
    pub err_long: Signal<Out, bool>,
    /// A bad control packet (one clock).
    pub err_control: Signal<Out, bool>,
    in_data: DFF<Pixel>,
    in_valid: DFF<bool>,
    in_first: DFF<bool>,
    in_last: DFF<bool>,
    ready_r: DFF<bool>,
    /// The core's `pixel_ready`, registered on entry like the beats: the
    /// emit that moves the FIFO and the position starts from a register
    /// beside them, not from the core's event FIFO across the chip.
    core_ready_r: DFF<bool>,
    fifo_data: [DFF<Pixel>; DEPTH],
    fifo_first: [DFF<bool>; DEPTH],
    fifo_last: [DFF<bool>; DEPTH],
    count: DFF<Count>,
    /// `count != 0`, decided from the next count (so the FIFO's "a beat
    /// is there" reads one register, not a compare of the count).
    have_r: DFF<bool>,
    count_next: Signal<Local, Count>,
    /// The entry a pushed beat goes into without a pop, and with one: both
    /// decided from the count alone, so the late `pop` only chooses.
    slot: Signal<Local, Count>,
    slot_pop: Signal<Local, Count>,
    /// `have_r` and `ready_r` of each next count (kept, one more, one less),
    /// from the count alone (a kept count keeps `have_r`).
    have_less: Signal<Local, bool>,
    ready_keep: Signal<Local, bool>,
    ready_more: Signal<Local, bool>,
    ready_less: Signal<Local, bool>,
    push: Signal<Local, bool>,
    pop: Signal<Local, bool>,
    have: Signal<Local, bool>,
    h_data: Signal<Local, Pixel>,
    h_first: Signal<Local, bool>,
    h_last: Signal<Local, bool>,
    state: DFF<State>,
    /// The next pixel's column and row, 0 between frames; the column is
    /// also 0 while `eol_r` marks the row's last one.
    x: DFF<Coord>,
    y: DFF<Coord>,
    last_x: DFF<Coord>,
    last_y: DFF<Coord>,
    /// `x == last_x` and `x == y == 0`, kept as registers beside the
    /// position (set at a frame start and at each pixel sent, from the
    /// compares of the next position): the state machine reads them, not
    /// the compares.
    eol_r: DFF<bool>,
    /// `y == last_y` of the last clock, compared on every clock: `y` and
    /// `last_y` change only at a row's end and a frame's start, and it is
    /// read only with `eol_r`, at the end of the next row (at least seven
    /// pixels later), so it needs no enable from the pixels sent.
    lasty_r: DFF<bool>,
    at_start_r: DFF<bool>,
    x_inc: Signal<Local, Coord>,
    y_inc: Signal<Local, Coord>,
    eol: Signal<Local, bool>,
    eof: Signal<Local, bool>,
    emit: Signal<Local, bool>,
    /// Between frames (the state register decoded).
    idle: Signal<Local, bool>,
    at_start: Signal<Local, bool>,
    start_frame: Signal<Local, bool>,
    emit_pixel: Signal<Local, Pixel>,
    nib: DFF<Bits<4>>,
    cw: DFF<Field>,
    ch: DFF<Field>,
    /// A control packet's width and height so far, shifted by the beat in
    /// the head, and whether each lies in `7 ..=` the maximum: registers
    /// loaded with `cw`, `ch`, so the packet's last beat reads them.
    cw_next: Signal<Local, Field>,
    ch_next: Signal<Local, Field>,
    cw_ok: DFF<bool>,
    ch_ok: DFF<bool>,
    pkt_w: DFF<Size>,
    pkt_h: DFF<Size>,
    new_w: Signal<Local, Size>,
    new_h: Signal<Local, Size>,
    o_pixel: DFF<Pixel>,
    o_valid: DFF<bool>,
    o_sof: DFF<bool>,
    o_width: DFF<Size>,
    o_height: DFF<Size>,
    o_t: DFF<Score>,
    o_num: DFF<Num>,
    o_started: DFF<bool>,
    o_short: DFF<bool>,
    o_long: DFF<bool>,
    o_control: DFF<bool>,
    avalon: Constant<bool>,
    max_w: Constant<Field>,
    max_h: Constant<Field>,
    max_w_size: Constant<Size>,
    max_h_size: Constant<Size>,
    min_side: Constant<Field>,
    one_size: Constant<Size>,
    zero_coord: Constant<Coord>,
    one_coord: Constant<Coord>,
    one_count: Constant<Count>,
    zero_count: Constant<Count>,
    room: Constant<Count>,
    zero_nib: Constant<Bits<4>>,
    one_nib: Constant<Bits<4>>,
    last_nib: Constant<Bits<4>>,
    control_type: Constant<Bits<4>>,
    zero_pixel: Constant<Pixel>,
}

impl VideoIn {
    /// An Avalon-ST Video (`avalon`) or AXI4-Stream sink for a core that
    /// takes frames of up to `max_width x max_height`.
    pub fn new(avalon: bool, max_width: usize, max_height: usize) -> Self {
        let (w, h) = (max_width as u64, max_height as u64);
        Self {
            clock: Default::default(),
            reset: Default::default(),
            data: Default::default(),
            valid: Default::default(),
            first: Default::default(),
            last: Default::default(),
            ready: Default::default(),
            set_enable: Default::default(),
            set_width: Default::default(),
            set_height: Default::default(),
            set_threshold: Default::default(),
            set_num: Default::default(),
            core_ready: Default::default(),
            pixel: Default::default(),
            pixel_valid: Default::default(),
            sof: Default::default(),
            width: Default::default(),
            height: Default::default(),
            threshold: Default::default(),
            prune_num: Default::default(),
            packet_width: Default::default(),
            packet_height: Default::default(),
            started: Default::default(),
            err_short: Default::default(),
            err_long: Default::default(),
            err_control: Default::default(),
            in_data: Default::default(),
            in_valid: Default::default(),
            in_first: Default::default(),
            in_last: Default::default(),
            ready_r: Default::default(),
            core_ready_r: Default::default(),
            fifo_data: Default::default(),
            fifo_first: Default::default(),
            fifo_last: Default::default(),
            count: Default::default(),
            have_r: Default::default(),
            count_next: Default::default(),
            slot: Default::default(),
            slot_pop: Default::default(),
            have_less: Default::default(),
            ready_keep: Default::default(),
            ready_more: Default::default(),
            ready_less: Default::default(),
            push: Default::default(),
            pop: Default::default(),
            have: Default::default(),
            h_data: Default::default(),
            h_first: Default::default(),
            h_last: Default::default(),
            state: Default::default(),
            x: Default::default(),
            y: Default::default(),
            last_x: Default::default(),
            last_y: Default::default(),
            eol_r: Default::default(),
            lasty_r: Default::default(),
            at_start_r: Default::default(),
            x_inc: Default::default(),
            y_inc: Default::default(),
            eol: Default::default(),
            eof: Default::default(),
            emit: Default::default(),
            idle: Default::default(),
            at_start: Default::default(),
            start_frame: Default::default(),
            emit_pixel: Default::default(),
            nib: Default::default(),
            cw: Default::default(),
            ch: Default::default(),
            cw_next: Default::default(),
            ch_next: Default::default(),
            cw_ok: Default::default(),
            ch_ok: Default::default(),
            pkt_w: Default::default(),
            pkt_h: Default::default(),
            new_w: Default::default(),
            new_h: Default::default(),
            o_pixel: Default::default(),
            o_valid: Default::default(),
            o_sof: Default::default(),
            o_width: Default::default(),
            o_height: Default::default(),
            o_t: Default::default(),
            o_num: Default::default(),
            o_started: Default::default(),
            o_short: Default::default(),
            o_long: Default::default(),
            o_control: Default::default(),
            avalon: Constant::new(avalon),
            max_w: Constant::new(w.into()),
            max_h: Constant::new(h.into()),
            max_w_size: Constant::new(w.into()),
            max_h_size: Constant::new(h.into()),
            min_side: Constant::new(7.into()),
            one_size: Constant::new(1.into()),
            zero_coord: Constant::new(0.into()),
            one_coord: Constant::new(1.into()),
            one_count: Constant::new(1.into()),
            zero_count: Constant::new(0.into()),
            room: Constant::new(((DEPTH - 2) as u64).into()),
            zero_nib: Constant::new(0.into()),
            one_nib: Constant::new(1.into()),
            last_nib: Constant::new(8.into()),
            control_type: Constant::new(15.into()),
            zero_pixel: Constant::new(0.into()),
        }
    }
}

impl Logic for VideoIn {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, in_data, in_valid, in_first, in_last, ready_r, count, have_r, state, x, y,
            last_x, last_y, eol_r, lasty_r, at_start_r, nib, cw, ch, cw_ok, ch_ok, pkt_w, pkt_h,
            o_pixel, o_valid, o_sof, o_width, o_height, o_t, o_num, o_started, o_short, o_long,
            o_control
        );
        self.core_ready_r.clock.next = self.clock.val();
        for i in 0..DEPTH {
            self.fifo_data[i].clock.next = self.clock.val();
            self.fifo_first[i].clock.next = self.clock.val();
            self.fifo_last[i].clock.next = self.clock.val();
            self.fifo_data[i].d.next = self.fifo_data[i].q.val();
            self.fifo_first[i].d.next = self.fifo_first[i].q.val();
            self.fifo_last[i].d.next = self.fifo_last[i].q.val();
        }
        // Input registers: a beat is taken with valid (Avalon) or with
        // valid and ready (AXI4-Stream).
        self.in_data.d.next = self.data.val();
        self.in_first.d.next = self.first.val();
        self.in_last.d.next = self.last.val();
        if self.avalon.val() {
            self.in_valid.d.next = self.valid.val();
        } else {
            self.in_valid.d.next = self.valid.val() & self.ready_r.q.val();
        }
        self.core_ready_r.d.next = self.core_ready.val();
        // The FIFO: its head is entry 0, a register.
        self.push.next = self.in_valid.q.val();
        self.h_data.next = self.fifo_data[0].q.val();
        self.h_first.next = self.fifo_first[0].q.val();
        self.h_last.next = self.fifo_last[0].q.val();
        self.cw_next.next =
            (self.cw.q.val() << 4) | bit_cast::<16, 4>(self.h_data.val().get_bits::<4>(0));
        self.ch_next.next =
            (self.ch.q.val() << 4) | bit_cast::<16, 4>(self.h_data.val().get_bits::<4>(0));
        self.have.next = self.have_r.q.val();
        // The frame's position.
        self.eol.next = self.eol_r.q.val();
        self.eof.next = self.eol_r.q.val() & self.lasty_r.q.val();
        self.at_start.next = self.at_start_r.q.val();
        // The size a frame starting now takes.
        if self.avalon.val() {
            self.new_w.next = self.pkt_w.q.val();
            self.new_h.next = self.pkt_h.q.val();
        } else {
            self.new_w.next = self.set_width.val();
            self.new_h.next = self.set_height.val();
        }
        self.pop.next = false;
        self.emit.next = false;
        self.idle.next = false;
        self.start_frame.next = false;
        self.emit_pixel.next = self.h_data.val();
        self.o_short.d.next = false;
        self.o_long.d.next = false;
        self.o_control.d.next = false;
        match self.state.q.val() {
            State::Idle => {
                self.idle.next = true;
                if self.have.val() {
                    if self.h_first.val() {
                        if self.avalon.val() {
                            // A packet header: its type.
                            self.pop.next = true;
                            self.nib.d.next = self.zero_nib.val();
                            if !self.h_last.val() {
                                if self.h_data.val().get_bits::<4>(0) == self.zero_nib.val() {
                                    if self.set_enable.val() {
                                        self.start_frame.next = true;
                                    } else {
                                        self.state.d.next = State::Skip;
                                    }
                                } else if self.h_data.val().get_bits::<4>(0)
                                    == self.control_type.val()
                                {
                                    self.state.d.next = State::Control;
                                } else {
                                    self.state.d.next = State::Skip;
                                }
                            }
                        } else if self.set_enable.val() {
                            // TUSER: the frame's first pixel, taken in Video.
                            self.start_frame.next = true;
                        } else {
                            self.pop.next = true;
                        }
                    } else {
                        self.pop.next = true;
                    }
                }
            }
            State::Video => {
                if self.have.val() & self.h_first.val() & (self.avalon.val() | !self.at_start.val())
                {
                    // A new frame or packet inside this one (an AXI4-Stream
                    // frame's own first pixel carries TUSER).
                    self.o_short.d.next = true;
                    self.state.d.next = State::Pad;
                } else if self.have.val() & self.core_ready_r.q.val() {
                    self.pop.next = true;
                    self.emit.next = true;
                    if self.avalon.val() {
                        if self.eof.val() {
                            if self.h_last.val() {
                                self.state.d.next = State::Idle;
                            } else {
                                self.o_long.d.next = true;
                                self.state.d.next = State::Skip;
                            }
                        } else if self.h_last.val() {
                            self.o_short.d.next = true;
                            self.state.d.next = State::Pad;
                        }
                    } else if self.eol.val() {
                        if !self.h_last.val() {
                            self.o_long.d.next = true;
                        }
                        if self.eof.val() {
                            self.state.d.next = State::Idle;
                        } else if !self.h_last.val() {
                            self.state.d.next = State::Pad;
                        }
                    } else if self.h_last.val() {
                        self.o_short.d.next = true;
                        self.state.d.next = State::Pad;
                    }
                }
            }
            State::Pad => {
                self.emit_pixel.next = self.zero_pixel.val();
                if self.core_ready_r.q.val() {
                    self.emit.next = true;
                    if self.eof.val() {
                        self.state.d.next = State::Idle;
                    }
                }
            }
            State::Control => {
                if self.have.val() {
                    if self.h_first.val() {
                        // Cut short by the next packet.
                        self.o_control.d.next = true;
                        self.state.d.next = State::Idle;
                    } else {
                        self.pop.next = true;
                        self.nib.d.next = self.nib.q.val() + self.one_nib.val();
                        if self.nib.q.val().get_bit(2) {
                            self.ch.d.next = self.ch_next.val();
                            self.ch_ok.d.next = (self.ch_next.val() >= self.min_side.val())
                                & (self.ch_next.val() <= self.max_h.val());
                        } else {
                            self.cw.d.next = self.cw_next.val();
                            self.cw_ok.d.next = (self.cw_next.val() >= self.min_side.val())
                                & (self.cw_next.val() <= self.max_w.val());
                        }
                        if self.nib.q.val() == self.last_nib.val() {
                            // The interlacing nibble: the packet is complete.
                            if self.cw_ok.q.val() & self.ch_ok.q.val() {
                                self.pkt_w.d.next = bit_cast::<13, 16>(self.cw.q.val());
                                self.pkt_h.d.next = bit_cast::<13, 16>(self.ch.q.val());
                            } else {
                                self.o_control.d.next = true;
                            }
                            if self.h_last.val() {
                                self.state.d.next = State::Idle;
                            } else {
                                self.state.d.next = State::Skip;
                            }
                        } else if self.h_last.val() {
                            self.o_control.d.next = true;
                            self.state.d.next = State::Idle;
                        }
                    }
                }
            }
            State::Skip => {
                if self.have.val() {
                    if self.h_first.val() {
                        self.state.d.next = State::Idle;
                    } else {
                        self.pop.next = true;
                        if self.h_last.val() {
                            self.state.d.next = State::Idle;
                        }
                    }
                }
            }
        }
        // A frame starts: its size and settings, held to its end.
        self.o_started.d.next = self.start_frame.val();
        if self.start_frame.val() {
            self.state.d.next = State::Video;
            // (Frames are at least 7 x 7: (0, 0) ends no row.)
            self.eol_r.d.next = false;
            self.at_start_r.d.next = true;
            self.last_x.d.next = bit_cast::<12, 13>(self.new_w.val() - self.one_size.val());
            self.last_y.d.next = bit_cast::<12, 13>(self.new_h.val() - self.one_size.val());
            self.o_width.d.next = self.new_w.val();
            self.o_height.d.next = self.new_h.val();
            self.o_t.d.next = self.set_threshold.val();
            self.o_num.d.next = self.set_num.val();
        }
        // A pixel to the core, and the next position.
        self.o_valid.d.next = self.emit.val();
        self.o_sof.d.next = self.emit.val() & self.at_start.val();
        self.x_inc.next = self.x.q.val() + self.one_coord.val();
        self.y_inc.next = self.y.q.val() + self.one_coord.val();
        self.lasty_r.d.next = self.y.q.val() == self.last_y.q.val();
        if self.emit.val() {
            self.o_pixel.d.next = self.emit_pixel.val();
            self.at_start_r.d.next = false;
            if self.eol.val() {
                self.y.d.next = self.y_inc.val();
                self.eol_r.d.next = false;
            } else {
                self.x.d.next = self.x_inc.val();
                self.eol_r.d.next = self.x_inc.val() == self.last_x.q.val();
            }
        }
        // Between frames the position is the origin; at a row's last column
        // the column count goes back to 0 at once (it is read only off the
        // row's end). So the counts' synchronous resets read registers, not
        // the late `emit`.
        if self.idle.val() | self.eol.val() {
            self.x.d.next = self.zero_coord.val();
        }
        if self.idle.val() {
            self.y.d.next = self.zero_coord.val();
        }
        // A pop moves every entry one toward the head; the pushed beat goes
        // into the first entry free after it.
        self.slot.next = self.count.q.val();
        self.slot_pop.next = self.count.q.val() - self.one_count.val();
        if self.pop.val() {
            // (0..DEPTH - 1: hdl_gen takes literal bounds.)
            for i in 0..3 {
                self.fifo_data[i].d.next = self.fifo_data[i + 1].q.val();
                self.fifo_first[i].d.next = self.fifo_first[i + 1].q.val();
                self.fifo_last[i].d.next = self.fifo_last[i + 1].q.val();
            }
        }
        if self.push.val() {
            for i in 0..DEPTH {
                if (!self.pop.val() & (self.slot.val().index() == i))
                    | (self.pop.val() & (self.slot_pop.val().index() == i))
                {
                    self.fifo_data[i].d.next = self.in_data.q.val();
                    self.fifo_first[i].d.next = self.in_first.q.val();
                    self.fifo_last[i].d.next = self.in_last.q.val();
                }
            }
        }
        self.count_next.next = self.count.q.val();
        if self.push.val() & !self.pop.val() {
            self.count_next.next = self.count.q.val() + self.one_count.val();
        }
        if !self.push.val() & self.pop.val() {
            self.count_next.next = self.count.q.val() - self.one_count.val();
        }
        self.count.d.next = self.count_next.val();
        self.have_less.next = self.count.q.val() != self.one_count.val();
        self.ready_keep.next = self.count.q.val() <= self.room.val();
        self.ready_more.next = self.count.q.val() < self.room.val();
        self.ready_less.next = self.count.q.val() <= self.room.val() + self.one_count.val();
        // `count_next != 0` and `count_next <= room`, chosen by the push and pop.
        self.have_r.d.next = false;
        self.ready_r.d.next = false;
        if !self.reset.val() {
            if self.push.val() & !self.pop.val() {
                self.have_r.d.next = true;
                self.ready_r.d.next = self.ready_more.val();
            } else if !self.push.val() & self.pop.val() {
                self.have_r.d.next = self.have_less.val();
                self.ready_r.d.next = self.ready_less.val();
            } else {
                self.have_r.d.next = self.have_r.q.val();
                self.ready_r.d.next = self.ready_keep.val();
            }
        }
        if self.reset.val() {
            self.count.d.next = self.zero_count.val();
            self.state.d.next = State::Idle;
            self.o_valid.d.next = false;
            self.pkt_w.d.next = self.max_w_size.val();
            self.pkt_h.d.next = self.max_h_size.val();
        }
        self.ready.next = self.ready_r.q.val();
        self.pixel.next = self.o_pixel.q.val();
        self.pixel_valid.next = self.o_valid.q.val();
        self.sof.next = self.o_sof.q.val();
        self.width.next = self.o_width.q.val();
        self.height.next = self.o_height.q.val();
        self.threshold.next = self.o_t.q.val();
        self.prune_num.next = self.o_num.q.val();
        self.packet_width.next = self.pkt_w.q.val();
        self.packet_height.next = self.pkt_h.q.val();
        self.started.next = self.o_started.q.val();
        self.err_short.next = self.o_short.q.val();
        self.err_long.next = self.o_long.q.val();
        self.err_control.next = self.o_control.q.val();
    }
}

const _: () = assert!(COORD_BITS == 12 && SIZE_BITS == 13 && DEPTH == 4);
