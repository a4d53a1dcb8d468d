// fmul_pack.v - the IEEE binary32 multiplier's last stage: round to nearest,
// ties to even, then the special results. The increment runs through the
// exponent field, so a subnormal that rounds up to 2^-126 and a normal that
// rounds up to 2^128 (infinity) come out right with no case of their own.
// Combinational, Verilog-2005.
module fmul_pack (
    input  wire        sign,
    input  wire [ 1:0] special,    // fmul_unpack's
    input  wire [ 7:0] exp_field,
    input  wire [22:0] mant,
    input  wire        guard,
    input  wire        sticky,
    input  wire        overflow,
    output wire [31:0] result
);
  wire        round_up = guard & (sticky | mant[0]);
  wire [30:0] rounded = {exp_field, mant} + {30'd0, round_up};
  wire [30:0] magnitude = overflow ? {8'hFF, 23'd0} : rounded;
  assign result = (special == 2'd3) ? 32'h7FC0_0000 :
                  (special == 2'd2) ? {sign, 8'hFF, 23'd0} :
                  (special == 2'd1) ? {sign, 31'd0} : {sign, magnitude};
endmodule
