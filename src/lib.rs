//! `harris-hdl`: a stream-based Harris corner detector in rust-hdl.
//!
//! The layers, from the bottom up; each module imports only from layers
//! below it:
//!
//! 1. [`params`]: every width and limit; [`design`]: the architecture,
//!    frame size and pruning fraction of one detector, and the types the
//!    hardware and the model share.
//! 2. [`model`]: the bit-exact integer specification; [`stages`]: one
//!    rust-hdl module per pipeline stage.
//! 3. [`top`]: the top levels composed from the stages, built from a design.
//! 4. [`sim`]: native simulation of a top level, [`stream`] of a wrapped
//!    one (video source and host); [`export`]: its Verilog,
//!    Quartus project and testbench; [`verilator`]: the exported Verilog
//!    under Verilator.
//! 5. [`engine`]: one interface to the model, the native simulation and
//!    Verilator.
//! 6. The flows: [`eval`] and [`report`] (Tables I, II, IV), [`power`],
//!    [`area`], [`timing`], [`bench`](mod@bench); [`io`] and [`fixtures`] for images.
//!
//! The command line (`src/main.rs`, `src/cli/`) parses options into a
//! [`design::Design`] and calls the flows.

pub mod area;
pub mod bench;
#[warn(missing_docs)]
pub mod design;
pub mod engine;
pub mod eval;
pub mod export;
pub mod fixtures;
pub mod io;
pub mod model;
pub mod params;
pub mod power;
pub mod report;
pub mod sim;
#[warn(missing_docs)]
pub mod stages;
#[warn(missing_docs)]
pub mod stream;
pub mod timing;
#[warn(missing_docs)]
pub mod top;
pub mod verilator;
