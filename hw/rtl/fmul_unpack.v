// fmul_unpack.v - the IEEE binary32 multiplier's first stage: both operands
// through fp_unpack (subnormals renormalized), the product's sign, its
// exponent before normalization and its special class.
//   es = exp_a + exp_b - 127: with significands in [2^23, 2^24) the product
//   P lies in [2^46, 2^48) and |a * b| = P * 2^(es - 173), so the biased
//   exponent of the result is es + P[47] (fmul_align).
//   special: 0 none, 1 zero (+-0), 2 infinity, 3 NaN (a NaN operand, or
//   inf * 0 either way round). A NaN result is the canonical quiet NaN.
// a's class, exponent and fraction are outputs too: the merged unit's
// Fastpow log reads them (fastpow_fmul.v). Combinational, Verilog-2005.
module fmul_unpack (
    input  wire [31:0] a,
    input  wire [31:0] b,
    output wire        a_zero,
    output wire [ 9:0] a_exp,
    output wire [22:0] a_frac,
    output wire [22:0] b_frac,
    output wire        sign,
    output wire [ 9:0] es,      // signed: -173 .. 383
    output wire [ 1:0] special
);
  wire a_inf, a_nan, b_zero, b_inf, b_nan;
  wire [9:0] b_exp;
  fp_unpack u_a (.x(a), .zero(a_zero), .inf(a_inf), .nan(a_nan), .exp(a_exp), .frac(a_frac));
  fp_unpack u_b (.x(b), .zero(b_zero), .inf(b_inf), .nan(b_nan), .exp(b_exp), .frac(b_frac));
  assign sign = a[31] ^ b[31];
  assign es = a_exp + b_exp - 10'd127;
  wire nan = a_nan | b_nan | (a_inf & b_zero) | (a_zero & b_inf);
  wire inf = a_inf | b_inf;
  wire zero = a_zero | b_zero;
  assign special = nan ? 2'd3 : inf ? 2'd2 : zero ? 2'd1 : 2'd0;
endmodule
