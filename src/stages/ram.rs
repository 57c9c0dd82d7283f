//! A row buffer: a simple dual-port block RAM as deep as the build's widest
//! row.
//!
//! - Ports: `read_address`, `write_address` (12 bits unsigned), `write_data`
//!   and `read_data` (`D`), `write_enable`; one clock for both ports.
//! - Behaviour: `read_data` is the word at `read_address` two clocks after
//!   (registered read, then an output register; a word written in the clock
//!   of its read reads its old value); `write_data` is stored at
//!   `write_address` when `write_enable` is high.
//! - Output register: a block RAM's read data come late in its clock (on
//!   ECP5 a DP16KD's data out is most of a 150 MHz clock), so nothing but a
//!   register reads them. Quartus packs it into the M10K's own output
//!   register. yosys does not use the DP16KD's, so with `HARRIS_HDL_ECP5`
//!   defined (the ECP5 flow of `harris-hdl timing`) the Verilog of a row
//!   buffer of up to [`ECP5_DEPTH`] words instantiates DP16KD blocks with
//!   it (`REGMODE_B = "OUTREG"`); `tests/blocks/line_ram.rs` runs that
//!   branch against a model of the primitive (`synth/cells/dp16kd_sim.v`).
//! - Depth: the build's maximum frame width, so that a 1920-pixel row of
//!   8-bit pixels takes two M10K blocks on Cyclone V and not four (the
//!   12-bit address would give 4096 words). Addresses at or beyond the
//!   depth are never used by a frame the core was built for (they read 0
//!   in native simulation, X in Verilog).
//! - Gray-coded addresses: in block RAM the memory is addressed by
//!   `a ^ (a >> 1)` on both ports, a one-to-one map, so the words are the
//!   same and only their places differ. The addresses count up by one a clock, and
//!   a binary count flips two bits a clock on average, its Gray code one:
//!   half the toggles at the block RAMs' address pins, the costliest pins
//!   after the multipliers' (every M10K of a row buffer has its own, four
//!   for the 33-bit score rows; [`crate::power::gate`]). The Gray code of
//!   an address below the depth is below the next power of two, which the
//!   memory spans: on Cyclone V the same M10K blocks, whose depths are
//!   powers of two, and on ECP5 the 2048 words of a DP16KD. The register
//!   build (`HARRIS_HDL_ROW_REGISTERS`, defined by the export) keeps binary
//!   addresses and exactly the depth's words of flip-flops. Native
//!   simulation addresses in binary: the behaviour is the same.
//! - Built empty: the Verilog has no `initial` block, the shape that yosys
//!   and Quartus infer as block RAM. Native simulation reads an unwritten
//!   word as 0; no decision of the pipeline depends on one.
//! - Latency [`LATENCY`].
//! - Implementation: the memory declaration carries [`STYLE_MARK`], which
//!   the export replaces with `(* ramstyle = "logic", mem2reg *)` (Quartus
//!   and yosys build the memory from registers) for a build with
//!   its row buffers in registers (`--row-buffers registers`, as the paper's
//!   design had them) and removes otherwise: the behaviour is the same.
//! - Power: the words and the read register are not counted, only the
//!   ports (the native probe cannot see them, and Verilator's toggle
//!   coverage is switched off for them; it would count the array of
//!   shallow builds).

use crate::params::ADDR_BITS;
use rust_hdl::prelude::*;

/// Where the export puts a row buffer's implementation attribute.
pub const STYLE_MARK: &str = "/*harris-hdl:ramstyle*/";

/// Clocks from `read_address` to `read_data`.
pub const LATENCY: usize = 2;

/// A row-buffer address.
pub type Address = Bits<ADDR_BITS>;

/// The deepest row buffer the ECP5 branch of the Verilog takes: one DP16KD
/// in its 2048 x 9 mode per nine bits of a word.
pub const ECP5_DEPTH: usize = 2048;

/// The ECP5 flow's row buffer of `bits`-bit words: DP16KD blocks of 2048 x
/// 9, written on port A, read on port B with the block's own output
/// register (`REGMODE_B = "OUTREG"`, which yosys does not use when it
/// infers the memory), so the block's slow data out reaches no logic.
fn ecp5_blocks(bits: usize) -> String {
    let mut v = format!("wire [{}:0] dob;\n", bits.div_ceil(9) * 9 - 1);
    for k in 0..bits.div_ceil(9) {
        let mut pins = Vec::new();
        for j in 0..9 {
            let bit = 9 * k + j;
            let din = if bit < bits {
                format!("write_data[{bit}]")
            } else {
                "1'b0".into()
            };
            pins.push(format!(".DIA{j}({din}), .DOB{j}(dob[{bit}])"));
        }
        for a in 0..14 {
            let (wa, ra) = if a < 3 {
                ("1'b0".to_string(), "1'b0".to_string())
            } else {
                (format!("wa[{}]", a - 3), format!("ra[{}]", a - 3))
            };
            pins.push(format!(".ADA{a}({wa}), .ADB{a}({ra})"));
        }
        v += &format!(
            "DP16KD #(.DATA_WIDTH_A(9), .DATA_WIDTH_B(9), .REGMODE_A(\"NOREG\"), \
             .REGMODE_B(\"OUTREG\"), .RESETMODE(\"SYNC\"), .CSDECODE_A(\"0b000\"), \
             .CSDECODE_B(\"0b000\"), .WRITEMODE_A(\"NORMAL\"), .WRITEMODE_B(\"NORMAL\"), \
             .GSR(\"DISABLED\"))\n\
             bram{k} (.CLKA(clock), .CEA(1'b1), .OCEA(1'b1), .WEA(write_enable), .RSTA(1'b0), \
             .CSA0(1'b0), .CSA1(1'b0), .CSA2(1'b0), .CLKB(clock), .CEB(1'b1), .OCEB(1'b1), \
             .WEB(1'b0), .RSTB(1'b0), .CSB0(1'b0), .CSB1(1'b0), .CSB2(1'b0),\n{});\n",
            pins.join(",\n")
        );
    }
    v + &format!("always @(*) read_data = dob[{}:0];", bits - 1)
}

/// A block RAM of `depth` words of `D` (see the module doc).
#[derive(LogicBlock)]
pub struct LineRam<D: Synth> {
    /// The clock of both ports.
    pub clock: Signal<In, Clock>,
    /// The word to read.
    pub read_address: Signal<In, Address>,
    /// The word read, [`LATENCY`] clocks after its address.
    pub read_data: Signal<Out, D>,
    /// The word to write.
    pub write_address: Signal<In, Address>,
    /// The data to write.
    pub write_data: Signal<In, D>,
    /// Write in this clock.
    pub write_enable: Signal<In, bool>,
    _mem: Vec<D>,
    /// The RAM's read register (native simulation).
    _read_q: D,
}

impl<D: Synth> LineRam<D> {
    /// An empty RAM of `depth` words.
    pub fn new(depth: usize) -> Self {
        assert!(
            (1..=1 << ADDR_BITS).contains(&depth),
            "a row buffer holds 1 ..= 4096 words"
        );
        Self {
            clock: Default::default(),
            read_address: Default::default(),
            read_data: Default::default(),
            write_address: Default::default(),
            write_data: Default::default(),
            write_enable: Default::default(),
            _mem: vec![D::default(); depth],
            _read_q: D::default(),
        }
    }

    /// Words the RAM holds.
    pub fn depth(&self) -> usize {
        self._mem.len()
    }
}

impl<D: Synth> Logic for LineRam<D> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            let read = self.read_address.val().index();
            self.read_data.next = self._read_q;
            self._read_q = self._mem.get(read).copied().unwrap_or_default();
            let write = self.write_address.val().index();
            if self.write_enable.val() && write < self._mem.len() {
                self._mem[write] = self.write_data.val();
            }
        }
    }

    fn connect(&mut self) {
        self.read_data.connect();
    }

    fn hdl(&self) -> Verilog {
        let top = ADDR_BITS - 1;
        let gray = format!(
            "/*verilator coverage_off*/\n\
             wire [{top}:0] ra = read_address ^ {{1'b0, read_address[{top}:1]}};\n\
             wire [{top}:0] wa = write_address ^ {{1'b0, write_address[{top}:1]}};\n\
             /*verilator coverage_on*/\n"
        );
        let body = |last: usize| {
            format!(
                "\
/*verilator coverage_off*/
{STYLE_MARK}reg [{msb}:0] mem [0:{last}];
reg [{msb}:0] read_q;
/*verilator coverage_on*/

always @(posedge clock) begin
   read_q <= mem[ra];
   read_data <= read_q;
end

always @(posedge clock) begin
   if (write_enable) begin
      mem[wa] <= write_data;
   end
end",
                msb = D::BITS - 1,
            )
        };
        let generic = format!(
            "`ifdef HARRIS_HDL_ROW_REGISTERS\n\
             /*verilator coverage_off*/\n\
             wire [{top}:0] ra = read_address;\n\
             wire [{top}:0] wa = write_address;\n\
             /*verilator coverage_on*/\n\
             {}\n`else\n{gray}{}\n`endif",
            body(self.depth() - 1),
            body(self.depth().next_power_of_two() - 1),
        );
        if self.depth() > ECP5_DEPTH {
            return Verilog::Custom(generic);
        }
        Verilog::Custom(format!(
            "`ifdef HARRIS_HDL_ECP5\n{gray}{}\n`else\n{generic}\n`endif",
            ecp5_blocks(D::BITS)
        ))
    }

    fn timing(&self) -> Vec<rust_hdl::core::timing::TimingInfo> {
        vec![rust_hdl::core::timing::TimingInfo {
            name: "ram".into(),
            clock: "clock".into(),
            inputs: vec![
                "read_address".into(),
                "write_address".into(),
                "write_data".into(),
                "write_enable".into(),
            ],
            outputs: vec!["read_data".into()],
        }]
    }
}
