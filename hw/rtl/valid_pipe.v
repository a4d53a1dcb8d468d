// valid_pipe.v - the valid bits of a pipeline with no stalls: out_valid is
// in_valid delayed by STAGES rising edges. rst_n (synchronous, active low)
// clears them; the data registers beside them load every cycle and are not
// reset. Verilog-2005.
module valid_pipe #(
    parameter STAGES = 4
) (
    input  wire clk,
    input  wire rst_n,
    input  wire in_valid,
    output wire out_valid
);
  reg [STAGES-1:0] valid;
  always @(posedge clk)
    if (!rst_n) valid <= {STAGES{1'b0}};
    else valid <= {valid[STAGES-2:0], in_valid};
  assign out_valid = valid[STAGES-1];
endmodule
