//! RPG: reset of the smoothed products of pruned centres (proposed architecture).
//!
//! - Formula: `a = b = c = 0` where the centre is a non-corner, so that the
//!   Corner Response stage sees zeros there and `R = 0`.
//! - Input: `a`, `c` (16-bit unsigned), `b` (17-bit two's complement) from
//!   Gaussian Smoothing, and `nc_in`, the NC flag of the slot as it leaves
//!   NCDZP; the flag is delayed here by the Product and Smoothing latencies
//!   so that it meets the same slot's smoothed values.
//! - Output: `a`, `b`, `c` gated. Latency 0 for the data (combinational).

use super::Parts;
use super::smoothing::{Ac, B};
use super::{product, smoothing};
use rust_hdl::prelude::*;

/// Clocks from NCDZP's output to Smoothing's output of the same slot.
pub const FLAG_DELAY: usize = product::LATENCY + smoothing::LATENCY;

/// The sub-blocks that are not plain data path (see [`super::Part`]).
pub const PARTS: Parts = &[];

/// `nc_in` one to four clocks later, in one register (one block to
/// simulate instead of four).
#[derive(Clone, Copy, Debug, PartialEq, Default, LogicStruct)]
struct Delayed {
    d1: bool,
    d2: bool,
    d3: bool,
    d4: bool,
}

/// RPG: `a = b = c = 0` at NC centres (proposed architecture).
#[derive(LogicBlock)]
pub struct Rpg {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// NC flag of the slot leaving NCDZP.
    pub nc_in: Signal<In, bool>,
    /// Smoothed `a`.
    pub a_in: Signal<In, Ac>,
    /// Smoothed `b`.
    pub b_in: Signal<In, B>,
    /// Smoothed `c`.
    pub c_in: Signal<In, Ac>,
    /// `a`, or 0 at an NC centre.
    pub a: Signal<Out, Ac>,
    /// `b`, or 0 at an NC centre.
    pub b: Signal<Out, B>,
    /// `c`, or 0 at an NC centre.
    pub c: Signal<Out, Ac>,
    nc: DFF<Delayed>,
    zero_ac: Constant<Ac>,
    zero_b: Constant<B>,
}

impl Default for Rpg {
    fn default() -> Self {
        Self {
            clock: Default::default(),
            nc_in: Default::default(),
            a_in: Default::default(),
            b_in: Default::default(),
            c_in: Default::default(),
            a: Default::default(),
            b: Default::default(),
            c: Default::default(),
            nc: Default::default(),
            zero_ac: Constant::new(0.into()),
            zero_b: Constant::new(0.into()),
        }
    }
}

impl Logic for Rpg {
    #[hdl_gen]
    fn update(&mut self) {
        self.nc.clock.next = self.clock.val();
        self.nc.d.next.d1 = self.nc_in.val();
        self.nc.d.next.d2 = self.nc.q.val().d1;
        self.nc.d.next.d3 = self.nc.q.val().d2;
        self.nc.d.next.d4 = self.nc.q.val().d3;
        self.a.next = self.a_in.val();
        self.b.next = self.b_in.val();
        self.c.next = self.c_in.val();
        if self.nc.q.val().d4 {
            self.a.next = self.zero_ac.val();
            self.b.next = self.zero_b.val();
            self.c.next = self.zero_ac.val();
        }
    }
}

// hdl_gen needs a literal index: the `3` above is `FLAG_DELAY - 1`.
const _: () = assert!(FLAG_DELAY == 4);
