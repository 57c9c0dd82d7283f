//! The pipeline stages, one rust-hdl module each, in stream order.
//!
//! Every stage takes the [`tag`] of its input slot and hands it on
//! delayed by its `LATENCY`, so the stages compose by wiring `tag_out` to
//! `tag_in`. Borders are handled by the trigger position in the tag: a stage
//! computes on whatever its window holds and masks (or the top level ignores)
//! results whose position is outside the stage's domain.

/// What a sub-block of a stage is, for the power estimate: its toggles
/// count as the stage's data unless the stage lists it in its `PARTS`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// Carries or splits the stream tags (valid, x, y): control.
    Control,
    /// A multiplier, mapped to DSP blocks.
    Multiplier,
    /// A row buffer, mapped to block RAM.
    Ram,
}

/// A stage's sub-blocks that are not plain data path, by field name.
pub type Parts = &'static [(&'static str, Part)];

pub mod arith;
pub mod boundary;
pub mod csr;
pub mod events;
pub mod gradient;
pub mod ncdzp;
pub mod nms;
pub mod position;
pub mod product;
pub mod quiet;
pub mod ram;
pub mod reg;
pub mod response;
pub mod rpg;
pub mod smoothing;
pub mod tag;
pub mod video_in;
pub mod window;
