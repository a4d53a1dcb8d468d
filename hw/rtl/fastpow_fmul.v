// fastpow_fmul.v - an IEEE binary32 multiplier that is also the Fastpow
// unit (the paper's Fig. 9): both share the operand unpacking, the 25x24
// partial-product reduction (mul_reduction) and the final adder; Fastpow
// adds its log (fastpow_log), the operand muxes, the underflow compare and
// its 2^eta stage (fastpow_exp2).
//   in_op = 0: out_result = in_a * in_b exactly as fmul32.v (round to
//              nearest even, subnormals exact, canonical NaN 0x7FC00000)
//   in_op = 1: out_result = fastpow_bits(in_a, in_b[23:0]) (in_a the base,
//              in_b[23:0] the 8.16 exponent register; in_b[31:24] ignored)
// Timing: one input per cycle in either mode, switching freely; out_valid
// is in_valid delayed by 4 cycles in both modes (as fmul32). rst_n
// (synchronous, active low) clears the valid bits only.
// The multiplier is 25 bits wide on in_a's side because the 8.16 log of an
// out-of-domain base (x > 1, inf, NaN) needs 25 bits; in_b's side (24 bits,
// the Booth digits) is the multiplier's.
module fastpow_fmul #(
    parameter LINEAR_ARRAY = 0
) (
    input  wire        clk,
    input  wire        rst_n,
    input  wire        in_valid,
    input  wire        in_op,
    input  wire [31:0] in_a,
    input  wire [31:0] in_b,
    output wire        out_valid,
    output reg  [31:0] out_result
);
  // Stage 1: both operands unpacked (in_a's renormalization serves both
  // modes), the multiplier's exponent and class, Fastpow's log and flags.
  wire a_zero, sign;
  wire [9:0] a_exp, es;
  wire [22:0] a_frac, b_frac;
  wire [1:0] special;
  fmul_unpack u_unpack (.a(in_a), .b(in_b), .a_zero(a_zero), .a_exp(a_exp), .a_frac(a_frac),
                        .b_frac(b_frac), .sign(sign), .es(es), .special(special));
  wire [31:0] log_sum, log_carry;
  wire force_res, force_one;
  fastpow_log u_log (.x(in_a), .x_zero(a_zero), .exp(a_exp), .frac(a_frac),
                     .s_zero(in_b[23:0] == 24'd0), .neglog_sum(log_sum),
                     .neglog_carry(log_carry), .force_res(force_res), .force_one(force_one));
  // The multiplier's operand a is neglog[31:7] (Fastpow) or the significand
  // (multiply). The log's carry-propagate adder is split across the stage
  // boundary: its low 16 bits here, their carry and the high bits' sum and
  // carry registered, the high adder at the start of stage 2, where the
  // Booth-Wallace tree leaves room (hw/README.md). In multiply mode the
  // high adder adds 0 to the significand's high bits.
  wire [16:0] log_low = {1'b0, log_sum[15:0]} + {1'b0, log_carry[15:0]};
  wire [24:0] significand = {2'b01, a_frac};
  reg [8:0] s1_a_low;  // a[8:0]: neglog[15:7], or the significand's
  reg [15:0] s1_a_high_x, s1_a_high_y;  // a[24:9] = x + y + carry_in
  reg s1_a_carry_in;
  reg [23:0] s1_b;
  reg [9:0] s1_es;
  reg [1:0] s1_special;
  reg s1_op, s1_sign, s1_force, s1_one;

  // Stage 2: the log's high adder, then the shared reduction.
  wire [15:0] a_high = s1_a_high_x + s1_a_high_y + {15'd0, s1_a_carry_in};
  wire [24:0] s1_a = {a_high, s1_a_low};
  wire [48:0] csa_sum, csa_carry;
  mul_reduction #(.WA(25), .WB(24), .LINEAR_ARRAY(LINEAR_ARRAY)) u_csa (
      .a(s1_a), .b(s1_b), .sum(csa_sum), .carry(csa_carry));
  reg [48:0] s2_sum, s2_carry;
  reg [9:0] s2_es;
  reg [1:0] s2_special;
  reg s2_op, s2_sign, s2_force, s2_one;

  // Stage 3: the shared final adder; the multiplier's alignment and sticky
  // bit, Fastpow's underflow compare, n and y (product in 16.32, shift 9).
  // The final adder as a carry select (two half-length carry chains, the
  // high half for both carries in): the alignment after it waits for half
  // the chain.
  wire [24:0] low_sum = {1'b0, s2_sum[23:0]} + {1'b0, s2_carry[23:0]};
  wire [24:0] high0 = s2_sum[48:24] + s2_carry[48:24];
  wire [24:0] high1 = s2_sum[48:24] + s2_carry[48:24] + 25'd1;
  wire [48:0] product = {low_sum[24] ? high1 : high0, low_sum[23:0]};
  wire [7:0] exp_field;
  wire [22:0] mant;
  wire guard, sticky, overflow;
  fmul_align u_align (.product(product[47:0]), .es(s2_es), .exp_field(exp_field), .mant(mant),
                      .guard(guard), .overflow(overflow));
  fmul_sticky u_sticky (.product_sum(s2_sum[47:0]), .product_carry(s2_carry[47:0]),
                        .top(product[47]), .es(s2_es), .sticky(sticky));
  wire underflow = (product[48:32] >= 17'd126);
  reg [7:0] s3_exp;
  reg [22:0] s3_mant;
  reg [1:0] s3_special;
  reg s3_guard, s3_sticky, s3_overflow, s3_sign;
  reg [6:0] s3_n;
  reg [22:0] s3_y;
  reg s3_uf, s3_op, s3_force, s3_one;

  // Stage 4: rounding or 2^eta, then the mode's result.
  wire [31:0] mul_result, pow_result;
  fmul_pack u_pack (.sign(s3_sign), .special(s3_special), .exp_field(s3_exp), .mant(s3_mant),
                    .guard(s3_guard), .sticky(s3_sticky), .overflow(s3_overflow),
                    .result(mul_result));
  fastpow_exp2 u_exp2 (.underflow(s3_uf), .n(s3_n), .y(s3_y), .force_res(s3_force),
                       .force_one(s3_one), .result(pow_result));

  always @(posedge clk) begin
    s1_a_low <= in_op ? log_low[15:7] : significand[8:0];
    s1_a_high_x <= in_op ? log_sum[31:16] : significand[24:9];
    s1_a_high_y <= in_op ? log_carry[31:16] : 16'd0;
    s1_a_carry_in <= in_op & log_low[16];
    s1_b <= in_op ? in_b[23:0] : {1'b1, b_frac};
    s1_es <= es;
    s1_special <= special;
    s1_op <= in_op;
    s1_sign <= sign;
    s1_force <= force_res;
    s1_one <= force_one;
    s2_sum <= csa_sum;
    s2_carry <= csa_carry;
    s2_es <= s1_es;
    s2_special <= s1_special;
    s2_op <= s1_op;
    s2_sign <= s1_sign;
    s2_force <= s1_force;
    s2_one <= s1_one;
    s3_exp <= exp_field;
    s3_mant <= mant;
    s3_special <= s2_special;
    s3_guard <= guard;
    s3_sticky <= sticky;
    s3_overflow <= overflow;
    s3_sign <= s2_sign;
    s3_n <= product[38:32];
    s3_y <= product[31:9];
    s3_uf <= underflow;
    s3_op <= s2_op;
    s3_force <= s2_force;
    s3_one <= s2_one;
    out_result <= s3_op ? pow_result : mul_result;
  end

  valid_pipe #(.STAGES(4)) u_valid (.clk(clk), .rst_n(rst_n), .in_valid(in_valid),
                                .out_valid(out_valid));

  wire unused_ok = &{1'b0, log_low[6:0], product[8:0]};
endmodule
