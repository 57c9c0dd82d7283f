// Simulation models of yosys's Cyclone V memory cells for the gate-level
// power flow of harris-hdl: MISTRAL_M10K (M10K block RAM, simple dual port)
// and MISTRAL_MLAB (one bit of an MLAB, 32 words).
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

// MISTRAL_MLAB: yosys's 32 x 1 slice of an MLAB (LUT RAM): A1EN high writes
// A1DATA at A1ADDR on the rising edge of CLK1, B1DATA reads B1ADDR
// combinationally. yosys's own model, without its timing.
module MISTRAL_MLAB(input [4:0] A1ADDR, input A1DATA, A1EN, CLK1,
    input [4:0] B1ADDR, output B1DATA);

reg [31:0] mem = 32'b0;

always @(posedge CLK1)
    if (A1EN) mem[A1ADDR] <= A1DATA;

assign B1DATA = mem[B1ADDR];

endmodule
