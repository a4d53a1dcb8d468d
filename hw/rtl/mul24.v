// mul24.v - a plain 24x24 unsigned multiplier, pipelined like the Fastpow
// unit's multiplier (the mantissa multiplier of a single-precision FP
// multiplier): operand registers, stage A = partial-product reduction (mul_reduction),
// stage B = final 48-bit carry-propagate adder. Product on p three rising
// edges after the edge that samples a and b. The reference for the area
// comparison in hw/README.md (the Fastpow unit minus this = its overhead).
module mul24 #(
    parameter LINEAR_ARRAY = 0
) (
    input  wire        clk,
    input  wire [23:0] a,
    input  wire [23:0] b,
    output reg  [47:0] p
);
  reg  [23:0] a_r, b_r;
  wire [47:0] s_w, c_w;
  reg  [47:0] s_r, c_r;
  mul_reduction #(.WA(24), .WB(24), .LINEAR_ARRAY(LINEAR_ARRAY)) u_csa (
      .a(a_r), .b(b_r), .sum(s_w), .carry(c_w));
  always @(posedge clk) begin
    a_r <= a;
    b_r <= b;
    s_r <= s_w;
    c_r <= c_w;
    p   <= s_r + c_r;
  end
endmodule
