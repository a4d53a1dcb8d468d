// fmul_prepare.v - the IEEE binary32 multiplier's first stage, after
// fp_unpack of both operands: the product's sign, its exponent before
// normalization and its special class.
//   es = exp_a + exp_b - 127: with significands in [2^23, 2^24) the product
//   P lies in [2^46, 2^48) and |a * b| = P * 2^(es - 173), so the biased
//   exponent of the result is es + P[47] (fmul_align).
//   special: 0 none, 1 zero (+-0), 2 infinity, 3 NaN (a NaN operand, or
//   inf * 0 either way round). A NaN result is the canonical quiet NaN.
// Combinational, Verilog-2005.
module fmul_prepare (
    input  wire       sign_a,
    input  wire       zero_a,
    input  wire       inf_a,
    input  wire       nan_a,
    input  wire [9:0] exp_a,
    input  wire       sign_b,
    input  wire       zero_b,
    input  wire       inf_b,
    input  wire       nan_b,
    input  wire [9:0] exp_b,
    output wire       sign,
    output wire [9:0] es,       // signed: -173 .. 383
    output wire [1:0] special
);
  assign sign = sign_a ^ sign_b;
  assign es = exp_a + exp_b - 10'd127;
  wire nan = nan_a | nan_b | (inf_a & zero_b) | (zero_a & inf_b);
  wire inf = inf_a | inf_b;
  wire zero = zero_a | zero_b;
  assign special = nan ? 2'd3 : inf ? 2'd2 : zero ? 2'd1 : 2'd0;
endmodule
