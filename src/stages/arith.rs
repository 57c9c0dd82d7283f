//! Arithmetic primitives the stages share.
//!
//! rust-hdl 0.46 multiplies only `Bits<16> x Bits<16>`, and simulates signed
//! values through BigInt. These blocks keep wide and signed arithmetic
//! fast in native simulation (plain `i64`) and plain in Verilog, where
//! synthesis maps `*` to DSP blocks (MISTRAL_MUL* on Cyclone V).

use rust_hdl::prelude::*;

/// Sign-extends the low `n` bits of `v` to an `i64`.
pub fn sign_extend(v: u64, n: usize) -> i64 {
    ((v << (64 - n)) as i64) >> (64 - n)
}

fn mask(n: usize) -> u64 {
    if n >= 64 { u64::MAX } else { (1u64 << n) - 1 }
}

/// Unsigned multiplier: `p = (a * b) >> SHIFT`, bits `SHIFT .. SHIFT+P` of
/// the exact product of the unsigned inputs `a` (`A` bits) and `b` (`B`
/// bits). Combinational. The shift is wiring, not logic. (Its products,
/// NCDZP's, are of unsigned values: factors taken as two's complement
/// would each need a sign bit that is always 0.)
#[derive(LogicBlock, Default)]
pub struct Mul<const A: usize, const B: usize, const P: usize, const SHIFT: usize> {
    /// First factor, unsigned.
    pub a: Signal<In, Bits<A>>,
    /// Second factor, unsigned.
    pub b: Signal<In, Bits<B>>,
    /// Product bits `SHIFT .. SHIFT+P`.
    pub p: Signal<Out, Bits<P>>,
}

impl<const A: usize, const B: usize, const P: usize, const SHIFT: usize> Logic
    for Mul<A, B, P, SHIFT>
{
    fn update(&mut self) {
        let p = (self.a.val().to_u64() * self.b.val().to_u64()) >> SHIFT;
        self.p.next = (p & mask(P)).into();
    }
    fn connect(&mut self) {
        assert!(A + B <= 64 && SHIFT + P <= A + B, "multiplier widths");
        self.p.connect();
    }
    fn hdl(&self) -> Verilog {
        Verilog::Custom(format!(
            "wire [{full}:0] product = a * b;\n\
             always @(*) p = product[{SHIFT} +: {P}];",
            full = A + B - 1
        ))
    }
}

/// Unsigned multiplier with registered factors and a registered product:
/// at each rising edge with `en` high the factor registers take `a`, `b`
/// and `p` takes bits `SHIFT .. SHIFT+P` of the product of the factors
/// they held; otherwise all hold. So `p` is the product of the factors of
/// two loads before (0 until the second load). For a product whose factors
/// change seldom (NCDZP's `t`), the registers take the multiply off the
/// paths into it and out of it.
///
/// Quartus packs the registers into the Cyclone V DSP block's input and
/// output registers. With `HARRIS_HDL_ECP5` defined (the ECP5 flow of
/// `harris-hdl timing`) the Verilog instantiates two MULT18X18D, one for
/// `a`'s low `A - A/2` bits and one for its high `A/2` bits, each with its
/// input and output registers (`REG_INPUTA_CLK`, `REG_INPUTB_CLK`,
/// `REG_OUTPUT_CLK` = `"CLK0"`, clock enable `CE0`), and `p` is the sum of
/// their registered partial products: the same value on every clock, with
/// no path from the fabric into a multiplier array or out of it to a
/// register.
#[derive(LogicBlock, Default)]
pub struct MulPipe<const A: usize, const B: usize, const P: usize, const SHIFT: usize> {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Load the registers in this clock (a clock enable).
    pub en: Signal<In, bool>,
    /// First factor, unsigned.
    pub a: Signal<In, Bits<A>>,
    /// Second factor, unsigned.
    pub b: Signal<In, Bits<B>>,
    /// Product bits `SHIFT .. SHIFT+P` of the factors two loads before.
    pub p: Signal<Out, Bits<P>>,
    a_r: Signal<Local, Bits<A>>,
    b_r: Signal<Local, Bits<B>>,
    p_r: Signal<Local, Bits<P>>,
}

impl<const A: usize, const B: usize, const P: usize, const SHIFT: usize> Logic
    for MulPipe<A, B, P, SHIFT>
{
    fn update(&mut self) {
        if self.clock.pos_edge() && self.en.val() {
            let p = (self.a_r.val().to_u64() * self.b_r.val().to_u64()) >> SHIFT;
            self.p_r.next = (p & mask(P)).into();
            self.a_r.next = self.a.val();
            self.b_r.next = self.b.val();
        }
        self.p.next = self.p_r.val();
    }
    fn connect(&mut self) {
        assert!(
            A + B <= 64
                && SHIFT + P <= A + B
                && A - A / 2 <= DSP_FACTOR_BITS
                && B <= DSP_FACTOR_BITS,
            "pipelined multiplier widths"
        );
        self.p.connect();
        self.a_r.connect();
        self.b_r.connect();
        self.p_r.connect();
    }
    fn hdl(&self) -> Verilog {
        let split = A - A / 2;
        // Bit `i` of `v`, or 0 from bit `end` on (zero extension).
        let bit = |v: &str, i: usize, end: usize| {
            if i < end {
                format!("{v}[{i}]")
            } else {
                "1'b0".to_string()
            }
        };
        // The partial product of `a[lo..hi]` and `b`, registered.
        let dsp = |name: &str, lo: usize, hi: usize| {
            mult18x18d(
                &format!("dsp_{name}"),
                name,
                false,
                true,
                |i| bit("a", lo + i, hi),
                |i| bit("b", i, B),
            )
        };
        Verilog::Custom(format!(
            "`ifdef HARRIS_HDL_ECP5\n\
             {lo}{hi}\
             wire [{full}:0] product = lo[{lo_top}:0] + ({{{{{split}{{1'b0}}}}, hi[{hi_top}:0]}} << {split});\n\
             always @(*) p = product[{SHIFT} +: {P}];\n\
             `else\n\
             initial begin a_r = 0; b_r = 0; p_r = 0; end\n\
             wire [{full}:0] product = a_r * b_r;\n\
             always @(posedge clock) if (en) begin a_r <= a; b_r <= b; p_r <= product[{SHIFT} +: {P}]; end\n\
             always @(*) p = p_r;\n\
             `endif",
            lo = dsp("lo", 0, split),
            hi = dsp("hi", split, A),
            full = A + B - 1,
            lo_top = split + B - 1,
            hi_top = A / 2 + B - 1,
        ))
    }
}

/// The Verilog of an ECP5 MULT18X18D instance `inst` (for the ECP5 flow,
/// `HARRIS_HDL_ECP5`): its factors in its input registers, clocked by
/// `clock` with enable `en`, and with `output_reg` its product in its
/// output register too (on the same clock and enable); the 36-bit product
/// on the wire `out`, declared here. `a(i)`, `b(i)` name the net on factor
/// pin `i`, `signed` makes both factors two's complement.
fn mult18x18d(
    inst: &str,
    out: &str,
    signed: bool,
    output_reg: bool,
    a: impl Fn(usize) -> String,
    b: impl Fn(usize) -> String,
) -> String {
    let n = DSP_FACTOR_BITS;
    let mut pins = Vec::new();
    for i in 0..n {
        pins.push(format!(".A{i}({}), .B{i}({}), .C{i}(1'b0)", a(i), b(i)));
    }
    for i in 0..2 * n {
        pins.push(format!(".P{i}({out}[{i}])"));
    }
    for k in 1..4 {
        pins.push(format!(".CLK{k}(1'b0), .CE{k}(1'b0), .RST{k}(1'b0)"));
    }
    let output = if output_reg {
        ", .REG_OUTPUT_CLK(\"CLK0\")"
    } else {
        ""
    };
    let s = if signed { "1'b1" } else { "1'b0" };
    format!(
        "wire [{top}:0] {out};\n\
         MULT18X18D #(.REG_INPUTA_CLK(\"CLK0\"), .REG_INPUTB_CLK(\"CLK0\"){output}, .GSR(\"DISABLED\"))\n\
         {inst} (.SIGNEDA({s}), .SIGNEDB({s}), .SOURCEA(1'b0), .SOURCEB(1'b0),\n\
         .CLK0(clock), .CE0(en), .RST0(1'b0), {pins});\n",
        top = 2 * n - 1,
        pins = pins.join(", ")
    )
}

/// The largest two's complement factor of a DSP block's input register on
/// the ECP5 flow (MULT18X18D).
pub const DSP_FACTOR_BITS: usize = 18;

/// Signed multiplier with registered factors: `p = (a_r * b_r) >> SHIFT`,
/// where `a_r`, `b_r` take `a`, `b` at each rising edge with `en` high and
/// hold otherwise (latency 1 from `a`, `b` to `p`; `p` combinational from
/// the registers). Bits as in [`Mul`], of two's complement factors.
///
/// The registers are the DSP block's own input registers: Quartus packs
/// them into the Cyclone V DSP by itself, and with `HARRIS_HDL_ECP5`
/// defined (the ECP5 flow of `harris-hdl timing`) the Verilog instantiates
/// a MULT18X18D with `REG_INPUTA_CLK`, `REG_INPUTB_CLK` = `"CLK0"`, since
/// yosys leaves a plain `a * b` combinational there and a route from fabric
/// registers into the block and out of it is too slow (about 140 MHz).
#[derive(LogicBlock, Default)]
pub struct MulReg<const A: usize, const B: usize, const P: usize, const SHIFT: usize> {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Load the factors in this clock (a clock enable).
    pub en: Signal<In, bool>,
    /// First factor, two's complement.
    pub a: Signal<In, Bits<A>>,
    /// Second factor, two's complement.
    pub b: Signal<In, Bits<B>>,
    /// Product bits `SHIFT .. SHIFT+P` of the registered factors.
    pub p: Signal<Out, Bits<P>>,
    a_r: Signal<Local, Bits<A>>,
    b_r: Signal<Local, Bits<B>>,
}

impl<const A: usize, const B: usize, const P: usize, const SHIFT: usize> Logic
    for MulReg<A, B, P, SHIFT>
{
    fn update(&mut self) {
        if self.clock.pos_edge() && self.en.val() {
            self.a_r.next = self.a.val();
            self.b_r.next = self.b.val();
        }
        let a = sign_extend(self.a_r.val().to_u64(), A);
        let b = sign_extend(self.b_r.val().to_u64(), B);
        self.p.next = (((a * b) >> SHIFT) as u64 & mask(P)).into();
    }
    fn connect(&mut self) {
        assert!(
            A <= DSP_FACTOR_BITS && B <= DSP_FACTOR_BITS && SHIFT + P <= A + B,
            "registered multiplier widths"
        );
        self.p.connect();
        self.a_r.connect();
        self.b_r.connect();
    }
    fn hdl(&self) -> Verilog {
        // Sign extension: the factor's top bit on the pins above it.
        let ext = |v: &str, w: usize, i: usize| format!("{v}[{}]", i.min(w - 1));
        let dsp = mult18x18d(
            "dsp",
            "dsp_p",
            true,
            false,
            |i| ext("a", A, i),
            |i| ext("b", B, i),
        );
        Verilog::Custom(format!(
            "`ifdef HARRIS_HDL_ECP5\n\
             {dsp}\
             always @(*) p = dsp_p[{SHIFT} +: {P}];\n\
             `else\n\
             initial begin a_r = 0; b_r = 0; end\n\
             always @(posedge clock) if (en) begin a_r <= a; b_r <= b; end\n\
             wire signed [{full}:0] product = $signed(a_r) * $signed(b_r);\n\
             always @(*) p = product[{SHIFT} +: {P}];\n\
             `endif",
            full = A + B - 1,
        ))
    }
}

/// The Gaussian weights `[1, 2, 1]` of three `IN`-bit values, extended to
/// `N` bits (sign extension when `SIGNED`, else zeros) and summed modulo
/// `2^N`; `out` is bits `SHIFT .. SHIFT+OUT` of the sum. One of the two
/// passes of the separable 3x3 weights `[1,2,1] x [1,2,1]`. Combinational,
/// with no named intermediate: native simulation in `u64`, and no BigUint
/// shifts.
#[derive(LogicBlock, Default)]
pub struct Gauss3<
    const IN: usize,
    const N: usize,
    const OUT: usize,
    const SHIFT: usize,
    const SIGNED: bool,
> {
    /// The three values, weights 1, 2, 1.
    pub w: [Signal<In, Bits<IN>>; 3],
    /// Bits `SHIFT .. SHIFT+OUT` of the weighted sum.
    pub out: Signal<Out, Bits<OUT>>,
}

impl<const IN: usize, const N: usize, const OUT: usize, const SHIFT: usize, const SIGNED: bool>
    Logic for Gauss3<IN, N, OUT, SHIFT, SIGNED>
{
    fn update(&mut self) {
        let mut sum = 0u64;
        for (w, s) in self.w.iter().zip([0, 1, 0]) {
            let v = w.val().to_u64();
            let v = if SIGNED { sign_extend(v, IN) as u64 } else { v };
            sum = sum.wrapping_add(v << s);
        }
        self.out.next = (((sum & mask(N)) >> SHIFT) & mask(OUT)).into();
    }
    fn connect(&mut self) {
        assert!(IN <= N && N < 64 && SHIFT + OUT <= N, "Gaussian sum widths");
        self.out.connect();
    }
    fn hdl(&self) -> Verilog {
        let ext = |i: usize| {
            let pad = N - IN;
            if pad == 0 {
                format!("w${i}")
            } else if SIGNED {
                format!("{{{{{pad}{{w${i}[{}]}}}}, w${i}}}", IN - 1)
            } else {
                format!("{{{pad}'d0, w${i}}}")
            }
        };
        Verilog::Custom(format!(
            "always @(*) out = ({} + ({} << 1) + {}) >> {SHIFT};",
            ext(0),
            ext(1),
            ext(2)
        ))
    }
}
