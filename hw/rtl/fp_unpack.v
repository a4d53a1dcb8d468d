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

  // Leading zeros of the 23-bit subnormal mantissa (23 when it is 0).
  reg [4:0] lz;
  integer k;
  always @* begin
    lz = 5'd23;
    for (k = 0; k < 23; k = k + 1) if (x[k]) lz = 5'd22 - k[4:0];
  end
  wire [ 5:0] sub_shift = {1'b0, lz} + 6'd1;
  wire [22:0] sub_frac = x[22:0] << sub_shift;  // the leading one drops off the top
  assign exp  = is_sub ? -{5'd0, lz} : {2'd0, field};
  assign frac = is_sub ? sub_frac : x[22:0];
endmodule
