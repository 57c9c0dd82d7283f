//! Control and status registers of the wrapped tops, and the two buses that
//! reach them: an Avalon-MM slave ([`AvalonMm`]) and an AXI4-Lite slave
//! ([`AxiLite`]).
//!
//! The register map (32-bit words; AXI4-Lite byte address = 4 x word):
//!
//! | word | name | access | reset | meaning |
//! |---|---|---|---|---|
//! | 0 | CONTROL | RW | 1 | bit 0 enable (frames that start while 0 are dropped), bit 1 interrupt enable |
//! | 1 | STATUS | RW1C | 0 | bit 0 frame-end interrupt pending; write 1 to clear |
//! | 2 | THRESHOLD | RW | build option | `T` |
//! | 3 | PRUNE_NUM | RW | 205 | pruning fraction, of 4096 (bits 11..0; proposed tops) |
//! | 4 | WIDTH | RW (AXI) / RO (Avalon) | maximum | AXI4-Stream: width of the frames; Avalon: the last control packet's |
//! | 5 | HEIGHT | RW (AXI) / RO (Avalon) | maximum | likewise the height |
//! | 6 | FRAME_SIZE | RO | 0 | the last frame started: height in 28..16, width in 12..0 |
//! | 7 | CORNERS | RO | 0 | corners of the last frame whose end the sink took |
//! | 8 | PRUNED | RO | 0 | that frame's NC centres |
//! | 9 | FRAME_MAX | RO | 0 | that frame's maximum `q` |
//! | 10 | PRUNE_T | RO | 0 | the `t` it used |
//! | 11 | FRAMES | RO | 0 | frame ends taken since reset |
//! | 12 | ERR_SHORT | RO | 0 | short lines or packets, frames started inside frames |
//! | 13 | ERR_LONG | RO | 0 | long lines or packets |
//! | 14 | ERR_CONTROL | RO | 0 | Avalon control packets cut short or out of range |
//! | 15 | INFO | RO | | bits 31..30 architecture (0 conventional, 1 proposed, 2 exact, 3 gated), 28..16 maximum height, 12..0 maximum width |
//!
//! THRESHOLD, PRUNE_NUM, WIDTH, HEIGHT and CONTROL's enable are taken by the
//! video input at each frame start, so a write takes effect with the next
//! frame. A WIDTH or HEIGHT outside `7 ..=` the maximum is ignored; one in
//! range lands a clock after the bus's write (for the clock rate; a read
//! issued after the write's response sees it). The
//! statistics registers change together when the sink takes a frame-end
//! record, which also raises the interrupt (`irq` = pending and enabled).

use super::boundary::Num;
use super::events::{FrameMax, Pruned};
use super::response::Score;
use super::tag::Size;
use rust_hdl::prelude::*;

/// A register's word address.
pub type Addr = Bits<4>;
/// A register's value.
pub type Word = Bits<32>;

/// The reset value of PRUNE_NUM.
pub const DEFAULT_NUM: u64 = 205;

/// The register file (see the module doc), with a plain internal bus.
#[derive(LogicBlock)]
pub struct CsrFile {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high (registered).
    pub reset: Signal<In, bool>,
    /// Write `wr_data` to word `wr_addr` in this clock.
    pub wr: Signal<In, bool>,
    /// The word written.
    pub wr_addr: Signal<In, Addr>,
    /// The value written.
    pub wr_data: Signal<In, Word>,
    /// The word read.
    pub rd_addr: Signal<In, Addr>,
    /// Its value, combinational.
    pub rd_data: Signal<Out, Word>,
    /// A frame started (video input).
    pub started: Signal<In, bool>,
    /// Its width.
    pub frame_width: Signal<In, Size>,
    /// Its height.
    pub frame_height: Signal<In, Size>,
    /// Avalon: the last control packet's width.
    pub packet_width: Signal<In, Size>,
    /// Avalon: the last control packet's height.
    pub packet_height: Signal<In, Size>,
    /// The sink took a corner record.
    pub corner_taken: Signal<In, bool>,
    /// The sink took a frame-end record.
    pub end_taken: Signal<In, bool>,
    /// Its NC centres.
    pub pruned: Signal<In, Pruned>,
    /// Its maximum `q`.
    pub frame_max: Signal<In, FrameMax>,
    /// Its `t`.
    pub prune_t: Signal<In, Score>,
    /// Error pulses of the video input.
    pub err_short: Signal<In, bool>,
    /// Error pulses of the video input.
    pub err_long: Signal<In, bool>,
    /// Error pulses of the video input.
    pub err_control: Signal<In, bool>,
    /// CONTROL bit 0.
    pub enable: Signal<Out, bool>,
    /// THRESHOLD.
    pub threshold: Signal<Out, Score>,
    /// PRUNE_NUM.
    pub prune_num: Signal<Out, Num>,
    /// WIDTH (AXI4-Stream).
    pub width: Signal<Out, Size>,
    /// HEIGHT (AXI4-Stream).
    pub height: Signal<Out, Size>,
    /// The interrupt: pending and enabled.
    pub irq: Signal<Out, bool>,
    en_r: DFF<bool>,
    irq_en_r: DFF<bool>,
    pending: DFF<bool>,
    t_r: DFF<Score>,
    num_r: DFF<Num>,
    w_r: DFF<Size>,
    h_r: DFF<Size>,
    fw_r: DFF<Size>,
    fh_r: DFF<Size>,
    corners_cur: DFF<Word>,
    corners_r: DFF<Word>,
    pruned_r: DFF<Pruned>,
    max_r: DFF<FrameMax>,
    pt_r: DFF<Score>,
    frames_r: DFF<Word>,
    short_r: DFF<Word>,
    long_r: DFF<Word>,
    control_r: DFF<Word>,
    size_ok: Signal<Local, bool>,
    /// A write of WIDTH or HEIGHT lands a clock after its bus cycle, from
    /// these registers: the value, and that it is in range for each (so
    /// the range compares feed one register, not the size registers' load
    /// enables).
    size_d: DFF<Size>,
    w_ok: DFF<bool>,
    h_ok: DFF<bool>,
    avalon: Constant<bool>,
    info: Constant<Word>,
    default_t: Constant<Score>,
    default_num: Constant<Num>,
    max_w: Constant<Size>,
    max_h: Constant<Size>,
    min_side: Constant<Size>,
    one: Constant<Word>,
    two: Constant<Word>,
    three: Constant<Word>,
    zero: Constant<Word>,
    zero_high: Constant<Bits<19>>,
}

impl CsrFile {
    /// The registers of a wrapped top: `avalon` (else AXI4-Stream), the
    /// core's largest frame, its architecture code (INFO bits 31..30) and
    /// THRESHOLD's reset value.
    pub fn new(avalon: bool, max: (usize, usize), arch_code: u64, default_t: u32) -> Self {
        let (w, h) = (max.0 as u64, max.1 as u64);
        Self {
            clock: Default::default(),
            reset: Default::default(),
            wr: Default::default(),
            wr_addr: Default::default(),
            wr_data: Default::default(),
            rd_addr: Default::default(),
            rd_data: Default::default(),
            started: Default::default(),
            frame_width: Default::default(),
            frame_height: Default::default(),
            packet_width: Default::default(),
            packet_height: Default::default(),
            corner_taken: Default::default(),
            end_taken: Default::default(),
            pruned: Default::default(),
            frame_max: Default::default(),
            prune_t: Default::default(),
            err_short: Default::default(),
            err_long: Default::default(),
            err_control: Default::default(),
            enable: Default::default(),
            threshold: Default::default(),
            prune_num: Default::default(),
            width: Default::default(),
            height: Default::default(),
            irq: Default::default(),
            en_r: Default::default(),
            irq_en_r: Default::default(),
            pending: Default::default(),
            t_r: Default::default(),
            num_r: Default::default(),
            w_r: Default::default(),
            h_r: Default::default(),
            fw_r: Default::default(),
            fh_r: Default::default(),
            corners_cur: Default::default(),
            corners_r: Default::default(),
            pruned_r: Default::default(),
            max_r: Default::default(),
            pt_r: Default::default(),
            frames_r: Default::default(),
            short_r: Default::default(),
            long_r: Default::default(),
            control_r: Default::default(),
            size_ok: Default::default(),
            size_d: Default::default(),
            w_ok: Default::default(),
            h_ok: Default::default(),
            avalon: Constant::new(avalon),
            info: Constant::new((arch_code << 30 | h << 16 | w).into()),
            default_t: Constant::new(u64::from(default_t).into()),
            default_num: Constant::new(DEFAULT_NUM.into()),
            max_w: Constant::new(w.into()),
            max_h: Constant::new(h.into()),
            min_side: Constant::new(7.into()),
            one: Constant::new(1.into()),
            two: Constant::new(2.into()),
            three: Constant::new(3.into()),
            zero: Constant::new(0.into()),
            zero_high: Constant::new(0.into()),
        }
    }
}

impl Logic for CsrFile {
    // hdl_gen takes no match guards.
    #[allow(clippy::collapsible_match)]
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            en_r,
            irq_en_r,
            pending,
            t_r,
            num_r,
            w_r,
            h_r,
            fw_r,
            fh_r,
            corners_cur,
            corners_r,
            pruned_r,
            max_r,
            pt_r,
            frames_r,
            short_r,
            long_r,
            control_r,
            size_d,
            w_ok,
            h_ok
        );
        // Writes.
        self.size_ok.next = (bit_cast::<13, 32>(self.wr_data.val()) >= self.min_side.val())
            & (self.wr_data.val().get_bits::<19>(13) == self.zero_high.val())
            & self.wr.val()
            & !self.reset.val();
        self.size_d.d.next = bit_cast::<13, 32>(self.wr_data.val());
        self.w_ok.d.next = self.size_ok.val()
            & (self.wr_addr.val().index() == 4)
            & (bit_cast::<13, 32>(self.wr_data.val()) <= self.max_w.val());
        self.h_ok.d.next = self.size_ok.val()
            & (self.wr_addr.val().index() == 5)
            & (bit_cast::<13, 32>(self.wr_data.val()) <= self.max_h.val());
        if self.w_ok.q.val() {
            self.w_r.d.next = self.size_d.q.val();
        }
        if self.h_ok.q.val() {
            self.h_r.d.next = self.size_d.q.val();
        }
        if self.wr.val() {
            match self.wr_addr.val().index() {
                0 => {
                    self.en_r.d.next = self.wr_data.val().get_bit(0);
                    self.irq_en_r.d.next = self.wr_data.val().get_bit(1);
                }
                1 => {
                    if self.wr_data.val().get_bit(0) {
                        self.pending.d.next = false;
                    }
                }
                2 => {
                    self.t_r.d.next = self.wr_data.val();
                }
                3 => {
                    self.num_r.d.next = self.wr_data.val().get_bits::<12>(0);
                }
                _ => {}
            }
        }
        // Status.
        if self.started.val() {
            self.fw_r.d.next = self.frame_width.val();
            self.fh_r.d.next = self.frame_height.val();
        }
        if self.corner_taken.val() {
            self.corners_cur.d.next = self.corners_cur.q.val() + self.one.val();
        }
        if self.end_taken.val() {
            self.corners_r.d.next = self.corners_cur.q.val();
            self.corners_cur.d.next = self.zero.val();
            self.pruned_r.d.next = self.pruned.val();
            self.max_r.d.next = self.frame_max.val();
            self.pt_r.d.next = self.prune_t.val();
            self.frames_r.d.next = self.frames_r.q.val() + self.one.val();
            self.pending.d.next = true;
        }
        if self.err_short.val() {
            self.short_r.d.next = self.short_r.q.val() + self.one.val();
        }
        if self.err_long.val() {
            self.long_r.d.next = self.long_r.q.val() + self.one.val();
        }
        if self.err_control.val() {
            self.control_r.d.next = self.control_r.q.val() + self.one.val();
        }
        if self.reset.val() {
            self.en_r.d.next = true;
            self.irq_en_r.d.next = false;
            self.pending.d.next = false;
            self.t_r.d.next = self.default_t.val();
            self.num_r.d.next = self.default_num.val();
            self.w_r.d.next = self.max_w.val();
            self.h_r.d.next = self.max_h.val();
            self.fw_r.d.next = 0.into();
            self.fh_r.d.next = 0.into();
            self.corners_cur.d.next = self.zero.val();
            self.corners_r.d.next = self.zero.val();
            self.pruned_r.d.next = 0.into();
            self.max_r.d.next = 0.into();
            self.pt_r.d.next = 0.into();
            self.frames_r.d.next = self.zero.val();
            self.short_r.d.next = self.zero.val();
            self.long_r.d.next = self.zero.val();
            self.control_r.d.next = self.zero.val();
        }
        // Reads.
        self.rd_data.next = self.zero.val();
        match self.rd_addr.val().index() {
            0 => {
                if self.en_r.q.val() {
                    if self.irq_en_r.q.val() {
                        self.rd_data.next = self.three.val();
                    } else {
                        self.rd_data.next = self.one.val();
                    }
                } else if self.irq_en_r.q.val() {
                    self.rd_data.next = self.two.val();
                }
            }
            1 => {
                if self.pending.q.val() {
                    self.rd_data.next = self.one.val();
                }
            }
            2 => {
                self.rd_data.next = self.t_r.q.val();
            }
            3 => {
                self.rd_data.next = bit_cast::<32, 12>(self.num_r.q.val());
            }
            4 => {
                if self.avalon.val() {
                    self.rd_data.next = bit_cast::<32, 13>(self.packet_width.val());
                } else {
                    self.rd_data.next = bit_cast::<32, 13>(self.w_r.q.val());
                }
            }
            5 => {
                if self.avalon.val() {
                    self.rd_data.next = bit_cast::<32, 13>(self.packet_height.val());
                } else {
                    self.rd_data.next = bit_cast::<32, 13>(self.h_r.q.val());
                }
            }
            6 => {
                self.rd_data.next = (bit_cast::<32, 13>(self.fh_r.q.val()) << 16)
                    | bit_cast::<32, 13>(self.fw_r.q.val());
            }
            7 => {
                self.rd_data.next = self.corners_r.q.val();
            }
            8 => {
                self.rd_data.next = bit_cast::<32, 24>(self.pruned_r.q.val());
            }
            9 => {
                self.rd_data.next = bit_cast::<32, 23>(self.max_r.q.val());
            }
            10 => {
                self.rd_data.next = self.pt_r.q.val();
            }
            11 => {
                self.rd_data.next = self.frames_r.q.val();
            }
            12 => {
                self.rd_data.next = self.short_r.q.val();
            }
            13 => {
                self.rd_data.next = self.long_r.q.val();
            }
            14 => {
                self.rd_data.next = self.control_r.q.val();
            }
            _ => {
                self.rd_data.next = self.info.val();
            }
        }
        self.enable.next = self.en_r.q.val();
        self.threshold.next = self.t_r.q.val();
        self.prune_num.next = self.num_r.q.val();
        self.width.next = self.w_r.q.val();
        self.height.next = self.h_r.q.val();
        self.irq.next = self.pending.q.val() & self.irq_en_r.q.val();
    }
}

/// Clocks from a read command on the Avalon-MM ports to `readdata`.
pub const AVALON_READ_LATENCY: usize = 2;

/// The Avalon-MM slave: `address` (word), `write` with `writedata`, `read`;
/// every input registered, so a write lands one clock after the command
/// and `readdata` is valid [`AVALON_READ_LATENCY`] clocks after the read
/// (fixed read latency, no wait states).
#[derive(LogicBlock, Default)]
pub struct AvalonMm {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Word address.
    pub address: Signal<In, Addr>,
    /// Write command.
    pub write: Signal<In, bool>,
    /// Write data.
    pub writedata: Signal<In, Word>,
    /// Read command.
    pub read: Signal<In, bool>,
    /// Read data, registered.
    pub readdata: Signal<Out, Word>,
    /// To the register file.
    pub wr: Signal<Out, bool>,
    /// To the register file.
    pub wr_addr: Signal<Out, Addr>,
    /// To the register file.
    pub wr_data: Signal<Out, Word>,
    /// To the register file.
    pub rd_addr: Signal<Out, Addr>,
    /// From the register file.
    pub rd_data: Signal<In, Word>,
    a_q: DFF<Addr>,
    w_q: DFF<bool>,
    d_q: DFF<Word>,
    r_q: DFF<bool>,
    out: DFF<Word>,
}

impl Logic for AvalonMm {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, a_q, w_q, d_q, r_q, out);
        self.a_q.d.next = self.address.val();
        self.w_q.d.next = self.write.val();
        self.d_q.d.next = self.writedata.val();
        self.r_q.d.next = self.read.val();
        self.wr.next = self.w_q.q.val();
        self.wr_addr.next = self.a_q.q.val();
        self.wr_data.next = self.d_q.q.val();
        self.rd_addr.next = self.a_q.q.val();
        if self.r_q.q.val() {
            self.out.d.next = self.rd_data.val();
        }
        self.readdata.next = self.out.q.val();
    }
}

/// The AXI4-Lite slave: 6-bit byte addresses (word = address / 4; the two
/// low bits and `wstrb` are ignored: every write is a whole word), one
/// write and one read outstanding, `bresp` and `rresp` always OKAY. The
/// ready and valid outputs are registers; the handshake inputs (`awvalid`,
/// `wvalid`, `bready`, `arvalid`, `rready`) act in their own clock, as the
/// protocol defines, and only load registers.
#[derive(LogicBlock, Default)]
pub struct AxiLite {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high (registered).
    pub reset: Signal<In, bool>,
    /// Write address.
    pub awaddr: Signal<In, Bits<6>>,
    /// Write address valid.
    pub awvalid: Signal<In, bool>,
    /// Write address ready.
    pub awready: Signal<Out, bool>,
    /// Write data.
    pub wdata: Signal<In, Word>,
    /// Write data valid.
    pub wvalid: Signal<In, bool>,
    /// Write data ready.
    pub wready: Signal<Out, bool>,
    /// Write response valid.
    pub bvalid: Signal<Out, bool>,
    /// Write response ready.
    pub bready: Signal<In, bool>,
    /// Read address.
    pub araddr: Signal<In, Bits<6>>,
    /// Read address valid.
    pub arvalid: Signal<In, bool>,
    /// Read address ready.
    pub arready: Signal<Out, bool>,
    /// Read data.
    pub rdata: Signal<Out, Word>,
    /// Read data valid.
    pub rvalid: Signal<Out, bool>,
    /// Read data ready.
    pub rready: Signal<In, bool>,
    /// To the register file.
    pub wr: Signal<Out, bool>,
    /// To the register file.
    pub wr_addr: Signal<Out, Addr>,
    /// To the register file.
    pub wr_data: Signal<Out, Word>,
    /// To the register file.
    pub rd_addr: Signal<Out, Addr>,
    /// From the register file.
    pub rd_data: Signal<In, Word>,
    aw_full: DFF<bool>,
    aw_addr: DFF<Addr>,
    w_full: DFF<bool>,
    w_data: DFF<Word>,
    b_r: DFF<bool>,
    ar_full: DFF<bool>,
    ar_addr: DFF<Addr>,
    r_r: DFF<bool>,
    r_data: DFF<Word>,
    awready_r: DFF<bool>,
    wready_r: DFF<bool>,
    arready_r: DFF<bool>,
    write_now: Signal<Local, bool>,
    read_now: Signal<Local, bool>,
    aw_next: Signal<Local, bool>,
    w_next: Signal<Local, bool>,
    ar_next: Signal<Local, bool>,
}

impl Logic for AxiLite {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, aw_full, aw_addr, w_full, w_data, b_r, ar_full, ar_addr, r_r, r_data,
            awready_r, wready_r, arready_r
        );
        // Write channel: address and data are held until both are in and
        // the previous response has gone.
        self.write_now.next = self.aw_full.q.val() & self.w_full.q.val() & !self.b_r.q.val();
        self.wr.next = self.write_now.val();
        self.wr_addr.next = self.aw_addr.q.val();
        self.wr_data.next = self.w_data.q.val();
        self.aw_next.next = self.aw_full.q.val();
        self.w_next.next = self.w_full.q.val();
        if self.awvalid.val() & self.awready_r.q.val() {
            self.aw_next.next = true;
            self.aw_addr.d.next = self.awaddr.val().get_bits::<4>(2);
        }
        if self.wvalid.val() & self.wready_r.q.val() {
            self.w_next.next = true;
            self.w_data.d.next = self.wdata.val();
        }
        if self.b_r.q.val() & self.bready.val() {
            self.b_r.d.next = false;
        }
        if self.write_now.val() {
            self.aw_next.next = false;
            self.w_next.next = false;
            self.b_r.d.next = true;
        }
        if self.reset.val() {
            self.aw_next.next = false;
            self.w_next.next = false;
        }
        self.aw_full.d.next = self.aw_next.val();
        self.w_full.d.next = self.w_next.val();
        self.awready_r.d.next = !self.aw_next.val() & !self.reset.val();
        self.wready_r.d.next = !self.w_next.val() & !self.reset.val();
        // Read channel.
        self.read_now.next = self.ar_full.q.val() & !self.r_r.q.val();
        self.rd_addr.next = self.ar_addr.q.val();
        self.ar_next.next = self.ar_full.q.val();
        if self.arvalid.val() & self.arready_r.q.val() {
            self.ar_next.next = true;
            self.ar_addr.d.next = self.araddr.val().get_bits::<4>(2);
        }
        if self.r_r.q.val() & self.rready.val() {
            self.r_r.d.next = false;
        }
        if self.read_now.val() {
            self.ar_next.next = false;
            self.r_r.d.next = true;
            self.r_data.d.next = self.rd_data.val();
        }
        if self.reset.val() {
            self.ar_next.next = false;
            self.b_r.d.next = false;
            self.r_r.d.next = false;
        }
        self.ar_full.d.next = self.ar_next.val();
        self.arready_r.d.next = !self.ar_next.val() & !self.reset.val();
        self.awready.next = self.awready_r.q.val();
        self.wready.next = self.wready_r.q.val();
        self.bvalid.next = self.b_r.q.val();
        self.arready.next = self.arready_r.q.val();
        self.rdata.next = self.r_data.q.val();
        self.rvalid.next = self.r_r.q.val();
    }
}
