// qei_axil: the quadrature encoder interface (qei_core) as an AXI4-Lite slave, window 0x10000
// (fw::board::qei_base; the registers at 0x00..0x1C, the rest reads 0).
`default_nettype none

module qei_axil #(
    parameter integer ADDR_WIDTH = 16,
    parameter integer FILTER_CYCLES = 3
) (
    input  wire                  clk,
    input  wire                  rst_n,
    input  wire [ADDR_WIDTH-1:0] s_axil_awaddr,
    input  wire                  s_axil_awvalid,
    output wire                  s_axil_awready,
    input  wire [31:0]           s_axil_wdata,
    input  wire [3:0]            s_axil_wstrb,
    input  wire                  s_axil_wvalid,
    output wire                  s_axil_wready,
    output wire [1:0]            s_axil_bresp,
    output wire                  s_axil_bvalid,
    input  wire                  s_axil_bready,
    input  wire [ADDR_WIDTH-1:0] s_axil_araddr,
    input  wire                  s_axil_arvalid,
    output wire                  s_axil_arready,
    output wire [31:0]           s_axil_rdata,
    output wire [1:0]            s_axil_rresp,
    output wire                  s_axil_rvalid,
    input  wire                  s_axil_rready,
    input  wire                  qei_a,
    input  wire                  qei_b,
    input  wire                  qei_i,
    output wire                  irq
);
  wire rst = !rst_n;

  wire                  reg_wr, reg_rd;
  wire [ADDR_WIDTH-1:0] reg_addr;
  wire [31:0]           reg_wdata, reg_rdata;
  wire [3:0]            reg_wstrb;

  axil_regbus #(.ADDR_WIDTH(ADDR_WIDTH)) bus (
      .clk(clk), .rst_n(rst_n),
      .s_axil_awaddr(s_axil_awaddr), .s_axil_awvalid(s_axil_awvalid), .s_axil_awready(s_axil_awready),
      .s_axil_wdata(s_axil_wdata), .s_axil_wstrb(s_axil_wstrb), .s_axil_wvalid(s_axil_wvalid),
      .s_axil_wready(s_axil_wready),
      .s_axil_bresp(s_axil_bresp), .s_axil_bvalid(s_axil_bvalid), .s_axil_bready(s_axil_bready),
      .s_axil_araddr(s_axil_araddr), .s_axil_arvalid(s_axil_arvalid), .s_axil_arready(s_axil_arready),
      .s_axil_rdata(s_axil_rdata), .s_axil_rresp(s_axil_rresp), .s_axil_rvalid(s_axil_rvalid),
      .s_axil_rready(s_axil_rready),
      .reg_wr(reg_wr), .reg_rd(reg_rd), .reg_addr(reg_addr), .reg_wdata(reg_wdata),
      .reg_wstrb(reg_wstrb), .reg_rdata(reg_rdata)
  );

  qei_core #(.ADDR_WIDTH(ADDR_WIDTH), .FILTER_CYCLES(FILTER_CYCLES)) core (
      .clk(clk), .rst(rst),
      .reg_wr(reg_wr), .reg_rd(reg_rd), .reg_addr(reg_addr), .reg_wdata(reg_wdata),
      .reg_wstrb(reg_wstrb), .reg_rdata(reg_rdata),
      .qei_a(qei_a), .qei_b(qei_b), .qei_i(qei_i), .irq(irq)
  );
endmodule

`default_nettype wire
