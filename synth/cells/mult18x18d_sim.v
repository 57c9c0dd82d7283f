// A behavioural model of the Lattice ECP5 MULT18X18D in the two
// configurations harris-hdl instantiates (with HARRIS_HDL_ECP5 defined):
// A and B registered on CLK0 with clock enable CE0 (REG_INPUTA_CLK,
// REG_INPUTB_CLK = "CLK0"), and either no output register
// (stages::arith::MulReg) or the product registered on CLK0 with CE0 too
// (REG_OUTPUT_CLK = "CLK0", stages::arith::MulPipe); no pipeline register,
// C, the cascade and the shift ports unused. yosys ships the
// primitive as a black box only; tests/blocks/mul.rs runs the ECP5 branch
// of the Verilog against this model, and the model refuses any other
// configuration. After Lattice's sysDSP usage guide (FPGA-TN-02205):
// SIGNEDA, SIGNEDB make A, B two's complement; P is the 36-bit product.
module MULT18X18D(A17, A16, A15, A14, A13, A12, A11, A10, A9, A8, A7, A6, A5, A4, A3, A2, A1, A0, B17, B16, B15, B14, B13, B12, B11, B10, B9, B8, B7, B6, B5, B4, B3, B2, B1, B0, C17, C16, C15, C14, C13, C12, C11, C10, C9, C8, C7, C6, C5, C4, C3, C2, C1, C0, SIGNEDA, SIGNEDB, SOURCEA, SOURCEB, CLK3, CLK2, CLK1, CLK0, CE3, CE2, CE1, CE0, RST3, RST2, RST1, RST0, P35, P34, P33, P32, P31, P30, P29, P28, P27, P26, P25, P24, P23, P22, P21, P20, P19, P18, P17, P16, P15, P14, P13, P12, P11, P10, P9, P8, P7, P6, P5, P4, P3, P2, P1, P0);
    input A17, A16, A15, A14, A13, A12, A11, A10, A9, A8, A7, A6, A5, A4, A3, A2, A1, A0, B17, B16, B15, B14, B13, B12, B11, B10, B9, B8, B7, B6, B5, B4, B3, B2, B1, B0, C17, C16, C15, C14, C13, C12, C11, C10, C9, C8, C7, C6, C5, C4, C3, C2, C1, C0, SIGNEDA, SIGNEDB, SOURCEA, SOURCEB, CLK3, CLK2, CLK1, CLK0, CE3, CE2, CE1, CE0, RST3, RST2, RST1, RST0;
    output P35, P34, P33, P32, P31, P30, P29, P28, P27, P26, P25, P24, P23, P22, P21, P20, P19, P18, P17, P16, P15, P14, P13, P12, P11, P10, P9, P8, P7, P6, P5, P4, P3, P2, P1, P0;
    parameter REG_INPUTA_CLK = "NONE";
    parameter REG_INPUTB_CLK = "NONE";
    parameter REG_PIPELINE_CLK = "NONE";
    parameter REG_OUTPUT_CLK = "NONE";
    parameter GSR = "ENABLED";
    wire [17:0] a = {A17, A16, A15, A14, A13, A12, A11, A10, A9, A8, A7, A6, A5, A4, A3, A2, A1, A0};
    wire [17:0] b = {B17, B16, B15, B14, B13, B12, B11, B10, B9, B8, B7, B6, B5, B4, B3, B2, B1, B0};
    reg [17:0] a_r = 18'd0;
    reg [17:0] b_r = 18'd0;
    always @(posedge CLK0) if (CE0) begin
        a_r <= a;
        b_r <= b;
    end
    wire signed [18:0] fa = {SIGNEDA & a_r[17], a_r};
    wire signed [18:0] fb = {SIGNEDB & b_r[17], b_r};
    wire signed [37:0] product = fa * fb;
    reg [35:0] p_r = 36'd0;
    always @(posedge CLK0) if (CE0) p_r <= product[35:0];
    wire [35:0] p = REG_OUTPUT_CLK == "CLK0" ? p_r : product[35:0];
    assign {P35, P34, P33, P32, P31, P30, P29, P28, P27, P26, P25, P24, P23, P22, P21, P20, P19, P18, P17, P16, P15, P14, P13, P12, P11, P10, P9, P8, P7, P6, P5, P4, P3, P2, P1, P0} = p;
    initial begin
        if (REG_INPUTA_CLK != "CLK0" || REG_INPUTB_CLK != "CLK0"
            || REG_PIPELINE_CLK != "NONE"
            || (REG_OUTPUT_CLK != "NONE" && REG_OUTPUT_CLK != "CLK0")) begin
            $display("MULT18X18D model: unsupported configuration");
            $finish;
        end
    end
endmodule
