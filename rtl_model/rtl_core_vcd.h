// SPDX-License-Identifier: Apache-2.0
// VCD tracing of RtlCore's ports and pipeline registers.
// Part of rtl_core.h (member definitions of the class template); include rtl_core.h, not this.
#pragma once

#include "rtl_model/rtl_core.h"

namespace ldc {
namespace rtl {

template <class Px, class P>
void RtlCore<Px, P>::open_trace(const std::string& path) {
  vcd_.reset();
  auto w = std::make_unique<VcdWriter>(path, "ldc_core");
  int k = 0;
  auto add = [&](const char* name, int width) {
    sig_[static_cast<std::size_t>(k++)] = w->add(name, width);
  };
  add("ap_rst_n", 1);
  add("s_axis_video_tvalid", 1);
  add("s_axis_video_tready", 1);
  add("s_axis_video_tdata", Px::kTdataBits);
  add("s_axis_video_tuser", 1);
  add("s_axis_video_tlast", 1);
  add("s_axis_lut_tvalid", 1);
  add("s_axis_lut_tready", 1);
  add("s_axis_lut_tdata", hw::LutFormat<P>::kWordBits);
  add("s_axis_mesh_tvalid", 1);
  add("s_axis_mesh_tready", 1);
  add("s_axis_mesh_tdata", hw::MeshFormatDefault::kNodeBits);
  add("m_axis_video_tvalid", 1);
  add("m_axis_video_tready", 1);
  add("m_axis_video_tdata", Px::kTdataBits);
  add("m_axis_video_tuser", 1);
  add("m_axis_video_tlast", 1);
  add("s_axi_ctrl_awvalid", 1);
  add("s_axi_ctrl_awready", 1);
  add("s_axi_ctrl_awaddr", 16);
  add("s_axi_ctrl_wvalid", 1);
  add("s_axi_ctrl_wready", 1);
  add("s_axi_ctrl_wdata", 32);
  add("s_axi_ctrl_bvalid", 1);
  add("s_axi_ctrl_bready", 1);
  add("s_axi_ctrl_arvalid", 1);
  add("s_axi_ctrl_arready", 1);
  add("s_axi_ctrl_araddr", 16);
  add("s_axi_ctrl_rvalid", 1);
  add("s_axi_ctrl_rready", 1);
  add("s_axi_ctrl_rdata", 32);
  add("row_period", 32);
  add("in_state", 3);
  add("in_row", 16);
  add("in_col", 16);
  add("issue_row", 16);
  add("issue_col", 16);
  add("lut_fifo_count", 16);
  add("out_fifo_count", 16);
  add("frames_in_flight", 4);
  add("status", 32);
  w->end_header();
  vcd_ = std::move(w);
}

template <class Px, class P>
void RtlCore<Px, P>::close_trace() {
  if (!vcd_) return;
  std::unique_ptr<VcdWriter> w = std::move(vcd_);
  w->close();
}

template <class Px, class P>
void RtlCore<Px, P>::trace() {
  VcdWriter& w = *vcd_;
  w.begin_cycle(cycle_);
  const std::uint64_t v[] = {ap_rst_n,
                             s_axis_video_tvalid,
                             s_axis_video_tready,
                             s_axis_video_tdata,
                             s_axis_video_tuser,
                             s_axis_video_tlast,
                             s_axis_lut_tvalid,
                             s_axis_lut_tready,
                             static_cast<std::uint64_t>(s_axis_lut_tdata),
                             s_axis_mesh_tvalid,
                             s_axis_mesh_tready,
                             s_axis_mesh_tdata,
                             m_axis_video_tvalid,
                             m_axis_video_tready,
                             m_axis_video_tdata,
                             m_axis_video_tuser,
                             m_axis_video_tlast,
                             s_axi_ctrl_awvalid,
                             s_axi_ctrl_awready,
                             s_axi_ctrl_awaddr,
                             s_axi_ctrl_wvalid,
                             s_axi_ctrl_wready,
                             s_axi_ctrl_wdata,
                             s_axi_ctrl_bvalid,
                             s_axi_ctrl_bready,
                             s_axi_ctrl_arvalid,
                             s_axi_ctrl_arready,
                             s_axi_ctrl_araddr,
                             s_axi_ctrl_rvalid,
                             s_axi_ctrl_rready,
                             s_axi_ctrl_rdata,
                             static_cast<std::uint64_t>(t_abs_) & 0xFFFFFFFFull,
                             static_cast<std::uint64_t>(in_),
                             static_cast<std::uint64_t>(in_row_),
                             static_cast<std::uint64_t>(in_col_),
                             static_cast<std::uint64_t>(iss_v_),
                             static_cast<std::uint64_t>(iss_u_),
                             static_cast<std::uint64_t>(lut_fifo_.size()),
                             static_cast<std::uint64_t>(out_fifo_.size()),
                             static_cast<std::uint64_t>(fr_count_),
                             flags_};
  for (std::size_t i = 0; i < sizeof(v) / sizeof(v[0]); ++i) w.set(sig_[i], v[i]);
}

}  // namespace rtl
}  // namespace ldc
