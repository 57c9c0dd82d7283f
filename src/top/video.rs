//! The wrapped tops: a core ([`super::HarrisConventional`] or
//! [`super::HarrisProposed`]) behind a standard video input, a standard
//! record output and control registers, for Platform Designer (Avalon) or
//! AXI systems.
//!
//! ```text
//!  video in ─► VideoIn ─► core ─► records ─► record out
//!               ▲   │ errors, sizes    │ statistics
//!   CSR bus ─► CsrFile ◄───────────────┘ ─► irq
//! ```
//!
//! Ports, all synchronous to `clock`, `reset` synchronous and active high:
//!
//! | interface | Avalon (`--interface avalon`) | AXI (`--interface axis`) |
//! |---|---|---|
//! | video in | `din_data[7:0]`, `din_valid`, `din_startofpacket`, `din_endofpacket`, `din_ready` (Avalon-ST Video sink, ready latency 1) | `s_axis_tdata[7:0]`, `s_axis_tvalid`, `s_axis_tuser`, `s_axis_tlast`, `s_axis_tready` (AXI4-Stream video) |
//! | records out | `dout_data[95:0]`, `dout_valid`, `dout_startofpacket`, `dout_endofpacket`, `dout_ready` (Avalon-ST source, ready latency 0; one packet per frame) | `m_axis_tdata[95:0]`, `m_axis_tvalid`, `m_axis_tlast`, `m_axis_tready` (AXI4-Stream; `TLAST` on the frame end) |
//! | registers | `csr_address[3:0]`, `csr_write`, `csr_writedata[31:0]`, `csr_read`, `csr_readdata[31:0]` (Avalon-MM, read latency 2) | `s_axi_*` AXI4-Lite, 6-bit addresses |
//! | interrupt | `irq`, high while a frame end is pending and enabled | `irq` |
//!
//! A record (`*_data`, 96 bits): bit 95 is 1 for a frame end. A corner has
//! `x` in bits 59..48, `y` in 43..32 and its score in 31..0; a frame end has
//! the NC centres in 87..64, the frame's maximum `q` in 54..32 and `t` in
//! 31..0 (zeros on the conventional top). The video input is described in
//! [`crate::stages::video_in`], the registers in [`crate::stages::csr`].
//!
//! Latency: the core's plus [`crate::stages::video_in::LATENCY`].

use super::{HarrisConventional, HarrisProposed};
use crate::stages::csr::{AvalonMm, AxiLite, CsrFile};
use crate::stages::video_in::VideoIn;
use rust_hdl::prelude::*;

/// A record word.
pub type Record = Bits<96>;

/// Bit 95 of a record: a frame end.
pub const RECORD_EOF: u128 = 1 << 95;

/// A record, decoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Decoded {
    /// A corner: x, y, score.
    Corner(usize, usize, u32),
    /// A frame end: NC centres, frame maximum, `t`.
    End(u64, u32, u32),
}

/// Decodes a record word.
pub fn decode(word: u128) -> Decoded {
    let field = |lo: u32, bits: u32| ((word >> lo) & ((1u128 << bits) - 1)) as u64;
    if word & RECORD_EOF != 0 {
        Decoded::End(field(64, 24), field(32, 23) as u32, field(0, 32) as u32)
    } else {
        Decoded::Corner(
            field(48, 12) as usize,
            field(32, 12) as usize,
            field(0, 32) as u32,
        )
    }
}

/// The part both wrapped tops share, for a core type: the video input, the
/// registers (on their internal bus), the core and the record word.
macro_rules! video_core {
    ($name:ident, $core:ty) => {
        /// A core behind its video input and registers (see the module doc).
        #[derive(LogicBlock)]
        pub struct $name {
            /// The clock.
            pub clock: Signal<In, Clock>,
            /// Synchronous reset, active high (the port).
            pub reset: Signal<In, bool>,
            /// `reset`, registered, for the bus.
            pub reset_q: Signal<Out, bool>,
            /// Video in: beat data.
            pub data: Signal<In, Bits<8>>,
            /// Video in: valid.
            pub valid: Signal<In, bool>,
            /// Video in: start of packet or frame.
            pub first: Signal<In, bool>,
            /// Video in: end of packet or line.
            pub last: Signal<In, bool>,
            /// Video in: ready.
            pub ready: Signal<Out, bool>,
            /// Records out: the word.
            pub rec_word: Signal<Out, Record>,
            /// Records out: valid.
            pub rec_valid: Signal<Out, bool>,
            /// Records out: a frame end.
            pub rec_eof: Signal<Out, bool>,
            /// Records out: the sink takes the record.
            pub rec_ready: Signal<In, bool>,
            /// Register bus: write.
            pub wr: Signal<In, bool>,
            /// Register bus: write address.
            pub wr_addr: Signal<In, Bits<4>>,
            /// Register bus: write data.
            pub wr_data: Signal<In, Bits<32>>,
            /// Register bus: read address.
            pub rd_addr: Signal<In, Bits<4>>,
            /// Register bus: read data.
            pub rd_data: Signal<Out, Bits<32>>,
            /// Frame-end interrupt.
            pub irq: Signal<Out, bool>,
            reset_r: DFF<bool>,
            vin: VideoIn,
            csr: CsrFile,
            /// The core (public for probing).
            pub core: $core,
            taken: Signal<Local, bool>,
            eof_bit: Constant<Record>,
        }

        impl $name {
            /// Wraps `core` behind an Avalon (`avalon`) or AXI4-Stream video
            /// input; `arch_code` for INFO, `threshold` THRESHOLD's reset value.
            pub fn wrap(core: $core, avalon: bool, arch_code: u64, threshold: u32) -> Self {
                let max = $crate::top::StreamTop::max_size(&core);
                Self {
                    clock: Default::default(),
                    reset: Default::default(),
                    reset_q: Default::default(),
                    data: Default::default(),
                    valid: Default::default(),
                    first: Default::default(),
                    last: Default::default(),
                    ready: Default::default(),
                    rec_word: Default::default(),
                    rec_valid: Default::default(),
                    rec_eof: Default::default(),
                    rec_ready: Default::default(),
                    wr: Default::default(),
                    wr_addr: Default::default(),
                    wr_data: Default::default(),
                    rd_addr: Default::default(),
                    rd_data: Default::default(),
                    irq: Default::default(),
                    reset_r: Default::default(),
                    vin: VideoIn::new(avalon, max.0, max.1),
                    csr: CsrFile::new(avalon, max, arch_code, threshold),
                    core,
                    taken: Default::default(),
                    eof_bit: Constant::new(Bits::<96>::from(1u64) << 95),
                }
            }

            /// The largest frame the core takes.
            pub fn max_size(&self) -> (usize, usize) {
                $crate::top::StreamTop::max_size(&self.core)
            }
        }

        impl Logic for $name {
            #[hdl_gen]
            fn update(&mut self) {
                dff_setup!(self, clock, reset_r);
                self.reset_r.d.next = self.reset.val();
                self.reset_q.next = self.reset_r.q.val();
                self.vin.clock.next = self.clock.val();
                self.vin.reset.next = self.reset_r.q.val();
                self.csr.clock.next = self.clock.val();
                self.csr.reset.next = self.reset_r.q.val();
                self.core.clock.next = self.clock.val();
                self.core.reset.next = self.reset.val();
                // Video in.
                self.vin.data.next = self.data.val();
                self.vin.valid.next = self.valid.val();
                self.vin.first.next = self.first.val();
                self.vin.last.next = self.last.val();
                self.ready.next = self.vin.ready.val();
                // Registers -> video input -> core.
                self.vin.set_enable.next = self.csr.enable.val();
                self.vin.set_width.next = self.csr.width.val();
                self.vin.set_height.next = self.csr.height.val();
                self.vin.set_threshold.next = self.csr.threshold.val();
                self.vin.set_num.next = self.csr.prune_num.val();
                self.vin.core_ready.next = self.core.pixel_ready.val();
                self.core.pixel.next = self.vin.pixel.val();
                self.core.pixel_valid.next = self.vin.pixel_valid.val();
                self.core.sof.next = self.vin.sof.val();
                self.core.width.next = self.vin.width.val();
                self.core.height.next = self.vin.height.val();
                self.core.threshold.next = self.vin.threshold.val();
                self.core.prune_num.next = self.vin.prune_num.val();
                // The register bus.
                self.csr.wr.next = self.wr.val();
                self.csr.wr_addr.next = self.wr_addr.val();
                self.csr.wr_data.next = self.wr_data.val();
                self.csr.rd_addr.next = self.rd_addr.val();
                self.rd_data.next = self.csr.rd_data.val();
                // Status into the registers.
                self.csr.started.next = self.vin.started.val();
                self.csr.frame_width.next = self.vin.width.val();
                self.csr.frame_height.next = self.vin.height.val();
                self.csr.packet_width.next = self.vin.packet_width.val();
                self.csr.packet_height.next = self.vin.packet_height.val();
                self.csr.err_short.next = self.vin.err_short.val();
                self.csr.err_long.next = self.vin.err_long.val();
                self.csr.err_control.next = self.vin.err_control.val();
                self.csr.pruned.next = self.core.event_pruned.val();
                self.csr.frame_max.next = self.core.event_frame_max.val();
                self.csr.prune_t.next = self.core.event_prune_threshold.val();
                // Records out; the registers count what the sink takes.
                self.core.event_ready.next = self.rec_ready.val();
                self.taken.next = self.core.event_valid.val() & self.rec_ready.val();
                self.csr.corner_taken.next = self.taken.val() & !self.core.event_eof.val();
                self.csr.end_taken.next = self.taken.val() & self.core.event_eof.val();
                // The record word: a 2:1 choice between the core's output registers.
                if self.core.event_eof.val() {
                    self.rec_word.next = self.eof_bit.val()
                        | (bit_cast::<96, 24>(self.core.event_pruned.val()) << 64)
                        | (bit_cast::<96, 23>(self.core.event_frame_max.val()) << 32)
                        | bit_cast::<96, 32>(self.core.event_prune_threshold.val());
                } else {
                    self.rec_word.next = (bit_cast::<96, 12>(self.core.event_x.val()) << 48)
                        | (bit_cast::<96, 12>(self.core.event_y.val()) << 32)
                        | bit_cast::<96, 32>(self.core.event_score.val());
                }
                self.rec_valid.next = self.core.event_valid.val();
                self.rec_eof.next = self.core.event_eof.val();
                self.irq.next = self.csr.irq.val();
            }
        }
    };
}

video_core!(VideoConventional, HarrisConventional);
video_core!(VideoProposed, HarrisProposed);

/// The Avalon wrapped top of a core type.
macro_rules! avalon_top {
    ($name:ident, $inner:ident, $core:ty) => {
        /// An Avalon wrapped top (see the module doc).
        #[derive(LogicBlock)]
        pub struct $name {
            /// The clock.
            pub clock: Signal<In, Clock>,
            /// Synchronous reset, active high.
            pub reset: Signal<In, bool>,
            /// Video in: a pixel or a packet header.
            pub din_data: Signal<In, Bits<8>>,
            /// Video in: valid.
            pub din_valid: Signal<In, bool>,
            /// Video in: start of packet.
            pub din_startofpacket: Signal<In, bool>,
            /// Video in: end of packet.
            pub din_endofpacket: Signal<In, bool>,
            /// Video in: ready (ready latency 1).
            pub din_ready: Signal<Out, bool>,
            /// Records out.
            pub dout_data: Signal<Out, Record>,
            /// Records out: valid.
            pub dout_valid: Signal<Out, bool>,
            /// Records out: a frame's first record.
            pub dout_startofpacket: Signal<Out, bool>,
            /// Records out: the frame end.
            pub dout_endofpacket: Signal<Out, bool>,
            /// Records out: the sink takes the record (ready latency 0).
            pub dout_ready: Signal<In, bool>,
            /// Registers: word address.
            pub csr_address: Signal<In, Bits<4>>,
            /// Registers: write.
            pub csr_write: Signal<In, bool>,
            /// Registers: write data.
            pub csr_writedata: Signal<In, Bits<32>>,
            /// Registers: read.
            pub csr_read: Signal<In, bool>,
            /// Registers: read data (read latency 2).
            pub csr_readdata: Signal<Out, Bits<32>>,
            /// Frame-end interrupt.
            pub irq: Signal<Out, bool>,
            /// The core behind its video input (public for probing).
            pub inner: $inner,
            bus: AvalonMm,
            first_rec: DFF<bool>,
        }

        impl $name {
            /// Wraps `core`; `arch_code` for INFO, `threshold` THRESHOLD's
            /// reset value.
            pub fn wrap(core: $core, arch_code: u64, threshold: u32) -> Self {
                Self {
                    clock: Default::default(),
                    reset: Default::default(),
                    din_data: Default::default(),
                    din_valid: Default::default(),
                    din_startofpacket: Default::default(),
                    din_endofpacket: Default::default(),
                    din_ready: Default::default(),
                    dout_data: Default::default(),
                    dout_valid: Default::default(),
                    dout_startofpacket: Default::default(),
                    dout_endofpacket: Default::default(),
                    dout_ready: Default::default(),
                    csr_address: Default::default(),
                    csr_write: Default::default(),
                    csr_writedata: Default::default(),
                    csr_read: Default::default(),
                    csr_readdata: Default::default(),
                    irq: Default::default(),
                    inner: $inner::wrap(core, true, arch_code, threshold),
                    bus: Default::default(),
                    first_rec: Default::default(),
                }
            }
        }

        impl Logic for $name {
            #[hdl_gen]
            fn update(&mut self) {
                dff_setup!(self, clock, first_rec);
                self.inner.clock.next = self.clock.val();
                self.inner.reset.next = self.reset.val();
                self.inner.data.next = self.din_data.val();
                self.inner.valid.next = self.din_valid.val();
                self.inner.first.next = self.din_startofpacket.val();
                self.inner.last.next = self.din_endofpacket.val();
                self.din_ready.next = self.inner.ready.val();
                self.bus.clock.next = self.clock.val();
                self.bus.address.next = self.csr_address.val();
                self.bus.write.next = self.csr_write.val();
                self.bus.writedata.next = self.csr_writedata.val();
                self.bus.read.next = self.csr_read.val();
                self.csr_readdata.next = self.bus.readdata.val();
                self.inner.wr.next = self.bus.wr.val();
                self.inner.wr_addr.next = self.bus.wr_addr.val();
                self.inner.wr_data.next = self.bus.wr_data.val();
                self.inner.rd_addr.next = self.bus.rd_addr.val();
                self.bus.rd_data.next = self.inner.rd_data.val();
                // Records: one packet per frame.
                self.inner.rec_ready.next = self.dout_ready.val();
                if self.inner.rec_valid.val() & self.dout_ready.val() {
                    self.first_rec.d.next = self.inner.rec_eof.val();
                }
                if self.inner.reset_q.val() {
                    self.first_rec.d.next = true;
                }
                self.dout_data.next = self.inner.rec_word.val();
                self.dout_valid.next = self.inner.rec_valid.val();
                self.dout_startofpacket.next = self.first_rec.q.val();
                self.dout_endofpacket.next = self.inner.rec_eof.val();
                self.irq.next = self.inner.irq.val();
            }
        }
    };
}

/// The AXI wrapped top of a core type.
macro_rules! axis_top {
    ($name:ident, $inner:ident, $core:ty) => {
        /// An AXI wrapped top (see the module doc).
        #[derive(LogicBlock)]
        pub struct $name {
            /// The clock.
            pub clock: Signal<In, Clock>,
            /// Synchronous reset, active high.
            pub reset: Signal<In, bool>,
            /// Video in: pixel.
            pub s_axis_tdata: Signal<In, Bits<8>>,
            /// Video in: valid.
            pub s_axis_tvalid: Signal<In, bool>,
            /// Video in: start of frame (`TUSER[0]`).
            pub s_axis_tuser: Signal<In, bool>,
            /// Video in: end of line.
            pub s_axis_tlast: Signal<In, bool>,
            /// Video in: ready.
            pub s_axis_tready: Signal<Out, bool>,
            /// Records out.
            pub m_axis_tdata: Signal<Out, Record>,
            /// Records out: valid.
            pub m_axis_tvalid: Signal<Out, bool>,
            /// Records out: the frame end.
            pub m_axis_tlast: Signal<Out, bool>,
            /// Records out: ready.
            pub m_axis_tready: Signal<In, bool>,
            /// AXI4-Lite: write address (bytes).
            pub s_axi_awaddr: Signal<In, Bits<6>>,
            /// AXI4-Lite.
            pub s_axi_awvalid: Signal<In, bool>,
            /// AXI4-Lite.
            pub s_axi_awready: Signal<Out, bool>,
            /// AXI4-Lite: write data.
            pub s_axi_wdata: Signal<In, Bits<32>>,
            /// AXI4-Lite: byte strobes (ignored: whole words are written).
            pub s_axi_wstrb: Signal<In, Bits<4>>,
            /// AXI4-Lite.
            pub s_axi_wvalid: Signal<In, bool>,
            /// AXI4-Lite.
            pub s_axi_wready: Signal<Out, bool>,
            /// AXI4-Lite: always OKAY.
            pub s_axi_bresp: Signal<Out, Bits<2>>,
            /// AXI4-Lite.
            pub s_axi_bvalid: Signal<Out, bool>,
            /// AXI4-Lite.
            pub s_axi_bready: Signal<In, bool>,
            /// AXI4-Lite: read address (bytes).
            pub s_axi_araddr: Signal<In, Bits<6>>,
            /// AXI4-Lite.
            pub s_axi_arvalid: Signal<In, bool>,
            /// AXI4-Lite.
            pub s_axi_arready: Signal<Out, bool>,
            /// AXI4-Lite: read data.
            pub s_axi_rdata: Signal<Out, Bits<32>>,
            /// AXI4-Lite: always OKAY.
            pub s_axi_rresp: Signal<Out, Bits<2>>,
            /// AXI4-Lite.
            pub s_axi_rvalid: Signal<Out, bool>,
            /// AXI4-Lite.
            pub s_axi_rready: Signal<In, bool>,
            /// Frame-end interrupt.
            pub irq: Signal<Out, bool>,
            /// The core behind its video input (public for probing).
            pub inner: $inner,
            bus: AxiLite,
            okay: Constant<Bits<2>>,
        }

        impl $name {
            /// Wraps `core`; `arch_code` for INFO, `threshold` THRESHOLD's
            /// reset value.
            pub fn wrap(core: $core, arch_code: u64, threshold: u32) -> Self {
                Self {
                    clock: Default::default(),
                    reset: Default::default(),
                    s_axis_tdata: Default::default(),
                    s_axis_tvalid: Default::default(),
                    s_axis_tuser: Default::default(),
                    s_axis_tlast: Default::default(),
                    s_axis_tready: Default::default(),
                    m_axis_tdata: Default::default(),
                    m_axis_tvalid: Default::default(),
                    m_axis_tlast: Default::default(),
                    m_axis_tready: Default::default(),
                    s_axi_awaddr: Default::default(),
                    s_axi_awvalid: Default::default(),
                    s_axi_awready: Default::default(),
                    s_axi_wdata: Default::default(),
                    s_axi_wstrb: Default::default(),
                    s_axi_wvalid: Default::default(),
                    s_axi_wready: Default::default(),
                    s_axi_bresp: Default::default(),
                    s_axi_bvalid: Default::default(),
                    s_axi_bready: Default::default(),
                    s_axi_araddr: Default::default(),
                    s_axi_arvalid: Default::default(),
                    s_axi_arready: Default::default(),
                    s_axi_rdata: Default::default(),
                    s_axi_rresp: Default::default(),
                    s_axi_rvalid: Default::default(),
                    s_axi_rready: Default::default(),
                    irq: Default::default(),
                    inner: $inner::wrap(core, false, arch_code, threshold),
                    bus: Default::default(),
                    okay: Constant::new(0.into()),
                }
            }
        }

        impl Logic for $name {
            #[hdl_gen]
            fn update(&mut self) {
                self.inner.clock.next = self.clock.val();
                self.inner.reset.next = self.reset.val();
                self.inner.data.next = self.s_axis_tdata.val();
                self.inner.valid.next = self.s_axis_tvalid.val();
                self.inner.first.next = self.s_axis_tuser.val();
                self.inner.last.next = self.s_axis_tlast.val();
                self.s_axis_tready.next = self.inner.ready.val();
                self.bus.clock.next = self.clock.val();
                self.bus.reset.next = self.inner.reset_q.val();
                self.bus.awaddr.next = self.s_axi_awaddr.val();
                self.bus.awvalid.next = self.s_axi_awvalid.val();
                self.s_axi_awready.next = self.bus.awready.val();
                self.bus.wdata.next = self.s_axi_wdata.val();
                self.bus.wvalid.next = self.s_axi_wvalid.val();
                self.s_axi_wready.next = self.bus.wready.val();
                self.s_axi_bresp.next = self.okay.val();
                self.s_axi_bvalid.next = self.bus.bvalid.val();
                self.bus.bready.next = self.s_axi_bready.val();
                self.bus.araddr.next = self.s_axi_araddr.val();
                self.bus.arvalid.next = self.s_axi_arvalid.val();
                self.s_axi_arready.next = self.bus.arready.val();
                self.s_axi_rdata.next = self.bus.rdata.val();
                self.s_axi_rresp.next = self.okay.val();
                self.s_axi_rvalid.next = self.bus.rvalid.val();
                self.bus.rready.next = self.s_axi_rready.val();
                self.inner.wr.next = self.bus.wr.val();
                self.inner.wr_addr.next = self.bus.wr_addr.val();
                self.inner.wr_data.next = self.bus.wr_data.val();
                self.inner.rd_addr.next = self.bus.rd_addr.val();
                self.bus.rd_data.next = self.inner.rd_data.val();
                self.inner.rec_ready.next = self.m_axis_tready.val();
                self.m_axis_tdata.next = self.inner.rec_word.val();
                self.m_axis_tvalid.next = self.inner.rec_valid.val();
                self.m_axis_tlast.next = self.inner.rec_eof.val();
                self.irq.next = self.inner.irq.val();
            }
        }
    };
}

avalon_top!(AvalonConventional, VideoConventional, HarrisConventional);
avalon_top!(AvalonProposed, VideoProposed, HarrisProposed);
axis_top!(AxisConventional, VideoConventional, HarrisConventional);
axis_top!(AxisProposed, VideoProposed, HarrisProposed);

/// Inputs of a wrapped top for one clock (both buses' signals; a top reads
/// those of its own interface).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BusIn {
    /// Synchronous reset.
    pub reset: bool,
    /// Video beat: data.
    pub data: u8,
    /// Video beat: valid.
    pub valid: bool,
    /// Video beat: start of packet / frame.
    pub first: bool,
    /// Video beat: end of packet / line.
    pub last: bool,
    /// The record sink takes the record shown.
    pub rec_ready: bool,
    /// Register word address (Avalon-MM) or byte address (AXI4-Lite).
    pub address: u8,
    /// Avalon-MM write; AXI4-Lite `awvalid` and `wvalid` are `aw_valid`, `w_valid`.
    pub write: bool,
    /// Write data.
    pub writedata: u32,
    /// Avalon-MM read.
    pub read: bool,
    /// AXI4-Lite `awvalid`.
    pub aw_valid: bool,
    /// AXI4-Lite `wvalid`.
    pub w_valid: bool,
    /// AXI4-Lite `bready`.
    pub b_ready: bool,
    /// AXI4-Lite `arvalid`.
    pub ar_valid: bool,
    /// AXI4-Lite `rready`.
    pub r_ready: bool,
}

/// Outputs of a wrapped top after one clock edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BusOut {
    /// Video in: ready.
    pub ready: bool,
    /// A record is shown.
    pub rec_valid: bool,
    /// The record word.
    pub rec_word: u128,
    /// Avalon-MM `readdata`, AXI4-Lite `rdata`.
    pub readdata: u32,
    /// AXI4-Lite `awready`.
    pub aw_ready: bool,
    /// AXI4-Lite `wready`.
    pub w_ready: bool,
    /// AXI4-Lite `bvalid`.
    pub b_valid: bool,
    /// AXI4-Lite `arready`.
    pub ar_ready: bool,
    /// AXI4-Lite `rvalid`.
    pub r_valid: bool,
    /// The interrupt.
    pub irq: bool,
}

/// A wrapped top driven clock by clock (see [`crate::stream`]).
pub trait VideoTop: Block {
    /// Avalon (else AXI).
    fn avalon(&self) -> bool;
    /// The largest frame.
    fn max_size(&self) -> (usize, usize);
    /// Drives the clock.
    fn set_clock(&mut self, high: bool);
    /// Drives the inputs.
    fn set_bus(&mut self, b: &BusIn);
    /// Reads the outputs.
    fn bus(&self) -> BusOut;
}

fn word(b: &Bits<96>) -> u128 {
    (b.get_bits::<48>(48).to_u64() as u128) << 48 | b.get_bits::<48>(0).to_u64() as u128
}

macro_rules! impl_avalon {
    ($t:ty) => {
        impl VideoTop for $t {
            fn avalon(&self) -> bool {
                true
            }
            fn max_size(&self) -> (usize, usize) {
                self.inner.max_size()
            }
            fn set_clock(&mut self, high: bool) {
                self.clock.next = Clock { clk: high };
            }
            fn set_bus(&mut self, b: &BusIn) {
                self.reset.next = b.reset;
                self.din_data.next = (b.data as u64).into();
                self.din_valid.next = b.valid;
                self.din_startofpacket.next = b.first;
                self.din_endofpacket.next = b.last;
                self.dout_ready.next = b.rec_ready;
                self.csr_address.next = (b.address as u64).into();
                self.csr_write.next = b.write;
                self.csr_writedata.next = (b.writedata as u64).into();
                self.csr_read.next = b.read;
            }
            fn bus(&self) -> BusOut {
                BusOut {
                    ready: self.din_ready.val(),
                    rec_valid: self.dout_valid.val(),
                    rec_word: word(&self.dout_data.val()),
                    readdata: self.csr_readdata.val().to_u32(),
                    irq: self.irq.val(),
                    ..Default::default()
                }
            }
        }
    };
}

macro_rules! impl_axis {
    ($t:ty) => {
        impl VideoTop for $t {
            fn avalon(&self) -> bool {
                false
            }
            fn max_size(&self) -> (usize, usize) {
                self.inner.max_size()
            }
            fn set_clock(&mut self, high: bool) {
                self.clock.next = Clock { clk: high };
            }
            fn set_bus(&mut self, b: &BusIn) {
                self.reset.next = b.reset;
                self.s_axis_tdata.next = (b.data as u64).into();
                self.s_axis_tvalid.next = b.valid;
                self.s_axis_tuser.next = b.first;
                self.s_axis_tlast.next = b.last;
                self.m_axis_tready.next = b.rec_ready;
                self.s_axi_awaddr.next = (b.address as u64).into();
                self.s_axi_araddr.next = (b.address as u64).into();
                self.s_axi_awvalid.next = b.aw_valid;
                self.s_axi_wvalid.next = b.w_valid;
                self.s_axi_wdata.next = (b.writedata as u64).into();
                self.s_axi_wstrb.next = 15.into();
                self.s_axi_bready.next = b.b_ready;
                self.s_axi_arvalid.next = b.ar_valid;
                self.s_axi_rready.next = b.r_ready;
            }
            fn bus(&self) -> BusOut {
                BusOut {
                    ready: self.s_axis_tready.val(),
                    rec_valid: self.m_axis_tvalid.val(),
                    rec_word: word(&self.m_axis_tdata.val()),
                    readdata: self.s_axi_rdata.val().to_u32(),
                    aw_ready: self.s_axi_awready.val(),
                    w_ready: self.s_axi_wready.val(),
                    b_valid: self.s_axi_bvalid.val(),
                    ar_ready: self.s_axi_arready.val(),
                    r_valid: self.s_axi_rvalid.val(),
                    irq: self.irq.val(),
                }
            }
        }
    };
}

impl_avalon!(AvalonConventional);
impl_avalon!(AvalonProposed);
impl_axis!(AxisConventional);
impl_axis!(AxisProposed);

/// The wrapped top of a design, whichever architecture and interface; a
/// [`Block`] invisible in the hierarchy, like [`super::Top`].
#[allow(clippy::large_enum_variant)]
pub enum Wrapped {
    /// Avalon, conventional core.
    AvalonConventional(AvalonConventional),
    /// Avalon, proposed core.
    AvalonProposed(AvalonProposed),
    /// AXI, conventional core.
    AxisConventional(AxisConventional),
    /// AXI, proposed core.
    AxisProposed(AxisProposed),
}

impl Wrapped {
    /// Builds the wrapped top of `design` (an interface other than raw).
    pub fn new(design: &crate::design::Design) -> Self {
        use crate::design::Interface;
        let (w, h) = design.max_size();
        let code = match design.arch() {
            crate::design::Arch::Conventional => 0,
            crate::design::Arch::Proposed => 1,
            crate::design::Arch::ProposedExact => 2,
            crate::design::Arch::ProposedGated => 3,
        };
        let t = crate::params::DEFAULT_THRESHOLD;
        let conv = || HarrisConventional::new(w, h).expect("a valid design");
        let prop = |_| super::proposed_top(design);
        match (design.interface(), design.mode()) {
            (Interface::Avalon, None) => {
                Self::AvalonConventional(AvalonConventional::wrap(conv(), code, t))
            }
            (Interface::Avalon, Some(m)) => {
                Self::AvalonProposed(AvalonProposed::wrap(prop(m), code, t))
            }
            (Interface::Axis, None) => {
                Self::AxisConventional(AxisConventional::wrap(conv(), code, t))
            }
            (Interface::Axis, Some(m)) => Self::AxisProposed(AxisProposed::wrap(prop(m), code, t)),
            (Interface::Raw, _) => panic!("a raw design has no wrapped top"),
        }
    }
}

macro_rules! each_wrapped {
    ($top:expr, $t:ident => $e:expr) => {
        match $top {
            Wrapped::AvalonConventional($t) => $e,
            Wrapped::AvalonProposed($t) => $e,
            Wrapped::AxisConventional($t) => $e,
            Wrapped::AxisProposed($t) => $e,
        }
    };
}

impl Logic for Wrapped {
    fn update(&mut self) {}
}

impl Block for Wrapped {
    fn connect_all(&mut self) {
        each_wrapped!(self, t => t.connect_all())
    }
    fn update_all(&mut self) {
        each_wrapped!(self, t => t.update_all())
    }
    fn has_changed(&self) -> bool {
        each_wrapped!(self, t => t.has_changed())
    }
    fn accept(&self, name: &str, probe: &mut dyn Probe) {
        each_wrapped!(self, t => t.accept(name, probe))
    }
}

impl VideoTop for Wrapped {
    fn avalon(&self) -> bool {
        each_wrapped!(self, t => t.avalon())
    }
    fn max_size(&self) -> (usize, usize) {
        each_wrapped!(self, t => t.max_size())
    }
    fn set_clock(&mut self, high: bool) {
        each_wrapped!(self, t => t.set_clock(high))
    }
    fn set_bus(&mut self, b: &BusIn) {
        each_wrapped!(self, t => t.set_bus(b))
    }
    fn bus(&self) -> BusOut {
        each_wrapped!(self, t => t.bus())
    }
}
