// SPDX-License-Identifier: Apache-2.0
// Generator state that changes between frames in flight, shared by the cycle model's test
// (testbench/rtl_model/test_rtl_generators.cpp, Core = RtlCore) and the co-simulation
// (testbench/rtl/test_verilog_cosim.cpp, Core = LockstepCore: every port compared every clock,
// the first mismatching clock reported). Both cases check every output frame against the HLS
// model run with the coordinates that frame must use (the HLS generator, run_radial_generator /
// run_mesh_generator, whose LUT goes through run_hls_model): an oracle that knows nothing of
// table banks, COMMIT timing or the node stream.
//
// Radial (docs/rtl-model.md, "Register-file timing"): the rgb8 radial golden vector's core with
// table A; during frame 0 table B is written and committed; one more table write (entry kEntry
// = X) lands `offset` clocks after the clock that accepts frame 1's SOF (found by a first,
// identical probe run): offset -1 writes the bank that becomes active at that SOF (frame 1 uses
// B with X), offsets 0 and +1 write the bank that is inactive after the switch (frame 1 uses B;
// the COMMIT written during frame 1 switches back at frame 2's SOF: frame 2 uses A with X).
//
// Mesh: the opencv mesh golden vector's core (spacing m = 3, 13 x 10 nodes); COMMITs during
// frames 0 and 1 give frame 1 the spacing m = 4 (7 x 6 nodes, the m = 3 nodes subsampled) and
// frame 2 m = 3 again. The node stream carries the three frames' nodes back to back; frames are
// back to back with random output backpressure, so frame 1's nodes are read while frame 0 is
// still being corrected (recorded in the outcome).
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "host/artifacts/core_file.h"
#include "host/hw/coord_modes.h"
#include "host/sim/hls_model.h"
#include "host/util/image_io.h"
#include "rtl_model/rtl_drivers.h"
#include "rtl_model/rtl_run_core.h"
#include "rtl_model/rtl_runner.h"
#include "rtl_model/rtl_timing.h"

namespace ldc {
namespace rtl {
namespace gen_switch {

/// What a run produced: the output frames (TDATA words), and where the run stopped.
template <class Core>
struct Outcome {
  std::vector<std::vector<typename Core::Tdata>> frames;
  bool finished = false;
  std::string error;                 ///< a lockstep mismatch (first clock) or a driver error
  std::uint64_t sof1_step = 0;       ///< radial: the step that accepted frame 1's SOF
  bool frame0_out_at_write = false;  ///< radial: frame 0 fully output at the SOF-clock write
  std::uint64_t mesh_nodes = 0;      ///< mesh: handshakes on s_axis_mesh
  std::size_t mesh_words_left = 0;   ///< mesh: node words never accepted
  /// mesh: output frames complete when the first node of frame 1 (2) was accepted.
  std::size_t out_frames_at_nodes1 = 99, out_frames_at_nodes2 = 99;
  std::uint32_t status = 0;  ///< STATUS read at the end (in lockstep: RDATA compared)
};

inline std::string vector_dir(const std::string& name) {
  return std::string(LDC_SOURCE_DIR) + "/vectors/" + name;
}

/// The HLS model's output for `core` with its (edited) generator parameters.
inline cv::Mat hls_expected(const LoadedCore& core, const cv::Mat& input) {
  QuantizedLut lut = core.mode == CoordMode::kRadial
                         ? run_radial_generator(core.radial, core.gen_format)
                         : run_mesh_generator(core.mesh, core.gen_format);
  lut.format = core.lut.format;
  return run_hls_model(input, *core.pixel, lut, core.regs).image;
}

/// Output frame k against the HLS model's: the number of differing words and the first ones.
template <class Px, class Core>
std::string compare_frame(const Outcome<Core>& o, std::size_t k, const cv::Mat& want_img) {
  std::ostringstream s;
  if (k >= o.frames.size()) {
    s << "frame " << k << " missing (" << o.frames.size() << " output frames)";
    return s.str();
  }
  const auto want = run_detail::image_to_tdata<Px>(want_img);
  const auto& got = o.frames[k];
  std::size_t bad = 0;
  for (std::size_t i = 0; i < want.size() && i < got.size(); ++i)
    if (got[i] != want[i] && bad++ < 6)
      s << "  (" << i % static_cast<std::size_t>(want_img.cols) << ","
        << i / static_cast<std::size_t>(want_img.cols) << "): got 0x" << std::hex
        << std::uint64_t{got[i]} << " expected 0x" << std::uint64_t{want[i]} << std::dec << "\n";
  if (bad == 0 && got.size() == want.size()) return std::string();
  return "frame " + std::to_string(k) + ": " + std::to_string(bad) + " differing pixels\n" +
         s.str();
}

template <class Px>
RegisterSet register_set(const LoadedCore& c, const cv::Mat& input) {
  return RegisterSet{input.cols,
                     input.rows,
                     c.lut.width,
                     c.lut.height,
                     c.regs.line_rows,
                     c.regs.latency_rows,
                     PixelPack<Px>::splat(c.regs.border)};
}

template <class Core>
void write_fields(Harness<Core>& hs, const std::vector<std::uint32_t>& f) {
  for (std::size_t k = 0; k < f.size(); ++k)
    hs.write_reg(kRegGenBase + 4u * static_cast<std::uint32_t>(k), f[k]);
}

// ----- radial ---------------------------------------------------------------------------------

constexpr int kEntry = 128;  ///< the table entry written around frame 1's SOF

struct RadialCase {
  LoadedCore a;  ///< the vector's core (table A)
  cv::Mat input;
  std::vector<std::int64_t> table_b;
  std::int64_t x = 0;  ///< the value written to entry kEntry around the SOF
  /// The core with `table`, entry kEntry replaced by x if `with_x`.
  LoadedCore with(const std::vector<std::int64_t>& table, bool with_x) const {
    LoadedCore c = a;
    c.radial.table = table;
    if (with_x) c.radial.table[static_cast<std::size_t>(kEntry)] = x;
    return c;
  }
  /// The HLS model's frames with tables A, B, B + X, A + X (radial_case fills them).
  cv::Mat img_a, img_b, img_bx, img_ax;
  /// The frames 0, 1, 2 must be for a write at `offset` (see the file comment).
  std::vector<cv::Mat> expected(int offset) const {
    if (offset < 0) return {img_a, img_bx, img_bx};
    return {img_a, img_b, img_ax};
  }
};

inline RadialCase radial_case() {
  RadialCase c;
  const std::string dir = vector_dir("rgb8_radial_fisheye_default");
  c.a = load_core(dir + "/core.json");
  c.input = read_image(dir + "/input.png");
  if (c.a.mode != CoordMode::kRadial || c.a.radial.table.size() <= kEntry)
    throw std::runtime_error(dir + ": not a radial core with a table");
  c.table_b = c.a.radial.table;
  for (std::int64_t& t : c.table_b) t += t / 32;  // P 3 % larger
  const std::int64_t a_k = c.a.radial.table[static_cast<std::size_t>(kEntry)];
  c.x = a_k - a_k / 6;  // P 17 % smaller around s = kEntry / 256 of the table range
  c.img_a = hls_expected(c.a, c.input);
  c.img_b = hls_expected(c.with(c.table_b, false), c.input);
  c.img_bx = hls_expected(c.with(c.table_b, true), c.input);
  c.img_ax = hls_expected(c.with(c.a.radial.table, true), c.input);
  return c;
}

/// Runs frames 0..2 of the radial case with the kEntry write at `offset` (-1, 0, +1) from the
/// clock that accepts frame 1's SOF.
template <class Core, class Px>
Outcome<Core> run_radial(const RadialCase& rc, int offset) {
  Outcome<Core> o;
  RtlParams params;
  params.coord_source = CoordSource::kRadial;
  const VideoTiming timing =
      parse_timing(std::to_string(rc.input.cols) + "x" + std::to_string(rc.input.rows) + "+8+24");
  const ReadyPattern ready = parse_ready_pattern("random:0.9:4242");
  const GeneratorConfig ga = generator_config_of(rc.a);
  const std::vector<std::uint32_t> tb = generator_config_of(rc.with(rc.table_b, false)).table;
  const std::uint32_t x_word =
      generator_config_of(rc.with(rc.table_b, true)).table[static_cast<std::size_t>(kEntry)];
  auto prefix = [&](Harness<Core>& hs) {
    hs.reset();
    write_fields(hs, ga.fields);
    for (std::size_t k = 0; k < ga.table.size(); ++k)
      hs.write_reg(kRegTableBase + 4u * static_cast<std::uint32_t>(k), ga.table[k]);
    hs.configure(register_set<Px>(rc.a, rc.input));
    typename VideoSource<Core>::Frame f;
    f.width = rc.input.cols;
    f.height = rc.input.rows;
    f.pixels = run_detail::image_to_tdata<Px>(rc.input);
    for (int k = 0; k < 3; ++k) hs.video.add_frame(f);
    for (int i = 0; i < 100000 && hs.core.stats().frames_in < 1; ++i) hs.step();
    for (int i = 0; i < 200; ++i) hs.step();
    for (std::size_t k = 0; k < tb.size(); ++k)  // table B into the inactive bank
      hs.write_reg(kRegTableBase + 4u * static_cast<std::uint32_t>(k), tb[k]);
    hs.write_reg(kRegControl, kControlEnable | kControlCommit);
  };
  auto steps_to_sof1 = [](Harness<Core>& hs) {
    std::uint64_t i = 0;
    for (; hs.core.stats().frames_in < 2 && i < 100000; ++i) hs.step();
    return i;
  };
  try {
    {
      Harness<Core> probe(params, timing, rc.a.lut.width, rc.a.lut.height, ready);
      prefix(probe);
      o.sof1_step = steps_to_sof1(probe) - 1;
    }
    Harness<Core> hs(params, timing, rc.a.lut.width, rc.a.lut.height, ready);
    prefix(hs);
    const std::uint64_t at =
        static_cast<std::uint64_t>(static_cast<std::int64_t>(o.sof1_step) + offset);
    for (std::uint64_t i = 0; i < at; ++i) hs.step();
    o.frame0_out_at_write = hs.sink.complete_frames() >= 1;
    // Performed in the next clock (AWVALID, WVALID, AWREADY and WREADY all high).
    hs.write_reg(kRegTableBase + 4u * static_cast<std::uint32_t>(kEntry), x_word);
    for (int i = 0; i < 300; ++i) hs.step();
    hs.write_reg(kRegControl, kControlEnable | kControlCommit);  // taken by frame 2's SOF
    o.finished = hs.run_until_idle(200000);
    o.status = hs.read_reg(kRegStatus);
    o.frames.assign(
        hs.sink.frames().begin(),
        hs.sink.frames().begin() + static_cast<std::ptrdiff_t>(hs.sink.complete_frames()));
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}

/// Every check of a radial run (empty if it passed): a clean run, frame 0 out before the write
/// (so no frame still reads the bank it goes to), and frames 0..2 equal to the HLS model with
/// the tables of `expected(offset)`, which must differ from each other where it matters.
template <class Px, class Core>
std::string check_radial(const RadialCase& rc, const Outcome<Core>& o, int offset) {
  std::string e;
  if (!o.error.empty()) return "run stopped: " + o.error;
  if (!o.finished) e += "did not finish\n";
  if (!o.frame0_out_at_write)
    e += "frame 0 still in the core at the write (the case needs it out)\n";
  auto differ = [](const cv::Mat& p, const cv::Mat& q) {
    cv::Mat d;
    cv::absdiff(p, q, d);
    return cv::countNonZero(d.reshape(1)) > 0;
  };
  if (!differ(rc.img_a, rc.img_b) || !differ(rc.img_b, rc.img_bx) || !differ(rc.img_a, rc.img_ax))
    e += "the tables A, B, B + X, A + X do not all give different frames\n";
  const std::vector<cv::Mat> want = rc.expected(offset);
  for (std::size_t k = 0; k < want.size(); ++k) e += compare_frame<Px>(o, k, want[k]);
  return e;
}

// ----- mesh -----------------------------------------------------------------------------------

struct MeshCase {
  LoadedCore a, b;  ///< frames 0 and 2 use a, frame 1 b: spacings m and m + delta (or swapped)
  cv::Mat input;
};

/// The opencv mesh vector's core (spacing m) and a coarser one of spacing m + delta (delta >= 1,
/// at most hw::kMeshMaxLog2): node (i, j) of the coarser mesh takes the vector's node
/// (f i + oi, f j + oj), f = 2^delta, clamped to the grid, so its displacements stay within the
/// range the vector's line-buffer plan covers. `swap` makes the coarse mesh frames 0 and 2.
/// The default is the directed case (m + 1, no offset).
inline MeshCase mesh_case(int delta = 1, int oi = 0, int oj = 0, bool swap = false) {
  MeshCase c;
  const std::string dir = vector_dir("mono8_mesh_barrel_opencv");
  c.a = load_core(dir + "/core.json");
  c.input = read_image(dir + "/input.png");
  const MeshParams& ma = c.a.mesh;
  if (c.a.mode != CoordMode::kMesh) throw std::runtime_error(dir + ": not a mesh core");
  if (delta < 1 || ma.log2_spacing + delta > hw::kMeshMaxLog2)
    throw std::runtime_error("mesh case: spacing 2^" + std::to_string(ma.log2_spacing + delta) +
                             " is outside the mesh generator's range");
  const int f = 1 << delta;
  c.b = c.a;
  MeshParams& mb = c.b.mesh;
  mb.log2_spacing = ma.log2_spacing + delta;
  mb.cols = mesh_cols(ma.out_width, mb.log2_spacing);
  mb.rows = mesh_rows(ma.out_height, mb.log2_spacing);
  mb.dx.clear();
  mb.dy.clear();
  for (int j = 0; j < mb.rows; ++j)
    for (int i = 0; i < mb.cols; ++i) {
      const std::size_t s = static_cast<std::size_t>(std::min(f * j + oj, ma.rows - 1) * ma.cols +
                                                     std::min(f * i + oi, ma.cols - 1));
      mb.dx.push_back(ma.dx[s]);
      mb.dy.push_back(ma.dy[s]);
    }
  if (mb.rows * mb.cols == ma.rows * ma.cols)
    throw std::runtime_error("mesh case: the spacings must give different node counts");
  if (swap) std::swap(c.a, c.b);
  return c;
}

/// A random mesh case: delta in 1..3 (within hw::kMeshMaxLog2), offsets in [0, 2^delta), swap;
/// `what` says which, for the failure message.
struct MeshDraw {
  int delta = 1, oi = 0, oj = 0;
  bool swap = false;
  std::string what;
};
inline MeshDraw mesh_draw(std::uint32_t seed, int max_delta) {
  std::mt19937 rng(seed);
  MeshDraw d;
  d.delta = 1 + static_cast<int>(rng() % static_cast<std::uint32_t>(max_delta));
  d.oi = static_cast<int>(rng() % (1u << d.delta));
  d.oj = static_cast<int>(rng() % (1u << d.delta));
  d.swap = (rng() & 1u) != 0;
  d.what = "seed " + std::to_string(seed) + ": spacing +" + std::to_string(d.delta) +
           ", node offset (" + std::to_string(d.oi) + ", " + std::to_string(d.oj) + ")" +
           (d.swap ? ", coarse mesh first" : ", vector mesh first");
  return d;
}

/// Frames 0, 1, 2 with meshes a, b, a (COMMITs after frames 0 and 1 start).
template <class Core, class Px>
Outcome<Core> run_mesh(const MeshCase& mc, std::uint32_t seed) {
  Outcome<Core> o;
  RtlParams params;
  params.coord_source = CoordSource::kMesh;
  const GeneratorConfig ga = generator_config_of(mc.a), gb = generator_config_of(mc.b);
  std::vector<std::uint64_t> words = ga.mesh;
  words.insert(words.end(), gb.mesh.begin(), gb.mesh.end());
  words.insert(words.end(), ga.mesh.begin(), ga.mesh.end());
  Harness<Core> hs(params, back_to_back_timing(), mc.a.lut.width, mc.a.lut.height,
                   parse_ready_pattern("random:0.8:" + std::to_string(seed)));
  try {
    hs.reset();
    hs.mesh.load(words, 1);
    hs.mesh.set_valid_probability(0.9, seed + 1);
    write_fields(hs, ga.fields);
    hs.configure(register_set<Px>(mc.a, mc.input));
    typename VideoSource<Core>::Frame f;
    f.width = mc.input.cols;
    f.height = mc.input.rows;
    f.pixels = run_detail::image_to_tdata<Px>(mc.input);
    for (int k = 0; k < 3; ++k) hs.video.add_frame(f);
    const std::uint64_t n_a = ga.mesh.size(), n_b = gb.mesh.size();
    auto watch = [&]() {
      const std::uint64_t n = hs.core.stats().mesh_nodes;
      if (n > n_a && o.out_frames_at_nodes1 == 99)
        o.out_frames_at_nodes1 = hs.sink.complete_frames();
      if (n > n_a + n_b && o.out_frames_at_nodes2 == 99)
        o.out_frames_at_nodes2 = hs.sink.complete_frames();
    };
    for (std::uint64_t n = 1; n <= 2; ++n) {
      for (int i = 0; i < 100000 && hs.core.stats().frames_in < n; ++i) {
        hs.step();
        watch();
      }
      write_fields(hs, n == 1 ? gb.fields : ga.fields);
      hs.write_reg(kRegControl, kControlEnable | kControlCommit);
    }
    for (std::uint64_t i = 0; i < 400000; ++i) {
      if (hs.video.done() && hs.core.idle() && !hs.axil.busy()) break;
      hs.step();
      watch();
    }
    o.finished = hs.video.done() && hs.core.idle();
    o.status = hs.read_reg(kRegStatus);
    o.mesh_nodes = hs.core.stats().mesh_nodes;
    o.mesh_words_left = hs.mesh.words_left();
    o.frames.assign(
        hs.sink.frames().begin(),
        hs.sink.frames().begin() + static_cast<std::ptrdiff_t>(hs.sink.complete_frames()));
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}

/// Every check of a mesh run (empty if it passed): a clean run, every node word read, frame 1's
/// nodes read while frame 0 was still being output, and frames 0..2 equal to the HLS model with
/// meshes a, b, a.
template <class Px, class Core>
std::string check_mesh(const MeshCase& mc, const Outcome<Core>& o) {
  std::string e;
  if (!o.error.empty()) return "run stopped: " + o.error;
  if (!o.finished) e += "did not finish\n";
  const std::uint64_t want_nodes = 2u * mc.a.mesh.dx.size() + mc.b.mesh.dx.size();
  if (o.mesh_nodes != want_nodes || o.mesh_words_left != 0)
    e += "s_axis_mesh: " + std::to_string(o.mesh_nodes) + " nodes read, " +
         std::to_string(o.mesh_words_left) + " left; expected " + std::to_string(want_nodes) +
         ", 0\n";
  if (o.out_frames_at_nodes1 != 0)
    e += "frame 1's first node was read after frame 0 was out (" +
         std::to_string(o.out_frames_at_nodes1) + " frames out): no overlap\n";
  if (o.out_frames_at_nodes2 > 1)
    e += "frame 2's first node was read after frame 1 was out: no overlap\n";
  const cv::Mat a = hls_expected(mc.a, mc.input), b = hls_expected(mc.b, mc.input);
  e += compare_frame<Px>(o, 0, a) + compare_frame<Px>(o, 1, b) + compare_frame<Px>(o, 2, a);
  return e;
}

}  // namespace gen_switch
}  // namespace rtl
}  // namespace ldc
