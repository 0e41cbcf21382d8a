// SPDX-License-Identifier: Apache-2.0
// ldc_ice40_pnr_top: ldc_core_top (MODE 0) behind four pins, for the nextpnr-ice40 timing run of
// scripts/synth only. Every core input (AXI4-Stream video in, s_axis_lut, m_axis_video TREADY and
// the AXI4-Lite channels, address bits 7:0 as in ldc_ice40_top) is a bit of one serial-in shift
// register loaded from pin `sin`; every core output is XOR-folded into one register driving pin
// `sout`, and ap_rst_n is registered once. So nothing of the core is constant or unobserved (Yosys
// keeps it: scripts/synth compares the cell counts), and the run needs 4 I/Os instead of 160. It
// measures the core's internal register-to-register paths only: I/O timing is not part of it, and
// the wrapper is not a usable interface. s_axis_mesh is tied off (unused by the LUT core).
module ldc_ice40_pnr_top #(
    parameter int MAX_WIDTH = 320,
    parameter int MAX_ROWS = 8,
    parameter int PIXEL_BITS = 8,
    parameter int CHANNELS = 1,
    parameter int COORD_FRAC = ldc_config_pkg::OPENCV_COORD_FRAC,
    parameter int WEIGHT_BITS = ldc_config_pkg::OPENCV_WEIGHT_BITS,
    // Derived (do not override).
    parameter int PAD_BITS = (PIXEL_BITS + 7) / 8 * 8,
    parameter int TDATA_BITS = CHANNELS * PAD_BITS,
    parameter int LUT_BITS = 2 * (ldc_config_pkg::LUT_COORD_INT_BITS + COORD_FRAC),
    // Core input bits fed from the shift register, core output bits folded into sout.
    parameter int IN_BITS = TDATA_BITS + 3 + LUT_BITS + 1 + 1 + 57,
    parameter int OUT_BITS = TDATA_BITS + 46
) (
    input  logic ap_clk,
    input  logic ap_rst_n,
    input  logic sin,
    output logic sout
);
  logic rst_n_q;
  logic [IN_BITS-1:0] sh;
  logic [OUT_BITS-1:0] o;

  always_ff @(posedge ap_clk) begin
    rst_n_q <= ap_rst_n;
    sh <= {sh[IN_BITS-2:0], sin};
    sout <= ^o;
  end

  // Input slices of the shift register, from bit 0 up.
  localparam int V = 0;  // video: tdata, tvalid, tuser, tlast
  localparam int L = V + TDATA_BITS + 3;  // lut: tdata, tvalid
  localparam int R = L + LUT_BITS + 1;  // m_axis_video_tready
  localparam int A = R + 1;  // AXI4-Lite (57 bits)

  /* verilator lint_off PINCONNECTEMPTY */
  ldc_core_top #(
      .MAX_WIDTH(MAX_WIDTH),
      .MAX_ROWS(MAX_ROWS),
      .PIXEL_BITS(PIXEL_BITS),
      .CHANNELS(CHANNELS),
      .COORD_FRAC(COORD_FRAC),
      .WEIGHT_BITS(WEIGHT_BITS),
      .MODE(0)
  ) u_core (
      .ap_clk,
      .ap_rst_n(rst_n_q),
      .s_axis_video_tdata(sh[V+:TDATA_BITS]),
      .s_axis_video_tvalid(sh[V+TDATA_BITS]),
      .s_axis_video_tuser(sh[V+TDATA_BITS+1]),
      .s_axis_video_tlast(sh[V+TDATA_BITS+2]),
      .s_axis_video_tready(o[0]),
      .s_axis_lut_tdata(sh[L+:LUT_BITS]),
      .s_axis_lut_tvalid(sh[L+LUT_BITS]),
      .s_axis_lut_tready(o[1]),
      .s_axis_mesh_tvalid(1'b0),
      .s_axis_mesh_tready(),
      .s_axis_mesh_tdata(36'd0),
      .m_axis_video_tready(sh[R]),
      .m_axis_video_tvalid(o[2]),
      .m_axis_video_tuser(o[3]),
      .m_axis_video_tlast(o[4]),
      .m_axis_video_tdata(o[5+:TDATA_BITS]),
      .s_axi_ctrl_awvalid(sh[A]),
      .s_axi_ctrl_awaddr({8'd0, sh[A+1+:8]}),
      .s_axi_ctrl_wvalid(sh[A+9]),
      .s_axi_ctrl_wdata(sh[A+10+:32]),
      .s_axi_ctrl_wstrb(sh[A+42+:4]),
      .s_axi_ctrl_bready(sh[A+46]),
      .s_axi_ctrl_arvalid(sh[A+47]),
      .s_axi_ctrl_araddr({8'd0, sh[A+48+:8]}),
      .s_axi_ctrl_rready(sh[A+56]),
      .s_axi_ctrl_awready(o[5+TDATA_BITS]),
      .s_axi_ctrl_wready(o[6+TDATA_BITS]),
      .s_axi_ctrl_bvalid(o[7+TDATA_BITS]),
      .s_axi_ctrl_bresp(o[8+TDATA_BITS+:2]),
      .s_axi_ctrl_arready(o[10+TDATA_BITS]),
      .s_axi_ctrl_rvalid(o[11+TDATA_BITS]),
      .s_axi_ctrl_rdata(o[12+TDATA_BITS+:32]),
      .s_axi_ctrl_rresp(o[44+TDATA_BITS+:2])
  );
  /* verilator lint_on PINCONNECTEMPTY */
endmodule
