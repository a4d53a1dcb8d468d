// fmul_align.v - the IEEE binary32 multiplier's third stage, after the
// final adder: the 48-bit significand product P aligned to the result's
// fields, with the guard bit for rounding (the sticky bit is fmul_sticky's,
// beside the adder).
//   es >= 1 (normal result): the leading one is P[47] or P[46]; exponent
//     field es + P[47], overflow when that is >= 255.
//   es <= 0 (subnormal result, or exactly the smallest normal): P >> -es,
//     whatever P[47] is (both candidates agree), exponent field = the bit
//     left in the implicit position. Shifts of 25 or more leave no guard bit,
//     so the amount is clamped to 31.
// Combinational, Verilog-2005.
module fmul_align (
    input  wire [47:0] product,
    input  wire [ 9:0] es,
    output wire [ 7:0] exp_field,
    output wire [22:0] mant,
    output wire        guard,
    output wire        overflow
);
  wire        normal = ~es[9] & (es != 10'd0);
  wire        top = product[47];
  wire [46:0] norm = top ? product[46:0] : {product[45:0], 1'b0};  // the leading one dropped
  wire [ 9:0] es_neg = -es;
  wire [ 4:0] rshift = (es_neg[9:5] != 5'd0) ? 5'd31 : es_neg[4:0];
  wire [47:0] sub = product >> rshift;
  wire [ 9:0] exp_normal = es + {9'd0, top};
  assign exp_field = normal ? exp_normal[7:0] : {7'd0, sub[47]};
  assign mant = normal ? norm[46:24] : sub[46:24];
  assign guard = normal ? norm[23] : sub[23];
  wire unused_ok = &{1'b0, sub[22:0], norm[22:0]};
  assign overflow = normal & (exp_normal >= 10'd255);
endmodule
