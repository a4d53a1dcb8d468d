// fastpow_unit.v - pipelined Fastpow unit: out = bits of x^s, the
// approximation of Kwon, Park and Kyung, bit exact with the runtime
// reference (include/fastpow/Datapath.h, fastpowBits with ScalarOps) on
// every input bit pattern:
//   8.16 mode : out_result = fastpow_bits(in_base, in_exp & 32'h00FFFFFF)
//               (the paper's 24-bit exponent register; in_exp[31:24] ignored)
//   16.16 mode: out_result = fastpow_wide_bits(in_base, in_exp)
//               (only with WIDE = 1 and in_wide = 1)
//
// Parameter WIDE: 0 = the paper's 8.16-only unit (25x24 multiplier: the
// shifted 8.23 log is 25 bits wide for out-of-domain bases, so 25 rows are
// needed to be exact on every input; in_wide is ignored). 1 = 32x32
// multiplier, both modes (in 8.16 mode the exponent enters as S << 7 so that
// both modes share one product format, 16.39 -> shift by 16).
//
// Timing: one input per cycle, no stalls. An input is sampled on a rising
// edge E (in_valid = 1 there); its result is registered on edge E+3 and is
// on out_result / out_valid from then until edge E+4, where a consumer
// clocked by clk captures it: latency 4 cycles (four register stages, the
// output is a register), throughput 1 result per cycle. out_valid is
// in_valid delayed by exactly 4 cycles (rst_n: synchronous, active low,
// clears the valid bits only; the data registers are not reset).
//
// Stages (Datapath.h functions in brackets):
//  1 [negLogOfFloat] fp_unpack (subnormals renormalized by a leading-zero
//    count and a shift) and fastpow_log: the segment offset chosen by
//    frac[22:21] (threeSegments), NegLog = Offset - {exp, frac} (equal to
//    Datapath.h's ExtraLog - Normal + Offset), and the saturation
//    conditions of [saturate] (x == 1.0, Mag == 0, s == 0) as two bits.
//  2 [powOfNegLog, mulWide] LogIn = NegLog >> 7 (8.16) or NegLog (16.16)
//    times S: partial products reduced to sum + carry (mul_reduction).
//  3 [powOfNegLog] final carry-propagate adder of the product; the underflow
//    compare (Product >= 126 << (23 + ProductShift)), n = integer part of
//    Scaled (7 bits suffice when there is no underflow) and y (23 bits).
//  4 [twoToMinus, saturate] fastpow_exp2: the three 2^eta segments into
//    the mantissa field, 126 - n into the exponent field, underflow -> 0,
//    then the saturation mux.
module fastpow_unit #(
    parameter WIDE = 1,
    parameter LINEAR_ARRAY = 0  // 1: stage 2 is the linear array (mul_reduction)
) (
    input  wire        clk,
    input  wire        rst_n,
    input  wire        in_valid,
    input  wire        in_wide,
    input  wire [31:0] in_base,
    input  wire [31:0] in_exp,
    output wire        out_valid,
    output reg  [31:0] out_result
);
  localparam WA = (WIDE != 0) ? 32 : 25;  // log operand
  localparam WB = (WIDE != 0) ? 32 : 24;  // exponent operand
  localparam W = WA + WB;  // product
  localparam PS = (WIDE != 0) ? 16 : 9;  // ProductShift (product -> 16.23)

  // ------------------------------------------------------------------
  // Stage 1: -log2 |x| in 8.23 (negLogOfFloat) and the saturation flags.
  // ------------------------------------------------------------------
  wire        mode_wide = (WIDE != 0) & in_wide;
  wire x_zero, x_inf, x_nan;
  wire [9:0] x_exp;
  wire [22:0] x_frac;
  fp_unpack u_x (.x(in_base), .zero(x_zero), .inf(x_inf), .nan(x_nan), .exp(x_exp), .frac(x_frac));
  wire s_zero = mode_wide ? (in_exp == 32'd0) : (in_exp[23:0] == 24'd0);
  wire [31:0] neglog_sum, neglog_carry;
  wire force_res, force_one;
  fastpow_log u_log (.x(in_base), .x_zero(x_zero), .exp(x_exp), .frac(x_frac), .s_zero(s_zero),
                     .neglog_sum(neglog_sum),
                     .neglog_carry(neglog_carry), .force_res(force_res), .force_one(force_one));
  wire [31:0] neglog = neglog_sum + neglog_carry;

  // Multiplier operands.
  wire [WA-1:0] mul_a;
  wire [WB-1:0] mul_b;
  generate
    if (WIDE != 0) begin : g_wide_ops
      assign mul_a = mode_wide ? neglog : {7'd0, neglog[31:7]};
      assign mul_b = mode_wide ? in_exp : {1'b0, in_exp[23:0], 7'd0};
    end else begin : g_paper_ops
      assign mul_a = neglog[31:7];
      assign mul_b = in_exp[23:0];
    end
  endgenerate

  reg [WA-1:0] s1_a;
  reg [WB-1:0] s1_b;
  reg s1_force, s1_one;

  // ------------------------------------------------------------------
  // Stage 2: partial products -> carry-save sum + carry.
  // ------------------------------------------------------------------
  wire [W-1:0] csa_sum, csa_carry;
  mul_reduction #(
      .WA(WA),
      .WB(WB),
      .LINEAR_ARRAY(LINEAR_ARRAY)
  ) u_csa (
      .a(s1_a),
      .b(s1_b),
      .sum(csa_sum),
      .carry(csa_carry)
  );
  reg [W-1:0] s2_sum, s2_carry;
  reg s2_force, s2_one;

  // ------------------------------------------------------------------
  // Stage 3: final adder, underflow, n and y.
  // ------------------------------------------------------------------
  wire [W-1:0] product = s2_sum + s2_carry;
  wire underflow = (product[W-1:23+PS] >= 126);
  reg s3_uf, s3_force, s3_one;
  reg [6:0] s3_n;
  reg [22:0] s3_y;

  // ------------------------------------------------------------------
  // Stage 4: 2^eta segments, exponent field, underflow, saturation.
  // ------------------------------------------------------------------
  wire [31:0] result;
  fastpow_exp2 u_exp2 (.underflow(s3_uf), .n(s3_n), .y(s3_y), .force_res(s3_force),
                       .force_one(s3_one), .result(result));

  always @(posedge clk) begin
    // Data registers: loaded every cycle (no enable, no reset).
    s1_a <= mul_a;
    s1_b <= mul_b;
    s1_force <= force_res;
    s1_one <= force_one;
    s2_sum <= csa_sum;
    s2_carry <= csa_carry;
    s2_force <= s1_force;
    s2_one <= s1_one;
    s3_uf <= underflow;
    s3_n <= product[PS+29:PS+23];
    s3_y <= product[PS+22:PS];
    s3_force <= s2_force;
    s3_one <= s2_one;
    out_result <= result;
  end

  valid_pipe #(.STAGES(4)) u_valid (.clk(clk), .rst_n(rst_n), .in_valid(in_valid),
                                .out_valid(out_valid));

  // Bits that do not influence the result (named *unused* for the linter):
  // the exponent's top byte in 8.16-only units, the product's low bits,
  // the log's 7 LSBs (8.16 only), the classes only the multiplier needs.
  wire unused_ok = &{1'b0, in_wide, in_exp[31:24], product[PS-1:0], neglog[6:0], x_inf, x_nan};
endmodule
