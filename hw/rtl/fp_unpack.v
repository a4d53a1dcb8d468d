// fp_unpack.v - one binary32 operand taken apart for a multiplier datapath
// (the Fastpow unit's log and the IEEE multiplier share it): its class, and
// its magnitude as 1.frac * 2^(exp - 127) with subnormals renormalized, so
// that the significand always has its leading one and the multiplier needs
// no normalization of its own inputs. The sign bit is ignored.
//   normal (field 1..254) and inf/NaN (field 255): exp = the field, frac = the field's
//   subnormal (field 0, m != 0): exp = -lz, frac = m shifted up past its leading one,
//     where lz = leading zeros of the 23-bit m (value m * 2^-149 = 2^(-127 - lz) * 1.frac)
//   zero: exp = -23, frac = 0 (callers test `zero` first)
// Combinational, Verilog-2005.
module fp_unpack (
    input  wire [31:0] x,
    output wire        zero,
    output wire        inf,
    output wire        nan,
    output wire [ 9:0] exp,   // signed, two's complement: -23 .. 255
    output wire [22:0] frac
);
  wire [7:0] field = x[30:23];
  wire       is_sub = (field == 8'd0);
  assign zero = is_sub & (x[22:0] == 23'd0);
  assign inf  = (field == 8'hFF) & (x[22:0] == 23'd0);
  assign nan  = (field == 8'hFF) & (x[22:0] != 23'd0);

  // Leading zeros of the 23-bit subnormal mantissa (23 when it is 0), as a
  // tree: the mantissa padded to 32 bits with a one below it, each pair of
  // bits a (found, position) node, merged five times (one LUT level each
  // on iCE40, where a priority chain took one LUT per bit).
  wire [31:0] padded = {x[22:0], 1'b1, 8'd0};
  // Level L: 32 >> L nodes, node k's position bits in pL[k*L +: L].
  wire [15:0] f1;
  wire [15:0] p1;
  wire [7:0] f2;
  wire [15:0] p2;
  wire [3:0] f3;
  wire [11:0] p3;
  wire [1:0] f4;
  wire [7:0] p4;
  genvar j;
  generate
    for (j = 0; j < 16; j = j + 1) begin : g_l1
      assign f1[j] = padded[2*j+1] | padded[2*j];
      assign p1[j] = ~padded[2*j+1];
    end
    for (j = 0; j < 8; j = j + 1) begin : g_l2
      assign f2[j] = f1[2*j+1] | f1[2*j];
      assign p2[2*j+:2] = f1[2*j+1] ? {1'b0, p1[2*j+1]} : {1'b1, p1[2*j]};
    end
    for (j = 0; j < 4; j = j + 1) begin : g_l3
      assign f3[j] = f2[2*j+1] | f2[2*j];
      assign p3[3*j+:3] = f2[2*j+1] ? {1'b0, p2[(2*j+1)*2+:2]} : {1'b1, p2[(2*j)*2+:2]};
    end
    for (j = 0; j < 2; j = j + 1) begin : g_l4
      assign f4[j] = f3[2*j+1] | f3[2*j];
      assign p4[4*j+:4] = f3[2*j+1] ? {1'b0, p3[(2*j+1)*3+:3]} : {1'b1, p3[(2*j)*3+:3]};
    end
  endgenerate
  // (f4[0] is set: the padding's one.)
  wire [4:0] lz = f4[1] ? {1'b0, p4[7:4]} : {1'b1, p4[3:0]};
  // Shifted up by lz the leading one is bit 22: the fraction is below it.
  wire [22:0] shifted = x[22:0] << lz;
  wire [22:0] sub_frac = {shifted[21:0], 1'b0};
  wire unused_ok = &{1'b0, x[31], shifted[22], f4[0]};  // the sign is the caller's
  assign exp  = is_sub ? -{5'd0, lz} : {2'd0, field};
  assign frac = is_sub ? sub_frac : x[22:0];
endmodule
