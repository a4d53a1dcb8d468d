// fmul_sticky.v - the IEEE binary32 multiplier's sticky bit, in the final
// adder's stage and without waiting for it: whether any bit of the 48-bit
// significand product P = sum + carry below the rounding position is set.
// The low k bits of sum + carry are all zero exactly where the low k bits
// of (sum ^ carry) ^ ((sum | carry) << 1) are (each bit's carry in is then
// the or of the bits below).
//   es >= 1: the bits below P[23] (P[47] set) or P[22] (clear);
//   es <= 0: the bits a right shift by min(-es, 31) drops below the guard
//     bit, P below bit 23 + min(-es, 31): es <= 22 - k drops bit k, a
//     compare with a constant a bit, from es alone.
// Combinational, Verilog-2005.
module fmul_sticky (
    input  wire [47:0] product_sum,
    input  wire [47:0] product_carry,
    input  wire        top,            // P[47], from the final adder
    input  wire [ 9:0] es,
    output wire        sticky
);
  wire normal = ~es[9] & (es != 10'd0);
  wire [47:0] nonzero = (product_sum ^ product_carry) ^ {(product_sum[46:0] | product_carry[46:0]), 1'b0};
  wire [47:0] below_mask;
  genvar k;
  generate
    for (k = 0; k < 48; k = k + 1) begin : g_mask
      if (k < 23) begin : g_always
        assign below_mask[k] = 1'b1;
      end else begin : g_compare
        localparam signed [9:0] LAST = 22 - k;  // the largest es that drops bit k
        assign below_mask[k] = $signed(es) <= LAST;
      end
    end
  endgenerate
  wire sticky_sub = (nonzero & below_mask) != 48'd0;
  wire sticky_normal = top ? (nonzero[22:0] != 23'd0) : (nonzero[21:0] != 22'd0);
  assign sticky = normal ? sticky_normal : sticky_sub;
endmodule
