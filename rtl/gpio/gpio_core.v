// gpio_core: Xilinx AXI GPIO v2.0 (PG144) as the ECU board has it: dual channel, interrupt
// present; channel 1 drives the LEDs, channel 2 reads the switches. Follows the project's model
// (firmware/board/gpio/src/gpio_model.cpp, register names in fw/drivers/gpio_regs.h).
//
// Registers (PG144 table 2-4; 32-bit words: a write with WSTRB != 4'b1111 or an unaligned address
// is ignored, as the model ignores narrow writes; a read returns the whole word):
//   0x000 GPIO_DATA   0x004 GPIO_TRI   0x008 GPIO2_DATA   0x00C GPIO2_TRI
//   0x11C GIER (bit 31)   0x120 IP ISR (toggle on write)   0x128 IP IER
// TRI bit 1 = input (3-stated), reset all ones (C_TRI_DEFAULT); DATA reset 0. A DATA read gives the
// pin for inputs and the output register for outputs. Channel-1 pins have no external driver here:
// as inputs they read 0 and never change, so IP ISR bit 0 is only ever set by software's toggle.
//
// Channel 2's pins are asynchronous switches: sync_ff, then a per-bit stable_filter of
// DEBOUNCE_CYCLES (PG144 has no debouncer; the board adds it so that a bouncing contact makes one
// change). A change of a debounced pin configured as input sets IP ISR bit 1 one edge after the
// filter passes it: 2 + DEBOUNCE_CYCLES + 1 edges after the edge that first sees the pin.
//
// The filters start from 0 at reset, so a switch held through reset would pass them only
// DEBOUNCE_CYCLES later and look like a change, which the driver, having taken the switches at init
// as its reference, would count as a press ("a switch held at boot is not a press"). So after reset
// each bit shows its synchronized pin undebounced, reporting no change, until its filter first
// agrees with that pin (at once for a 0, after DEBOUNCE_CYCLES for a held 1); from then on the
// filter's output, every change reported. The handover itself is never a change: the filter and
// the pin agree at that edge.
`default_nettype none

module gpio_core #(
    parameter integer ADDR_WIDTH = 16,
    parameter integer WIDTH1 = 8,                 // channel 1 (LEDs), 1..32
    parameter integer WIDTH2 = 8,                 // channel 2 (switches), 1..32
    parameter integer DEBOUNCE_CYCLES = 100000    // 1 ms at 100 MHz; >= 1
) (
    input  wire                  clk,
    input  wire                  rst,        // synchronous, active high
    // register bus (axil_regbus)
    input  wire                  reg_wr,
    input  wire                  reg_rd,
    input  wire [ADDR_WIDTH-1:0] reg_addr,
    input  wire [31:0]           reg_wdata,
    input  wire [3:0]            reg_wstrb,
    output wire [31:0]           reg_rdata,
    // pins
    output wire [WIDTH1-1:0]     gpio_io_o,    // channel-1 output register
    output wire [WIDTH1-1:0]     gpio_io_t,    // channel-1 3-state control, 1 = input (not driven)
    input  wire [WIDTH2-1:0]     gpio2_io_i,   // channel-2 inputs (asynchronous)
    output wire [WIDTH1-1:0]     leds,         // what channel 1 drives: the model's leds()
    output wire                  irq
);
  localparam integer DEB_W  = (DEBOUNCE_CYCLES <= 2) ? 1 : $clog2(DEBOUNCE_CYCLES);

  // Word addresses (byte offset / 4) within the window.
  localparam integer WA = ADDR_WIDTH - 2;
  localparam [WA-1:0] W_DATA  = 'h000 >> 2;
  localparam [WA-1:0] W_TRI   = 'h004 >> 2;
  localparam [WA-1:0] W_DATA2 = 'h008 >> 2;
  localparam [WA-1:0] W_TRI2  = 'h00C >> 2;
  localparam [WA-1:0] W_GIER  = 'h11C >> 2;
  localparam [WA-1:0] W_ISR   = 'h120 >> 2;
  localparam [WA-1:0] W_IER   = 'h128 >> 2;

  reg [WIDTH1-1:0] gpio_data, gpio_tri;
  reg [WIDTH2-1:0] gpio2_data, gpio2_tri;
  reg              gier;          // GIER bit 31
  reg [1:0]        ier, isr;
  reg [WIDTH2-1:0] seen2;         // the channel-2 pins as last reported
  reg [WIDTH2-1:0] booted;        // per bit: its filter has agreed with the pin since reset
  reg [1:0]        sync_valid;    // the synchronizer holds the pins (2 edges after reset)

  // ------------------------------------------------------------------ channel-2 pins
  wire [WIDTH2-1:0] pins2_s, pins2_f;
  sync_ff #(.WIDTH(WIDTH2)) sync (.clk(clk), .rst(rst), .d(gpio2_io_i), .q(pins2_s));
  genvar i;
  generate
    for (i = 0; i < WIDTH2; i = i + 1) begin : deb
      stable_filter #(.STABLE_CYCLES(DEBOUNCE_CYCLES), .COUNT_WIDTH(DEB_W)) filt (
          .clk(clk), .rst(rst), .d(pins2_s[i]), .q(pins2_f[i])
      );
    end
  endgenerate
  wire [WIDTH2-1:0] pins2 = (booted & pins2_f) | (~booted & pins2_s);
  // Any change of an input pin sets the channel's status bit, enabled or not (PG144, IP ISR).
  wire ch2_event = |((pins2 ^ seen2) & gpio2_tri & booted);

  // ------------------------------------------------------------------ register writes
  wire [WA-1:0] word  = reg_addr[ADDR_WIDTH-1:2];
  wire          wr_ok = reg_wr & (reg_wstrb == 4'b1111) & (reg_addr[1:0] == 2'b00);

  always @(posedge clk) begin
    if (rst) begin
      gpio_data  <= {WIDTH1{1'b0}};
      gpio_tri   <= {WIDTH1{1'b1}};
      gpio2_data <= {WIDTH2{1'b0}};
      gpio2_tri  <= {WIDTH2{1'b1}};
      gier       <= 1'b0;
      ier        <= 2'b00;
      isr        <= 2'b00;
      seen2      <= {WIDTH2{1'b0}};
      booted     <= {WIDTH2{1'b0}};
      sync_valid <= 2'b00;
    end else begin
      sync_valid <= {sync_valid[0], 1'b1};
      if (sync_valid[1]) booted <= booted | ~(pins2_f ^ pins2_s);
      seen2 <= pins2;
      if (wr_ok) begin
        case (word)
          W_DATA:  gpio_data  <= reg_wdata[WIDTH1-1:0];
          W_TRI:   gpio_tri   <= reg_wdata[WIDTH1-1:0];
          W_DATA2: gpio2_data <= reg_wdata[WIDTH2-1:0];
          W_TRI2:  gpio2_tri  <= reg_wdata[WIDTH2-1:0];
          W_GIER:  gier       <= reg_wdata[31];
          W_IER:   ier        <= reg_wdata[1:0];
          default: ;
        endcase
      end
      // Toggle on write (PG144: writing 1 flips the bit); a change in the same cycle still sets it.
      isr <= (isr ^ ((wr_ok && word == W_ISR) ? reg_wdata[1:0] : 2'b00)) | {ch2_event, 1'b0};
    end
  end

  // ------------------------------------------------------------------ reads
  reg [31:0] rdata;
  always @* begin
    rdata = 32'd0;
    case (word)
      W_DATA:  rdata[WIDTH1-1:0] = gpio_data & ~gpio_tri;  // input pins read 0: nothing drives them
      W_TRI:   rdata[WIDTH1-1:0] = gpio_tri;
      W_DATA2: rdata[WIDTH2-1:0] = (pins2 & gpio2_tri) | (gpio2_data & ~gpio2_tri);
      W_TRI2:  rdata[WIDTH2-1:0] = gpio2_tri;
      W_GIER:  rdata[31]         = gier;
      W_ISR:   rdata[1:0]        = isr;
      W_IER:   rdata[1:0]        = ier;
      default: ;
    endcase
  end
  assign reg_rdata = rdata;

  assign gpio_io_o = gpio_data;
  assign gpio_io_t = gpio_tri;
  assign leds      = gpio_data & ~gpio_tri;
  assign irq       = gier & |(isr & ier);

  // No read has a side effect; only the documented bits of a written word are stored.
  wire unused_ok = &{1'b0, reg_rd, reg_wdata[30:0]};
endmodule

`default_nettype wire
