// fmul32.v - a pipelined IEEE binary32 multiplier: the reference for the
// merged unit (fastpow_fmul.v), with the same ports less in_op, the same
// pieces, the same semantics in multiply mode and the same timing.
//   out_result = a * b, rounded to nearest even; subnormal inputs and
//   outputs exact; infinities and zeros as IEEE; a NaN result is the
//   canonical quiet NaN 0x7FC00000 (as RISC-V F).
// Timing: one input per cycle; out_valid is in_valid delayed by 4 cycles
// (an input sampled on edge E is on out_result from edge E+3 to E+4).
// rst_n (synchronous, active low) clears the valid bits only.
// Stages:
//  1 fmul_unpack: fp_unpack of both operands (subnormals renormalized by a
//    leading-zero count and a shift), sign, exponent sum, class
//  2 24x24 partial products -> carry-save sum + carry (mul_reduction: the
//    Booth-Wallace tree, or with LINEAR_ARRAY = 1 the linear array)
//  3 final 48-bit adder, fmul_align (normalize by one bit, or shift a
//    subnormal result right; guard bit); the sticky bit beside the adder
//    (fmul_sticky, from the carry-save pair and es)
//  4 fmul_pack (round to nearest even, special results)
module fmul32 #(
    parameter LINEAR_ARRAY = 0
) (
    input  wire        clk,
    input  wire        rst_n,
    input  wire        in_valid,
    input  wire [31:0] in_a,
    input  wire [31:0] in_b,
    output wire        out_valid,
    output reg  [31:0] out_result
);
  // Stage 1.
  wire a_zero, sign;
  wire [9:0] a_exp, es;
  wire [22:0] a_frac, b_frac;
  wire [1:0] special;
  fmul_unpack u_unpack (.a(in_a), .b(in_b), .a_zero(a_zero), .a_exp(a_exp), .a_frac(a_frac),
                        .b_frac(b_frac), .sign(sign), .es(es), .special(special));
  reg [23:0] s1_a, s1_b;
  reg [9:0] s1_es;
  reg s1_sign;
  reg [1:0] s1_special;

  // Stage 2.
  wire [47:0] csa_sum, csa_carry;
  mul_reduction #(.WA(24), .WB(24), .LINEAR_ARRAY(LINEAR_ARRAY)) u_csa (
      .a(s1_a), .b(s1_b), .sum(csa_sum), .carry(csa_carry));
  reg [47:0] s2_sum, s2_carry;
  reg [9:0] s2_es;
  reg s2_sign;
  reg [1:0] s2_special;

  // Stage 3.
  // The final adder as a carry select (two half-length carry chains, the
  // high half for both carries in): the alignment after it waits for half
  // the chain.
  wire [24:0] low_sum = {1'b0, s2_sum[23:0]} + {1'b0, s2_carry[23:0]};
  wire [23:0] high0 = s2_sum[47:24] + s2_carry[47:24];
  wire [23:0] high1 = s2_sum[47:24] + s2_carry[47:24] + 24'd1;
  wire [47:0] product = {low_sum[24] ? high1 : high0, low_sum[23:0]};
  wire [7:0] exp_field;
  wire [22:0] mant;
  wire guard, sticky, overflow;
  fmul_align u_align (.product(product), .es(s2_es), .exp_field(exp_field), .mant(mant),
                      .guard(guard), .overflow(overflow));
  fmul_sticky u_sticky (.product_sum(s2_sum), .product_carry(s2_carry), .top(product[47]),
                        .es(s2_es), .sticky(sticky));
  reg [7:0] s3_exp;
  reg [22:0] s3_mant;
  reg s3_guard, s3_sticky, s3_overflow, s3_sign;
  reg [1:0] s3_special;

  // Stage 4.
  wire [31:0] result;
  fmul_pack u_pack (.sign(s3_sign), .special(s3_special), .exp_field(s3_exp), .mant(s3_mant),
                    .guard(s3_guard), .sticky(s3_sticky), .overflow(s3_overflow), .result(result));

  always @(posedge clk) begin
    s1_a <= {1'b1, a_frac};
    s1_b <= {1'b1, b_frac};
    s1_es <= es;
    s1_sign <= sign;
    s1_special <= special;
    s2_sum <= csa_sum;
    s2_carry <= csa_carry;
    s2_es <= s1_es;
    s2_sign <= s1_sign;
    s2_special <= s1_special;
    s3_exp <= exp_field;
    s3_mant <= mant;
    s3_guard <= guard;
    s3_sticky <= sticky;
    s3_overflow <= overflow;
    s3_sign <= s2_sign;
    s3_special <= s2_special;
    out_result <= result;
  end

  valid_pipe #(.STAGES(4)) u_valid (.clk(clk), .rst_n(rst_n), .in_valid(in_valid),
                                .out_valid(out_valid));

  wire unused_ok = &{1'b0, a_zero, a_exp};  // (the merged unit's log reads them)
endmodule
