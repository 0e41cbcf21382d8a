// SPDX-License-Identifier: Apache-2.0
// Drives a LockstepCore (cycle model + Verilated RTL) with the rtl_model drivers: frames with
// optional per-line lengths and beat edits (broken streams), a LUT stream, an output TREADY
// pattern and real timing; after every complete output frame, and once more at the end, it reads
// every status, counter and evidence register over AXI4-Lite, so the register file is compared
// at the end of each frame (LockstepCore compares RDATA on every read).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rtl/cosim/verilog_core.h"
#include "rtl_model/rtl_drivers.h"

namespace ldc {
namespace rtl {

/// The registers read back after every frame: STATUS, CONTROL, the active set, counters and
/// evidence (the whole read-only map of the LUT core), and the shadow and active generator
/// fields of a generator core (`gen_fields` of them), and the first and last radial table
/// entries (`table_entries` of them; write-only, they read 0).
inline std::vector<std::uint32_t> cosim_readback_registers(std::size_t gen_fields = 0,
                                                           std::size_t table_entries = 0) {
  std::vector<std::uint32_t> regs = {kRegControl,     kRegStatus,      kRegMaxWidth, kRegMaxHeight,
                                     kRegMaxLineRows, kRegPixelFormat, kRegLutFormat};
  for (std::uint32_t a = kRegActiveBase; a < kRegActiveBase + 4u * kConfigRegs; a += 4)
    regs.push_back(a);
  for (std::uint32_t a = kRegScheduleViolations; a <= kRegMeshNodes; a += 4) regs.push_back(a);
  for (std::uint32_t a = kRegLatencyCycles; a <= kRegGenLatency; a += 4) regs.push_back(a);
  for (std::uint32_t k = 0; k < gen_fields; ++k) {
    regs.push_back(kRegGenBase + 4u * k);
    regs.push_back(kRegGenActiveBase + 4u * k);
  }
  if (table_entries > 0) {
    regs.push_back(kRegTableBase);
    regs.push_back(kRegTableBase + 4u * static_cast<std::uint32_t>(table_entries - 1));
  }
  return regs;
}

template <class Core>
struct CosimStimulus {
  using Frame = typename VideoSource<Core>::Frame;
  std::vector<Frame> frames;
  int out_width = 0, out_height = 0;
  std::vector<std::uint64_t> lut_words;  ///< one frame of s_axis_lut words
  int lut_frames = 0;                    ///< LUT repetitions (usually frames.size())
  RegisterSet regs;
  std::vector<std::uint32_t> gen_fields;  ///< generator register words (Core::kCoordSource)
  /// After output frame k: write gen_updates[k] to the generator's shadow fields and COMMIT
  /// (it takes effect at a later SOF, while earlier frames are still in the pipeline).
  std::vector<std::vector<std::uint32_t>> gen_updates;
  /// Radial table entries (MODE 2), written before the first COMMIT; gen_table_updates[k]
  /// (when present and not empty) is written with gen_updates[k], before its COMMIT.
  std::vector<std::uint32_t> gen_table;
  std::vector<std::vector<std::uint32_t>> gen_table_updates;
  VideoTiming timing = back_to_back_timing();
  ReadyPattern out_ready;
  double lut_valid_probability = 1.0;
  std::uint32_t lut_seed = 1;
  std::vector<std::uint64_t> mesh_words;  ///< one frame of s_axis_mesh node words (mesh core)
  int mesh_frames = 0;                    ///< node-stream repetitions
  double mesh_valid_probability = 1.0;    ///< s_axis_mesh TVALID per clock
  std::uint32_t mesh_seed = 1;
  std::uint64_t max_clocks = 2000000;
};

template <class Core>
struct CosimOutcome {
  bool finished = false;     ///< source exhausted, core idle, no mismatch
  bool mismatch = false;     ///< the RTL and the model disagreed (see what, cycle)
  std::string what;          ///< the first mismatch
  std::uint64_t cycle = 0;   ///< its clock
  std::uint64_t clocks = 0;  ///< clocks compared
  std::uint64_t register_reads = 0;
  RtlStats stats;  ///< the cycle model's statistics at the end (equal to the RTL's registers)
  std::vector<std::vector<typename Core::Tdata>> frames;  ///< complete output frames
};

/// Runs the stimulus; never throws for a mismatch (it is returned).
template <class Core>
CosimOutcome<Core> run_cosim(const CosimStimulus<Core>& s) {
  CosimOutcome<Core> out;
  RtlParams params;
  params.coord_source = Core::kCoordSource;
  params.max_width = Core::kRtlMaxWidth;
  params.max_line_rows = Core::kRtlMaxLineRows;
  Harness<Core> hs(params, s.timing, s.out_width, s.out_height, s.out_ready);
  const std::vector<std::uint32_t> readback =
      cosim_readback_registers(s.gen_fields.size(), s.gen_table.size());
  try {
    hs.reset();
    hs.lut.load(s.lut_words, s.lut_frames);
    hs.lut.set_valid_probability(s.lut_valid_probability, s.lut_seed);
    hs.mesh.load(s.mesh_words, s.mesh_frames);
    hs.mesh.set_valid_probability(s.mesh_valid_probability, s.mesh_seed);
    // Generator registers: shadow writes, committed with the core's by configure().
    for (std::size_t k = 0; k < s.gen_fields.size(); ++k)
      hs.write_reg(kRegGenBase + 4u * static_cast<std::uint32_t>(k), s.gen_fields[k]);
    for (std::size_t k = 0; k < s.gen_table.size(); ++k)
      hs.write_reg(kRegTableBase + 4u * static_cast<std::uint32_t>(k), s.gen_table[k]);
    hs.configure(s.regs);
    for (const auto& f : s.frames) hs.video.add_frame(f);
    std::size_t seen = 0;
    for (std::uint64_t i = 0; i < s.max_clocks; ++i) {
      if (hs.video.done() && hs.core.idle() && !hs.axil.busy()) break;
      hs.step();
      if (hs.sink.complete_frames() != seen) {
        seen = hs.sink.complete_frames();
        for (std::uint32_t a : readback) hs.axil.queue_read(a);
        if (seen <= s.gen_updates.size()) {
          const std::vector<std::uint32_t>& u = s.gen_updates[seen - 1];
          for (std::size_t k = 0; k < u.size(); ++k)
            hs.axil.queue_write(kRegGenBase + 4u * static_cast<std::uint32_t>(k), u[k]);
          if (seen <= s.gen_table_updates.size()) {
            const std::vector<std::uint32_t>& t = s.gen_table_updates[seen - 1];
            for (std::size_t k = 0; k < t.size(); ++k)
              hs.axil.queue_write(kRegTableBase + 4u * static_cast<std::uint32_t>(k), t[k]);
          }
          hs.axil.queue_write(kRegControl, kControlEnable | kControlCommit);
        }
      }
      hs.axil.results().clear();
    }
    out.finished = hs.video.done() && hs.core.idle() && !hs.axil.busy();
    for (std::uint32_t a : readback) hs.read_reg(a);
    out.register_reads = hs.core.register_reads();
  } catch (const CosimMismatch& e) {
    out.mismatch = true;
    out.finished = false;
    out.what = e.what();
    out.cycle = e.cycle();
  }
  out.clocks = hs.core.clocks_compared();
  out.stats = hs.core.stats();
  const std::size_t complete = hs.sink.complete_frames();
  for (std::size_t i = 0; i < complete; ++i) out.frames.push_back(hs.sink.frames()[i]);
  return out;
}

}  // namespace rtl
}  // namespace ldc
