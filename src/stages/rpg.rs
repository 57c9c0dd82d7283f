//! RPG: reset of the smoothed products of pruned centres (proposed architecture).
//!
//! - Formula: `a = b = c = 0` where the centre is a non-corner, so that the
//!   Corner Response stage sees zeros there and `R = 0`.
//! - Input: `nc_in`, the NC flag of the slot as it leaves NCDZP.
//! - Output: `clear`, the flag delayed by the Product and Smoothing
//!   latencies less one: high in the clock in which Smoothing's sum
//!   registers take that slot's `a`, `b`, `c` (16-bit unsigned, 17-bit two's
//!   complement, 16-bit unsigned), so they reset them by their synchronous
//!   clear ([`super::smoothing::Smoothing::clear_centre`]) and hold zeros
//!   when Response reads them. A reset, as the paper's name says, and no
//!   multiplexer in front of Response (one stood here before, 49 bits).
//! - Latency: `clear` 3 clocks after `nc_in`; the data does not pass here.

use super::Parts;
use super::{product, smoothing};
use rust_hdl::prelude::*;

/// Clocks from NCDZP's output to Smoothing's output of the same slot.
pub const FLAG_DELAY: usize = product::LATENCY + smoothing::LATENCY;

/// The sub-blocks that are not plain data path (see [`super::Part`]).
pub const PARTS: Parts = &[];

/// `nc_in` one to three clocks later, in one register (one block to
/// simulate instead of three).
#[derive(Clone, Copy, Debug, Default, LogicStruct)]
struct Delayed {
    d1: bool,
    d2: bool,
    d3: bool,
}
crate::stages::fields_eq!(Delayed: d1, d2, d3);

/// RPG: the reset of `a`, `b`, `c` at NC centres (proposed architecture).
#[derive(LogicBlock, Default)]
pub struct Rpg {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// NC flag of the slot leaving NCDZP.
    pub nc_in: Signal<In, bool>,
    /// Clear Smoothing's sum registers in this clock (`nc_in`
    /// `FLAG_DELAY - 1` clocks later).
    pub clear: Signal<Out, bool>,
    nc: DFF<Delayed>,
}

impl Logic for Rpg {
    #[hdl_gen]
    fn update(&mut self) {
        self.nc.clock.next = self.clock.val();
        self.nc.d.next.d1 = self.nc_in.val();
        self.nc.d.next.d2 = self.nc.q.val().d1;
        self.nc.d.next.d3 = self.nc.q.val().d2;
        self.clear.next = self.nc.q.val().d3;
    }
}

// hdl_gen needs a literal field: `d3` above is `FLAG_DELAY - 1`.
const _: () = assert!(FLAG_DELAY == 4);
