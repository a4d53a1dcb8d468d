// fastpow_exp2.v - the Fastpow unit's last stage (Fig. 7): 2^-(n + y) from
// the three linear segments of 2^eta (Eq. 8) written straight into the
// exponent and mantissa fields, then underflow and saturation.
//   eta = 7FFFFF - y = ~y; mantissa = the segment of eta on 23 bits (a 23-bit
//   CSA and adder; its value lies in [0, 7FFFFE] for every eta, so no carry
//   reaches the exponent); exponent field 126 - n (8-bit subtracter).
// Datapath.h: twoToMinus, powOfNegLog's select, saturate. Combinational.
module fastpow_exp2 (
    input  wire        underflow,  // -log2 x^s >= 126
    input  wire [ 6:0] n,          // integer part of -log2 x^s (no underflow: < 126)
    input  wire [22:0] y,          // its fraction, 0.23
    input  wire        force_res,
    input  wire        force_one,
    output wire [31:0] result
);
  wire [22:0] eta = ~y;
  wire [22:0] eq = {2'd0, eta[22:2]};
  wire [22:0] mant = (eta[22:21] == 2'd0) ? (eta - eq) :
                     (eta[22:21] == 2'd3) ? (eta + eq - 23'h200000) : (eta - 23'h080000);
  wire [ 7:0] exp_field = 8'd126 - {1'b0, n};
  wire [31:0] pow_bits = underflow ? 32'd0 : {1'b0, exp_field, mant};
  assign result = force_res ? (force_one ? 32'h3F80_0000 : 32'd0) : pow_bits;
endmodule
