// SPDX-License-Identifier: Apache-2.0
// ldc_core_top: the full-LUT lens-distortion-correction core in SystemVerilog 2012.
//
// The cycle behaviour is the cycle model's (rtl_model/rtl_core*.h, docs/rtl-model.md): the same
// ports, the same registers, the same row-period schedule and pipeline, so the Verilated RTL is
// compared with the model cycle for cycle (testbench/rtl/test_verilog_cosim.cpp).
//
//   s_axis_lut -> LUT FIFO -> S0 coordinate -> S1 decode (floor, weights, inside, due period)
//     --issue: window check, slot, column--> A (bank addresses) -> R1 (block-RAM latch)
//     -> R2 (block-RAM output register) -> H1, H2 horizontal pass (products, sums)
//     -> V1, V2 vertical pass (products, sum + rounding) -> output FIFO -> m_axis_video
//   s_axis_video -> framing (SOF/EOL checks, pad, fill, drop) -> one bank write per clock
//     (registered: it reaches the RAM one clock later, as the reads do)
//
// Pipelined for 300 MHz on UltraScale+: one register per DSP48E2 stage, block-RAM read latency
// 2, bank addresses from registers, and the issue's differences taken from registers so that
// this clock's row start only selects among them (docs/rtl.md, "Pipeline and latency").
// Issue to m_axis_video: 8 clocks. Latency (first input pixel to first output pixel) =
// LATENCY_ROWS x line period + 8 clocks. II = 1 with OUT_FIFO_DEPTH >= 9.
// Line buffer: four simple-dual-port RAMs (absolute row parity x column parity), each
// ceil(MAX_ROWS/2) slots of ceil(MAX_WIDTH/2) words; row a lives in slot (a >> 1) mod slots.
// Q-formats: LUT coordinates Q{LUT_COORD_INT_BITS}.{COORD_FRAC}; weights UQ1.{WEIGHT_BITS};
// horizontal pass UQ{PIXEL_BITS}.{WEIGHT_BITS}; vertical pass UQ{PIXEL_BITS}.{2 WEIGHT_BITS},
// rounded half up to UQ{PIXEL_BITS}.0 in V2 (the only rounding).
//
// Widths and maxima come from ldc_config_pkg (generated from hls/ldc_config.h).
// MODE selects the coordinate source: 0 = s_axis_lut; 1 = the polynomial generator
// (ldc_poly_gen.sv), whose words enter the LUT FIFO in place of s_axis_lut (TREADY held low);
// its registers are the generator fields at 0x100 + 4k (shadow) / 0x200 + 4k (active), taken
// at the SOF after COMMIT like the core's and carried in the frame descriptor. 2 = the
// radial-table generator (ldc_radial_gen.sv): the same 13 fields, and the table (write-only,
// entry k at 0x1000 + 4k) in a double-buffered RAM: writes go to the inactive bank, the SOF that
// takes a COMMIT after table writes makes it the active bank, each frame descriptor names its
// bank. 3 = the mesh generator (ldc_mesh_gen.sv) with nodes on s_axis_mesh (TREADY 0 in the
// other modes).
module ldc_core_top #(
    parameter int MAX_WIDTH = ldc_config_pkg::MAX_WIDTH,  // compiled line capacity, pixels
    parameter int MAX_ROWS = ldc_config_pkg::MAX_LINE_ROWS,  // line-buffer capacity, rows
    parameter int PIXEL_BITS = 8,  // bits per sample
    parameter int CHANNELS = 1,  // samples per pixel (UG934 order)
    parameter int COORD_FRAC = ldc_config_pkg::DEFAULT_COORD_FRAC,  // F
    parameter int WEIGHT_BITS = ldc_config_pkg::DEFAULT_WEIGHT_BITS,  // B
    parameter int MODE = 0,  // 0 lut, 1 poly, 2 radial, 3 mesh
    parameter int LUT_FIFO_DEPTH = 16,  // LUT prefetch FIFO, words
    parameter int OUT_FIFO_DEPTH = 16,  // output FIFO, beats (>= 9 for II = 1)
    parameter int FRAME_FIFO_DEPTH = 2,  // frame descriptors in flight
    // Derived (do not override).
    parameter int PAD_BITS = (PIXEL_BITS + 7) / 8 * 8,
    parameter int TDATA_BITS = CHANNELS * PAD_BITS,
    parameter int LUT_BITS = 2 * (ldc_config_pkg::LUT_COORD_INT_BITS + COORD_FRAC),
    parameter int MESH_NODE_BITS = 2 * (ldc_config_pkg::MESH_OFFSET_INT_BITS +
                                        ldc_config_pkg::MESH_OFFSET_FRAC_BITS)
) (
    input logic ap_clk,
    input logic ap_rst_n,

    input  logic                  s_axis_video_tvalid,
    output logic                  s_axis_video_tready,
    input  logic [TDATA_BITS-1:0] s_axis_video_tdata,
    input  logic                  s_axis_video_tuser,
    input  logic                  s_axis_video_tlast,

    input  logic                s_axis_lut_tvalid,
    output logic                s_axis_lut_tready,
    input  logic [LUT_BITS-1:0] s_axis_lut_tdata,

    /* verilator lint_off UNUSEDSIGNAL */
    input  logic                      s_axis_mesh_tvalid,
    output logic                      s_axis_mesh_tready,
    input  logic [MESH_NODE_BITS-1:0] s_axis_mesh_tdata,
    /* verilator lint_on UNUSEDSIGNAL */

    output logic                  m_axis_video_tvalid,
    input  logic                  m_axis_video_tready,
    output logic [TDATA_BITS-1:0] m_axis_video_tdata,
    output logic                  m_axis_video_tuser,
    output logic                  m_axis_video_tlast,

    input  logic        s_axi_ctrl_awvalid,
    output logic        s_axi_ctrl_awready,
    input  logic [15:0] s_axi_ctrl_awaddr,
    input  logic        s_axi_ctrl_wvalid,
    output logic        s_axi_ctrl_wready,
    input  logic [31:0] s_axi_ctrl_wdata,
    input  logic [ 3:0] s_axi_ctrl_wstrb,
    output logic        s_axi_ctrl_bvalid,
    input  logic        s_axi_ctrl_bready,
    output logic [ 1:0] s_axi_ctrl_bresp,
    input  logic        s_axi_ctrl_arvalid,
    output logic        s_axi_ctrl_arready,
    input  logic [15:0] s_axi_ctrl_araddr,
    output logic        s_axi_ctrl_rvalid,
    input  logic        s_axi_ctrl_rready,
    output logic [31:0] s_axi_ctrl_rdata,
    output logic [ 1:0] s_axi_ctrl_rresp
);
  // ---- widths ---------------------------------------------------------------------------------
  localparam int MAX_HEIGHT = ldc_config_pkg::MAX_HEIGHT;
  localparam int DW = ldc_config_pkg::DIM_BITS;  // size registers
  localparam int RB = ldc_config_pkg::ROWS_BITS;  // LINE_ROWS register
  localparam int CI = ldc_config_pkg::LUT_COORD_INT_BITS;
  localparam int CB = CI + COORD_FRAC;  // one coordinate
  localparam int WORD = CHANNELS * PIXEL_BITS;  // packed pixel, line-buffer word
  localparam int HALF_ROWS = (MAX_ROWS + 1) / 2;
  localparam int HALF_COLS = (MAX_WIDTH + 1) / 2;
  localparam int BANK_DEPTH = HALF_ROWS * HALF_COLS;
  localparam int BANK_AW = $clog2(BANK_DEPTH);
  localparam int SLOT_W = (HALF_ROWS > 1) ? $clog2(HALF_ROWS) : 1;  // a bank slot, 0..HALF_ROWS-1
  localparam int MOD2H = 2 * HALF_ROWS;  // absolute rows mod this give parity and slot
  localparam int TM_W = $clog2(MOD2H + 1);
  localparam int FD = FRAME_FIFO_DEPTH;
  localparam int FD_W = (FD > 1) ? $clog2(FD) : 1;
  localparam int FC_W = $clog2(FD + 1);
  localparam int LF_W = (LUT_FIFO_DEPTH > 1) ? $clog2(LUT_FIFO_DEPTH) : 1;
  localparam int LC_W = $clog2(LUT_FIFO_DEPTH + 1);
  localparam int OF_W = (OUT_FIFO_DEPTH > 1) ? $clog2(OUT_FIFO_DEPTH) : 1;
  localparam int OC_W = $clog2(OUT_FIFO_DEPTH + 1);
  // Row-period arithmetic (t_abs, frame bases, due periods) is modulo 2^TW: only differences are
  // used, and every difference compared is below 2 MAX_HEIGHT + 2^(CI-1) + 3 in magnitude
  // (docs/rtl.md, "Narrow period arithmetic"), so TW bits give the values 32 or 64 bits give.
  localparam int TW = $clog2(2 * MAX_HEIGHT + (1 << (CI - 1)) + 3) + 2;
  localparam int PW = 14;  // signed tap positions (-2^(CI-1) .. MAX + 1)
  localparam int HW = PIXEL_BITS + WEIGHT_BITS;  // UQ{P}.{B}
  localparam int VW = PIXEL_BITS + 2 * WEIGHT_BITS + 1;  // UQ{P}.{2B} + rounding carry
  localparam int WB = WEIGHT_BITS + 1;  // UQ1.B
  localparam int OB = TDATA_BITS + 3 + 4;
  localparam logic [WB-1:0] ONE_W = WB'(1 << WEIGHT_BITS);  // 1.0 in UQ1.B  // output FIFO entry: data, user, last, eof, id

  localparam logic [2:0] S_WAIT_SOF = 3'd0, S_ROW = 3'd1, S_PAD = 3'd2, S_GAP = 3'd3,
                         S_FILL_GAP = 3'd4, S_FILL_ROW = 3'd5, S_DROP_EOL = 3'd6,
                         S_DROP_FRAME = 3'd7;
  localparam logic [31:0] ST_SCHED = 32'(ldc_config_pkg::STATUS_SCHEDULE_VIOLATION);
  localparam logic [31:0] ST_OUTSIDE = 32'(ldc_config_pkg::STATUS_OUTSIDE);
  localparam logic [31:0] ST_PARTIAL = 32'(ldc_config_pkg::STATUS_PARTIAL_BORDER);
  localparam logic [31:0] ST_SOF_MISSING = 32'(ldc_config_pkg::STATUS_SOF_MISSING);
  localparam logic [31:0] ST_SOF_UNEXPECTED = 32'(ldc_config_pkg::STATUS_SOF_UNEXPECTED);
  localparam logic [31:0] ST_EOL_EARLY = 32'(ldc_config_pkg::STATUS_EOL_EARLY);
  localparam logic [31:0] ST_EOL_MISSING = 32'(ldc_config_pkg::STATUS_EOL_MISSING);
  localparam logic [31:0] ST_CONFIG_ERROR = 32'(ldc_config_pkg::STATUS_CONFIG_ERROR);
  localparam logic [31:0] ST_LINES_MISSING = 32'h100;  // rtl::kStatusLinesMissing
  localparam logic [31:0] ST_LINES_EXTRA = 32'h200;  // rtl::kStatusLinesExtra
  localparam logic [31:0] ST_INPUT_STALLED = 32'h400;  // rtl::kStatusInputStalled
  localparam logic [31:0] DIM_MASK = 32'((64'd1 << DW) - 1);
  localparam logic [31:0] ROWS_MASK = 32'((64'd1 << RB) - 1);
  localparam logic [31:0] WORD_MASK = (WORD >= 32) ? 32'hFFFF_FFFF : 32'((64'd1 << WORD) - 1);

  generate
    if (MODE < 0 || MODE > 3) begin : g_mode
      // No such coordinate source: elaboration stops here.
      ldc_generator_mode_not_implemented_in_rtl u_missing ();
    end
  endgenerate
  // Coordinate source: generator fields (host/regmap.h order after the seven core fields) and
  // pipeline depth (register GEN_LATENCY; rtl::gen_latency of the cycle model).
  localparam int NGF = (MODE == 1) ? 13 + ldc_config_pkg::POLY_MAX_DEGREE + 1 : (MODE == 2) ? 13 : 1;
  localparam int GEN_LATENCY = (MODE == 1) ? 8 + 3 * ldc_config_pkg::POLY_MAX_DEGREE + 8 :
      (MODE == 2) ? 8 + 6 + 8 :  // radial: ldc_radial_gen.sv
      (MODE == 3) ? 10 : 0;  // mesh: ldc_mesh_gen.sv
  // Radial table window (MODE 2): entry k at 0x1000 + 4k, write-only.
  localparam int NTE = ldc_config_pkg::RADIAL_ENTRIES;
  localparam int TI_W = $clog2(NTE);
  localparam int GI_W = (NGF > 1) ? $clog2(NGF) : 1;

  function automatic logic [31:0] sat_add(input logic [31:0] v, input logic [3:0] inc);
    logic [32:0] s;
    s = {1'b0, v} + 33'(inc);
    sat_add = s[32] ? 32'hFFFF_FFFF : s[31:0];
  endfunction

  function automatic logic [WORD-1:0] unpack(input logic [TDATA_BITS-1:0] d);
    logic [WORD-1:0] w;
    w = '0;
    for (int c = 0; c < CHANNELS; c++) w[c*PIXEL_BITS+:PIXEL_BITS] = d[c*PAD_BITS+:PIXEL_BITS];
    unpack = w;
  endfunction

  function automatic logic [TDATA_BITS-1:0] pack(input logic [WORD-1:0] w);
    logic [TDATA_BITS-1:0] d;
    d = '0;
    for (int c = 0; c < CHANNELS; c++) d[c*PAD_BITS+:PIXEL_BITS] = w[c*PIXEL_BITS+:PIXEL_BITS];
    pack = d;
  endfunction

  // UQ1.B weight of the second tap: the UQ0.F fraction rounded half up to B bits.
  function automatic logic [WB-1:0] weight_of(input logic [COORD_FRAC-1:0] f);
    logic [COORD_FRAC:0] r;
    if (WEIGHT_BITS == COORD_FRAC) begin
      r = {1'b0, f};
    end else begin
      r = ({1'b0, f} + (COORD_FRAC + 1)'((1 << (COORD_FRAC - WEIGHT_BITS)) >> 1)) >>
          (COORD_FRAC - WEIGHT_BITS);
    end
    weight_of = WB'(r);
  endfunction

  function automatic logic signed [PW-1:0] floor_of(input logic [CB-1:0] raw);
    logic signed [CB-1:0] s;
    s = $signed(raw);
    floor_of = PW'(s >>> COORD_FRAC);
  endfunction

  // ---- registers ------------------------------------------------------------------------------
  // Register file: shadow and active configuration.
  logic [DW-1:0] sh_in_w, sh_in_h, sh_out_w, sh_out_h, sh_lat;
  logic [RB-1:0] sh_rows;
  logic [WORD-1:0] sh_border;
  logic [DW-1:0] ac_in_w, ac_in_h, ac_out_w, ac_out_h, ac_lat;
  logic [RB-1:0] ac_rows;
  logic [WORD-1:0] ac_border;
  logic enable, commit_pending;
  // Capacity-check verdicts, registered (docs/rtl.md, "Register-file timing"): sh_ok is computed
  // in the clock a size register is written, ac_ok is copied from it at the SOF that takes a
  // COMMIT; the framing selects one of the two.
  logic sh_ok, ac_ok;
  logic [11:0] flags;
  logic aw_full, w_full, b_valid, r_valid;
  logic [15:0] aw_addr;
  logic [31:0] w_data, r_data;
  logic [3:0] w_strb;
  logic [1:0] b_resp, r_resp;
  // Generator registers (MODE != 0): shadow and active raw words.
  logic [31:0] gsh[NGF], gac[NGF];
  // Radial table (MODE 2): active bank, "written since the last switch", the registered write.
  logic tsel, tdirty;
  /* verilator lint_off UNUSEDSIGNAL */
  logic tw_en, tw_bank;  // (read when MODE == 2)
  logic [TI_W-1:0] tw_index;
  logic [23:0] tw_data;
  logic [2:0] tw_strb;
  logic [FD-1:0] fr_tbank;  // table bank of each frame descriptor
  /* verilator lint_on UNUSEDSIGNAL */
  // Counters (saturating at 2^32 - 1) and evidence registers. Counter i reads at 0x080 + 4 i.
  localparam int NCNT = 13;
  localparam int C_SCHED = 0, C_OUTSIDE = 1, C_PARTIAL = 2, C_STREAM_ERR = 3, C_IN_PIXELS = 4;
  localparam int C_OUT_PIXELS = 5, C_CYCLES = 6, C_DROPPED = 7, C_FRAMES_IN = 8;
  localparam int C_FRAMES_OUT = 9, C_READS_EARLY = 10, C_READS_LATE = 11, C_IN_STALL = 12;
  logic [31:0] cnt[NCNT];
  logic [31:0] latency_last;
  logic [RB:0] line_rows_hwm;
  logic [LC_W-1:0] lut_hwm;
  logic [OC_W-1:0] out_hwm;
  logic [FC_W-1:0] frame_hwm;
  // Row periods.
  logic [TW-1:0] t_abs;  // absolute row period (mod 2^TW; only differences are used)
  logic [TM_W-1:0] t_mod;  // t_abs mod MOD2H
  logic [31:0] since_period, p_meas, last_sol_cycle, cycle;
  logic last_start_real;
  // Input side.
  logic [2:0] in_state;
  logic in_frame_open;
  logic [DW-1:0] in_w, in_h;
  logic [WORD-1:0] in_border;
  logic [TW-1:0] in_base;
  logic [DW-1:0] in_row, in_col;
  logic w_rp;
  logic [TM_W-1:0] w_amod;  // (absolute row of the open line) mod MOD2H
  logic fill_rest, drop_eol, hold_valid, drop_run, last_frame_valid;
  logic [TDATA_BITS-1:0] hold_data;
  logic hold_user, hold_last;
  logic [3:0] next_id;
  logic [31:0] sof_cycle[16];
  // Frame descriptor FIFO.
  logic [DW-1:0] fr_in_w[FD], fr_in_h[FD], fr_out_w[FD], fr_out_h[FD];
  logic [RB-1:0] fr_rows[FD];
  logic [WORD-1:0] fr_border[FD];
  logic [TW-1:0] fr_base[FD];
  logic [TW-1:0] fr_due0[FD];  // base + L: the period output row 0 is due (one adder, at push)
  logic [3:0] fr_id[FD];
  /* verilator lint_off UNUSEDSIGNAL */
  logic [32*NGF-1:0] fr_gen[FD];  // generator registers of the frame (read when MODE != 0)
  /* verilator lint_on UNUSEDSIGNAL */
  logic [FD_W-1:0] fr_head;
  logic [FC_W-1:0] fr_count, fetch_off;
  logic [DW-1:0] fetch_u, fetch_v, iss_u, iss_v;
  // LUT FIFO and output FIFO (small: registers / distributed RAM).
  logic [LUT_BITS-1:0] lut_mem[LUT_FIFO_DEPTH];
  logic [LF_W-1:0] lut_head;
  logic [LC_W-1:0] lut_count;
  logic [OB-1:0] out_mem[OUT_FIFO_DEPTH];
  logic [OF_W-1:0] out_head;
  logic [OC_W-1:0] out_count;
  // Pipeline.
  logic s0_valid;
  logic [LUT_BITS-1:0] s0_word;
  logic [DW-1:0] s0_u, s0_v;
  logic [FD_W-1:0] s0_frame;
  logic s1_valid;
  logic [FD_W-1:0] s1_frame;
  logic [DW-1:0] s1_u, s1_v;
  logic [TW-1:0] s1_due;
  logic [TW-1:0] s1_a0;  // absolute row (mod 2^TW) of the first tap row: base + y0
  logic signed [PW-1:0] s1_x0, s1_y0;
  logic [WB-1:0] s1_ax, s1_ay;
  logic [3:0] s1_inside;  // bit 2*dy+dx
  logic s2_valid;
  logic [3:0] s2_use;  // tap (dy, dx) comes from its bank (else the border)
  logic s2_prow, s2_pcol;  // parity of the first tap row (absolute) and column
  logic [WB-1:0] s2_ax, s2_ay;
  logic s2_border_out;
  logic [WORD-1:0] s2_border;
  logic s2_user, s2_last, s2_eof;
  logic [3:0] s2_id;
  logic [WB-1:0] s2_inv_ax, s2_inv_ay;  // UQ1.B: 1 - w
  logic a_re[4];  // stage A: bank k is read, from slot a_slot[k], column pair a_chalf[k]
  logic [SLOT_W-1:0] a_slot[4];
  logic [DW-1:0] a_chalf[4];
  // Line-buffer ports.
  logic bank_we[4], bank_re[4];
  logic [BANK_AW-1:0] bank_waddr, bank_raddr[4];
  logic [WORD-1:0] bank_wdata, bank_q[4];
  // Registered line-buffer write (one clock after the framing decides it).
  logic wq_valid, wq_rp;
  logic [SLOT_W-1:0] wq_slot;
  logic [DW-1:0] wq_col;
  logic [WORD-1:0] wq_data;
  // After the issue (A): R1, R2 bank reads, H1, H2 horizontal pass, V1, V2 vertical pass.
  localparam int SW = 4 + 2 + 4 * WB + 1 + WORD + 7;  // what A carries beside the bank reads
  logic r1_valid, r2_valid, h1_valid, h2_valid, v1_valid, v2_valid;
  logic [SW-1:0] r1_side, r2_side;
  logic [3:0] r2_use;
  logic r2_prow, r2_pcol, r2_border_out, h1_border_out, h2_border_out, v1_border_out;
  logic [WB-1:0] r2_ax, r2_inv_ax, r2_ay, r2_inv_ay, h1_ay, h1_inv_ay, h2_ay, h2_inv_ay;
  logic [WORD-1:0] r2_border, h1_border, h2_border, v1_border;
  logic [6:0] r2_meta, h1_meta, h2_meta, v1_meta;  // user, last, eof, id
  logic [HW-1:0] h1_p[CHANNELS][4];  // UQ{P}.{B}: tap k times its column weight
  logic [HW-1:0] h2_top[CHANNELS], h2_bot[CHANNELS];  // UQ{P}.{B}
  logic [VW-1:0] v1_p[CHANNELS][2];  // UQ{P}.{2B}: row sums times their row weights
  logic [OB-1:0] v2_beat;
  logic [WORD-1:0] r2_tap[4], v2_px;
  logic [VW-1:0] v2_sum;

  // ---- next state -----------------------------------------------------------------------------
  logic [DW-1:0] sh_in_w_d, sh_in_h_d, sh_out_w_d, sh_out_h_d, sh_lat_d;
  logic [RB-1:0] sh_rows_d;
  logic [WORD-1:0] sh_border_d;
  logic [DW-1:0] ac_in_w_d, ac_in_h_d, ac_out_w_d, ac_out_h_d, ac_lat_d;
  logic [RB-1:0] ac_rows_d;
  logic [WORD-1:0] ac_border_d;
  logic enable_d, commit_pending_d;
  logic sh_ok_d, ac_ok_d;
  logic commit_wr;  // a COMMIT written in this clock (stays pending past this clock's SOF)
  logic [31:0] flags_d;
  logic aw_full_d, w_full_d, b_valid_d, r_valid_d;
  logic [15:0] aw_addr_d;
  logic [31:0] w_data_d, r_data_d;
  logic [3:0] w_strb_d;
  logic [1:0] b_resp_d, r_resp_d;
  logic [31:0] gsh_d[NGF], gac_d[NGF];
  logic tsel_d, tdirty_d, tw_en_d;
  logic [TI_W-1:0] tw_index_d;
  // Counter i: cnt_now[i] after this clock's CLEAR (the value a read returns), then one
  // saturating add of cnt_inc[i], the sum of this clock's events (saturating addition of
  // non-negative steps is associative, so one adder per counter gives the same value).
  logic [31:0] cnt_d[NCNT], cnt_now[NCNT];
  logic [3:0] cnt_inc[NCNT];
  logic cnt_clear;
  logic [31:0] latency_last_d;
  logic [RB:0] line_rows_hwm_d;
  logic [LC_W-1:0] lut_hwm_d;
  logic [OC_W-1:0] out_hwm_d;
  logic [FC_W-1:0] frame_hwm_d;
  logic [TW-1:0] t_abs_d;
  logic [31:0] since_period_d, p_meas_d, last_sol_cycle_d;
  logic [TM_W-1:0] t_mod_d, t_mod_inc;
  logic last_start_real_d;
  logic [2:0] in_state_d;
  logic in_frame_open_d;
  logic [DW-1:0] in_w_d, in_h_d, in_row_d, in_col_d;
  logic [WORD-1:0] in_border_d;
  logic [TW-1:0] in_base_d;
  logic w_rp_d;
  logic [TM_W-1:0] w_amod_d;
  logic fill_rest_d, drop_eol_d, hold_valid_d, drop_run_d, last_frame_valid_d;
  logic [TDATA_BITS-1:0] hold_data_d;
  logic hold_user_d, hold_last_d;
  logic [3:0] next_id_d;
  logic sof_we;
  logic [FD_W-1:0] fr_head_d;
  logic [FC_W-1:0] fr_count_d, fetch_off_d;
  logic [DW-1:0] fetch_u_d, fetch_v_d, iss_u_d, iss_v_d;
  logic fr_push;
  logic [FD_W-1:0] fr_tail;
  logic [LF_W-1:0] lut_head_d, lut_tail;
  logic [LC_W-1:0] lut_count_d;
  logic lut_push;
  logic [OF_W-1:0] out_head_d, out_tail;
  logic [OC_W-1:0] out_count_d;
  logic out_push;
  logic s0_valid_d;
  logic [LUT_BITS-1:0] s0_word_d;
  logic [DW-1:0] s0_u_d, s0_v_d;
  logic [FD_W-1:0] s0_frame_d;
  logic s1_valid_d;
  logic [FD_W-1:0] s1_frame_d;
  logic [DW-1:0] s1_u_d, s1_v_d;
  logic [TW-1:0] s1_due_d, s1_a0_d;
  logic signed [PW-1:0] s1_x0_d, s1_y0_d;
  logic [WB-1:0] s1_ax_d, s1_ay_d;
  logic [3:0] s1_inside_d;
  logic s2_valid_d;
  logic [3:0] s2_use_d;
  logic s2_prow_d, s2_pcol_d;
  logic [WB-1:0] s2_ax_d, s2_ay_d;
  logic s2_border_out_d;
  logic [WORD-1:0] s2_border_d;
  logic s2_user_d, s2_last_d, s2_eof_d;
  logic [3:0] s2_id_d;
  logic [WB-1:0] s2_inv_ax_d, s2_inv_ay_d;
  logic a_re_d[4];
  logic [SLOT_W-1:0] a_slot_d[4];
  logic [DW-1:0] a_chalf_d[4];

  // Temporaries of the next-state logic.
  logic in_acc, lut_acc, out_acc, rows_pending, frame_was_open, sol, can_row, col_last, row_last;
  logic [31:0] wmask, rdv;
  logic [1:0] rresp_v;
  logic [15:0] addr;
  logic [GI_W-1:0] gidx;
  logic b_go, b_from_hold, b_user, b_last, do_pixel, do_border, do_finish, do_start_frame;
  logic do_start_row, start_real;
  logic [TDATA_BITS-1:0] b_data;
  logic [DW-1:0] start_row_n, wcol;
  logic [WORD-1:0] wval;
  logic wr;
  logic cfg_ok, credit, issue_now, late;
  logic [TW-1:0] t_next;
  logic [TM_W-1:0] t_next_mod;
  logic [FD_W-1:0] hf, sf;
  logic [TW-1:0] head_due;
  logic signed [TW:0] e_due, d_rel, dist_c[4];  // see the issue stage
  logic rd_c[3], early_c[3], early[2];
  logic [1:0] jsel;
  logic readable[2];
  logic [1:0] row_taps[2];
  logic [TM_W-1:0] amod[2];
  logic [2:0] n_early, n_late;
  logic [RB:0] depth;
  logic [2:0] n_inside;
  logic bdy, bdx;
  logic signed [PW-1:0] tap_col;
  logic [DW-1:0] tap_col_half;
  logic [CB-1:0] xr, yr;
  logic signed [PW-1:0] fx0, fy0;
  logic rw0, rw1, cl0, cl1;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [OB-1:0] front_beat;  // only user, eof and id are read here
  /* verilator lint_on UNUSEDSIGNAL */
  logic [LC_W:0] lut_sum;
  logic [OC_W:0] out_sum;

  // Read-address select: word address bits 7..2, and bit 6 set for any address outside them.
  function automatic logic [6:0] rsel_of(input logic [15:0] a);
    rsel_of = {a[15:8] != 8'd0 || a[1:0] != 2'd0, a[7:2]};
  endfunction

  // Frames ring index helpers.
  function automatic logic [FD_W-1:0] ring(input logic [FD_W-1:0] h, input logic [FC_W-1:0] off);
    logic [FC_W+FD_W:0] s;
    s = (FC_W + FD_W + 1)'(h) + (FC_W + FD_W + 1)'(off);
    if (s >= (FC_W + FD_W + 1)'(FD)) s = s - (FC_W + FD_W + 1)'(FD);
    ring = FD_W'(s);
  endfunction

  always_comb begin
    // ---- defaults: hold every register ----
    sh_in_w_d = sh_in_w;
    sh_in_h_d = sh_in_h;
    sh_out_w_d = sh_out_w;
    sh_out_h_d = sh_out_h;
    sh_rows_d = sh_rows;
    sh_lat_d = sh_lat;
    sh_border_d = sh_border;
    ac_in_w_d = ac_in_w;
    ac_in_h_d = ac_in_h;
    ac_out_w_d = ac_out_w;
    ac_out_h_d = ac_out_h;
    ac_rows_d = ac_rows;
    ac_lat_d = ac_lat;
    ac_border_d = ac_border;
    enable_d = enable;
    commit_pending_d = commit_pending;
    commit_wr = 1'b0;
    sh_ok_d = sh_ok;
    ac_ok_d = ac_ok;
    flags_d = {20'd0, flags};
    aw_full_d = aw_full;
    w_full_d = w_full;
    b_valid_d = b_valid;
    r_valid_d = r_valid;
    aw_addr_d = aw_addr;
    w_data_d = w_data;
    w_strb_d = w_strb;
    r_data_d = r_data;
    b_resp_d = b_resp;
    r_resp_d = r_resp;
    for (int k = 0; k < NGF; k++) begin
      gsh_d[k] = gsh[k];
      gac_d[k] = gac[k];
    end
    gidx = '0;
    tsel_d = tsel;
    tdirty_d = tdirty;
    tw_en_d = 1'b0;
    tw_index_d = '0;
    latency_last_d = latency_last;
    for (int i = 0; i < NCNT; i++) cnt_inc[i] = '0;
    cnt_clear = 1'b0;
    line_rows_hwm_d = line_rows_hwm;
    lut_hwm_d = lut_hwm;
    out_hwm_d = out_hwm;
    frame_hwm_d = frame_hwm;
    since_period_d = since_period;
    p_meas_d = p_meas;
    last_sol_cycle_d = last_sol_cycle;
    last_start_real_d = last_start_real;
    in_state_d = in_state;
    in_frame_open_d = in_frame_open;
    in_w_d = in_w;
    in_h_d = in_h;
    in_border_d = in_border;
    in_base_d = in_base;
    in_row_d = in_row;
    in_col_d = in_col;
    w_rp_d = w_rp;
    w_amod_d = w_amod;
    fill_rest_d = fill_rest;
    drop_eol_d = drop_eol;
    hold_valid_d = hold_valid;
    hold_data_d = hold_data;
    hold_user_d = hold_user;
    hold_last_d = hold_last;
    drop_run_d = drop_run;
    last_frame_valid_d = last_frame_valid;
    next_id_d = next_id;
    sof_we = 1'b0;
    fr_head_d = fr_head;
    fr_count_d = fr_count;
    fetch_off_d = fetch_off;
    fetch_u_d = fetch_u;
    fetch_v_d = fetch_v;
    iss_u_d = iss_u;
    iss_v_d = iss_v;
    fr_push = 1'b0;
    fr_tail = ring(fr_head, fr_count);
    lut_head_d = lut_head;
    lut_count_d = lut_count;
    lut_sum = (LC_W + 1)'(lut_head) + (LC_W + 1)'(lut_count);
    lut_tail = LF_W'((lut_sum >= (LC_W + 1)'(LUT_FIFO_DEPTH)) ?
                         lut_sum - (LC_W + 1)'(LUT_FIFO_DEPTH) : lut_sum);
    lut_push = 1'b0;
    out_head_d = out_head;
    out_count_d = out_count;
    out_sum = (OC_W + 1)'(out_head) + (OC_W + 1)'(out_count);
    out_tail = OF_W'((out_sum >= (OC_W + 1)'(OUT_FIFO_DEPTH)) ?
                         out_sum - (OC_W + 1)'(OUT_FIFO_DEPTH) : out_sum);
    out_push = 1'b0;
    s0_valid_d = s0_valid;
    s0_word_d = s0_word;
    s0_u_d = s0_u;
    s0_v_d = s0_v;
    s0_frame_d = s0_frame;
    s1_valid_d = s1_valid;
    s1_frame_d = s1_frame;
    s1_u_d = s1_u;
    s1_v_d = s1_v;
    s1_due_d = s1_due;
    s1_a0_d = s1_a0;
    s1_x0_d = s1_x0;
    s1_y0_d = s1_y0;
    s1_ax_d = s1_ax;
    s1_ay_d = s1_ay;
    s1_inside_d = s1_inside;
    s2_valid_d = 1'b0;
    s2_use_d = s2_use;
    s2_prow_d = s2_prow;
    s2_pcol_d = s2_pcol;
    s2_ax_d = s2_ax;
    s2_ay_d = s2_ay;
    s2_border_out_d = s2_border_out;
    s2_border_d = s2_border;
    s2_user_d = s2_user;
    s2_last_d = s2_last;
    s2_eof_d = s2_eof;
    s2_id_d = s2_id;
    s2_inv_ax_d = s2_inv_ax;
    s2_inv_ay_d = s2_inv_ay;
    for (int k = 0; k < 4; k++) begin
      a_re_d[k] = 1'b0;
      a_slot_d[k] = a_slot[k];
      a_chalf_d[k] = a_chalf[k];
    end
    wmask = '0;
    rdv = '0;
    rresp_v = 2'd0;
    addr = '0;
    b_go = 1'b0;
    b_from_hold = 1'b0;
    b_user = 1'b0;
    b_last = 1'b0;
    b_data = '0;
    do_pixel = 1'b0;
    do_border = 1'b0;
    do_finish = 1'b0;
    do_start_frame = 1'b0;
    do_start_row = 1'b0;
    start_real = 1'b0;
    start_row_n = '0;
    wcol = '0;
    wval = '0;
    wr = 1'b0;
    sol = 1'b0;
    cfg_ok = 1'b0;
    late = 1'b0;
    n_early = '0;
    n_late = '0;
    depth = '0;
    n_inside = '0;
    bdy = 1'b0;
    bdx = 1'b0;
    tap_col = '0;
    tap_col_half = '0;
    xr = '0;
    yr = '0;
    fx0 = '0;
    fy0 = '0;
    rw0 = 1'b0;
    rw1 = 1'b0;
    cl0 = 1'b0;
    cl1 = 1'b0;
    jsel = '0;
    for (int d = 0; d < 2; d++) begin
      readable[d] = 1'b0;
      early[d] = 1'b0;
      row_taps[d] = '0;
      amod[d] = '0;
    end

    in_acc = s_axis_video_tvalid && s_axis_video_tready;
    lut_acc = s_axis_lut_tvalid && s_axis_lut_tready;
    out_acc = m_axis_video_tvalid && m_axis_video_tready;
    hf = fr_head;
    head_due = fr_due0[hf] + TW'(iss_v);

    // ---- observe ports ----
    if (s_axis_video_tvalid && !s_axis_video_tready) cnt_inc[C_IN_STALL] = 4'd1;

    // ---- AXI4-Lite ----
    if (s_axi_ctrl_bvalid && s_axi_ctrl_bready) b_valid_d = 1'b0;
    if (s_axi_ctrl_rvalid && s_axi_ctrl_rready) r_valid_d = 1'b0;
    if (s_axi_ctrl_awvalid && s_axi_ctrl_awready) begin
      aw_full_d = 1'b1;
      aw_addr_d = s_axi_ctrl_awaddr;
    end
    if (s_axi_ctrl_wvalid && s_axi_ctrl_wready) begin
      w_full_d = 1'b1;
      w_data_d = s_axi_ctrl_wdata;
      w_strb_d = s_axi_ctrl_wstrb;
    end
    if (aw_full_d && w_full_d && !b_valid_d) begin
      b_valid_d = 1'b1;
      aw_full_d = 1'b0;
      w_full_d = 1'b0;
      b_resp_d = 2'd2;
      for (int b = 0; b < 4; b++) if (w_strb_d[b]) wmask[b*8+:8] = 8'hFF;
      if (aw_addr_d[1:0] == 2'b00) begin
        b_resp_d = 2'd0;
        case (aw_addr_d)
          16'h020: sh_in_w_d = DW'(((32'(sh_in_w) & ~wmask) | (w_data_d & wmask)) & DIM_MASK);
          16'h024: sh_in_h_d = DW'(((32'(sh_in_h) & ~wmask) | (w_data_d & wmask)) & DIM_MASK);
          16'h028: sh_out_w_d = DW'(((32'(sh_out_w) & ~wmask) | (w_data_d & wmask)) & DIM_MASK);
          16'h02C: sh_out_h_d = DW'(((32'(sh_out_h) & ~wmask) | (w_data_d & wmask)) & DIM_MASK);
          16'h030: sh_rows_d = RB'(((32'(sh_rows) & ~wmask) | (w_data_d & wmask)) & ROWS_MASK);
          16'h034: sh_lat_d = DW'(((32'(sh_lat) & ~wmask) | (w_data_d & wmask)) & DIM_MASK);
          16'h038:
          sh_border_d = WORD'(((32'(sh_border) & ~wmask) | (w_data_d & wmask)) & WORD_MASK);
          16'h000: begin
            if (wmask[7:0] != 8'd0) begin
              enable_d = w_data_d[0];
              if (w_data_d[1]) begin
                commit_pending_d = 1'b1;
                commit_wr = 1'b1;
              end
              if (w_data_d[2]) begin
                // CLEAR: counters and high-water marks.
                cnt_clear = 1'b1;
                latency_last_d = '0;
                line_rows_hwm_d = '0;
                lut_hwm_d = lut_count;
                out_hwm_d = out_count;
                frame_hwm_d = fr_count;
              end
            end
          end
          16'h004: flags_d = flags_d & ~(w_data_d & wmask);
          default:
          if (MODE != 0 && aw_addr_d >= 16'h100 && aw_addr_d < 16'(256 + 4 * NGF)) begin
            gidx = GI_W'(aw_addr_d[9:2]);
            gsh_d[gidx] = (gsh[gidx] & ~wmask) | (w_data_d & wmask);
          end else if (MODE == 2 && aw_addr_d >= 16'h1000 && aw_addr_d < 16'(4096 + 4 * NTE)) begin
            tw_en_d = 1'b1;
            tw_index_d = TI_W'(aw_addr_d[11:2]);
            tdirty_d = 1'b1;
          end else begin
            b_resp_d = 2'd2;
          end
        endcase
      end
    end
    // The verdict of the shadow set as written in this clock, registered with it.
    sh_ok_d = sh_in_w_d >= 2 && 32'(sh_in_w_d) <= 32'(MAX_WIDTH) && sh_in_h_d >= 2 &&
        32'(sh_in_h_d) <= 32'(MAX_HEIGHT) && sh_out_w_d >= 1 &&
        32'(sh_out_w_d) <= 32'(MAX_WIDTH) && sh_out_h_d >= 1 &&
        32'(sh_out_h_d) <= 32'(MAX_HEIGHT) && sh_rows_d >= 2 &&
        32'(sh_rows_d) <= 32'(MAX_ROWS) && 32'(sh_lat_d) <= 32'(MAX_HEIGHT);
    // CONTROL.CLEAR of this clock wins over this clock's events, except the input stall
    // observed before the register write (the cycle model's order).
    for (int i = 0; i < NCNT; i++)
      cnt_now[i] = cnt_clear ? '0 : (i == C_IN_STALL) ? sat_add(cnt[i], cnt_inc[i]) : cnt[i];
    if (s_axi_ctrl_arvalid && s_axi_ctrl_arready) begin
      addr = s_axi_ctrl_araddr;
      rresp_v = 2'd0;
      // Decoded on word-address bits 7..2 (the map ends at 0x0DC); an address with another bit
      // set is unmapped or misaligned: bit 6 of rsel, matching no item.
      case (rsel_of(addr))
        rsel_of(16'h000): rdv = {30'd0, commit_pending_d, enable_d};
        rsel_of(16'h004): rdv = flags_d;
        rsel_of(16'h008): rdv = 32'(MAX_WIDTH);
        rsel_of(16'h00C): rdv = 32'(MAX_HEIGHT);
        rsel_of(16'h010): rdv = 32'(MAX_ROWS);
        rsel_of(16'h014): rdv = 32'(PIXEL_BITS) | (32'(CHANNELS) << 8);
        rsel_of(16'h018): rdv = 32'(COORD_FRAC) | (32'(WEIGHT_BITS) << 8) | (32'(CB) << 16);
        rsel_of(16'h020): rdv = 32'(sh_in_w_d);
        rsel_of(16'h024): rdv = 32'(sh_in_h_d);
        rsel_of(16'h028): rdv = 32'(sh_out_w_d);
        rsel_of(16'h02C): rdv = 32'(sh_out_h_d);
        rsel_of(16'h030): rdv = 32'(sh_rows_d);
        rsel_of(16'h034): rdv = 32'(sh_lat_d);
        rsel_of(16'h038): rdv = 32'(sh_border_d);
        rsel_of(16'h040): rdv = 32'(ac_in_w_d);
        rsel_of(16'h044): rdv = 32'(ac_in_h_d);
        rsel_of(16'h048): rdv = 32'(ac_out_w_d);
        rsel_of(16'h04C): rdv = 32'(ac_out_h_d);
        rsel_of(16'h050): rdv = 32'(ac_rows_d);
        rsel_of(16'h054): rdv = 32'(ac_lat_d);
        rsel_of(16'h058): rdv = 32'(ac_border_d);
        rsel_of(16'h080): rdv = cnt_now[C_SCHED];
        rsel_of(16'h084): rdv = cnt_now[C_OUTSIDE];
        rsel_of(16'h088): rdv = cnt_now[C_PARTIAL];
        rsel_of(16'h08C): rdv = cnt_now[C_STREAM_ERR];
        rsel_of(16'h090): rdv = cnt_now[C_IN_PIXELS];
        rsel_of(16'h094): rdv = cnt_now[C_OUT_PIXELS];
        rsel_of(16'h098): rdv = cnt_now[C_CYCLES];
        rsel_of(16'h09C): rdv = cnt_now[C_DROPPED];
        rsel_of(16'h0A0): rdv = cnt_now[C_FRAMES_IN];
        rsel_of(16'h0A4): rdv = cnt_now[C_FRAMES_OUT];
        rsel_of(16'h0A8): rdv = cnt_now[C_READS_EARLY];
        rsel_of(16'h0AC): rdv = cnt_now[C_READS_LATE];
        rsel_of(16'h0B0): rdv = cnt_now[C_IN_STALL];
        rsel_of(16'h0B4): rdv = cnt_clear ? '0 : mesh_rd[0];  // mesh (0 unless MODE 3)
        rsel_of(16'h0B8): rdv = cnt_clear ? '0 : mesh_rd[1];
        rsel_of(16'h0BC): rdv = cnt_clear ? '0 : mesh_rd[2];
        rsel_of(16'h0D8): rdv = cnt_clear ? '0 : mesh_rd[3];
        rsel_of(16'h0DC): rdv = 32'(GEN_LATENCY);
        rsel_of(16'h0C0): rdv = latency_last_d;
        rsel_of(16'h0C4): rdv = p_meas_d;
        rsel_of(16'h0C8): rdv = 32'(line_rows_hwm_d);
        rsel_of(16'h0CC): rdv = 32'(lut_hwm_d);
        rsel_of(16'h0D0): rdv = 32'(out_hwm_d);
        rsel_of(16'h0D4): rdv = 32'(frame_hwm_d);
        default:
        if (MODE != 0 && addr >= 16'h100 && addr < 16'(256 + 4 * NGF)) begin
          rdv = gsh_d[GI_W'(addr[9:2])];
        end else if (MODE != 0 && addr >= 16'h200 && addr < 16'(512 + 4 * NGF)) begin
          rdv = gac_d[GI_W'(addr[9:2])];
        end else if (MODE == 2 && addr >= 16'h1000 && addr < 16'(4096 + 4 * NTE) &&
                     addr[1:0] == 2'b00) begin
          rdv = '0;  // the table is write-only
        end else begin
          rresp_v = 2'd2;
        end
      endcase
      r_data_d = rdv;
      r_resp_d = rresp_v;
      r_valid_d = 1'b1;
    end

    // ---- input side: framing ----
    rows_pending = (fr_count != '0) && ($signed(head_due - t_abs) <= 0);
    frame_was_open = in_frame_open;
    can_row = !rows_pending;
    t_mod_inc = (t_mod == TM_W'(MOD2H - 1)) ? '0 : t_mod + 1'b1;
    col_last = in_col == in_w - 1'b1;
    row_last = in_row == in_h - 1'b1;
    case (in_state)
      S_ROW:
      if (in_acc) begin
        if (s_axis_video_tuser) begin
          // SOF inside a line: pad it, fill the missing rows, then start the held frame.
          flags_d = flags_d | ST_SOF_UNEXPECTED |
              ((32'(in_row) < 32'(in_h) - 1) ? ST_LINES_MISSING : 32'd0);
          cnt_inc[C_STREAM_ERR] = cnt_inc[C_STREAM_ERR] + 4'd1;
          hold_valid_d = 1'b1;
          hold_data_d = s_axis_video_tdata;
          hold_user_d = s_axis_video_tuser;
          hold_last_d = s_axis_video_tlast;
          fill_rest_d = 1'b1;
          in_state_d = S_PAD;
        end else begin
          do_pixel = 1'b1;
          b_data = s_axis_video_tdata;
          b_last = s_axis_video_tlast;
        end
      end
      S_PAD: begin
        do_border = 1'b1;
        if (in_acc) begin
          hold_valid_d = 1'b1;
          hold_data_d = s_axis_video_tdata;
          hold_user_d = s_axis_video_tuser;
          hold_last_d = s_axis_video_tlast;
        end
      end
      S_FILL_ROW: do_border = 1'b1;
      S_FILL_GAP:
      if (can_row) begin
        do_start_row = 1'b1;
        start_real = 1'b0;
        start_row_n = in_row + 1'b1;
        do_border = 1'b1;
      end
      S_GAP, S_WAIT_SOF, S_DROP_FRAME: begin
        b_go = hold_valid || in_acc;
        b_from_hold = hold_valid;
        b_data = hold_valid ? hold_data : s_axis_video_tdata;
        b_user = hold_valid ? hold_user : s_axis_video_tuser;
        b_last = hold_valid ? hold_last : s_axis_video_tlast;
      end
      default: begin  // S_DROP_EOL
        if (in_acc) begin
          if (s_axis_video_tuser) begin
            drop_eol_d = 1'b0;
            if (in_frame_open) begin
              flags_d = flags_d | ST_LINES_MISSING;
              cnt_inc[C_STREAM_ERR] = cnt_inc[C_STREAM_ERR] + 4'd1;
              hold_valid_d = 1'b1;
              hold_data_d = s_axis_video_tdata;
              hold_user_d = s_axis_video_tuser;
              hold_last_d = s_axis_video_tlast;
              fill_rest_d = 1'b1;
              in_state_d = S_FILL_GAP;
            end else begin
              // A SOF ends the drop: handled as a frame beat below.
              in_state_d = S_WAIT_SOF;
              b_go = 1'b1;
              b_from_hold = 1'b0;
              b_data = s_axis_video_tdata;
              b_user = 1'b1;
              b_last = s_axis_video_tlast;
            end
          end else begin
            cnt_inc[C_DROPPED] = cnt_inc[C_DROPPED] + 4'd1;
            if (s_axis_video_tlast) begin
              drop_eol_d = 1'b0;
              in_state_d = in_frame_open ? S_GAP : S_WAIT_SOF;
            end
          end
        end
      end
    endcase
    // A beat at a line start (gap) or frame start (no frame open).
    if (b_go && in_state == S_GAP) begin
      if (b_user) begin
        flags_d = flags_d | ST_LINES_MISSING;
        cnt_inc[C_STREAM_ERR] = cnt_inc[C_STREAM_ERR] + 4'd1;
        if (!b_from_hold) begin
          hold_valid_d = 1'b1;
          hold_data_d = b_data;
          hold_user_d = b_user;
          hold_last_d = b_last;
        end
        fill_rest_d = 1'b1;
        in_state_d = S_FILL_GAP;
      end else if (!can_row) begin
        if (!b_from_hold) begin
          hold_valid_d = 1'b1;
          hold_data_d = b_data;
          hold_user_d = b_user;
          hold_last_d = b_last;
          flags_d = flags_d | ST_INPUT_STALLED;
        end
      end else begin
        if (b_from_hold) hold_valid_d = 1'b0;
        do_start_row = 1'b1;
        start_real = 1'b1;
        start_row_n = in_row + 1'b1;
        do_pixel = 1'b1;
      end
    end else if (b_go) begin  // S_WAIT_SOF, S_DROP_FRAME
      if (!b_user) begin
        if (b_from_hold) hold_valid_d = 1'b0;
        cnt_inc[C_DROPPED] = cnt_inc[C_DROPPED] + 4'd1;
        if ((in_state == S_WAIT_SOF || in_state == S_DROP_EOL) && !drop_run) begin
          // Right after a frame's last line (within two line periods) they are extra lines,
          // otherwise a frame without its SOF.
          drop_run_d = 1'b1;
          flags_d = flags_d | ((last_frame_valid &&
                                 ({1'b0, cycle - last_sol_cycle} < {p_meas, 1'b0})) ?
                                   ST_LINES_EXTRA : ST_SOF_MISSING);
          cnt_inc[C_STREAM_ERR] = cnt_inc[C_STREAM_ERR] + 4'd1;
        end
      end else if (!can_row || fr_count >= FC_W'(FD) || !enable) begin
        if (!b_from_hold) begin
          hold_valid_d = 1'b1;
          hold_data_d = b_data;
          hold_user_d = b_user;
          hold_last_d = b_last;
          flags_d = flags_d | ST_INPUT_STALLED;
        end
      end else begin
        if (b_from_hold) hold_valid_d = 1'b0;
        do_start_frame = 1'b1;
      end
    end
    if (do_start_frame) begin
      drop_run_d = 1'b0;
      // The register file as registered at the start of this clock (commit_pending, sh_*, gsh,
      // sh_ok, tdirty): this clock's AXI4-Lite write belongs to a later SOF, so no path runs
      // from the write decode through the active set and the capacity check into the framing.
      if (commit_pending) begin
        ac_in_w_d = sh_in_w;
        ac_in_h_d = sh_in_h;
        ac_out_w_d = sh_out_w;
        ac_out_h_d = sh_out_h;
        ac_rows_d = sh_rows;
        ac_lat_d = sh_lat;
        ac_border_d = sh_border;
        ac_ok_d = sh_ok;
        for (int k = 0; k < NGF; k++) gac_d[k] = gsh[k];
        if (tdirty) tsel_d = !tsel;
        tdirty_d = tw_en_d;  // a table write of this clock goes to the new inactive bank
        commit_pending_d = commit_wr;
      end
      cfg_ok = commit_pending ? sh_ok : ac_ok;
      if (!cfg_ok) begin
        flags_d = flags_d | ST_CONFIG_ERROR;
        cnt_inc[C_DROPPED] = cnt_inc[C_DROPPED] + 4'd1;
        in_state_d = S_DROP_FRAME;
      end else begin
        in_w_d = ac_in_w_d;
        in_h_d = ac_in_h_d;
        in_border_d = ac_border_d;
        in_base_d = t_abs + 1'b1;
        if (p_meas == '0) p_meas_d = (ac_in_w_d > ac_out_w_d) ? 32'(ac_in_w_d) : 32'(ac_out_w_d);
        fr_push = 1'b1;
        sof_we = 1'b1;
        next_id_d = next_id + 1'b1;
        cnt_inc[C_FRAMES_IN] = cnt_inc[C_FRAMES_IN] + 4'd1;
        last_frame_valid_d = 1'b1;
        in_frame_open_d = 1'b1;
        fill_rest_d = 1'b0;
        drop_eol_d = 1'b0;
        do_start_row = 1'b1;
        start_real = 1'b1;
        start_row_n = '0;
        do_pixel = 1'b1;
      end
    end
    if (do_start_row) begin
      sol = 1'b1;
      in_row_d = start_row_n;
      in_col_d = '0;
      // The row starting now is absolute row t_abs + 1 (one row per period inside a frame).
      w_amod_d = t_mod_inc;
      w_rp_d = t_mod_inc[0];
      if (start_real) begin
        if (start_row_n != '0 && last_start_real) p_meas_d = cycle - last_sol_cycle;
        last_sol_cycle_d = cycle;
      end
      last_start_real_d = start_real;
      in_state_d = start_real ? S_ROW : S_FILL_ROW;
    end
    if (do_pixel) begin
      wr = 1'b1;
      wcol = in_col_d;
      wval = unpack(b_data);
      cnt_inc[C_IN_PIXELS] = cnt_inc[C_IN_PIXELS] + 4'd1;
      // col_last is in_col == in_w - 1 from registers. A row start (frame start included) makes
      // this column 0, never the last: in_w >= 2 once a frame has passed the capacity check,
      // 0 before. So the test needs neither in_col_d nor the SOF's in_w_d select.
      if (!do_start_row && col_last) begin
        if (!b_last) begin
          flags_d = flags_d | ST_EOL_MISSING;
          cnt_inc[C_STREAM_ERR] = cnt_inc[C_STREAM_ERR] + 4'd1;
          drop_eol_d = 1'b1;
        end
        do_finish = 1'b1;
      end else if (b_last) begin
        flags_d = flags_d | ST_EOL_EARLY;
        cnt_inc[C_STREAM_ERR] = cnt_inc[C_STREAM_ERR] + 4'd1;
        in_col_d = in_col_d + 1'b1;
        in_state_d = S_PAD;
      end else begin
        in_col_d = in_col_d + 1'b1;
        in_state_d = S_ROW;
      end
    end
    if (do_border) begin
      wr = 1'b1;
      wcol = in_col_d;
      wval = in_border;
      // The column written is the last: compared before the increment, from registers as above
      // (a row start writes column 0), so no adder or select sits in front of the compare.
      if (!do_start_row && col_last) do_finish = 1'b1;
      in_col_d = in_col_d + 1'b1;
    end
    if (do_finish) begin
      if (row_last) begin  // (no line ends in a row-start clock: see above)
        in_frame_open_d = 1'b0;
        fill_rest_d = 1'b0;
        in_state_d = drop_eol_d ? S_DROP_EOL : S_WAIT_SOF;
      end else if (fill_rest_d) begin
        in_state_d = S_FILL_GAP;
      end else begin
        in_state_d = drop_eol_d ? S_DROP_EOL : S_GAP;
      end
    end
    // Blank period (vertical blanking or flush): one per measured line period.
    // p_meas (not p_meas_d): p_meas_d differs from p_meas only in a clock that starts a row,
    // where sol is already set, so the blank test does not wait for the framing logic.
    if (!sol && !frame_was_open && p_meas != '0 && {1'b0, since_period} + 33'd1 >= {1'b0, p_meas} &&
        !rows_pending)
      sol = 1'b1;
    t_next = t_abs + TW'(sol);
    t_next_mod = sol ? t_mod_inc : t_mod;

    // ---- output side ----
    credit = 32'(out_count) + 32'(s2_valid) + 32'(r1_valid) + 32'(r2_valid) + 32'(h1_valid) +
        32'(h2_valid) + 32'(v1_valid) + 32'(v2_valid) < 32'(OUT_FIFO_DEPTH);
    front_beat = out_mem[out_head];
    if (out_acc) begin
      cnt_inc[C_OUT_PIXELS] = cnt_inc[C_OUT_PIXELS] + 4'd1;
      if (front_beat[6]) latency_last_d = cycle - sof_cycle[front_beat[3:0]];  // user
      if (front_beat[4]) cnt_inc[C_FRAMES_OUT] = cnt_inc[C_FRAMES_OUT] + 4'd1;  // eof
      out_head_d = (out_head == OF_W'(OUT_FIFO_DEPTH - 1)) ? '0 : out_head + 1'b1;
      out_count_d = out_count_d - 1'b1;
    end
    if (v2_valid) begin
      out_push = 1'b1;
      out_count_d = out_count_d + 1'b1;
      if (out_count_d > out_hwm_d) out_hwm_d = out_count_d;
    end
    // S1 -> A: issue the four bank reads once the window's row period has come.
    sf = s1_frame;
    // Every difference below is taken from registers (t_abs, not t_next = t_abs + sol): the
    // row start of this clock (sol, the end of the framing logic) only chooses between
    // precomputed candidates, so the period start and the issue are not one adder chain.
    // The values are those of t_next: s1_due - t_next <= 0 iff s1_due - t_abs <= sol, and the
    // row distance t_next - (base + y0 + dy) is d_rel + sol - dy, candidate dist_c[sol - dy + 1].
    e_due = (TW + 1)'($signed(s1_due - t_abs));
    issue_now = s1_valid && (sol ? e_due <= 1 : e_due <= 0) && credit;
    d_rel = (TW + 1)'($signed(t_abs - s1_a0));
    for (int j = 0; j < 4; j++) dist_c[j] = d_rel + (TW + 1)'(j) - 1;
    for (int j = 0; j < 3; j++) begin
      rd_c[j] = dist_c[j] >= 1 && dist_c[j] <= $signed((TW + 1)'(fr_rows[sf])) - 1;
      early_c[j] = dist_c[j] < 1;
    end
    if (issue_now) begin
      for (int d = 0; d < 2; d++) begin
        jsel = 2'(sol) + 2'd1 - 2'(d);
        row_taps[d] = s1_inside[2*d+:2];
        readable[d] = rd_c[jsel];
        early[d] = early_c[jsel];
        if (row_taps[d] != 2'b00) begin
          if (!readable[d]) begin
            late = 1'b1;
            if (early[d]) n_early = n_early + ((row_taps[d] == 2'b11) ? 3'd2 : 3'd1);
            else n_late = n_late + ((row_taps[d] == 2'b11) ? 3'd2 : 3'd1);
          end else if (dist_c[jsel+1][RB:0] > depth) begin
            depth = dist_c[jsel+1][RB:0];  // distance + 1
          end
        end
        // Slot of the tap row: (t_next mod 2H) - distance = (t_abs mod 2H) - (d_rel - dy), with
        // 0 <= d_rel - dy < 2H whenever the row is readable (sol does not enter).
        amod[d] = ((TW + 1)'(t_mod) >= dist_c[1-d]) ? TM_W'((TW + 1)'(t_mod) - dist_c[1-d]) :
            TM_W'((TW + 1)'(t_mod) + (TW + 1)'(MOD2H) - dist_c[1-d]);
      end
      n_inside = 3'(s1_inside[0]) + 3'(s1_inside[1]) + 3'(s1_inside[2]) + 3'(s1_inside[3]);
      for (int k = 0; k < 4; k++) begin
        // Bank k = (row parity, column parity) = (k >> 1, k & 1) serves tap (bdy, bdx).
        bdy = s1_a0[0] ^ 1'(k >> 1);
        bdx = s1_x0[0] ^ 1'(k & 1);
        tap_col = s1_x0 + PW'(bdx);
        tap_col_half = DW'(tap_col >>> 1);
        a_re_d[k] = readable[bdy] && s1_inside[{bdy, bdx}];
        a_slot_d[k] = SLOT_W'(amod[bdy] >> 1);
        a_chalf_d[k] = tap_col_half;
      end
      if (late) begin
        flags_d = flags_d | ST_SCHED;
        cnt_inc[C_SCHED] = cnt_inc[C_SCHED] + 4'd1;
      end else if (n_inside == 3'd0) begin
        flags_d = flags_d | ST_OUTSIDE;
        cnt_inc[C_OUTSIDE] = cnt_inc[C_OUTSIDE] + 4'd1;
      end else begin
        if (n_inside != 3'd4) begin
          flags_d = flags_d | ST_PARTIAL;
          cnt_inc[C_PARTIAL] = cnt_inc[C_PARTIAL] + 4'd1;
        end
        if (depth > line_rows_hwm_d) line_rows_hwm_d = depth;
      end
      cnt_inc[C_READS_EARLY] = cnt_inc[C_READS_EARLY] + 4'(n_early);
      cnt_inc[C_READS_LATE] = cnt_inc[C_READS_LATE] + 4'(n_late);
      s2_valid_d = 1'b1;
      for (int k = 0; k < 4; k++) s2_use_d[k] = readable[k>>1] && s1_inside[k];
      s2_prow_d = s1_a0[0];
      s2_pcol_d = s1_x0[0];
      s2_ax_d = s1_ax;
      s2_ay_d = s1_ay;
      s2_inv_ax_d = ONE_W - s1_ax;
      s2_inv_ay_d = ONE_W - s1_ay;
      s2_border_out_d = late || n_inside == 3'd0;
      s2_border_d = fr_border[sf];
      s2_user_d = s1_u == '0 && s1_v == '0;
      s2_last_d = s1_u == fr_out_w[sf] - 1'b1;
      s2_eof_d = s2_last_d && s1_v == fr_out_h[sf] - 1'b1;
      s2_id_d = fr_id[sf];
      s1_valid_d = 1'b0;
      if (iss_u + 1'b1 == fr_out_w[sf]) begin
        iss_u_d = '0;
        if (iss_v + 1'b1 == fr_out_h[sf]) begin
          iss_v_d = '0;
          fr_head_d = ring(fr_head, FC_W'(1));
          fr_count_d = fr_count - 1'b1;
          fetch_off_d = fetch_off - 1'b1;
        end else begin
          iss_v_d = iss_v + 1'b1;
        end
      end else begin
        iss_u_d = iss_u + 1'b1;
      end
    end
    // S0 -> S1: decode.
    if (!s1_valid_d && s0_valid) begin
      xr = s0_word[CB-1:0];
      yr = s0_word[2*CB-1:CB];
      fx0 = floor_of(xr);
      fy0 = floor_of(yr);
      s1_valid_d = 1'b1;
      s1_frame_d = s0_frame;
      s1_u_d = s0_u;
      s1_v_d = s0_v;
      s1_due_d = fr_due0[s0_frame] + TW'(s0_v);
      s1_a0_d = fr_base[s0_frame] + TW'(fy0);
      s1_x0_d = fx0;
      s1_y0_d = fy0;
      s1_ax_d = weight_of(xr[COORD_FRAC-1:0]);
      s1_ay_d = weight_of(yr[COORD_FRAC-1:0]);
      rw0 = fy0 >= 0 && fy0 < $signed({2'b00, fr_in_h[s0_frame]});
      rw1 = fy0 + 1 >= 0 && fy0 + 1 < $signed({2'b00, fr_in_h[s0_frame]});
      cl0 = fx0 >= 0 && fx0 < $signed({2'b00, fr_in_w[s0_frame]});
      cl1 = fx0 + 1 >= 0 && fx0 + 1 < $signed({2'b00, fr_in_w[s0_frame]});
      s1_inside_d = {rw1 & cl1, rw1 & cl0, rw0 & cl1, rw0 & cl0};
      s0_valid_d = 1'b0;
    end
    // LUT FIFO -> S0, once the frame the word belongs to has started.
    if (!s0_valid_d && lut_count != '0 && fetch_off_d < fr_count_d) begin
      s0_valid_d = 1'b1;
      s0_word_d = lut_mem[lut_head];
      s0_u_d = fetch_u;
      s0_v_d = fetch_v;
      s0_frame_d = ring(fr_head_d, fetch_off_d);
      lut_head_d = (lut_head == LF_W'(LUT_FIFO_DEPTH - 1)) ? '0 : lut_head + 1'b1;
      lut_count_d = lut_count_d - 1'b1;
      if (fetch_u + 1'b1 == fr_out_w[s0_frame_d]) begin
        fetch_u_d = '0;
        if (fetch_v + 1'b1 == fr_out_h[s0_frame_d]) begin
          fetch_v_d = '0;
          fetch_off_d = fetch_off_d + 1'b1;
        end else begin
          fetch_v_d = fetch_v + 1'b1;
        end
      end else begin
        fetch_u_d = fetch_u + 1'b1;
      end
    end
    // s_axis_lut (MODE 0) or the generator -> LUT FIFO.
    if (lut_acc || gen_push) begin
      lut_push = 1'b1;
      lut_count_d = lut_count_d + 1'b1;
      if (lut_count_d > lut_hwm_d) lut_hwm_d = lut_count_d;
    end

    // ---- end of the clock ----
    t_abs_d = t_next;
    t_mod_d = t_next_mod;
    since_period_d = sol ? 32'd0 : ((since_period == 32'hFFFF_FFFF) ? since_period :
                                                                      since_period + 1);
    if (fr_push) begin
      fr_count_d = fr_count_d + 1'b1;
      if (fr_count_d > frame_hwm_d) frame_hwm_d = fr_count_d;
    end
    cnt_inc[C_CYCLES] = cnt_inc[C_CYCLES] + 4'd1;
    for (int i = 0; i < NCNT; i++)
      cnt_d[i] = (i == C_IN_STALL) ? cnt_now[i] : sat_add(cnt_now[i], cnt_inc[i]);
  end

  // Start word of bank slot s, s x HALF_COLS, as a table of constants built at elaboration and
  // indexed by the registered slot. Why not the product: HALF_COLS is not a power of two in
  // 1920-wide builds (960), and slot x HALF_COLS on the five bank ports became five DSP48E2
  // without a pipeline register between the stage-A / wq_* registers and the RAM address pins.
  // The table is a ROM of HALF_ROWS entries (SLOT_W <= 6 address bits: one LUT6 level per
  // address bit; 7 with MUXF7 for more than 128 rows), so this path is a LUT and the column add
  // and needs no register: no clock is added, the latency and the cycle model are unchanged. Not
  // in the issue stage either, which is already the long path. A column field of 2^k words
  // (concatenated slot and column) would need no add but costs block RAM (960 -> 1024 words).
  function automatic logic [BANK_AW-1:0] slot_base(input logic [SLOT_W-1:0] s);
    slot_base = '0;
    for (int i = 0; i < HALF_ROWS; i++)
      if (s == SLOT_W'(i)) slot_base = BANK_AW'(i * HALF_COLS);
  endfunction

  // Line-buffer write port: the open line's bank pair, one pixel per clock, registered (the
  // write lands one clock after the framing decides it, as the reads land one clock after their
  // issue: the pair keeps the read/write order the cycle model checks).
  always_ff @(posedge ap_clk) begin
    wq_valid <= ap_rst_n && wr;
    wq_rp <= w_rp_d;
    wq_slot <= SLOT_W'(w_amod_d >> 1);
    wq_col <= wcol;
    wq_data <= wval;
  end
  always_comb begin
    for (int k = 0; k < 4; k++)
      bank_we[k] = wq_valid && (1'(k >> 1) == wq_rp) && (1'(k & 1) == wq_col[0]);
    bank_waddr = slot_base(wq_slot) + BANK_AW'(wq_col[DW-1:1]);
    bank_wdata = wq_data;
    // Stage A: the issue's slot and column pair, registered, address the banks.
    for (int k = 0; k < 4; k++) begin
      bank_re[k] = a_re[k];
      bank_raddr[k] = slot_base(a_slot[k]) + BANK_AW'(a_chalf[k]);
    end
  end

  for (genvar k = 0; k < 4; k++) begin : g_bank
    ldc_bank_ram #(
        .WIDTH(WORD),
        .DEPTH(BANK_DEPTH)
    ) u_bank (
        .clk  (ap_clk),
        .we   (bank_we[k] && ap_rst_n),
        .waddr(bank_waddr),
        .wdata(bank_wdata),
        .re   (bank_re[k] && ap_rst_n),
        .raddr(bank_raddr[k]),
        .rdata(bank_q[k])
    );
  end

  // Small storage: frame descriptors, start-of-frame clocks, LUT FIFO and output FIFO entries.
  always_ff @(posedge ap_clk) begin
    if (ap_rst_n) begin
      if (fr_push) begin
        fr_in_w[fr_tail] <= in_w_d;
        fr_in_h[fr_tail] <= in_h_d;
        fr_out_w[fr_tail] <= ac_out_w_d;
        fr_out_h[fr_tail] <= ac_out_h_d;
        fr_rows[fr_tail] <= ac_rows_d;
        fr_due0[fr_tail] <= in_base_d + TW'(ac_lat_d);
        fr_border[fr_tail] <= in_border_d;
        fr_base[fr_tail] <= in_base_d;
        fr_id[fr_tail] <= next_id;
        for (int k = 0; k < NGF; k++) fr_gen[fr_tail][32*k+:32] <= gac_d[k];
        fr_tbank[fr_tail] <= tsel_d;
      end
      if (sof_we) sof_cycle[next_id] <= cycle;
      if (lut_push) lut_mem[lut_tail] <= (MODE != 0) ? gen_word : s_axis_lut_tdata;
      if (out_push) out_mem[out_tail] <= v2_beat;
    end
  end

  always_ff @(posedge ap_clk) begin
    cycle <= ap_rst_n ? cycle + 1 : '0;
    if (!ap_rst_n) begin
      sh_in_w <= '0;
      sh_in_h <= '0;
      sh_out_w <= '0;
      sh_out_h <= '0;
      sh_rows <= '0;
      sh_lat <= '0;
      sh_border <= '0;
      for (int k = 0; k < NGF; k++) begin
        gsh[k] <= '0;
        gac[k] <= '0;
      end
      ac_in_w <= '0;
      ac_in_h <= '0;
      ac_out_w <= '0;
      ac_out_h <= '0;
      ac_rows <= '0;
      ac_lat <= '0;
      ac_border <= '0;
      enable <= 1'b0;
      commit_pending <= 1'b0;
      sh_ok <= 1'b0;
      ac_ok <= 1'b0;
      flags <= '0;
      aw_full <= 1'b0;
      w_full <= 1'b0;
      b_valid <= 1'b0;
      r_valid <= 1'b0;
      aw_addr <= '0;
      w_data <= '0;
      w_strb <= '0;
      r_data <= '0;
      b_resp <= '0;
      r_resp <= '0;
      for (int i = 0; i < NCNT; i++) cnt[i] <= '0;
      latency_last <= '0;
      line_rows_hwm <= '0;
      lut_hwm <= '0;
      out_hwm <= '0;
      frame_hwm <= '0;
      t_abs <= '0;
      t_mod <= '0;
      since_period <= '0;
      p_meas <= '0;
      last_sol_cycle <= '0;
      last_start_real <= 1'b0;
      in_state <= S_WAIT_SOF;
      in_frame_open <= 1'b0;
      in_w <= '0;
      in_h <= '0;
      in_border <= '0;
      in_base <= '0;
      in_row <= '0;
      in_col <= '0;
      w_rp <= 1'b0;
      w_amod <= '0;
      fill_rest <= 1'b0;
      drop_eol <= 1'b0;
      hold_valid <= 1'b0;
      hold_data <= '0;
      hold_user <= 1'b0;
      hold_last <= 1'b0;
      drop_run <= 1'b0;
      last_frame_valid <= 1'b0;
      next_id <= '0;
      fr_head <= '0;
      fr_count <= '0;
      fetch_off <= '0;
      fetch_u <= '0;
      fetch_v <= '0;
      iss_u <= '0;
      iss_v <= '0;
      lut_head <= '0;
      lut_count <= '0;
      out_head <= '0;
      out_count <= '0;
      s0_valid <= 1'b0;
      s1_valid <= 1'b0;
      s2_valid <= 1'b0;
      for (int k = 0; k < 4; k++) a_re[k] <= 1'b0;
    end else begin
      sh_in_w <= sh_in_w_d;
      sh_in_h <= sh_in_h_d;
      sh_out_w <= sh_out_w_d;
      sh_out_h <= sh_out_h_d;
      sh_rows <= sh_rows_d;
      sh_lat <= sh_lat_d;
      sh_border <= sh_border_d;
      for (int k = 0; k < NGF; k++) begin
        gsh[k] <= gsh_d[k];
        gac[k] <= gac_d[k];
      end
      ac_in_w <= ac_in_w_d;
      ac_in_h <= ac_in_h_d;
      ac_out_w <= ac_out_w_d;
      ac_out_h <= ac_out_h_d;
      ac_rows <= ac_rows_d;
      ac_lat <= ac_lat_d;
      ac_border <= ac_border_d;
      enable <= enable_d;
      commit_pending <= commit_pending_d;
      sh_ok <= sh_ok_d;
      ac_ok <= ac_ok_d;
      flags <= flags_d[11:0] | gen_flags;
      aw_full <= aw_full_d;
      w_full <= w_full_d;
      b_valid <= b_valid_d;
      r_valid <= r_valid_d;
      aw_addr <= aw_addr_d;
      w_data <= w_data_d;
      w_strb <= w_strb_d;
      r_data <= r_data_d;
      b_resp <= b_resp_d;
      r_resp <= r_resp_d;
      for (int i = 0; i < NCNT; i++) cnt[i] <= cnt_d[i];
      latency_last <= latency_last_d;
      line_rows_hwm <= line_rows_hwm_d;
      lut_hwm <= lut_hwm_d;
      out_hwm <= out_hwm_d;
      frame_hwm <= frame_hwm_d;
      t_abs <= t_abs_d;
      t_mod <= t_mod_d;
      since_period <= since_period_d;
      p_meas <= p_meas_d;
      last_sol_cycle <= last_sol_cycle_d;
      last_start_real <= last_start_real_d;
      in_state <= in_state_d;
      in_frame_open <= in_frame_open_d;
      in_w <= in_w_d;
      in_h <= in_h_d;
      in_border <= in_border_d;
      in_base <= in_base_d;
      in_row <= in_row_d;
      in_col <= in_col_d;
      w_rp <= w_rp_d;
      w_amod <= w_amod_d;
      fill_rest <= fill_rest_d;
      drop_eol <= drop_eol_d;
      hold_valid <= hold_valid_d;
      hold_data <= hold_data_d;
      hold_user <= hold_user_d;
      hold_last <= hold_last_d;
      drop_run <= drop_run_d;
      last_frame_valid <= last_frame_valid_d;
      next_id <= next_id_d;
      fr_head <= fr_head_d;
      fr_count <= fr_count_d;
      fetch_off <= fetch_off_d;
      fetch_u <= fetch_u_d;
      fetch_v <= fetch_v_d;
      iss_u <= iss_u_d;
      iss_v <= iss_v_d;
      lut_head <= lut_head_d;
      lut_count <= lut_count_d;
      out_head <= out_head_d;
      out_count <= out_count_d;
      s0_valid <= s0_valid_d;
      s0_word <= s0_word_d;
      s0_u <= s0_u_d;
      s0_v <= s0_v_d;
      s0_frame <= s0_frame_d;
      s1_valid <= s1_valid_d;
      s1_frame <= s1_frame_d;
      s1_u <= s1_u_d;
      s1_v <= s1_v_d;
      s1_due <= s1_due_d;
      s1_a0 <= s1_a0_d;
      s1_x0 <= s1_x0_d;
      s1_y0 <= s1_y0_d;
      s1_ax <= s1_ax_d;
      s1_ay <= s1_ay_d;
      s1_inside <= s1_inside_d;
      s2_valid <= s2_valid_d;
      s2_use <= s2_use_d;
      s2_prow <= s2_prow_d;
      s2_pcol <= s2_pcol_d;
      s2_ax <= s2_ax_d;
      s2_ay <= s2_ay_d;
      s2_border_out <= s2_border_out_d;
      s2_border <= s2_border_d;
      s2_user <= s2_user_d;
      s2_last <= s2_last_d;
      s2_eof <= s2_eof_d;
      s2_id <= s2_id_d;
      s2_inv_ax <= s2_inv_ax_d;
      s2_inv_ay <= s2_inv_ay_d;
      for (int k = 0; k < 4; k++) begin
        a_re[k] <= a_re_d[k];
        a_slot[k] <= a_slot_d[k];
        a_chalf[k] <= a_chalf_d[k];
      end
    end
  end

  // ---- coordinate generator (MODE != 0) ----
  // The cycle model's CoordGen control (rtl_model/rtl_coord_gen.h): a frame starts in the
  // generator once its descriptor exists (after this clock's head pop, before this clock's push)
  // and the previous frame has entered the pipeline; one pixel enters per clock unless the
  // pipeline stalls (its last word finds the LUT FIFO full: every stage holds).
  logic gen_active, gen_active_d, gen_start, gen_act, gen_ce, gen_out_valid, gen_push, gen_pop;
  logic [DW-1:0] gen_u, gen_v, gen_u_d, gen_v_d, gen_ue, gen_ve;
  logic [FD_W-1:0] gen_slot, gen_slot_d, gen_se;
  logic [FC_W-1:0] gen_off, gen_off_d, gen_off_e, gen_count_e;
  logic [LUT_BITS-1:0] gen_word;
  logic gen_go;  // the offered pixel enters the generator (the mesh waits for its nodes)
  logic [11:0] gen_flags;  // status bits raised by the generator this clock
  logic [31:0] mesh_rd[4];  // MESH_UNDERRUN, MESH_NODE_WAIT, MESH_NODES, MESH_ROWS_HWM
  // Stall and push depend on registers only (the big next-state block reads gen_push).
  assign gen_ce = !(gen_out_valid && lut_count == LC_W'(LUT_FIFO_DEPTH));
  assign gen_push = gen_out_valid && gen_ce;
  always_comb begin
    gen_count_e = fr_count_d - FC_W'(fr_push);
    gen_pop = gen_count_e != fr_count;
    gen_off_e = gen_off - FC_W'(gen_pop);
    gen_start = (MODE != 0) && !gen_active && gen_off_e < gen_count_e;
    gen_se = gen_start ? ring(fr_head_d, gen_off_e) : gen_slot;
    gen_ue = gen_start ? '0 : gen_u;
    gen_ve = gen_start ? '0 : gen_v;
    gen_act = gen_active || gen_start;
  end
  always_comb begin
    gen_off_d = gen_off_e + FC_W'(gen_start);
    gen_active_d = gen_act;
    gen_slot_d = gen_se;
    gen_u_d = gen_ue;
    gen_v_d = gen_ve;
    if (gen_act && gen_ce && gen_go) begin
      if (gen_ue + 1'b1 == fr_out_w[gen_se]) begin
        gen_u_d = '0;
        if (gen_ve + 1'b1 == fr_out_h[gen_se]) begin
          gen_v_d = '0;
          gen_active_d = 1'b0;
        end else begin
          gen_v_d = gen_ve + 1'b1;
        end
      end else begin
        gen_u_d = gen_ue + 1'b1;
      end
    end
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      gen_active <= 1'b0;
      gen_off <= '0;
      gen_u <= '0;
      gen_v <= '0;
      gen_slot <= '0;
    end else begin
      gen_active <= gen_active_d;
      gen_off <= gen_off_d;
      gen_u <= gen_u_d;
      gen_v <= gen_v_d;
      gen_slot <= gen_slot_d;
    end
  end
  // Radial table state and its registered write (MODE 2; constant otherwise). The write reaches
  // the bank that was inactive at its AXI4-Lite handshake one clock later (a switch in that
  // clock makes that bank the active one: the write and the COMMIT's SOF of one clock agree).
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      tsel <= 1'b0;
      tdirty <= 1'b0;
      tw_en <= 1'b0;
    end else begin
      tsel <= (MODE == 2) && tsel_d;
      tdirty <= (MODE == 2) && tdirty_d;
      tw_en <= (MODE == 2) && tw_en_d;
    end
    tw_index <= tw_index_d;
    tw_bank <= !tsel_d;  // the bank inactive after this clock's SOF
    tw_data <= w_data_d[23:0];
    tw_strb <= w_strb_d[2:0];
  end
  // The frame descriptors' generator registers and input sizes, flattened per slot for the
  // generator (read when MODE != 0).
  /* verilator lint_off UNUSEDSIGNAL */
  logic [FD*NGF*32-1:0] regs_all;
  logic [FD*DW-1:0] in_w_all, in_h_all;
  /* verilator lint_on UNUSEDSIGNAL */
  for (genvar f = 0; f < FD; f++) begin : g_slot
    assign regs_all[f*NGF*32+:NGF*32] = fr_gen[f];
    assign in_w_all[f*DW+:DW] = fr_in_w[f];
    assign in_h_all[f*DW+:DW] = fr_in_h[f];
  end
  generate
    if (MODE == 1) begin : g_poly
      ldc_poly_gen #(
          .FD        (FD),
          .FD_W      (FD_W),
          .COORD_FRAC(COORD_FRAC)
      ) u_gen (
          .clk      (ap_clk),
          .rst_n    (ap_rst_n),
          .ce       (gen_ce),
          .in_valid (gen_act),
          .in_u     (gen_ue),
          .in_v     (gen_ve),
          .in_slot  (gen_se),
          .regs     (regs_all),
          .in_w_all (in_w_all),
          .in_h_all (in_h_all),
          .out_valid(gen_out_valid),
          .out_word (gen_word)
      );
    end else if (MODE == 2) begin : g_radial
      ldc_radial_gen #(
          .FD        (FD),
          .FD_W      (FD_W),
          .COORD_FRAC(COORD_FRAC)
      ) u_gen (
          .clk      (ap_clk),
          .rst_n    (ap_rst_n),
          .ce       (gen_ce),
          .in_valid (gen_act),
          .in_u     (gen_ue),
          .in_v     (gen_ve),
          .in_slot  (gen_se),
          .regs     (regs_all),
          .in_w_all (in_w_all),
          .in_h_all (in_h_all),
          .bank_all (fr_tbank),
          .wr_en    (tw_en),
          .wr_bank  (tw_bank),
          .wr_index (tw_index),
          .wr_data  (tw_data),
          .wr_strb  (tw_strb),
          .out_valid(gen_out_valid),
          .out_word (gen_word)
      );
    end else if (MODE == 3) begin : g_mesh
      // Mesh nodes on s_axis_mesh into the generator's node-row buffer; its counters and
      // status bits (the cycle model's generator_step: a node wait is an underrun when the
      // issue stage is starved and a row is due after this clock).
      logic [FD*DW-1:0] out_w_all, out_h_all;
      for (genvar f = 0; f < FD; f++) begin : g_slot
        assign out_w_all[f*DW+:DW] = fr_out_w[f];
        assign out_h_all[f*DW+:DW] = fr_out_h[f];
      end
      logic node_wait, start_bad, underrun;
      logic [1:0] rows_buf;
      logic [31:0] m_cnt[3];
      logic [1:0] m_hwm, m_hwm_e;
      ldc_mesh_gen #(
          .FD        (FD),
          .FD_W      (FD_W),
          .COORD_FRAC(COORD_FRAC),
          .NF        (NGF)
      ) u_gen (
          .clk        (ap_clk),
          .rst_n      (ap_rst_n),
          .ce         (gen_ce),
          .start      (gen_start),
          .in_valid   (gen_act),
          .in_u       (gen_ue),
          .in_v       (gen_ve),
          .in_slot    (gen_se),
          .regs       (regs_all),
          .out_w_all  (out_w_all),
          .out_h_all  (out_h_all),
          .in_w_all   (in_w_all),
          .in_h_all   (in_h_all),
          .active_next(gen_active_d),
          .v_next     (gen_v_d),
          .node_valid (s_axis_mesh_tvalid),
          .node_ready (s_axis_mesh_tready),
          .node_data  (s_axis_mesh_tdata),
          .go         (gen_go),
          .node_wait  (node_wait),
          .start_bad  (start_bad),
          .rows_buf   (rows_buf),
          .out_valid  (gen_out_valid),
          .out_word   (gen_word)
      );
      assign underrun = node_wait && lut_count_d == '0 && !s0_valid_d && !s1_valid_d &&
          gen_count_e != '0 && $signed(fr_due0[fr_head_d] + TW'(iss_v_d) - t_next) <= 0;
      assign gen_flags = (start_bad ? ST_CONFIG_ERROR[11:0] : 12'd0) |
          (underrun ? 12'h800 : 12'd0);  // rtl::kStatusMeshUnderrun
      assign m_hwm_e = cnt_clear ? 2'd0 : m_hwm;
      always_ff @(posedge ap_clk) begin
        if (!ap_rst_n) begin
          for (int k = 0; k < 3; k++) m_cnt[k] <= '0;
          m_hwm <= '0;
        end else begin
          m_cnt[0] <= sat_add(cnt_clear ? '0 : m_cnt[0], 4'(underrun));
          m_cnt[1] <= sat_add(cnt_clear ? '0 : m_cnt[1], 4'(node_wait));
          m_cnt[2] <= sat_add(cnt_clear ? '0 : m_cnt[2],
                              4'(s_axis_mesh_tvalid && s_axis_mesh_tready));
          m_hwm <= (rows_buf > m_hwm_e) ? rows_buf : m_hwm_e;
        end
      end
      for (genvar k = 0; k < 3; k++) begin : g_rd
        assign mesh_rd[k] = m_cnt[k];
      end
      assign mesh_rd[3] = {30'd0, m_hwm};
    end else begin : g_lut
      assign gen_out_valid = 1'b0;
      assign gen_word = '0;
    end
    if (MODE != 3) begin : g_no_mesh
      assign gen_go = 1'b1;
      assign gen_flags = '0;
      assign s_axis_mesh_tready = 1'b0;
      for (genvar k = 0; k < 4; k++) begin : g_rd
        assign mesh_rd[k] = '0;
      end
    end
  endgenerate

  // ---- after the issue: R1, R2 (bank reads), H1, H2 (horizontal pass), V1, V2 (vertical) --
  // One register per DSP48E2 stage: products (MREG), then sums (PREG); no stage holds more
  // than one multiply or one add. Valid bits are reset; data registers are not.
  assign {r2_use, r2_prow, r2_pcol, r2_ax, r2_inv_ax, r2_ay, r2_inv_ay, r2_border_out, r2_border,
          r2_meta} = r2_side;
  always_comb begin
    // Tap k = (dy, dx) = (k >> 1, k & 1) sits in bank (row parity, column parity).
    for (int k = 0; k < 4; k++)
      r2_tap[k] = r2_use[k] ? bank_q[{r2_prow ^ 1'(k >> 1), r2_pcol ^ 1'(k & 1)}] : r2_border;
    v2_px = '0;
    for (int c = 0; c < CHANNELS; c++) begin
      v2_sum = v1_p[c][0] + v1_p[c][1] + VW'(1 << (2 * WEIGHT_BITS - 1));
      v2_px[c*PIXEL_BITS+:PIXEL_BITS] = PIXEL_BITS'(v2_sum >> (2 * WEIGHT_BITS));
    end
  end

  always_ff @(posedge ap_clk) begin
    r1_valid <= ap_rst_n && s2_valid;
    r2_valid <= ap_rst_n && r1_valid;
    h1_valid <= ap_rst_n && r2_valid;
    h2_valid <= ap_rst_n && h1_valid;
    v1_valid <= ap_rst_n && h2_valid;
    v2_valid <= ap_rst_n && v1_valid;
    // A -> R1 -> R2: the banks' latch and output register; the rest of the beat rides along.
    r1_side <= {s2_use, s2_prow, s2_pcol, s2_ax, s2_inv_ax, s2_ay, s2_inv_ay, s2_border_out,
                s2_border, s2_user, s2_last, s2_eof, s2_id};
    r2_side <= r1_side;
    // R2 -> H1: the four products of the horizontal pass.
    for (int c = 0; c < CHANNELS; c++) begin
      for (int k = 0; k < 4; k += 2) begin
        h1_p[c][k] <= HW'(r2_tap[k][c*PIXEL_BITS+:PIXEL_BITS]) * HW'(r2_inv_ax);
        h1_p[c][k+1] <= HW'(r2_tap[k+1][c*PIXEL_BITS+:PIXEL_BITS]) * HW'(r2_ax);
      end
    end
    h1_ay <= r2_ay;
    h1_inv_ay <= r2_inv_ay;
    h1_border_out <= r2_border_out;
    h1_border <= r2_border;
    h1_meta <= r2_meta;
    // H1 -> H2: the two row sums, exact (UQ{P}.{B}).
    for (int c = 0; c < CHANNELS; c++) begin
      h2_top[c] <= h1_p[c][0] + h1_p[c][1];
      h2_bot[c] <= h1_p[c][2] + h1_p[c][3];
    end
    h2_ay <= h1_ay;
    h2_inv_ay <= h1_inv_ay;
    h2_border_out <= h1_border_out;
    h2_border <= h1_border;
    h2_meta <= h1_meta;
    // H2 -> V1: the products of the vertical pass.
    for (int c = 0; c < CHANNELS; c++) begin
      v1_p[c][0] <= VW'(h2_top[c]) * VW'(h2_inv_ay);
      v1_p[c][1] <= VW'(h2_bot[c]) * VW'(h2_ay);
    end
    v1_border_out <= h2_border_out;
    v1_border <= h2_border;
    v1_meta <= h2_meta;
    // V1 -> V2: the sum and the one rounding (half up), or the border.
    v2_beat <= {pack(v1_border_out ? v1_border : v2_px), v1_meta};
  end

  // ---- registered outputs ----
  assign s_axis_video_tready = enable && !hold_valid;
  assign s_axis_lut_tready = (MODE == 0) && (lut_count != LC_W'(LUT_FIFO_DEPTH));
  assign m_axis_video_tvalid = (out_count != '0);
  assign m_axis_video_tdata = out_mem[out_head][OB-1-:TDATA_BITS];
  assign m_axis_video_tuser = out_mem[out_head][OB-TDATA_BITS-1];
  assign m_axis_video_tlast = out_mem[out_head][OB-TDATA_BITS-2];
  assign s_axi_ctrl_awready = !aw_full;
  assign s_axi_ctrl_wready = !w_full;
  assign s_axi_ctrl_bvalid = b_valid;
  assign s_axi_ctrl_bresp = b_resp;
  assign s_axi_ctrl_arready = !r_valid;
  assign s_axi_ctrl_rvalid = r_valid;
  assign s_axi_ctrl_rdata = r_data;
  assign s_axi_ctrl_rresp = r_resp;
endmodule
