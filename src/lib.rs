//! `harris-hdl`: a stream-based Harris corner detector in rust-hdl.
//!
//! - [`model`]: the bit-exact integer specification.
//! - [`stages`]: one rust-hdl module per pipeline stage.
//! - [`top`]: the top levels composed from the stages.
//! - [`sim`]: native simulation of a top level on whole frames.

pub mod area;
pub mod bench;
pub mod detect;
pub mod eval;
pub mod export;
pub mod fixtures;
pub mod io;
pub mod model;
pub mod params;
pub mod power;
pub mod report;
pub mod sim;
pub mod stages;
pub mod top;
pub mod verilator;
