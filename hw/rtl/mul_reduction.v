// mul_reduction.v - the partial-product reduction every design's stage 2
// instantiates: mul_booth_wallace (radix-4 Booth recoding and a Wallace
// tree, the paper's multiplier), or with LINEAR_ARRAY = 1 the linear
// carry-save array mul_csa that the designs used before, kept for the
// comparison in hw/README.md. Both give sum + carry = a * b (mod
// 2^(WA+WB)). Combinational, Verilog-2005.
module mul_reduction #(
    parameter WA = 24,
    parameter WB = 24,
    parameter LINEAR_ARRAY = 0
) (
    input  wire [WA-1:0]    a,
    input  wire [WB-1:0]    b,
    output wire [WA+WB-1:0] sum,
    output wire [WA+WB-1:0] carry
);
  generate
    if (LINEAR_ARRAY != 0) begin : g_linear
      mul_csa #(.WA(WA), .WB(WB)) u_csa (.a(a), .b(b), .sum(sum), .carry(carry));
    end else begin : g_tree
      mul_booth_wallace #(.WA(WA), .WB(WB)) u_tree (.a(a), .b(b), .sum(sum), .carry(carry));
    end
  endgenerate
endmodule
