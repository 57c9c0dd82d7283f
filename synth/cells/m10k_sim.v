// A simulation model of yosys's MISTRAL_M10K cell (Cyclone V M10K block RAM,
// simple dual port) for the gate-level power flow of harris-hdl.
//
// yosys 0.23's own model (intel_alm/common/mem_sim.v) slices its memory with a
// variable address, which neither Icarus 11 nor Verilator 5.006 elaborates.
// This one has the same ports and parameters and the same behaviour: A1EN low
// writes A1DATA at A1ADDR, B1EN high reads B1ADDR into the B1DATA register on
// the rising edge of CLK1. Words and the read register start at 0, as the
// rust-hdl RAM reads unwritten words natively.
module MISTRAL_M10K(CLK1, A1ADDR, A1DATA, A1EN, B1ADDR, B1DATA, B1EN);

parameter CFG_ABITS = 10;
parameter CFG_DBITS = 10;

input CLK1;
input [CFG_ABITS-1:0] A1ADDR, B1ADDR;
input [CFG_DBITS-1:0] A1DATA;
input A1EN, B1EN;
output reg [CFG_DBITS-1:0] B1DATA;

reg [CFG_DBITS-1:0] mem [0:(1 << CFG_ABITS) - 1];

integer i;
initial begin
    B1DATA = 0;
    for (i = 0; i < (1 << CFG_ABITS); i = i + 1) mem[i] = 0;
end

always @(posedge CLK1) begin
    if (!A1EN)
        mem[A1ADDR] <= A1DATA;
    if (B1EN)
        B1DATA <= mem[B1ADDR];
end

endmodule
