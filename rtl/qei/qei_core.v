// qei_core: the cpsdrive quadrature encoder interface (the project's own IP; register map in
// firmware/drivers/qei/include/cpsdrive/fw/drivers/qei_regs.h, behaviour in docs/firmware-qei-imu.md
// and the C++ model firmware/board/qei/src/qei_model.cpp, which this core follows pin by pin).
// Modelled on an STM32 timer in encoder mode (x4 / x2 counting, direction bit, divided input
// sampling) and TI's eQEP (reset on index, index latch, unit-time velocity capture, phase error).
//
// Pipeline from a pin to the registers: sync_ff (2 edges), stable_filter (FILTER_CYCLES edges), then
// the decoder, which compares the filtered A/B/I with its previous sample at the next sample edge
// (every edge with SDIV = 0) and updates COUNT, the index registers and STATUS at that edge. So with
// SDIV = 0 a pin change is in COUNT / STATUS / irq 2 + FILTER_CYCLES + 1 edges after the edge that
// first sees it (6 with the default filter).
//
// Registers (32-bit words; a write with WSTRB != 4'b1111 or an unaligned address is ignored, as the
// model ignores narrow writes; a read returns the whole word whatever the low address bits):
//   0x00 CTRL  0x04 STATUS  0x08 COUNT  0x0C INDEX_COUNT  0x10 INDEX_LATCH  0x14 CAPTURE_PERIOD
//   0x18 VELOCITY; the rest of the window reads 0 and ignores writes.
`default_nettype none

module qei_core #(
    parameter integer ADDR_WIDTH = 16,
    parameter integer FILTER_CYCLES = 3   // a pin change must hold this many cycles to be seen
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
    // encoder pins (asynchronous)
    input  wire                  qei_a,
    input  wire                  qei_b,
    input  wire                  qei_i,
    output wire                  irq
);
  // qei_regs.h: qei_ctrl_writable = EN | MODE | IDXRST | IE_IDX | IE_CAP | IE_PHE | SDIV.
  localparam [31:0] CTRL_WRITABLE = 32'h0000_F717;
  localparam integer FILTER_W = (FILTER_CYCLES <= 2) ? 1 : $clog2(FILTER_CYCLES);

  // ------------------------------------------------------------------ registers
  reg  [31:0] ctrl /*verilator public_flat_rd*/;   // stored masked by CTRL_WRITABLE (RST reads 0)
  reg  [2:0]  flags;            // STATUS[2:0]: PHE, CAP, IDX
  reg         dir;              // STATUS[8]
  reg  [31:0] count;
  reg  [31:0] index_count;
  reg  [31:0] index_latch;
  reg  [31:0] period;           // CAPTURE_PERIOD
  reg  [31:0] velocity;
  reg  [31:0] motion;           // COUNT change by the decoder in the running period (model's
                                // count_ - capture_base_: a software preset moves both)
  reg         period_nz;        // CAPTURE_PERIOD != 0
  reg  [31:0] cap_left /*verilator public_flat_rd*/;  // edges to the next capture (1 = the next edge)
  reg         cap_running /*verilator public_flat_rd*/;  // CTRL.EN && CAPTURE_PERIOD != 0
  reg  [14:0] sdiv_count;       // free-running: the sample grid is absolute time, as the model's
  reg         prev_a, prev_b, prev_i;  // the decoder's previous sample

  wire       en     = ctrl[0];
  wire [1:0] mode   = ctrl[2:1];
  wire       idxrst = ctrl[4];
  wire [3:0] sdiv   = ctrl[15:12];

  // ------------------------------------------------------------------ pins
  wire [2:0] pins_s;
  sync_ff #(.WIDTH(3)) sync (
      .clk(clk), .rst(rst), .d({qei_i, qei_b, qei_a}), .q(pins_s)
  );
  wire fa, fb, fi;
  stable_filter #(.STABLE_CYCLES(FILTER_CYCLES), .COUNT_WIDTH(FILTER_W)) filt_a (
      .clk(clk), .rst(rst), .d(pins_s[0]), .q(fa)
  );
  stable_filter #(.STABLE_CYCLES(FILTER_CYCLES), .COUNT_WIDTH(FILTER_W)) filt_b (
      .clk(clk), .rst(rst), .d(pins_s[1]), .q(fb)
  );
  stable_filter #(.STABLE_CYCLES(FILTER_CYCLES), .COUNT_WIDTH(FILTER_W)) filt_i (
      .clk(clk), .rst(rst), .d(pins_s[2]), .q(fi)
  );

  // ------------------------------------------------------------------ decoder
  // Sample every 2^SDIV cycles (STM32's divided sampling clock): at the edges where the low SDIV
  // bits of the cycle counter are 0.
  wire [14:0] sdiv_mask = ~(15'h7FFF << sdiv);
  wire        sample = en & ~|(sdiv_count & sdiv_mask);

  // Quadrature phase 0..3 of A/B (tick p has A/B = 00, 10, 11, 01 for p mod 4 = 0..3): {B, A^B}.
  wire [1:0] ph_new = {fb, fa ^ fb};
  wire [1:0] ph_old = {prev_b, prev_a ^ prev_b};
  wire [1:0] moved  = ph_new - ph_old;
  // One tick either way is a step; "three forward" is indistinguishable from one back and counts
  // so; two (A and B both changed) is a phase error with no count and no direction (model's
  // sampled_move).
  wire step_f = sample & (moved == 2'd1);
  wire step_b = sample & (moved == 2'd3);
  wire phase_err = sample & (moved == 2'd2);

  // Which steps the mode counts (the differences of the model's scaled()): x4 (and the reserved 3)
  // every step, x2 the A edges, x1 the A edge with B = 0 (00 <-> 10: A rising forward, falling
  // backward, so rocking over it does not drift).
  wire a_edge = fa ^ prev_a;
  reg  counted;
  always @* begin
    case (mode)
      2'd1:    counted = a_edge;
      2'd2:    counted = a_edge & ~fb;
      default: counted = 1'b1;
    endcase
  end
  wire inc_f = step_f & counted;
  wire inc_b = step_b & counted;

  // The index line lies between tick kT-1 (01) and kT (00), the index high on the kT side: forward
  // it is crossed on reaching 00 with I high, backward on leaving 00 (I high in the old sample).
  wire idx_f = step_f & (ph_new == 2'd0) & fi;
  wire idx_b = step_b & (ph_old == 2'd0) & prev_i;
  wire idx_ev = idx_f | idx_b;

  // The model's legal_move() for one step: forward, count the step, latch, then (IDXRST) zero;
  // backward, latch COUNT at the line, (IDXRST) zero, then count the step (-1 in x4).
  wire [31:0] count_from = (idx_b & idxrst) ? 32'd0 : count;
  wire [31:0] count_step = count_from + {{31{inc_b}}, inc_f | inc_b};
  wire [31:0] count_next = (idx_f & idxrst) ? 32'd0 : count_step;  // COUNT after the decoder
  wire [31:0] latch_next = idx_f ? count_step : count;
  // What the decoder adds to COUNT at this edge, count_next - count, without a subtractor: the step
  // (+1, -1, 0), or with IDXRST zeroing at the line -COUNT (forward, or backward uncounted) or
  // -COUNT - 1 = ~COUNT (backward counted in x4).
  wire        zeroed = idxrst & idx_ev;
  wire [31:0] motion_next = motion + (zeroed ? ~count : {{31{inc_b}}, inc_f | inc_b})
                            + {31'd0, zeroed & ~inc_b};

  // ------------------------------------------------------------------ register writes
  wire        word_ok = ~|reg_addr[ADDR_WIDTH-1:5];
  wire        wr_ok   = reg_wr & word_ok & (reg_wstrb == 4'b1111) & (reg_addr[1:0] == 2'b00);
  wire [2:0]  word    = reg_addr[4:2];
  wire        wr_ctrl   = wr_ok & (word == 3'd0);
  wire        wr_status = wr_ok & (word == 3'd1);
  wire        wr_count  = wr_ok & (word == 3'd2);
  wire        wr_period = wr_ok & (word == 3'd5);

  wire clear_counts = wr_ctrl & reg_wdata[3];                   // CTRL.RST
  // The model's restart_capture(): CAPTURE_PERIOD written, RST, or EN changed.
  wire restart = wr_period | clear_counts | (wr_ctrl & (reg_wdata[0] ^ en));
  wire capture = cap_running & (cap_left == 32'd1);

  always @(posedge clk) begin
    if (rst) begin
      ctrl        <= 32'd0;
      flags       <= 3'd0;
      dir         <= 1'b0;
      count       <= 32'd0;
      index_count <= 32'd0;
      index_latch <= 32'd0;
      period      <= 32'd0;
      velocity    <= 32'd0;
      motion      <= 32'd0;
      period_nz   <= 1'b0;
      cap_left    <= 32'd0;
      cap_running <= 1'b0;
      sdiv_count  <= 15'd0;
      prev_a      <= 1'b0;
      prev_b      <= 1'b0;
      prev_i      <= 1'b0;
    end else begin
      sdiv_count <= sdiv_count + 15'd1;
      // Off, the decoder follows the pins without decoding, so enabling resumes from the present
      // state without a phantom count.
      if (sample | ~en) begin
        prev_a <= fa;
        prev_b <= fb;
        prev_i <= fi;
      end

      if (wr_ctrl) ctrl <= reg_wdata & CTRL_WRITABLE;
      if (wr_period) begin
        period    <= reg_wdata;
        period_nz <= |reg_wdata;
      end
      if (wr_ctrl) cap_running <= reg_wdata[0] & period_nz;
      else if (wr_period) cap_running <= en & (|reg_wdata);

      if (step_f) dir <= 1'b1;
      else if (step_b) dir <= 1'b0;
      // A flag raised in the cycle software clears it stays set: the event is not lost.
      flags <= (flags & ~(wr_status ? reg_wdata[2:0] : 3'b000)) | {phase_err, capture, idx_ev};

      // The decoder's work at this edge comes first; the bus access overrides it (the model
      // decodes up to the access's time, then applies it).
      if (clear_counts) begin
        count       <= 32'd0;
        index_count <= 32'd0;
        index_latch <= 32'd0;
        velocity    <= 32'd0;
        motion      <= 32'd0;
      end else begin
        count <= wr_count ? reg_wdata : count_next;
        if (idx_ev) begin
          index_count <= index_count + {{31{idx_b}}, 1'b1};
          index_latch <= latch_next;
        end
        // VELOCITY = the decoder's COUNT changes over the period, this edge's included (the model
        // decodes up to the capture instant); a COUNT preset is not motion and is not in it.
        if (capture) velocity <= motion_next;
        motion <= (capture | restart) ? 32'd0 : motion_next;
      end

      if (restart) cap_left <= wr_period ? reg_wdata : period;
      else if (capture) cap_left <= period;
      else if (cap_running) cap_left <= cap_left - 32'd1;
    end
  end

  // ------------------------------------------------------------------ reads
  reg [31:0] rdata;
  always @* begin
    case (word)
      3'd0:    rdata = ctrl;
      3'd1:    rdata = {23'd0, dir, 5'd0, flags};
      3'd2:    rdata = count;
      3'd3:    rdata = index_count;
      3'd4:    rdata = index_latch;
      3'd5:    rdata = period;
      3'd6:    rdata = velocity;
      default: rdata = 32'd0;
    endcase
  end
  assign reg_rdata = word_ok ? rdata : 32'd0;

  assign irq = |(flags & ctrl[10:8]);

  // No read has a side effect; the write data's upper bits matter only for whole registers.
  wire unused_ok = &{1'b0, reg_rd};
endmodule

`default_nettype wire
