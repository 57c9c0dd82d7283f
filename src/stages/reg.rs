//! A flip-flop with a synchronous clear: `q <= clear ? 0 : d` on the rising
//! clock edge.
//!
//! The stages clear their tags and counters with `reset` through this block
//! rather than with an `if reset` in their own `update`: rust-hdl writes a
//! block's `update` as one `always @(*)`, and one read of the `reset` input
//! there makes Verilator evaluate that logic again at every `eval` (its
//! input-combinational region), twice per clock. Here `reset` is read only
//! at the clock edge. The behaviour is the same as `DFF` plus a reset
//! multiplexer in front of `d`.

use super::tag::Flags;
use rust_hdl::prelude::*;

/// A flip-flop with a synchronous clear (see the module doc).
#[derive(Clone, Debug, LogicBlock)]
pub struct ClearDff<T: Synth> {
    /// Data, loaded at the rising edge.
    pub d: Signal<In, T>,
    /// Synchronous, active high: `q` becomes `T::default()` (zero).
    pub clear: Signal<In, bool>,
    /// The registered value.
    pub q: Signal<Out, T>,
    /// The clock.
    pub clock: Signal<In, Clock>,
}

impl<T: Synth> Default for ClearDff<T> {
    fn default() -> Self {
        Self {
            d: Signal::default(),
            clear: Signal::default(),
            q: Signal::default(),
            clock: Signal::default(),
        }
    }
}

impl<T: Synth> Logic for ClearDff<T> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self.q.next = if self.clear.val() {
                T::default()
            } else {
                self.d.val()
            };
        }
    }
    fn connect(&mut self) {
        self.q.connect();
    }
    fn hdl(&self) -> Verilog {
        let zero = T::default().verilog();
        Verilog::Custom(format!(
            "initial begin\n   q = {zero:x};\nend\n\nalways @(posedge clock) begin\n   if (clear) q <= {zero:x};\n   else q <= d;\nend\n"
        ))
    }
}

/// A flip-flop with a clock enable and a synchronous clear: `q <= clear ?
/// 0 : en ? d : q` on the rising clock edge. Written so in its own
/// Verilog, yosys maps both to the Cyclone V register's `SCLR` and `ENA`
/// pins, where a multiplexer of zeros in front of `d` would take LUTs
/// (NCDZP's output column, 54 bits; Smoothing's sums, which RPG resets, 49).
#[derive(Clone, Debug, LogicBlock)]
pub struct ClearEnDff<T: Synth> {
    /// Data, loaded at the rising edge with `en` high.
    pub d: Signal<In, T>,
    /// Load `d` (when `clear` is low).
    pub en: Signal<In, bool>,
    /// Synchronous, active high: `q` becomes `T::default()` (zero).
    pub clear: Signal<In, bool>,
    /// The registered value.
    pub q: Signal<Out, T>,
    /// The clock.
    pub clock: Signal<In, Clock>,
}

impl<T: Synth> Default for ClearEnDff<T> {
    fn default() -> Self {
        Self {
            d: Signal::default(),
            en: Signal::default(),
            clear: Signal::default(),
            q: Signal::default(),
            clock: Signal::default(),
        }
    }
}

impl<T: Synth> Logic for ClearEnDff<T> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            if self.clear.val() {
                self.q.next = T::default();
            } else if self.en.val() {
                self.q.next = self.d.val();
            }
        }
    }
    fn connect(&mut self) {
        self.q.connect();
    }
    fn hdl(&self) -> Verilog {
        let zero = T::default().verilog();
        Verilog::Custom(format!(
            "initial begin\n   q = {zero:x};\nend\n\nalways @(posedge clock) begin\n   if (clear) q <= {zero:x};\n   else if (en) q <= d;\nend\n"
        ))
    }
}

/// A frame's setting inside a stage: `q` is `d` in the first valid slot
/// after a frame's last slot (or after `reset`), and in every later slot of
/// that frame the value taken then. A stage latches a per-frame input
/// (threshold, prune fraction) with the tag of the slot that uses it, so
/// the previous frame's last slots, still in flight when the next frame's
/// value arrives, keep their own.
///
/// - Inputs: `tag` (the slot's [`Flags`]: valid, end of frame), `d`; output `q`,
///   combinational (latency 0), and `q_r`, the `q` of the clock before,
///   registered: the setting of a slot a clock after it was in `tag`.
#[derive(LogicBlock)]
pub struct FrameLatch<const N: usize> {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high: the next valid slot starts a frame.
    pub reset: Signal<In, bool>,
    /// The flags of the slot that uses the setting.
    pub tag: Signal<In, Flags>,
    /// The setting of the frame whose first slot is in `tag`.
    pub d: Signal<In, Bits<N>>,
    /// The setting of the slot in `tag`.
    pub q: Signal<Out, Bits<N>>,
    /// `q` of the clock before.
    pub q_r: Signal<Out, Bits<N>>,
    held: DFF<Bits<N>>,
    in_frame: ClearDff<bool>,
}

impl<const N: usize> Default for FrameLatch<N> {
    fn default() -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            tag: Default::default(),
            d: Default::default(),
            q: Default::default(),
            q_r: Default::default(),
            held: Default::default(),
            in_frame: Default::default(),
        }
    }
}

impl<const N: usize> Logic for FrameLatch<N> {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, held);
        self.in_frame.clock.next = self.clock.val();
        self.in_frame.clear.next = self.reset.val();
        self.q.next = self.held.q.val();
        self.in_frame.d.next = self.in_frame.q.val();
        if self.tag.val().valid {
            if !self.in_frame.q.val() {
                self.q.next = self.d.val();
            }
            self.in_frame.d.next = !self.tag.val().eof;
        }
        self.held.d.next = self.q.val();
        self.q_r.next = self.held.q.val();
    }
}
