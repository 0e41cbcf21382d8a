// SPDX-License-Identifier: Apache-2.0
// The Verilated ldc_core_top behind the cycle model's API, and a lockstep core that runs both
// and compares every output port after every clock.
//
// VerilogCore<V, Px, Precision, kSource> derives from the Verilator class V (built from rtl/ with
// the parameters of Px and Precision, and MODE = the coordinate source kSource), so its ports are
// members with the cycle model's names and the rtl_model drivers (rtl_drivers.h: VideoSource,
// LutSource, VideoSink, AxiLiteMaster, Harness) drive it unchanged. LockstepCore<V, Px, Precision>
// is an rtl::RtlCore whose tick() also ticks a VerilogCore with the same inputs and throws
// CosimMismatch at the first clock where any output differs: TREADY of
// s_axis_video/s_axis_lut/s_axis_mesh, TVALID of m_axis_video (and TDATA, TUSER, TLAST while TVALID
// is high), and every AXI4-Lite output (BRESP while BVALID, RDATA and RRESP while RVALID). Inputs
// are identical by construction, so equal outputs mean equal handshakes on every port at every
// clock.
#pragma once

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rtl_model/rtl_core.h"

namespace ldc {
namespace rtl {

/// The first clock at which the Verilated RTL and the cycle model disagree.
class CosimMismatch : public std::runtime_error {
 public:
  CosimMismatch(std::uint64_t cycle, const std::string& what)
      : std::runtime_error("cycle " + std::to_string(cycle) + ": " + what), cycle_(cycle) {}
  std::uint64_t cycle() const { return cycle_; }

 private:
  std::uint64_t cycle_;
};

template <class V, class Px, class Precision, CoordSource kSource = CoordSource::kLutStream,
          int kMaxWidth = hw::kMaxWidth, int kMaxLineRows = hw::kMaxLineRows>
class VerilogCore : public V {
 public:
  using Pack = PixelPack<Px>;
  using Tdata = typename Pack::Tdata;
  using LutData = typename UintOf<hw::LutFormat<Precision>::kWordBits>::type;

  /// The RTL's FIFO depths, capacity and MODE are Verilog parameters fixed at Verilation (the
  /// defaults of RtlParams but MAX_WIDTH = kMaxWidth and MAX_ROWS = kMaxLineRows, coordinate
  /// source kSource); std::invalid_argument if `params` asks for others.
  explicit VerilogCore(const RtlParams& params = RtlParams()) {
    const RtlParams d;
    if (params.lut_fifo_depth != d.lut_fifo_depth || params.out_fifo_depth != d.out_fifo_depth ||
        params.frame_fifo_depth != d.frame_fifo_depth || params.max_line_rows != kMaxLineRows ||
        params.max_width != kMaxWidth || params.max_height != d.max_height ||
        params.coord_source != kSource)
      throw std::invalid_argument(
          "the Verilated RTL is built with the default RtlParams (its own capacity) and its own "
          "coordinate source");
    this->ap_clk = 0;
    this->ap_rst_n = 1;
    this->eval();
  }
  /// One rising edge of ap_clk.
  void tick() {
    this->ap_clk = 0;
    this->eval();
    this->ap_clk = 1;
    this->eval();
    ++cycle_;
  }
  std::uint64_t cycle() const { return cycle_; }

 private:
  std::uint64_t cycle_ = 0;
};

template <class V, class Px, class Precision, CoordSource kSource = CoordSource::kLutStream,
          int kMaxWidth = hw::kMaxWidth, int kMaxLineRows = hw::kMaxLineRows>
class LockstepCore : public RtlCore<Px, Precision> {
  using Model = RtlCore<Px, Precision>;
  using Rtl = VerilogCore<V, Px, Precision, kSource, kMaxWidth, kMaxLineRows>;

 public:
  using Pixel = Px;
  using Prec = Precision;
  static constexpr CoordSource kCoordSource = kSource;
  static constexpr int kRtlMaxWidth = kMaxWidth;        ///< the build's MAX_WIDTH
  static constexpr int kRtlMaxLineRows = kMaxLineRows;  ///< the build's MAX_ROWS
  explicit LockstepCore(const RtlParams& params = RtlParams()) : Model(params), rtl_(params) {}

  void tick() {
    Rtl& v = rtl_;
    v.ap_rst_n = this->ap_rst_n;
    v.s_axis_video_tvalid = this->s_axis_video_tvalid;
    v.s_axis_video_tdata = this->s_axis_video_tdata;
    v.s_axis_video_tuser = this->s_axis_video_tuser;
    v.s_axis_video_tlast = this->s_axis_video_tlast;
    v.s_axis_lut_tvalid = this->s_axis_lut_tvalid;
    v.s_axis_lut_tdata = this->s_axis_lut_tdata;
    v.s_axis_mesh_tvalid = this->s_axis_mesh_tvalid;
    v.s_axis_mesh_tdata = this->s_axis_mesh_tdata;
    v.m_axis_video_tready = this->m_axis_video_tready;
    v.s_axi_ctrl_awvalid = this->s_axi_ctrl_awvalid;
    v.s_axi_ctrl_awaddr = this->s_axi_ctrl_awaddr;
    v.s_axi_ctrl_wvalid = this->s_axi_ctrl_wvalid;
    v.s_axi_ctrl_wdata = this->s_axi_ctrl_wdata;
    v.s_axi_ctrl_wstrb = this->s_axi_ctrl_wstrb;
    v.s_axi_ctrl_bready = this->s_axi_ctrl_bready;
    v.s_axi_ctrl_arvalid = this->s_axi_ctrl_arvalid;
    v.s_axi_ctrl_araddr = this->s_axi_ctrl_araddr;
    v.s_axi_ctrl_rready = this->s_axi_ctrl_rready;
    const std::uint64_t c = Model::cycle();
    v.tick();
    Model::tick();
    std::ostringstream diff;
    auto cmp = [&](const char* name, std::uint64_t model, std::uint64_t rtl) {
      if (model != rtl)
        diff << name << " model 0x" << std::hex << model << " rtl 0x" << rtl << std::dec << "; ";
    };
    cmp("s_axis_video_tready", this->s_axis_video_tready, v.s_axis_video_tready);
    cmp("s_axis_lut_tready", this->s_axis_lut_tready, v.s_axis_lut_tready);
    cmp("s_axis_mesh_tready", this->s_axis_mesh_tready, v.s_axis_mesh_tready);
    cmp("m_axis_video_tvalid", this->m_axis_video_tvalid, v.m_axis_video_tvalid);
    if (this->m_axis_video_tvalid) {
      cmp("m_axis_video_tdata", this->m_axis_video_tdata, v.m_axis_video_tdata);
      cmp("m_axis_video_tuser", this->m_axis_video_tuser, v.m_axis_video_tuser);
      cmp("m_axis_video_tlast", this->m_axis_video_tlast, v.m_axis_video_tlast);
    }
    cmp("s_axi_ctrl_awready", this->s_axi_ctrl_awready, v.s_axi_ctrl_awready);
    cmp("s_axi_ctrl_wready", this->s_axi_ctrl_wready, v.s_axi_ctrl_wready);
    cmp("s_axi_ctrl_bvalid", this->s_axi_ctrl_bvalid, v.s_axi_ctrl_bvalid);
    if (this->s_axi_ctrl_bvalid)
      cmp("s_axi_ctrl_bresp", this->s_axi_ctrl_bresp, v.s_axi_ctrl_bresp);
    cmp("s_axi_ctrl_arready", this->s_axi_ctrl_arready, v.s_axi_ctrl_arready);
    cmp("s_axi_ctrl_rvalid", this->s_axi_ctrl_rvalid, v.s_axi_ctrl_rvalid);
    if (this->s_axi_ctrl_rvalid) {
      cmp("s_axi_ctrl_rdata", this->s_axi_ctrl_rdata, v.s_axi_ctrl_rdata);
      cmp("s_axi_ctrl_rresp", this->s_axi_ctrl_rresp, v.s_axi_ctrl_rresp);
    }
    if (!diff.str().empty()) throw CosimMismatch(c, diff.str());
    if (this->s_axi_ctrl_rvalid && this->s_axi_ctrl_rready) ++reads_;
    ++checked_;
  }
  /// AXI4-Lite reads whose RDATA was compared.
  std::uint64_t register_reads() const { return reads_; }
  /// Clocks compared so far.
  std::uint64_t clocks_compared() const { return checked_; }

 private:
  Rtl rtl_;
  std::uint64_t checked_ = 0, reads_ = 0;
};

}  // namespace rtl
}  // namespace ldc
