// fastpow_fmul.v - an IEEE binary32 multiplier that is also the Fastpow
// unit (the paper's Fig. 9): both share the operand unpacking, the 25x24
// carry-save array and the final adder; Fastpow adds its log (fastpow_log),
// the operand muxes, the underflow compare and its 2^eta stage
// (fastpow_exp2).
//   in_op = 0: out_result = in_a * in_b exactly as fmul32.v (round to
//              nearest even, subnormals exact, canonical NaN 0x7FC00000)
//   in_op = 1: out_result = fastpow_bits(in_a, in_b[23:0]) (in_a the base,
//              in_b[23:0] the 8.16 exponent register; in_b[31:24] ignored)
// Timing: one input per cycle in either mode, switching freely; out_valid
// is in_valid delayed by 4 cycles in both modes (as fmul32). rst_n
// (synchronous, active low) clears the valid bits only.
// The array is 25 columns wide because the 8.16 log of an out-of-domain
// base (x > 1, inf, NaN) needs 25 bits; its depth (24 rows, in_b's side) is
// the multiplier's.
module fastpow_fmul (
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
  wire [31:0] neglog;
  wire force_res, force_one;
  fastpow_log u_log (.x(in_a), .x_zero(a_zero), .exp(a_exp), .frac(a_frac),
                     .s_zero(in_b[23:0] == 24'd0), .neglog(neglog),
                     .force_res(force_res), .force_one(force_one));
  reg [24:0] s1_a;
  reg [23:0] s1_b;
  reg [9:0] s1_es;
  reg [1:0] s1_special;
  reg s1_op, s1_sign, s1_force, s1_one;

  // Stage 2: the shared array.
  wire [48:0] csa_sum, csa_carry;
  mul_csa #(.WA(25), .WB(24)) u_csa (.a(s1_a), .b(s1_b), .sum(csa_sum), .carry(csa_carry));
  reg [48:0] s2_sum, s2_carry;
  reg [9:0] s2_es;
  reg [1:0] s2_special;
  reg s2_op, s2_sign, s2_force, s2_one;

  // Stage 3: the shared final adder; the multiplier's alignment and
  // Fastpow's underflow compare, n and y (product in 16.32, shift 9).
  wire [48:0] product = s2_sum + s2_carry;
  wire [7:0] exp_field;
  wire [22:0] mant;
  wire guard, sticky, overflow;
  fmul_align u_align (.product(product[47:0]), .es(s2_es), .exp_field(exp_field), .mant(mant),
                      .guard(guard), .sticky(sticky), .overflow(overflow));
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
    s1_a <= in_op ? neglog[31:7] : {2'b01, a_frac};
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

  wire unused_ok = &{1'b0, neglog[6:0], product[8:0]};
endmodule
