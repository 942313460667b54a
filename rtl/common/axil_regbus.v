// axil_regbus: an AXI4-Lite slave that turns each transaction into one access of a simple register
// bus, the interface every cpsdrive peripheral core implements. One transaction at a time; a write
// whose address and data both arrived goes first, then a waiting read.
//
// Register bus (all in the clk domain, one access per pulse):
//   reg_wr    one-cycle pulse: write reg_wdata under reg_wstrb at reg_addr (the byte address)
//   reg_rd    one-cycle pulse: read reg_addr; the core drives reg_rdata combinationally in that
//             cycle (the value before the read's side effects, which happen at its clock edge)
// The AXI side answers OKAY always: a register block decodes every address of its window, a
// reserved one reads 0 and ignores writes (as Xilinx's AXI IP does), so there is no SLVERR to give.
// A write's response comes one cycle after the handshake of its last channel, a read's data one
// cycle after ARVALID/ARREADY.
`default_nettype none

module axil_regbus #(
    parameter integer ADDR_WIDTH = 16
) (
    input  wire                  clk,
    input  wire                  rst_n,          // ARESETn: synchronous, active low
    // AXI4-Lite slave
    input  wire [ADDR_WIDTH-1:0] s_axil_awaddr,
    input  wire                  s_axil_awvalid,
    output wire                  s_axil_awready,
    input  wire [31:0]           s_axil_wdata,
    input  wire [3:0]            s_axil_wstrb,
    input  wire                  s_axil_wvalid,
    output wire                  s_axil_wready,
    output wire [1:0]            s_axil_bresp,
    output reg                   s_axil_bvalid,
    input  wire                  s_axil_bready,
    input  wire [ADDR_WIDTH-1:0] s_axil_araddr,
    input  wire                  s_axil_arvalid,
    output wire                  s_axil_arready,
    output reg  [31:0]           s_axil_rdata,
    output wire [1:0]            s_axil_rresp,
    output reg                   s_axil_rvalid,
    input  wire                  s_axil_rready,
    // register bus master
    output wire                  reg_wr,
    output wire                  reg_rd,
    output wire [ADDR_WIDTH-1:0] reg_addr,
    output wire [31:0]           reg_wdata,
    output wire [3:0]            reg_wstrb,
    input  wire [31:0]           reg_rdata
);
  // The write's two channels are captured independently (AXI lets either come first).
  reg                  aw_held, w_held;
  reg [ADDR_WIDTH-1:0] aw_addr;
  reg [31:0]           w_data;
  reg [3:0]            w_strb;

  // A channel is accepted while its holding register is empty and no response is outstanding.
  assign s_axil_awready = !aw_held && !s_axil_bvalid;
  assign s_axil_wready  = !w_held && !s_axil_bvalid;

  wire aw_now = s_axil_awvalid && s_axil_awready;
  wire w_now  = s_axil_wvalid && s_axil_wready;
  wire have_aw = aw_held || aw_now;
  wire have_w  = w_held || w_now;

  // The register access of a write happens in the cycle both halves are present.
  assign reg_wr = have_aw && have_w && !s_axil_bvalid;
  wire [ADDR_WIDTH-1:0] wr_addr = aw_held ? aw_addr : s_axil_awaddr;

  // A read is accepted when no read response waits and no write access is being made this cycle.
  assign s_axil_arready = !s_axil_rvalid && !reg_wr;
  assign reg_rd = s_axil_arvalid && s_axil_arready;

  assign reg_addr  = reg_wr ? wr_addr : s_axil_araddr;
  assign reg_wdata = w_held ? w_data : s_axil_wdata;
  assign reg_wstrb = w_held ? w_strb : s_axil_wstrb;

  assign s_axil_bresp = 2'b00;
  assign s_axil_rresp = 2'b00;

  always @(posedge clk) begin
    if (!rst_n) begin
      aw_held       <= 1'b0;
      w_held        <= 1'b0;
      aw_addr       <= {ADDR_WIDTH{1'b0}};
      w_data        <= 32'd0;
      w_strb        <= 4'd0;
      s_axil_bvalid <= 1'b0;
      s_axil_rvalid <= 1'b0;
      s_axil_rdata  <= 32'd0;
    end else begin
      if (reg_wr) begin
        aw_held       <= 1'b0;
        w_held        <= 1'b0;
        s_axil_bvalid <= 1'b1;
      end else begin
        if (aw_now) begin
          aw_held <= 1'b1;
          aw_addr <= s_axil_awaddr;
        end
        if (w_now) begin
          w_held <= 1'b1;
          w_data <= s_axil_wdata;
          w_strb <= s_axil_wstrb;
        end
      end
      if (s_axil_bvalid && s_axil_bready) s_axil_bvalid <= 1'b0;

      if (reg_rd) begin
        s_axil_rvalid <= 1'b1;
        s_axil_rdata  <= reg_rdata;
      end else if (s_axil_rvalid && s_axil_rready) begin
        s_axil_rvalid <= 1'b0;
      end
    end
  end
endmodule

`default_nettype wire
