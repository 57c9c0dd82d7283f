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
