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

/// `PartialEq` of a `LogicStruct` by its fields, every field compared
/// (`&`, not `&&`) and inlined: native simulation compares each signal's
/// value with its next in every settle pass, and a derived `eq` is a call
/// with a branch per field. The list must name every field: an exhaustive
/// pattern of them checks it when it compiles.
macro_rules! fields_eq {
    ($name:ident: $($field:ident),+) => {
        impl PartialEq for $name {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                let $name { $($field: _),+ } = self;
                true $(& (self.$field == other.$field))+
            }
        }
    };
}
pub(crate) use fields_eq;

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
