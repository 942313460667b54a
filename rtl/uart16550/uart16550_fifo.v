// uart16550_fifo: the 16-entry FIFO behind THR and RBR. The core decides what is legal (capacity
// 16 in FIFO mode, 1 in 16450 mode, overruns); this only stores. The head is read combinationally:
// RBR must show it in the read's own cycle, and the transmitter loads it the cycle it pops.
// Flip-flops, not block RAM: a RAM's registered read port could not give the head that same cycle.
`default_nettype none

module uart16550_fifo #(
    parameter integer WIDTH = 8
) (
    input  wire             clk,
    input  wire             rst,    // synchronous, active high
    input  wire             clr,    // empties the FIFO; wins over push and pop in the same cycle
    input  wire             push,   // append wdata (the caller checked there is room, or pops too)
    input  wire             pop,    // drop the head (the caller checked it is not empty)
    input  wire             ovw,    // replace the head with wdata (16450 mode overrun, one entry)
    input  wire [WIDTH-1:0] wdata,
    output wire [WIDTH-1:0] head,   // undefined while empty
    output reg  [4:0]       level   // 0..16
);
  reg [WIDTH-1:0] mem[0:15];
  reg [3:0]       wp, rp;

  assign head = mem[rp];

  always @(posedge clk) begin
    if (rst || clr) begin
      wp    <= 4'd0;
      rp    <= 4'd0;
      level <= 5'd0;
    end else begin
      if (push) wp <= wp + 4'd1;
      if (pop) rp <= rp + 4'd1;
      if (push && !pop) level <= level + 5'd1;
      else if (pop && !push) level <= level - 5'd1;
    end
  end

  // No reset: an entry is never read before it is written (head is only used while level != 0).
  always @(posedge clk) begin
    if (push) mem[wp] <= wdata;
    else if (ovw) mem[rp] <= wdata;
  end
endmodule

`default_nettype wire
