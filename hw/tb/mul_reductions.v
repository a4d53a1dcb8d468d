/* verilator lint_off DECLFILENAME */
// mul_reductions.v - the two testbench tops of tb_mul.cpp, each a model of
// its own (so that the runs at the designs' widths do not evaluate the
// small ones).
//
// mul_small_widths: mul_booth_wallace at every width from 1 x 1 to 10 x 10,
// each instance reading the low bits of small_a and small_b; slot k =
// (WA - 1) * 10 + (WB - 1) of small_out holds its sum in bits [64k +: 32]
// and its carry in [64k + 32 +: 32].
module mul_small_widths (
    input  wire [9:0]    small_a,
    input  wire [9:0]    small_b,
    output wire [6399:0] small_out
);
  genvar wa, wb;
  generate
    for (wa = 1; wa <= 10; wa = wa + 1) begin : g_a
      for (wb = 1; wb <= 10; wb = wb + 1) begin : g_b
        localparam integer K = (wa - 1) * 10 + (wb - 1);
        wire [wa+wb-1:0] s, c;
        mul_booth_wallace #(.WA(wa), .WB(wb)) u (.a(small_a[wa-1:0]), .b(small_b[wb-1:0]),
                                                  .sum(s), .carry(c));
        assign small_out[64*K+:64] = {{(32 - wa - wb) {1'b0}}, c, {(32 - wa - wb) {1'b0}}, s};
      end
    end
  endgenerate
endmodule

// mul_design_widths: mul_booth_wallace at the designs' widths, 24 x 24,
// 25 x 24 and 32 x 32, and the linear array mul_csa at 32 x 32 beside it.
module mul_design_widths (
    input  wire [31:0] big_a,
    input  wire [31:0] big_b,
    output wire [47:0] sum24,
    output wire [47:0] carry24,
    output wire [48:0] sum25,
    output wire [48:0] carry25,
    output wire [63:0] sum32,
    output wire [63:0] carry32,
    output wire [63:0] csa_sum32,
    output wire [63:0] csa_carry32
);
  mul_booth_wallace #(.WA(24), .WB(24)) u24 (.a(big_a[23:0]), .b(big_b[23:0]), .sum(sum24),
                                             .carry(carry24));
  mul_booth_wallace #(.WA(25), .WB(24)) u25 (.a(big_a[24:0]), .b(big_b[23:0]), .sum(sum25),
                                             .carry(carry25));
  mul_booth_wallace #(.WA(32), .WB(32)) u32 (.a(big_a), .b(big_b), .sum(sum32), .carry(carry32));
  mul_csa #(.WA(32), .WB(32)) u_csa32 (.a(big_a), .b(big_b), .sum(csa_sum32), .carry(csa_carry32));
endmodule
