//! Top levels: the stages of [`crate::stages`] composed into detectors.
//!
//! Every top level has the same stream interface (see [`conventional`]) and
//! implements [`StreamTop`], through which [`crate::sim`] drives it.
//! [`Top::new`] is the one place that builds the top level of a
//! [`Design`]; the latency of each architecture is derived here too.

pub mod conventional;
pub mod proposed;
pub mod video;

use crate::design::{Arch, Design, Mode, Pruning};
use crate::stages::Parts;
use rust_hdl::prelude::*;

pub use conventional::HarrisConventional;
pub use proposed::HarrisProposed;

/// The top level of a design, whichever architecture it has. It is a
/// [`Block`] that is invisible in the hierarchy (probes, Verilog and
/// simulation see the architecture's own top level).
// Built once per run and never moved in a loop: no need to box.
#[allow(clippy::large_enum_variant)]
pub enum Top {
    /// The conventional architecture.
    Conventional(HarrisConventional),
    /// A proposed architecture (either mode).
    Proposed(HarrisProposed),
}

impl Top {
    /// Builds the top level of `design`.
    pub fn new(design: &Design) -> Self {
        let (w, h) = design.max_size();
        match design.mode() {
            None => Top::Conventional(HarrisConventional::new(w, h).expect("a valid design")),
            Some(_) => Top::Proposed(proposed_top(design)),
        }
    }
}

/// The proposed top level of `design`, whose architecture is a proposed one.
pub(crate) fn proposed_top(design: &Design) -> HarrisProposed {
    let (w, h) = design.max_size();
    let mode = design.mode().expect("a proposed architecture");
    if design.arch().gated() {
        HarrisProposed::gated(w, h)
    } else {
        HarrisProposed::new(w, h, mode)
    }
    .expect("a valid design")
}

/// Dispatches a call to the architecture's own top level.
macro_rules! each_top {
    ($top:expr, $t:ident => $e:expr) => {
        match $top {
            Top::Conventional($t) => $e,
            Top::Proposed($t) => $e,
        }
    };
}

impl Logic for Top {
    fn update(&mut self) {}
}

impl Block for Top {
    fn connect_all(&mut self) {
        each_top!(self, t => t.connect_all())
    }
    fn update_all(&mut self) {
        each_top!(self, t => t.update_all())
    }
    fn has_changed(&self) -> bool {
        each_top!(self, t => t.has_changed())
    }
    fn accept(&self, name: &str, probe: &mut dyn Probe) {
        each_top!(self, t => t.accept(name, probe))
    }
}

impl StreamTop for Top {
    fn max_size(&self) -> (usize, usize) {
        each_top!(self, t => t.max_size())
    }
    fn set_clock(&mut self, high: bool) {
        each_top!(self, t => t.set_clock(high))
    }
    fn set_inputs(&mut self, inp: &StreamIn) {
        each_top!(self, t => t.set_inputs(inp))
    }
    fn outputs(&self) -> StreamOut {
        each_top!(self, t => t.outputs())
    }
    fn latency(&self) -> usize {
        each_top!(self, t => t.latency())
    }
    fn pruning(&self) -> Option<Pruning> {
        each_top!(self, t => t.pruning())
    }
}

/// A field of a top level: the sub-block, the pipeline stage its power
/// counts to, and that block's own parts (see [`crate::stages::Part`]).
#[derive(Clone, Copy, Debug)]
pub struct Member {
    /// The field's name (its instance name in the Verilog).
    pub field: &'static str,
    /// The stage, as the power tables name it.
    pub stage: &'static str,
    /// The sub-blocks of the field that are not plain data path.
    pub parts: Parts,
}

/// Every sub-block field of a top level with its stage.
pub type Stages = &'static [Member];

/// Shorthand for the tables of the top levels.
pub(crate) const fn member(field: &'static str, stage: &'static str, parts: Parts) -> Member {
    Member {
        field,
        stage,
        parts,
    }
}

/// The stage membership of an architecture's top level.
pub fn stages(arch: Arch) -> Stages {
    match arch.mode() {
        None => conventional::STAGES,
        Some(_) => proposed::STAGES,
    }
}

/// Clocks from the pixel that completes a decision to its record
/// (`event_valid`), at one pixel per clock with the sink ready: the
/// conventional stages' latencies and the event FIFO's, plus NCDZP's in
/// the proposed architectures. The frame-end record is on the outputs
/// `latency` clock edges after the edge that took the frame's last pixel.
pub fn latency(mode: Option<Mode>) -> usize {
    conventional::LATENCY + mode.map_or(0, crate::stages::ncdzp::latency)
}

impl Design {
    /// [`latency`] of this design's architecture.
    pub fn latency(&self) -> usize {
        latency(self.mode())
    }

    /// Idle clocks after a frame's last pixel until its `frame_done` has
    /// come out (see [`StreamTop::drain_clocks`]).
    pub fn drain_clocks(&self) -> usize {
        self.latency()
    }
}

/// Inputs of a top level for one clock (see [`conventional`] for the ports).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StreamIn {
    /// Gray pixel.
    pub pixel: u8,
    /// `pixel` is valid.
    pub pixel_valid: bool,
    /// With the first pixel of a frame.
    pub sof: bool,
    /// Synchronous reset, active high.
    pub reset: bool,
    /// The threshold `T`, taken with a frame's first pixel.
    pub threshold: u32,
    /// The pruning numerator (of 4096), taken with a frame's first pixel.
    pub prune_num: u16,
    /// Width of the frame, taken with its first pixel.
    pub width: u16,
    /// Height of the frame, taken with its first pixel.
    pub height: u16,
    /// The event sink is not ready (`event_ready` low) in this clock.
    pub sink_stall: bool,
}

/// Outputs of a top level after one clock edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StreamOut {
    /// A corner event.
    pub corner_valid: bool,
    /// Its column.
    pub corner_x: usize,
    /// Its row.
    pub corner_y: usize,
    /// Its score.
    pub corner_score: u32,
    /// A frame-end record (after the frame's last corner).
    pub frame_done: bool,
    /// The core takes a pixel in the next clock.
    pub pixel_ready: bool,
}

/// A top level with the detector's stream interface.
pub trait StreamTop: Block {
    /// The largest frame the top level was built for.
    fn max_size(&self) -> (usize, usize);
    /// Drives the clock input.
    fn set_clock(&mut self, high: bool);
    /// Drives the stream inputs.
    fn set_inputs(&mut self, inp: &StreamIn);
    /// Reads the stream outputs.
    fn outputs(&self) -> StreamOut;
    /// Clocks from the pixel that completes a decision to its
    /// `corner_valid` (see [`latency`]).
    fn latency(&self) -> usize;
    /// Idle clocks after a frame's last pixel until its `frame_done`: the
    /// `frame_done` is on the outputs after the `latency`-th clock edge
    /// after the edge that took the last pixel.
    fn drain_clocks(&self) -> usize {
        self.latency()
    }
    /// The pruning statistics of the frame-end record on the outputs, where
    /// the architecture has them; `centres` is 0 (the hardware does not count
    /// them: see [`crate::sim::FrameSizes`]).
    fn pruning(&self) -> Option<Pruning> {
        None
    }
}

/// Implements [`StreamTop`] for a top level with the standard port names.
macro_rules! impl_stream_top {
    ($t:ty) => {
        $crate::top::impl_stream_top!($t, {
            fn latency(&self) -> usize {
                $crate::top::latency(None)
            }
        });
    };
    ($t:ty, pruning) => {
        $crate::top::impl_stream_top!($t, {
            fn latency(&self) -> usize {
                $crate::top::latency(Some(self.mode()))
            }
            fn pruning(&self) -> Option<$crate::design::Pruning> {
                Some($crate::design::Pruning {
                    centres: 0,
                    pruned: self.event_pruned.val().to_u64(),
                    frame_max: self.event_frame_max.val().to_u32(),
                    prune_threshold: self.event_prune_threshold.val().to_u32(),
                })
            }
        });
    };
    ($t:ty, { $($extra:tt)* }) => {
        impl $crate::top::StreamTop for $t {
            fn max_size(&self) -> (usize, usize) {
                self._max_size
            }
            fn set_clock(&mut self, high: bool) {
                self.clock.next = Clock { clk: high };
            }
            fn set_inputs(&mut self, inp: &$crate::top::StreamIn) {
                self.pixel.next = (inp.pixel as u64).into();
                self.pixel_valid.next = inp.pixel_valid;
                self.sof.next = inp.sof;
                self.reset.next = inp.reset;
                self.threshold.next = (inp.threshold as u64).into();
                self.prune_num.next = (inp.prune_num as u64).into();
                self.width.next = (inp.width as u64).into();
                self.height.next = (inp.height as u64).into();
                self.event_ready.next = !inp.sink_stall;
            }
            fn outputs(&self) -> $crate::top::StreamOut {
                let (valid, eof) = (self.event_valid.val(), self.event_eof.val());
                $crate::top::StreamOut {
                    corner_valid: valid & !eof,
                    corner_x: self.event_x.val().index(),
                    corner_y: self.event_y.val().index(),
                    corner_score: self.event_score.val().to_u32(),
                    frame_done: valid & eof,
                    pixel_ready: self.pixel_ready.val(),
                }
            }
            $($extra)*
        }
    };
}
pub(crate) use impl_stream_top;
