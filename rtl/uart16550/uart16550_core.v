// uart16550_core: a National/TI PC16550D register set (as Xilinx's AXI UART 16550, PG143, has it),
// bit for bit the semantics of the project's C++ model (firmware/board/uart16550, documented in
// docs/firmware-uart16550.md), with real line timing: one bit is 16 * divisor clock cycles.
//
// Register index n is at byte offset REG_OFFSET + (n << REG_SHIFT) of the block's bus window. The
// register's 8 bits travel on byte lane reg_addr[1:0] for REG_SHIFT < 2, on lane 0 otherwise; an
// address off the stride or outside the eight registers reads 0 and changes nothing, and a write
// counts only if its lane's strobe is set.
//
// Several things can happen in one clock cycle (a bus access, a character arriving, the shift
// register finishing); none is lost. A register read reports the state before the cycle's edge,
// and what arrives in that same cycle stays pending for the next read.
//
// Timing against the model's instantaneous events (clock edges counted from the access's edge E):
//   THR write to an idle transmitter: the shift register loads at E+1, sout shows the start bit
//     after edge E+2, so every character's stop bit ends on sout 2 cycles after the model's
//     stop_end; back-to-back characters are exactly char_cycles apart.
//   Receiver: a character enters the RX FIFO at the edge 3 cycles after its first stop bit ended
//     on sin (2 in the synchronizer, 1 to detect the start bit); the character timeout comes
//     4 character times after that edge, or after the edge of the last RBR read.
//   Modem inputs reach MSR 3 edges after they change (synchronizer). Hold rst for at least 3
//     cycles: MSR 7:4 then come out of reset equal to the pins, with no delta.
//   rx_overrun_pulse / tx_overflow_pulse are high for the one cycle after the edge that lost the
//     character (one cycle per lost character).
`default_nettype none

module uart16550_core #(
    parameter integer ADDR_WIDTH = 16,
    parameter integer REG_SHIFT  = 2,        // 2: the AXI IP's 4-byte stride; 0: byte-wide
    parameter integer REG_OFFSET = 'h1000    // the registers' offset in the window
) (
    input  wire                  clk,
    input  wire                  rst,        // synchronous, active high
    // register bus (see axil_regbus)
    input  wire                  reg_wr,
    input  wire                  reg_rd,
    input  wire [ADDR_WIDTH-1:0] reg_addr,
    input  wire [31:0]           reg_wdata,
    input  wire [3:0]            reg_wstrb,
    output wire [31:0]           reg_rdata,
    output wire                  irq,        // IIR bit 0 clear
    // serial line and modem pins (inputs asynchronous)
    input  wire                  sin,
    output reg                   sout,
    input  wire                  cts_n,
    input  wire                  dsr_n,
    input  wire                  ri_n,
    input  wire                  dcd_n,
    output wire                  rts_n,
    output wire                  dtr_n,
    output wire                  out1_n,
    output wire                  out2_n
);
  // ---------------------------------------------------------------- registers
  reg [7:0] lcr /*verilator public_flat_rd*/;
  reg [7:0] dll /*verilator public_flat_rd*/;
  reg [7:0] dlm /*verilator public_flat_rd*/;
  reg [4:0] mcr /*verilator public_flat_rd*/;
  reg [3:0] ier;
  reg [7:0] scr;
  reg       fifo_on;              // FCR0
  reg [1:0] rx_trig;              // FCR 7:6 as last programmed (with FCR0 set)
  reg       lsr_oe;
  reg [2:0] lsr_lat;              // BI, FE, PE latched from characters that were at the top
  reg       top_fresh;            // the top character's BI/FE/PE still count in LSR
  reg       fifo_err;             // LSR bit 7 latch
  reg [4:0] err_count;            // characters in the RX FIFO with BI, FE or PE
  reg       thre_pending;
  reg       timeout_pending;
  reg [3:0] msr_state;            // MSR 7:4 (CTS, DSR, RI, DCD) as last sampled
  reg [3:0] msr_delta;            // MSR 3:0
  reg [7:0] rbr_last;
  reg       tsr_busy /*verilator public_flat_rd*/;
  reg       rx_overrun_pulse /*verilator public_flat_rd*/;
  reg       tx_overflow_pulse /*verilator public_flat_rd*/;
  wire [4:0] rx_level /*verilator public_flat_rd*/;
  wire [4:0] tx_level /*verilator public_flat_rd*/;

  wire        dlab  = lcr[7];
  wire        loop  = mcr[4];
  wire [15:0] div   = {dlm, dll};
  wire        div_nz = |div;      // a divisor of 0 means no line rate at all
  wire [15:0] divm1 = div - 16'd1;

  // ---------------------------------------------------------------- address decode
  wire                hit;
  wire [REG_SHIFT+2:0] roff;      // the byte offset within the eight registers' span
  generate
    if (REG_OFFSET % (8 << REG_SHIFT) == 0) begin : g_aligned
      // The usual case: the register block is aligned to its own size, so no subtraction.
      localparam [ADDR_WIDTH-1:0] BASE = REG_OFFSET[ADDR_WIDTH-1:0];
      assign hit  = reg_addr[ADDR_WIDTH-1:REG_SHIFT+3] == BASE[ADDR_WIDTH-1:REG_SHIFT+3];
      assign roff = reg_addr[REG_SHIFT+2:0];
    end else begin : g_unaligned
      localparam [ADDR_WIDTH-1:0] BASE = REG_OFFSET[ADDR_WIDTH-1:0];
      wire [ADDR_WIDTH-1:0] off = reg_addr - BASE;
      assign hit  = off[ADDR_WIDTH-1:REG_SHIFT+3] == {(ADDR_WIDTH-REG_SHIFT-3){1'b0}};
      assign roff = off[REG_SHIFT+2:0];
    end
  endgenerate
  wire [2:0] idx = roff[REG_SHIFT+2:REG_SHIFT];

  // The register's own byte is the first of its stride (an access off it decodes to nothing); its
  // data travels on byte lane reg_addr[1:0] of a byte- or halfword-strided block, else on lane 0.
  wire       on_stride;
  wire [1:0] lane;
  generate
    if (REG_SHIFT == 0) begin : g_byte
      assign on_stride = 1'b1;
      assign lane      = reg_addr[1:0];
    end else if (REG_SHIFT == 1) begin : g_half
      assign on_stride = !roff[0];
      assign lane      = {reg_addr[1], 1'b0};
    end else begin : g_word
      assign on_stride = roff[REG_SHIFT-1:0] == {REG_SHIFT{1'b0}};
      assign lane      = 2'd0;
    end
  endgenerate

  wire       sel   = hit && on_stride;
  wire [7:0] wbyte = reg_wdata[{lane, 3'b000} +: 8];
  wire       wr    = reg_wr && sel && reg_wstrb[lane];
  wire       rd    = reg_rd && sel;

  wire wr_thr = wr && idx == 3'd0 && !dlab;
  wire wr_dll = wr && idx == 3'd0 && dlab;
  wire wr_ier = wr && idx == 3'd1 && !dlab;
  wire wr_dlm = wr && idx == 3'd1 && dlab;
  wire wr_fcr = wr && idx == 3'd2;
  wire wr_lcr = wr && idx == 3'd3;
  wire wr_mcr = wr && idx == 3'd4;
  wire wr_scr = wr && idx == 3'd7;
  wire rd_rbr = rd && idx == 3'd0 && !dlab;
  wire rd_iir = rd && idx == 3'd2;
  wire rd_lsr = rd && idx == 3'd5;
  wire rd_msr = rd && idx == 3'd6;

  // FCR: changing FCR0 empties both FIFOs; the reset bits act only in a write with FCR0 set.
  wire fcr_mode_change = wr_fcr && (wbyte[0] != fifo_on);
  wire rx_clr = fcr_mode_change || (wr_fcr && wbyte[0] && wbyte[1]);
  wire tx_clr = fcr_mode_change || (wr_fcr && wbyte[0] && wbyte[2]);

  // ---------------------------------------------------------------- pins
  wire       sin_s;
  wire [3:0] modem_n_s;
  sync_ff #(.WIDTH(1), .RESET_VALUE(1'b1)) sync_sin (
      .clk(clk), .rst(rst), .d(sin), .q(sin_s));
  // Not reset: MSR 7:4 must come out of reset equal to the inputs with no delta (model's reset()),
  // so the synchronizer keeps sampling the pins while rst is held.
  sync_ff #(.WIDTH(4), .RESET_VALUE(4'b1111)) sync_modem (
      .clk(clk), .rst(1'b0), .d({dcd_n, ri_n, dsr_n, cts_n}), .q(modem_n_s));

  // PC16550D loopback: the modem outputs are forced inactive, and internally RTS -> CTS,
  // DTR -> DSR, OUT1 -> RI, OUT2 -> DCD.
  assign dtr_n  = !(mcr[0] && !loop);
  assign rts_n  = !(mcr[1] && !loop);
  assign out1_n = !(mcr[2] && !loop);
  assign out2_n = !(mcr[3] && !loop);

  // ---------------------------------------------------------------- FIFOs
  wire [7:0]  tx_head;
  wire [10:0] rx_head;            // {BI, FE, PE, data}
  wire [2:0]  head_err  = rx_head[10:8];
  wire [7:0]  head_data = rx_head[7:0];

  // Transmitter side (declared below): the shift register takes a byte.
  wire tx_pop;
  // Receiver side (declared below): a character ends its stop bit.
  wire        rx_push;
  wire [7:0]  rx_data;
  wire [2:0]  rx_err;

  wire tx_full    = fifo_on ? tx_level[4] : (tx_level != 5'd0);
  wire tx_room    = !tx_full || tx_pop;          // the shift register frees a place this cycle
  wire tx_push    = wr_thr && tx_room;
  wire tx_lost    = wr_thr && !tx_room;          // the datasheet leaves it undefined: the byte is lost
  wire tx_to_empty = tx_pop && tx_level == 5'd1 && !tx_push;

  wire rx_full    = fifo_on ? rx_level[4] : (rx_level != 5'd0);
  wire rbr_pop    = rd_rbr && rx_level != 5'd0;
  wire rx_room    = !rx_full || rbr_pop;
  wire rx_push_ok = rx_push && !rx_clr && rx_room;
  wire rx_lost    = rx_push && !rx_clr && !rx_room;
  wire rx_ovw     = rx_lost && !fifo_on;         // 16450 mode: the new character overwrites RBR

  uart16550_fifo #(.WIDTH(8)) tx_fifo (
      .clk(clk), .rst(rst), .clr(tx_clr), .push(tx_push), .pop(tx_pop), .ovw(1'b0),
      .wdata(wbyte), .head(tx_head), .level(tx_level));

  uart16550_fifo #(.WIDTH(11)) rx_fifo (
      .clk(clk), .rst(rst), .clr(rx_clr), .push(rx_push_ok), .pop(rbr_pop), .ovw(rx_ovw),
      .wdata({rx_err, rx_data}), .head(rx_head), .level(rx_level));

  // ---------------------------------------------------------------- LSR, IIR, MSR
  // PE/FE/BI belong to the character at the top of the RX FIFO: they count in LSR from the moment
  // it reaches the top (top_fresh) until an LSR read, and move into the latch when it is read.
  wire [2:0] lsr_err = lsr_lat | (top_fresh ? head_err : 3'b000);
  wire       tx_empty = tx_level == 5'd0;
  wire [7:0] lsr = {fifo_on && fifo_err, tx_empty && !tsr_busy, tx_empty, lsr_err, lsr_oe,
                    rx_level != 5'd0};

  reg rda_level;
  always @* begin
    case (rx_trig)
      2'd0:    rda_level = rx_level != 5'd0;
      2'd1:    rda_level = rx_level >= 5'd4;
      2'd2:    rda_level = rx_level >= 5'd8;
      default: rda_level = rx_level >= 5'd14;
    endcase
  end

  wire src_rls  = ier[2] && (lsr_oe || lsr_err != 3'b000);
  wire src_rda  = ier[0] && (fifo_on ? rda_level : rx_level != 5'd0);
  wire src_cti  = ier[0] && timeout_pending;
  wire src_thre = ier[1] && thre_pending;
  wire src_msr  = ier[3] && msr_delta != 4'd0;
  assign irq = src_rls || src_rda || src_cti || src_thre || src_msr;
  // IIR 3:1 of the highest-priority source: RLS 011, RDA 010, CTI 110, THRE 001, MSR 000.
  wire [2:0] iir_id = src_rls ? 3'b011 : src_rda ? 3'b010 : src_cti ? 3'b110 :
                      src_thre ? 3'b001 : 3'b000;
  wire [7:0] iir = {fifo_on, fifo_on, 2'b00, iir_id, !irq};

  reg [7:0] rbyte;
  always @* begin
    case (idx)
      3'd0:    rbyte = dlab ? dll : (rx_level != 5'd0 ? head_data : rbr_last);
      3'd1:    rbyte = dlab ? dlm : {4'b0000, ier};
      3'd2:    rbyte = iir;
      3'd3:    rbyte = lcr;
      3'd4:    rbyte = {3'b000, mcr};
      3'd5:    rbyte = lsr;
      3'd6:    rbyte = {msr_state, msr_delta};
      default: rbyte = scr;
    endcase
  end
  assign reg_rdata = sel ? ({24'd0, rbyte} << {lane, 3'b000}) : 32'd0;

  // ---------------------------------------------------------------- control registers
  always @(posedge clk) begin
    if (rst) begin
      lcr     <= 8'd0;
      dll     <= 8'd0;
      dlm     <= 8'd0;
      mcr     <= 5'd0;
      ier     <= 4'd0;
      scr     <= 8'd0;
      fifo_on <= 1'b0;
      rx_trig <= 2'd0;
    end else begin
      if (wr_lcr) lcr <= wbyte;
      if (wr_dll) dll <= wbyte;
      if (wr_dlm) dlm <= wbyte;
      if (wr_mcr) mcr <= wbyte[4:0];
      if (wr_ier) ier <= wbyte[3:0];
      if (wr_scr) scr <= wbyte;
      if (wr_fcr) begin
        fifo_on <= wbyte[0];
        if (wbyte[0]) rx_trig <= wbyte[7:6];  // programmed only while FCR0 is written 1
      end
    end
  end

  // THR empty latch (the model's thre_pending_). Set when the shift register takes the last FIFO
  // byte; cleared by a THR write and by the IIR read that reports it; ETBEI turned on with THR
  // empty sets it at once (8250 behaviour drivers rely on), turned off forgets it; changing FCR0
  // makes the next THR-empty interrupt immediate; a TX reset of a non-empty FIFO empties THR, so
  // sets it. In one cycle the shift register's pop comes first, then the access (model order).
  always @(posedge clk) begin
    if (rst) begin
      thre_pending <= 1'b0;
    end else if (wr_fcr) begin
      if (fcr_mode_change) thre_pending <= ier[1];
      else if (tx_clr && !tx_empty) thre_pending <= 1'b1;
      else if (tx_to_empty) thre_pending <= 1'b1;
    end else if (wr_ier && (wbyte[1] != ier[1])) begin
      thre_pending <= wbyte[1] && (tx_empty || tx_to_empty);
    end else if (wr_thr || (rd_iir && iir_id == 3'b001)) begin
      thre_pending <= 1'b0;
    end else if (tx_to_empty) begin
      thre_pending <= 1'b1;
    end
  end

  // ---------------------------------------------------------------- LSR error bookkeeping
  reg [2:0] lat_n;
  reg       fresh_n, fifo_err_n, oe_n;
  reg [4:0] err_count_n;
  always @* begin
    lat_n       = lsr_lat;
    fresh_n     = top_fresh;
    fifo_err_n  = fifo_err;
    oe_n        = lsr_oe;
    err_count_n = err_count;
    // The read reported these; what arrives in its cycle is added after.
    if (rd_lsr) begin
      lat_n      = 3'b000;
      fresh_n    = 1'b0;
      oe_n       = 1'b0;
      fifo_err_n = err_count != 5'd0;  // "cleared ... if there are no subsequent errors in the FIFO"
    end
    if (rbr_pop) begin
      if (top_fresh) lat_n = lat_n | head_err;
      fresh_n = rx_level != 5'd1 || rx_push_ok;  // the next character reaches the top
      if (head_err != 3'b000) err_count_n = err_count_n - 5'd1;
    end
    if (rx_push_ok) begin
      if (rx_level == 5'd0) fresh_n = 1'b1;
      if (rx_err != 3'b000) begin
        fifo_err_n  = 1'b1;
        err_count_n = err_count_n + 5'd1;
      end
    end
    if (rx_lost) oe_n = 1'b1;  // reported as soon as it happens, not with a character
    if (rx_ovw) begin
      // 16450 mode: RBR's character is replaced and the new one's errors show at once.
      lat_n       = lat_n | (fresh_n ? head_err : 3'b000) | rx_err;
      fresh_n     = 1'b0;
      err_count_n = {4'd0, rx_err != 3'b000};
    end
    if (rx_clr) begin
      // The characters go, with the errors that belong to them; an overrun stays reported.
      lat_n       = 3'b000;
      fresh_n     = 1'b0;
      fifo_err_n  = 1'b0;
      err_count_n = 5'd0;
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      lsr_lat          <= 3'b000;
      top_fresh        <= 1'b0;
      fifo_err         <= 1'b0;
      lsr_oe           <= 1'b0;
      err_count        <= 5'd0;
      rbr_last         <= 8'd0;
      rx_overrun_pulse <= 1'b0;
      tx_overflow_pulse <= 1'b0;
    end else begin
      lsr_lat          <= lat_n;
      top_fresh        <= fresh_n;
      fifo_err         <= fifo_err_n;
      lsr_oe           <= oe_n;
      err_count        <= err_count_n;
      if (rbr_pop) rbr_last <= head_data;  // an empty RBR reads its last character again
      rx_overrun_pulse  <= rx_lost;
      tx_overflow_pulse <= tx_lost;
    end
  end

  // ---------------------------------------------------------------- modem status
  wire [3:0] pin_state  = ~modem_n_s;                    // {DCD, RI, DSR, CTS} asserted
  wire [3:0] loop_state = {mcr[3], mcr[2], mcr[0], mcr[1]};
  wire [3:0] new_state  = loop ? loop_state : pin_state;
  wire [3:0] changed    = new_state ^ msr_state;
  // TERI: RI went inactive (the trailing edge of a ring); the others on any change.
  wire [3:0] new_delta  = {changed[3], changed[2] && !new_state[2], changed[1], changed[0]};

  always @(posedge clk) begin
    if (rst) begin
      msr_state <= pin_state;
      msr_delta <= 4'd0;
    end else begin
      msr_state <= new_state;
      msr_delta <= (rd_msr ? 4'd0 : msr_delta) | new_delta;
    end
  end

  // ---------------------------------------------------------------- transmitter
  // A character's format and bit time are fixed when it enters the shift register. Bit timing:
  // a prescaler of divisor cycles makes the 16x tick; tx_six counts sixteenths of the character,
  // so 1.5 stop bits (5-bit words) end at a half bit.
  reg [15:0] tx_presc, tx_divm1;
  reg [7:0]  tx_six, tx_last;
  reg [8:0]  tx_frame;            // the bits after the current one: data, parity, then stop 1s
  reg        tx_ser;              // the transmitter's serial output (before break and loopback)

  wire tx_tick   = tsr_busy && tx_presc == 16'd0;
  wire tx_end    = tx_tick && tx_six == tx_last;
  assign tx_pop  = !tx_empty && div_nz && (!tsr_busy || tx_end);

  // LCR parity: PEN = 3, EPS = 4, stick = 5 (stick: the parity bit is the inverse of EPS).
  function parity_bit(input eps, input stick, input data_xor);
    parity_bit = stick ? !eps : (eps ? data_xor : !data_xor);
  endfunction

  // The bits after the start bit: the word, the parity bit (PEN) and stop 1s. A function, not an
  // always @* block: it is only evaluated when a character is loaded (Verilator speed).
  function [8:0] frame_of(input [1:0] wls, input pen, input eps, input stick, input [7:0] d);
    reg p;
    begin
      case (wls)
        2'd0:    p = parity_bit(eps, stick, ^d[4:0]);
        2'd1:    p = parity_bit(eps, stick, ^d[5:0]);
        2'd2:    p = parity_bit(eps, stick, ^d[6:0]);
        default: p = parity_bit(eps, stick, ^d[7:0]);
      endcase
      p = p || !pen;
      case (wls)
        2'd0:    frame_of = {3'b111, p, d[4:0]};
        2'd1:    frame_of = {2'b11, p, d[5:0]};
        2'd2:    frame_of = {1'b1, p, d[6:0]};
        default: frame_of = {p, d[7:0]};
      endcase
    end
  endfunction

  // Sixteenths in the character, minus 1: 16 * (start + data + parity) + 16, 24 or 32 of stop.
  function [7:0] last_of(input [1:0] wls, input stb, input pen);
    last_of = {(4'd6 + {2'b00, wls} + {3'b000, pen}), 4'b0000} - 8'd1 +
              (!stb ? 8'd16 : (wls == 2'd0 ? 8'd24 : 8'd32));
  endfunction

  always @(posedge clk) begin
    if (rst) begin
      tsr_busy <= 1'b0;
      tx_ser   <= 1'b1;
      tx_presc <= 16'd0;
      tx_divm1 <= 16'd0;
      tx_six   <= 8'd0;
      tx_last  <= 8'd0;
      tx_frame <= 9'h1FF;
    end else if (tx_pop) begin
      // The next start bit begins in the cycle the previous stop bit ends (back to back).
      tsr_busy <= 1'b1;
      tx_ser   <= 1'b0;
      tx_presc <= divm1;
      tx_divm1 <= divm1;
      tx_six   <= 8'd0;
      tx_last  <= last_of(lcr[1:0], lcr[2], lcr[3]);
      tx_frame <= frame_of(lcr[1:0], lcr[3], lcr[4], lcr[5], tx_head);
    end else if (tx_end) begin
      tsr_busy <= 1'b0;
      tx_ser   <= 1'b1;
    end else if (tsr_busy) begin
      if (tx_tick) begin
        tx_presc <= tx_divm1;
        tx_six   <= tx_six + 8'd1;
        if (tx_six[3:0] == 4'd15) begin
          tx_ser   <= tx_frame[0];
          tx_frame <= {1'b1, tx_frame[8:1]};
        end
      end else begin
        tx_presc <= tx_presc - 16'd1;
      end
    end
  end

  // PC16550D: loopback holds SOUT marking; LCR bit 6 (set break) forces it spacing.
  always @(posedge clk) begin
    if (rst) sout <= 1'b1;
    else sout <= loop || (!lcr[6] && tx_ser);
  end

  // ---------------------------------------------------------------- receiver
  // The start bit is found as a low line while hunting (idle, or the very cycle a stop bit ends, so
  // a back-to-back character loses no time), confirmed at mid-bit, and every further bit sampled
  // at its middle; the character goes into the FIFO when its first stop bit ends. After a framing
  // error or a break the line must have been high again (rx_armed) before a new start counts.
  wire rx_in = loop ? tx_ser : sin_s;  // loopback: the receiver's input is the shift register's

  reg [15:0] rx_presc, rx_divm1;
  reg [7:0]  rx_six;
  reg        rx_busy, rx_armed;
  reg [1:0]  rx_wls;
  reg [3:0]  rx_stop_idx;         // the bit number of the (first) stop bit
  reg        rx_pen, rx_eps, rx_stick;
  reg [7:0]  rx_sr;
  reg        rx_xor, rx_pe, rx_stop_ok, rx_any_high;

  wire [3:0] rx_bit  = rx_six[7:4];
  wire       rx_tick = rx_busy && rx_presc == 16'd0;
  wire       rx_mid  = rx_tick && rx_six[3:0] == 4'd7;
  wire       rx_end  = rx_tick && rx_six[3:0] == 4'd15 && rx_bit == rx_stop_idx;
  wire       rx_start = (!rx_busy || rx_end) && rx_armed && !rx_in && div_nz;

  assign rx_push = rx_end;
  // A break (data, parity and stop all low) is one 0x00 character with BI only.
  wire rx_break = !rx_stop_ok && !rx_any_high;
  assign rx_err  = rx_break ? 3'b100 : {1'b0, !rx_stop_ok, rx_pe};
  assign rx_data = rx_wls == 2'd0 ? {3'b000, rx_sr[7:3]} :
                   rx_wls == 2'd1 ? {2'b00, rx_sr[7:2]} :
                   rx_wls == 2'd2 ? {1'b0, rx_sr[7:1]} : rx_sr;

  always @(posedge clk) begin
    if (rst) begin
      rx_busy     <= 1'b0;
      rx_armed    <= 1'b1;
      rx_presc    <= 16'd0;
      rx_divm1    <= 16'd0;
      rx_six      <= 8'd0;
      rx_wls      <= 2'd0;
      rx_stop_idx <= 4'd0;
      rx_pen      <= 1'b0;
      rx_eps      <= 1'b0;
      rx_stick    <= 1'b0;
      rx_sr       <= 8'd0;
      rx_xor      <= 1'b0;
      rx_pe       <= 1'b0;
      rx_stop_ok  <= 1'b1;
      rx_any_high <= 1'b0;
    end else begin
      rx_armed <= rx_armed || rx_in;
      if (rx_start) begin
        rx_busy     <= 1'b1;
        rx_presc    <= divm1;
        rx_divm1    <= divm1;
        rx_six      <= 8'd0;
        rx_wls      <= lcr[1:0];
        rx_stop_idx <= 4'd6 + {2'b00, lcr[1:0]} + {3'b000, lcr[3]};
        rx_pen      <= lcr[3];
        rx_eps      <= lcr[4];
        rx_stick    <= lcr[5];
        rx_xor      <= 1'b0;
        rx_pe       <= 1'b0;
        rx_any_high <= 1'b0;
      end else if (rx_end) begin
        rx_busy <= 1'b0;
      end else if (rx_busy) begin
        if (rx_tick) begin
          rx_presc <= rx_divm1;
          rx_six   <= rx_six + 8'd1;
        end else begin
          rx_presc <= rx_presc - 16'd1;
        end
        if (rx_mid) begin
          if (rx_bit == 4'd0) begin
            if (rx_in) rx_busy <= 1'b0;  // false start: the line is high again at mid-bit
          end else if (rx_bit == rx_stop_idx) begin
            rx_stop_ok  <= rx_in;
            rx_any_high <= rx_any_high || rx_in;
            rx_armed    <= rx_in;      // a low stop bit: wait for the line to go high
          end else if (rx_pen && rx_bit == rx_stop_idx - 4'd1) begin
            rx_pe       <= rx_in != (rx_stick ? !rx_eps : (rx_eps ? rx_xor : !rx_xor));
            rx_any_high <= rx_any_high || rx_in;
          end else begin
            rx_sr       <= {rx_in, rx_sr[7:1]};
            rx_xor      <= rx_xor ^ rx_in;
            rx_any_high <= rx_any_high || rx_in;
          end
        end
      end
    end
  end

  // ---------------------------------------------------------------- character timeout
  // FIFO mode: four character times (at the current LCR) with a character waiting and none going
  // into or out of the FIFO. 4 characters are a whole number of bits (4 * 1.5 = 6), so the timer
  // counts bits: a prescaler of divisor cycles, 16 of those a bit.
  reg [15:0] to_presc;
  reg [3:0]  to_six;
  reg [5:0]  to_bits;
  wire [5:0] to_target = 6'd24 + {2'b00, lcr[1:0], 2'b00} + {3'b000, lcr[3], 2'b00} +
                         (!lcr[2] ? 6'd4 : (lcr[1:0] == 2'd0 ? 6'd6 : 6'd8));
  wire rx_activity = rx_push_ok || rx_ovw || rbr_pop || rx_clr;
  wire to_run = fifo_on && rx_level != 5'd0 && !timeout_pending && div_nz;

  always @(posedge clk) begin
    if (rst) begin
      to_presc        <= 16'd0;
      to_six          <= 4'd0;
      to_bits         <= 6'd0;
      timeout_pending <= 1'b0;
    end else if (rx_activity) begin
      // Every character in or out restarts the timer; a read (or RX reset) clears the timeout,
      // a new character after it has occurred does not.
      to_presc <= divm1;
      to_six   <= 4'd0;
      to_bits  <= 6'd0;
      if (rbr_pop || rx_clr) timeout_pending <= 1'b0;
    end else if (to_run) begin
      if (to_presc == 16'd0) begin
        to_presc <= divm1;
        to_six   <= to_six + 4'd1;
        if (to_six == 4'd15) begin
          to_bits <= to_bits + 6'd1;
          if (to_bits + 6'd1 >= to_target) timeout_pending <= 1'b1;
        end
      end else begin
        to_presc <= to_presc - 16'd1;
      end
    end
  end
endmodule

`default_nettype wire
