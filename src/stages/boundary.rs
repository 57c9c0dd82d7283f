//! The core's input registers, shared by every top level.
//!
//! - Formula: each output is its input one clock earlier (`q <= d`).
//! - Inputs: `reset`, `sof`, `pixel_valid` 1 bit each, `pixel` 8 bits
//!   unsigned, `width`, `height` 13 bits unsigned, `threshold` 32 bits
//!   unsigned, `prune_num` 12 bits unsigned: the top level's input ports
//!   but `event_ready`, which by the stream handshake (valid/ready, ready
//!   latency 0) acts in its own clock: it drives only the load enable of
//!   the event FIFO's output register ([`super::events`]).
//! - Outputs: the same widths, registered; the pipeline sees only these, so
//!   no input pin drives logic (the row-buffer addresses, the 34-bit
//!   threshold compare) directly. The outputs of every stage that leaves the
//!   core (the records of the event FIFO, `pixel_ready`) are registered by
//!   their stage.
//! - Latency 1, included in the top level's latency.
//! - Border rule: none; the registers hold no state of a frame. They have no
//!   reset of their own: the registered `reset` is the pipeline's reset, one
//!   clock after the port's, together with the pixels.

use super::response::Score;
use super::tag::Size;
use super::window::Pixel;

/// The pruning numerator (`prune_num` port).
pub type Num = Bits<{ crate::params::FRAC_NUM_BITS }>;
use rust_hdl::prelude::*;

/// Clocks from an input port to the pipeline.
pub const LATENCY: usize = 1;

/// The input registers (see the module doc).
#[derive(LogicBlock, Default)]
pub struct InputRegs {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// The `reset` port.
    pub reset: Signal<In, bool>,
    /// The `pixel` port.
    pub pixel: Signal<In, Pixel>,
    /// The `pixel_valid` port.
    pub pixel_valid: Signal<In, bool>,
    /// The `sof` port.
    pub sof: Signal<In, bool>,
    /// The `threshold` port.
    pub threshold: Signal<In, Score>,
    /// The `prune_num` port.
    pub prune_num: Signal<In, Num>,
    /// The `width` port.
    pub width: Signal<In, Size>,
    /// The `height` port.
    pub height: Signal<In, Size>,
    /// `reset`, registered.
    pub reset_q: Signal<Out, bool>,
    /// `pixel`, registered.
    pub pixel_q: Signal<Out, Pixel>,
    /// `pixel_valid`, registered.
    pub pixel_valid_q: Signal<Out, bool>,
    /// `sof`, registered.
    pub sof_q: Signal<Out, bool>,
    /// `threshold`, registered.
    pub threshold_q: Signal<Out, Score>,
    /// `prune_num`, registered.
    pub prune_num_q: Signal<Out, Num>,
    /// `width`, registered.
    pub width_q: Signal<Out, Size>,
    /// `height`, registered.
    pub height_q: Signal<Out, Size>,
    reset_r: DFF<bool>,
    pixel_r: DFF<Pixel>,
    pixel_valid_r: DFF<bool>,
    sof_r: DFF<bool>,
    threshold_r: DFF<Score>,
    width_r: DFF<Size>,
    height_r: DFF<Size>,
    prune_num_r: DFF<Num>,
}

impl Logic for InputRegs {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            reset_r,
            pixel_r,
            pixel_valid_r,
            sof_r,
            threshold_r,
            width_r,
            height_r,
            prune_num_r
        );
        self.reset_r.d.next = self.reset.val();
        self.pixel_r.d.next = self.pixel.val();
        self.pixel_valid_r.d.next = self.pixel_valid.val();
        self.sof_r.d.next = self.sof.val();
        self.threshold_r.d.next = self.threshold.val();
        self.reset_q.next = self.reset_r.q.val();
        self.pixel_q.next = self.pixel_r.q.val();
        self.pixel_valid_q.next = self.pixel_valid_r.q.val();
        self.sof_q.next = self.sof_r.q.val();
        self.threshold_q.next = self.threshold_r.q.val();
        self.width_r.d.next = self.width.val();
        self.height_r.d.next = self.height.val();
        self.width_q.next = self.width_r.q.val();
        self.height_q.next = self.height_r.q.val();
        self.prune_num_r.d.next = self.prune_num.val();
        self.prune_num_q.next = self.prune_num_r.q.val();
    }
}
