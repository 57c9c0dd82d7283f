//! Each custom Verilog block (a native `update` beside a hand-written
//! Verilog body) against its own Verilog in Icarus, on the extremes of its
//! widths and on random vectors, in every parameterisation the stages use.
//! One file per block.

mod harness;

mod clear_dff;
mod gauss3;
mod line_ram;
mod lookahead;
mod mul;
mod residual;
mod tag_fields;
mod tag_join;
