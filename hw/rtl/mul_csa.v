// mul_csa.v - carry-save partial-product reduction of an unsigned WA x WB
// multiplier as a linear array: one row of 3:2 counters per partial
// product, WB rows deep. sum + carry (mod 2^(WA+WB)) is the exact product
// a * b; the final carry-propagate adder is the instantiating module's next
// stage. The designs' reduction before mul_booth_wallace, and now its
// comparison (mul_reduction with LINEAR_ARRAY = 1; hw/README.md): the same
// function, about the same full adders, four times the logic depth.
// Combinational, Verilog-2005.
module mul_csa #(
    parameter WA = 24,
    parameter WB = 24
) (
    input  wire [WA-1:0]    a,
    input  wire [WB-1:0]    b,
    output reg  [WA+WB-1:0] sum,
    output reg  [WA+WB-1:0] carry
);
  localparam W = WA + WB;
  reg [W-1:0] pp;
  reg [W-1:0] s_next;
  integer i;
  always @* begin
    sum   = {W{1'b0}};
    carry = {W{1'b0}};
    for (i = 0; i < WB; i = i + 1) begin
      pp     = b[i] ? ({{WB{1'b0}}, a} << i) : {W{1'b0}};
      // 3:2 counter row: sum + carry + pp = s_next + (majority << 1).
      s_next = sum ^ carry ^ pp;
      carry  = ((sum & carry) | (sum & pp) | (carry & pp)) << 1;
      sum    = s_next;
    end
  end
endmodule
