//! Top levels: the stages of [`crate::stages`] composed into detectors.
//!
//! Every top level has the same stream interface (see [`conventional`]) and
//! implements [`StreamTop`], through which [`crate::sim`] drives it.

pub mod conventional;
pub mod proposed;

use rust_hdl::prelude::*;

pub use conventional::HarrisConventional;
pub use proposed::HarrisProposed;

/// Inputs of a top level for one clock.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StreamIn {
    pub pixel: u8,
    pub pixel_valid: bool,
    pub sof: bool,
    pub reset: bool,
    pub threshold: u32,
}

/// Outputs of a top level after one clock edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StreamOut {
    pub corner_valid: bool,
    pub corner_x: usize,
    pub corner_y: usize,
    pub corner_score: u32,
    pub frame_done: bool,
}

/// A top level with the detector's stream interface.
pub trait StreamTop: Block {
    /// Frame width and height the top level was built for.
    fn frame_size(&self) -> (usize, usize);
    /// Drives the clock input.
    fn set_clock(&mut self, high: bool);
    /// Drives the stream inputs.
    fn set_inputs(&mut self, inp: &StreamIn);
    /// Reads the stream outputs.
    fn outputs(&self) -> StreamOut;
    /// The pruning statistics of the last finished frame, where the
    /// architecture has them.
    fn pruning(&self) -> Option<crate::model::proposed::Pruning> {
        None
    }
}

/// Implements [`StreamTop`] for a top level with the standard port names.
macro_rules! impl_stream_top {
    ($t:ty) => {
        $crate::top::impl_stream_top!($t, {});
    };
    ($t:ty, pruning) => {
        $crate::top::impl_stream_top!($t, {
            fn pruning(&self) -> Option<$crate::model::proposed::Pruning> {
                let (w, h) = $crate::top::StreamTop::frame_size(self);
                Some($crate::model::proposed::Pruning {
                    centres: ((w - 4) * (h - 4)) as u64,
                    pruned: self.stat_pruned.val().to_u64(),
                    frame_max: self.stat_frame_max.val().to_u32(),
                    prune_threshold: self.stat_prune_threshold.val().to_u32(),
                })
            }
        });
    };
    ($t:ty, { $($extra:tt)* }) => {
        impl $crate::top::StreamTop for $t {
            fn frame_size(&self) -> (usize, usize) {
                let (_, x, y) = $crate::stages::tag::untag(self.last.val());
                (x + 1, y + 1)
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
            }
            fn outputs(&self) -> $crate::top::StreamOut {
                $crate::top::StreamOut {
                    corner_valid: self.corner_valid.val(),
                    corner_x: self.corner_x.val().index(),
                    corner_y: self.corner_y.val().index(),
                    corner_score: self.corner_score.val().to_u32(),
                    frame_done: self.frame_done.val(),
                }
            }
            $($extra)*
        }
    };
}
pub(crate) use impl_stream_top;
