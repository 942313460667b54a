// sync_ff: a two-flip-flop synchronizer for an asynchronous input (a pin: a switch, an encoder
// phase, a serial line). Its output follows the input two clock edges later; the first stage may go
// metastable on real silicon and has a whole cycle to settle before the second samples it.
`default_nettype none

module sync_ff #(
    parameter integer WIDTH = 1,
    parameter [WIDTH-1:0] RESET_VALUE = {WIDTH{1'b0}}
) (
    input  wire             clk,
    input  wire             rst,    // synchronous, active high
    input  wire [WIDTH-1:0] d,
    output wire [WIDTH-1:0] q
);
  (* ASYNC_REG = "TRUE" *) reg [WIDTH-1:0] meta, stable;
  always @(posedge clk) begin
    if (rst) begin
      meta   <= RESET_VALUE;
      stable <= RESET_VALUE;
    end else begin
      meta   <= d;
      stable <= meta;
    end
  end
  assign q = stable;
endmodule

`default_nettype wire
