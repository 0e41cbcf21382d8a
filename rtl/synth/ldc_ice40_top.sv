// SPDX-License-Identifier: Apache-2.0
// ldc_ice40_top: ldc_core_top (MODE 0) with the port bits an iCE40 package cannot spare tied off,
// for the nextpnr-ice40 run of scripts/synth only. The core's 214 port bits exceed the 206 user
// I/Os of an iCE40HX8K-CT256, so this wrapper ties s_axis_mesh (unused by the LUT core: its TDATA
// is ignored and its TREADY is constant 0) and the AXI4-Lite address bits above bit 7 (every
// register of the LUT core's map is below 0x100) to 0. The core inside is unchanged: the same
// module and parameters the co-simulation Verilates; only which port bits reach pins differs.
module ldc_ice40_top #(
    parameter int MAX_WIDTH = 320,
    parameter int MAX_ROWS = 8,
    parameter int PIXEL_BITS = 8,
    parameter int CHANNELS = 1,
    parameter int COORD_FRAC = ldc_config_pkg::OPENCV_COORD_FRAC,
    parameter int WEIGHT_BITS = ldc_config_pkg::OPENCV_WEIGHT_BITS,
    // Derived (do not override).
    parameter int PAD_BITS = (PIXEL_BITS + 7) / 8 * 8,
    parameter int TDATA_BITS = CHANNELS * PAD_BITS,
    parameter int LUT_BITS = 2 * (ldc_config_pkg::LUT_COORD_INT_BITS + COORD_FRAC)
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

    output logic                  m_axis_video_tvalid,
    input  logic                  m_axis_video_tready,
    output logic [TDATA_BITS-1:0] m_axis_video_tdata,
    output logic                  m_axis_video_tuser,
    output logic                  m_axis_video_tlast,

    input  logic        s_axi_ctrl_awvalid,
    output logic        s_axi_ctrl_awready,
    input  logic [ 7:0] s_axi_ctrl_awaddr,
    input  logic        s_axi_ctrl_wvalid,
    output logic        s_axi_ctrl_wready,
    input  logic [31:0] s_axi_ctrl_wdata,
    input  logic [ 3:0] s_axi_ctrl_wstrb,
    output logic        s_axi_ctrl_bvalid,
    input  logic        s_axi_ctrl_bready,
    output logic [ 1:0] s_axi_ctrl_bresp,
    input  logic        s_axi_ctrl_arvalid,
    output logic        s_axi_ctrl_arready,
    input  logic [ 7:0] s_axi_ctrl_araddr,
    output logic        s_axi_ctrl_rvalid,
    input  logic        s_axi_ctrl_rready,
    output logic [31:0] s_axi_ctrl_rdata,
    output logic [ 1:0] s_axi_ctrl_rresp
);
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
      .ap_rst_n,
      .s_axis_video_tvalid,
      .s_axis_video_tready,
      .s_axis_video_tdata,
      .s_axis_video_tuser,
      .s_axis_video_tlast,
      .s_axis_lut_tvalid,
      .s_axis_lut_tready,
      .s_axis_lut_tdata,
      .s_axis_mesh_tvalid(1'b0),
      .s_axis_mesh_tready(),
      .s_axis_mesh_tdata(36'd0),
      .m_axis_video_tvalid,
      .m_axis_video_tready,
      .m_axis_video_tdata,
      .m_axis_video_tuser,
      .m_axis_video_tlast,
      .s_axi_ctrl_awvalid,
      .s_axi_ctrl_awready,
      .s_axi_ctrl_awaddr({8'd0, s_axi_ctrl_awaddr}),
      .s_axi_ctrl_wvalid,
      .s_axi_ctrl_wready,
      .s_axi_ctrl_wdata,
      .s_axi_ctrl_wstrb,
      .s_axi_ctrl_bvalid,
      .s_axi_ctrl_bready,
      .s_axi_ctrl_bresp,
      .s_axi_ctrl_arvalid,
      .s_axi_ctrl_arready,
      .s_axi_ctrl_araddr({8'd0, s_axi_ctrl_araddr}),
      .s_axi_ctrl_rvalid,
      .s_axi_ctrl_rready,
      .s_axi_ctrl_rdata,
      .s_axi_ctrl_rresp
  );
  /* verilator lint_on PINCONNECTEMPTY */
endmodule
