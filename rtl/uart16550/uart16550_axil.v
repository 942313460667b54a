// uart16550_axil: the 16550 UART behind an AXI4-Lite slave, as the board has Xilinx's AXI UART
// 16550 (PG143): a 64 KiB window (ADDR_WIDTH 16) with the eight registers at REG_OFFSET on a
// 1 << REG_SHIFT byte stride (2 on the board; 0 for a byte-wide 16550 as QEMU virt has it).
`default_nettype none

module uart16550_axil #(
    parameter integer ADDR_WIDTH = 16,
    parameter integer REG_SHIFT  = 2,
    parameter integer REG_OFFSET = 'h1000
) (
    input  wire                  clk,
    input  wire                  rst_n,
    // AXI4-Lite slave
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
    // interrupt and pins
    output wire                  irq,
    input  wire                  sin,
    output wire                  sout,
    input  wire                  cts_n,
    input  wire                  dsr_n,
    input  wire                  ri_n,
    input  wire                  dcd_n,
    output wire                  rts_n,
    output wire                  dtr_n,
    output wire                  out1_n,
    output wire                  out2_n
);
  wire                  rst = !rst_n;
  wire                  reg_wr, reg_rd;
  wire [ADDR_WIDTH-1:0] reg_addr;
  wire [31:0]           reg_wdata, reg_rdata;
  wire [3:0]            reg_wstrb;

  axil_regbus #(.ADDR_WIDTH(ADDR_WIDTH)) bus (
      .clk(clk), .rst_n(rst_n),
      .s_axil_awaddr(s_axil_awaddr), .s_axil_awvalid(s_axil_awvalid), .s_axil_awready(s_axil_awready),
      .s_axil_wdata(s_axil_wdata), .s_axil_wstrb(s_axil_wstrb), .s_axil_wvalid(s_axil_wvalid),
      .s_axil_wready(s_axil_wready), .s_axil_bresp(s_axil_bresp), .s_axil_bvalid(s_axil_bvalid),
      .s_axil_bready(s_axil_bready), .s_axil_araddr(s_axil_araddr), .s_axil_arvalid(s_axil_arvalid),
      .s_axil_arready(s_axil_arready), .s_axil_rdata(s_axil_rdata), .s_axil_rresp(s_axil_rresp),
      .s_axil_rvalid(s_axil_rvalid), .s_axil_rready(s_axil_rready),
      .reg_wr(reg_wr), .reg_rd(reg_rd), .reg_addr(reg_addr), .reg_wdata(reg_wdata),
      .reg_wstrb(reg_wstrb), .reg_rdata(reg_rdata));

  uart16550_core #(.ADDR_WIDTH(ADDR_WIDTH), .REG_SHIFT(REG_SHIFT), .REG_OFFSET(REG_OFFSET)) core (
      .clk(clk), .rst(rst),
      .reg_wr(reg_wr), .reg_rd(reg_rd), .reg_addr(reg_addr), .reg_wdata(reg_wdata),
      .reg_wstrb(reg_wstrb), .reg_rdata(reg_rdata), .irq(irq),
      .sin(sin), .sout(sout), .cts_n(cts_n), .dsr_n(dsr_n), .ri_n(ri_n), .dcd_n(dcd_n),
      .rts_n(rts_n), .dtr_n(dtr_n), .out1_n(out1_n), .out2_n(out2_n));
endmodule

`default_nettype wire
