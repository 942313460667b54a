// gpio_axil: the AXI GPIO (gpio_core, Xilinx PG144 v2.0, dual channel, interrupt) as an AXI4-Lite
// slave, window 0x10000 (fw::board::gpio_base; PG144's 64 KB address range).
`default_nettype none

module gpio_axil #(
    parameter integer ADDR_WIDTH = 16,
    parameter integer WIDTH1 = 8,
    parameter integer WIDTH2 = 8,
    parameter integer DEBOUNCE_CYCLES = 100000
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
    output wire [WIDTH1-1:0]     gpio_io_o,
    output wire [WIDTH1-1:0]     gpio_io_t,
    input  wire [WIDTH2-1:0]     gpio2_io_i,
    output wire [WIDTH1-1:0]     leds,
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

  gpio_core #(
      .ADDR_WIDTH(ADDR_WIDTH), .WIDTH1(WIDTH1), .WIDTH2(WIDTH2), .DEBOUNCE_CYCLES(DEBOUNCE_CYCLES)
  ) core (
      .clk(clk), .rst(rst),
      .reg_wr(reg_wr), .reg_rd(reg_rd), .reg_addr(reg_addr), .reg_wdata(reg_wdata),
      .reg_wstrb(reg_wstrb), .reg_rdata(reg_rdata),
      .gpio_io_o(gpio_io_o), .gpio_io_t(gpio_io_t), .gpio2_io_i(gpio2_io_i), .leds(leds), .irq(irq)
  );
endmodule

`default_nettype wire
