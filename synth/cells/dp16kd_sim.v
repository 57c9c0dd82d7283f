// A behavioural model of the Lattice ECP5 DP16KD in the one configuration
// harris-hdl instantiates (stages::ram::LineRam, with HARRIS_HDL_ECP5
// defined): port A writes 2048 x 9 (ADA13..ADA3, WEA, CEA), port B reads
// 2048 x 9 (ADB13..ADB3, CEB) with its output register (REGMODE_B =
// "OUTREG", OCEB), both on the rising edge, chip selects and resets unused.
// yosys ships the primitive as a black box only; tests/blocks/line_ram.rs
// runs the ECP5 branch of the Verilog against this model, and the model
// refuses any other configuration. After Lattice's ECP5 memory usage guide
// (FPGA-TN-02204): in x9 mode the word address is AD13..AD3; with OUTREG,
// DOB shows the word read one clock after its read.
module DP16KD(
    input DIA8, DIA7, DIA6, DIA5, DIA4, DIA3, DIA2, DIA1, DIA0,
    input ADA13, ADA12, ADA11, ADA10, ADA9, ADA8, ADA7, ADA6, ADA5, ADA4, ADA3, ADA2, ADA1, ADA0,
    input CEA, OCEA, CLKA, WEA, RSTA, CSA2, CSA1, CSA0,
    input ADB13, ADB12, ADB11, ADB10, ADB9, ADB8, ADB7, ADB6, ADB5, ADB4, ADB3, ADB2, ADB1, ADB0,
    input CEB, OCEB, CLKB, WEB, RSTB, CSB2, CSB1, CSB0,
    output DOB8, DOB7, DOB6, DOB5, DOB4, DOB3, DOB2, DOB1, DOB0
);
    parameter DATA_WIDTH_A = 18;
    parameter DATA_WIDTH_B = 18;
    parameter REGMODE_A = "NOREG";
    parameter REGMODE_B = "NOREG";
    parameter RESETMODE = "SYNC";
    parameter CSDECODE_A = "0b000";
    parameter CSDECODE_B = "0b000";
    parameter WRITEMODE_A = "NORMAL";
    parameter WRITEMODE_B = "NORMAL";
    parameter GSR = "ENABLED";
    initial begin
        if (DATA_WIDTH_A != 9 || DATA_WIDTH_B != 9 || REGMODE_B != "OUTREG"
            || CSDECODE_A != "0b000" || CSDECODE_B != "0b000") begin
            $display("dp16kd_sim.v: only the 2048 x 9, OUTREG read configuration is modelled");
            $finish;
        end
    end
    wire [10:0] addr_a = {ADA13, ADA12, ADA11, ADA10, ADA9, ADA8, ADA7, ADA6, ADA5, ADA4, ADA3};
    wire [10:0] addr_b = {ADB13, ADB12, ADB11, ADB10, ADB9, ADB8, ADB7, ADB6, ADB5, ADB4, ADB3};
    wire [8:0] dia = {DIA8, DIA7, DIA6, DIA5, DIA4, DIA3, DIA2, DIA1, DIA0};
    reg [8:0] mem [0:2047];
    reg [8:0] read_q;
    reg [8:0] out_q;
    always @(posedge CLKA) if (CEA && WEA && !RSTA) mem[addr_a] <= dia;
    always @(posedge CLKB) begin
        if (CEB) read_q <= mem[addr_b];
        if (OCEB) out_q <= read_q;
    end
    assign {DOB8, DOB7, DOB6, DOB5, DOB4, DOB3, DOB2, DOB1, DOB0} = out_q;
endmodule
