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

/// Signed multiplier: `p = (a * b) >> SHIFT`, bits `SHIFT .. SHIFT+P` of
/// the exact product of the two's complement inputs `a` (`A` bits) and `b`
/// (`B` bits). Combinational. An unsigned operand is passed zero-extended by
/// one bit. The shift is wiring, not logic.
#[derive(LogicBlock, Default)]
pub struct Mul<const A: usize, const B: usize, const P: usize, const SHIFT: usize> {
    /// First factor, two's complement.
    pub a: Signal<In, Bits<A>>,
    /// Second factor, two's complement.
    pub b: Signal<In, Bits<B>>,
    /// Product bits `SHIFT .. SHIFT+P`.
    pub p: Signal<Out, Bits<P>>,
}

impl<const A: usize, const B: usize, const P: usize, const SHIFT: usize> Logic
    for Mul<A, B, P, SHIFT>
{
    fn update(&mut self) {
        let a = sign_extend(self.a.val().to_u64(), A);
        let b = sign_extend(self.b.val().to_u64(), B);
        let p = ((a * b) >> SHIFT) as u64 & mask(P);
        self.p.next = p.into();
    }
    fn connect(&mut self) {
        assert!(A + B <= 64 && SHIFT + P <= A + B, "multiplier widths");
        self.p.connect();
    }
    fn hdl(&self) -> Verilog {
        Verilog::Custom(format!(
            "wire signed [{full}:0] product = $signed(a) * $signed(b);\n\
             always @(*) p = product[{SHIFT} +: {P}];",
            full = A + B - 1
        ))
    }
}

/// The Gaussian 3x3 sum `sum w_i * z_i` with weights `[1,2,1],[2,4,2],[1,2,1]`
/// (window `[row * 3 + col]`) of `IN`-bit values, extended to `N` bits (sign
/// extension when `SIGNED`, else zeros) and summed modulo `2^N`; `out` is
/// bits `SHIFT .. SHIFT+OUT` of the sum. Combinational, with no named
/// intermediate: native simulation in `u64`, and no BigUint shifts.
#[derive(LogicBlock, Default)]
pub struct Gauss3x3<
    const IN: usize,
    const N: usize,
    const OUT: usize,
    const SHIFT: usize,
    const SIGNED: bool,
> {
    /// The 3x3 window, `[row * 3 + col]`.
    pub w: [Signal<In, Bits<IN>>; 9],
    /// Bits `SHIFT .. SHIFT+OUT` of the weighted sum.
    pub out: Signal<Out, Bits<OUT>>,
}

/// The weights' shifts of [`Gauss3x3`].
const GAUSS_W: [u32; 9] = [0, 1, 0, 1, 2, 1, 0, 1, 0];

impl<const IN: usize, const N: usize, const OUT: usize, const SHIFT: usize, const SIGNED: bool>
    Logic for Gauss3x3<IN, N, OUT, SHIFT, SIGNED>
{
    fn update(&mut self) {
        let mut sum = 0u64;
        for (w, s) in self.w.iter().zip(GAUSS_W) {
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
        let terms: Vec<String> = GAUSS_W
            .iter()
            .enumerate()
            .map(|(i, &s)| match s {
                0 => ext(i),
                s => format!("({} << {s})", ext(i)),
            })
            .collect();
        Verilog::Custom(format!(
            "always @(*) out = ({}) >> {SHIFT};",
            terms.join(" + ")
        ))
    }
}
