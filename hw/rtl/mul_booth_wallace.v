// mul_booth_wallace.v - partial-product reduction of an unsigned WA x WB
// multiplier as the paper's multiplier does it: radix-4 (modified) Booth
// recoding of b, then a Wallace tree of 3:2 counters. The interface is
// mul_csa's (the linear array it replaces in every design): sum + carry
// (mod 2^(WA+WB)) is the exact product a * b; the carry-propagate adder is
// the instantiating module's next stage. Combinational, Verilog-2005.
//
// Booth: b, zero-extended, is read in ND = WB/2 + 1 overlapping groups
// (b[2i+1], b[2i], b[2i-1]), each a digit d_i in {-2, -1, 0, 1, 2} with
// b = sum d_i 4^i (the last group's b[2i+1] is an extension zero, so its
// digit is not negative). Row i is d_i * a << 2i as a (WA+2)-bit two's
// complement number: |d_i| * a, inverted where b[2i+1] is set, whose +1
// goes into row i+1's bit 2i (empty there: that row starts at 2i+2). Its
// sign s_i = b[2i+1] is not extended: s_i * -2^(WA+1) = ~s_i * 2^(WA+1) -
// 2^(WA+1), so row i has ~s_i at bit WA+1 and one constant row holds the
// sum of the -2^(WA+1+2i), all modulo 2^(WA+WB).
//
// Wallace: the ND + 1 rows are reduced level by level, each level's rows
// three at a time into a row of full adders (their sum, and their majority
// shifted up one), the one or two left over passed down, until two rows
// remain: 6 levels for 24 x 24 (14 rows), where mul_csa chains 24. Rows
// are full width; synthesis drops the counters of constant-zero bits.
module mul_booth_wallace #(
    parameter WA = 24,
    parameter WB = 24
) (
    input  wire [WA-1:0]    a,
    input  wire [WB-1:0]    b,
    output wire [WA+WB-1:0] sum,
    output wire [WA+WB-1:0] carry
);
  localparam W = WA + WB;
  localparam ND = WB / 2 + 1;  // Booth digits
  localparam N0 = ND + 1;  // rows entering the tree: one per digit, and the constant

  // Rows at level `level` of the tree (level 0: N0).
  function integer rows_at;
    input integer level;
    integer l, n;
    begin
      n = N0;
      for (l = 0; l < level; l = l + 1) n = (n / 3) * 2 + n % 3;
      rows_at = n;
    end
  endfunction
  // Levels of counters until two rows remain.
  function integer tree_levels;
    input integer unused;
    integer l;
    begin
      l = 0;
      while (rows_at(l) > 2) l = l + 1;
      tree_levels = l + 0 * unused;
    end
  endfunction
  // The sign rows' constant: -sum 2^(WA+1+2i), modulo 2^W.
  function [W-1:0] sign_constant;
    input integer unused;
    integer k;
    reg [W+2*ND+WA:0] c;
    begin
      c = 0;
      for (k = 0; k < ND; k = k + 1) c = c - ({{(W + 2 * ND + WA) {1'b0}}, 1'b1} << (WA + 1 + 2 * k));
      sign_constant = c[W-1:0] | {W{1'b0 & unused[0]}};
    end
  endfunction

  localparam NL = tree_levels(0);

  // --- Level 0: the Booth rows, then the constant row --------------------
  // Row r is rows0[r*W +: W]; each level of the tree has its own vector.
  wire [W*N0-1:0] rows0;
  // b with b[-1] = 0 below and extension zeros above.
  wire [2*ND:0] bx = {{(2 * ND - WB) {1'b0}}, b, 1'b0};
  genvar i;
  generate
    for (i = 0; i < ND; i = i + 1) begin : g_digit
      wire low_bit = bx[2*i], mid_bit = bx[2*i+1], high_bit = bx[2*i+2];
      wire one = mid_bit ^ low_bit;
      wire two = (high_bit & ~mid_bit & ~low_bit) | (~high_bit & mid_bit & low_bit);
      // |d_i| * a in WA + 1 bits, inverted for a negative digit.
      wire [WA:0] mag = one ? {1'b0, a} : two ? {a, 1'b0} : {(WA + 1) {1'b0}};
      wire [W+2*ND+WA:0] digit_row = {{(W + 2 * ND - 1) {1'b0}}, ~high_bit,
                                      mag ^ {(WA + 1) {high_bit}}} << (2 * i);
      wire unused_high = &{1'b0, digit_row[W+2*ND+WA:W]};  // beyond 2^W
      if (i == 0) begin : g_first
        assign rows0[0+:W] = digit_row[W-1:0];
      end else begin : g_next
        // The previous digit's +1, at bit 2i - 2.
        wire [W+2*ND:0] plus_one = {{(W + 2 * ND) {1'b0}}, bx[2*i]} << (2 * i - 2);
        wire unused_plus = &{1'b0, plus_one[W+2*ND:W]};
        assign rows0[i*W+:W] = digit_row[W-1:0] | plus_one[W-1:0];
      end
    end
  endgenerate
  assign rows0[ND*W+:W] = sign_constant(0);

  // --- The tree ----------------------------------------------------------
  genvar lv, g, j;
  generate
    for (lv = 0; lv < NL; lv = lv + 1) begin : g_level
      localparam integer N = rows_at(lv);
      localparam integer N2 = rows_at(lv + 1);
      wire [W*N-1:0] in_rows;
      wire [W*N2-1:0] out_rows;
      if (lv == 0) begin : g_from_booth
        assign in_rows = rows0;
      end else begin : g_from_level
        assign in_rows = g_level[lv-1].out_rows;
      end
      for (g = 0; g < N / 3; g = g + 1) begin : g_counter
        wire [W-1:0] x = in_rows[(3*g)*W+:W], y = in_rows[(3*g+1)*W+:W], z = in_rows[(3*g+2)*W+:W];
        wire [W-1:0] majority = (x & y) | (x & z) | (y & z);
        wire unused_top = majority[W-1];  // beyond 2^W
        assign out_rows[(2*g)*W+:W] = x ^ y ^ z;
        assign out_rows[(2*g+1)*W+:W] = {majority[W-2:0], 1'b0};
      end
      for (j = 0; j < N % 3; j = j + 1) begin : g_pass
        assign out_rows[(2*(N/3)+j)*W+:W] = in_rows[(3*(N/3)+j)*W+:W];
      end
    end
    if (NL == 0) begin : g_no_tree
      assign sum = rows0[0+:W];
      assign carry = rows0[W+:W];
    end else begin : g_tree_out
      assign sum = g_level[NL-1].out_rows[0+:W];
      assign carry = g_level[NL-1].out_rows[W+:W];
    end
  endgenerate
endmodule
