//! The pipeline stages, one rust-hdl module each, in stream order.
//!
//! Every stage takes the [`tag`] of its input slot and hands it on
//! delayed by its `LATENCY`, so the stages compose by wiring `tag_out` to
//! `tag_in`. Borders are handled by the trigger position in the tag: a stage
//! computes on whatever its window holds and masks (or the top level ignores)
//! results whose position is outside the stage's domain.

pub mod arith;
pub mod gradient;
pub mod ncdzp;
pub mod nms;
pub mod position;
pub mod product;
pub mod reg;
pub mod response;
pub mod rpg;
pub mod smoothing;
pub mod tag;
pub mod window;
