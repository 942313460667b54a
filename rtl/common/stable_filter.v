// stable_filter: passes a (synchronized) input on only after it has held one value for STABLE_CYCLES
// consecutive clock cycles. With a few cycles it is an encoder's glitch filter (a spike shorter than
// that never reaches the decoder); with a millisecond's worth it debounces a mechanical switch.
`default_nettype none

module stable_filter #(
    parameter integer STABLE_CYCLES = 4,   // >= 1; 1 passes every change one cycle late
    parameter integer COUNT_WIDTH = 3,     // holds STABLE_CYCLES - 1
    parameter         RESET_VALUE = 1'b0
) (
    input  wire clk,
    input  wire rst,   // synchronous, active high
    input  wire d,
    output reg  q
);
  reg [COUNT_WIDTH-1:0] same;  // cycles d has differed from q, in a row

  always @(posedge clk) begin
    if (rst) begin
      q    <= RESET_VALUE;
      same <= {COUNT_WIDTH{1'b0}};
    end else if (d == q) begin
      same <= {COUNT_WIDTH{1'b0}};
    end else if (same == STABLE_CYCLES[COUNT_WIDTH-1:0] - 1'b1) begin
      q    <= d;
      same <= {COUNT_WIDTH{1'b0}};
    end else begin
      same <= same + 1'b1;
    end
  end
endmodule

`default_nettype wire
