// fastpow_log.v - the Fastpow unit's first stage (Fig. 6): -log2 |x| in
// 8.23 fixed point from the three linear segments of the mantissa (Eq. 3),
// and the saturation conditions of Datapath.h's `saturate`.
//   neglog_sum + neglog_carry = Offset(frac) - {exp, frac}, mod 2^32
// where {exp, frac} is fp_unpack's magnitude (exp sign-extended), so that
// for a normal x it is the bits of |x| and for a subnormal it equals
// Datapath.h's ExtraLog - float(m) (149 << 23 - ((149 - lz) << 23 | frac)).
// Offset is the segment's constant and slope term selected by frac[22:21]
// (the select form of threeSegments, equal to its max-of-lines form for
// every frac). The log leaves in carry-save form, as the paper's CSA gives
// it: the instantiating design places the carry-propagate adder (one stage
// or split across two, fastpow_fmul.v). Combinational, Verilog-2005.
module fastpow_log (
    input  wire [31:0] x,          // the base, any bit pattern
    input  wire        x_zero,     // fp_unpack's zero
    input  wire [ 9:0] exp,        // fp_unpack's exp
    input  wire [22:0] frac,       // fp_unpack's frac
    input  wire        s_zero,     // the exponent register is 0
    output wire [31:0] neglog_sum,
    output wire [31:0] neglog_carry,
    output wire        force_res,  // the result is forced: s == 0, x == +-0 or x == 1
    output wire        force_one   // ... to 1.0 (else to +0)
);
  wire [31:0] quarter = {11'd0, frac[22:2]};
  localparam [31:0] LOGK0 = 32'd127 << 23;
  localparam [31:0] LOGK1 = (32'd127 << 23) - (32'd1 << 19);
  localparam [31:0] LOGK2 = (32'd127 << 23) - (32'd1 << 21);
  // Offset - magnitude as one carry-save step: K + (-q, 0 or q) +
  // ~magnitude + 1, the segment's +1s folded into its constant. Each bit
  // reads frac[22:21], one quarter bit and one magnitude bit: one LUT4 on
  // iCE40, ahead of the design's carry chain.
  wire seg0 = (frac[22:21] == 2'd0), seg3 = (frac[22:21] == 2'd3);
  wire [31:0] constant = seg0 ? LOGK0 + 32'd2 : seg3 ? LOGK2 + 32'd1 : LOGK1 + 32'd1;
  wire [31:0] slope = seg0 ? ~quarter : seg3 ? quarter : 32'd0;
  wire [31:0] inv_mag = ~{exp[8:0], frac};  // exp * 2^23 mod 2^32, inverted
  wire [31:0] csa_s = constant ^ slope ^ inv_mag;
  wire [31:0] csa_c = (constant & slope) | (constant & inv_mag) | (slope & inv_mag);
  assign neglog_sum = csa_s;
  assign neglog_carry = {csa_c[30:0], 1'b0};

  // Precedence: s == 0 -> 1.0, else x == +-0 -> 0, else x == 1 -> 1.0.
  wire x_one = (x == 32'h3F80_0000);
  assign force_res = s_zero | x_zero | x_one;
  assign force_one = s_zero | (~x_zero & x_one);

  wire unused_ok = &{1'b0, csa_c[31], exp[9]};  // above 2^32
endmodule
