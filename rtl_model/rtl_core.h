// SPDX-License-Identifier: Apache-2.0
// The cycle-level RTL model of the full-LUT correction core: ports, pipeline registers, tick().
//
// Verilator-shaped: every port is a public member named like the RTL port with a fixed-width
// type; set the inputs, call tick() once per rising clock edge, read the (registered) outputs.
// All outputs are functions of the register state only (no combinational input-to-output path),
// so a testbench may read them before deciding its inputs for the same clock.
//
// Schedule (the rule of hls/ldc_core.h, with real time):
//   The model counts row periods continuously: a period starts with every input line (its first
//   beat is accepted, or a fill row is started) and, while no frame is arriving (vertical
//   blanking, flush), every measured input line period. A frame's source row r belongs to
//   absolute period base + r. Output row y of that frame is due in period base + y + L; its
//   taps are read in that period (the row window of hls/ldc_core.h: rows t-N+1 .. t-1 of the
//   current period t are readable). Frames may overlap: when L + H_out exceeds the input frame
//   period in rows, the next frame's rows are written while the last output rows are read.
//   A new period may start only when every read due in the current period has been issued; with
//   real timing and a ready output that is always already true, so TREADY stays high.
// Pipeline (one pixel per clock, explicit registers):
//   LUT FIFO -> S0 coordinate register -> S1 address/bank select (decoded window, weights,
//   inside flags, due period) -> [issue: four bank reads, window check] -> S2 taps -> S3
//   horizontal pass -> S4 vertical pass + rounding (output register) -> output FIFO -> m_axis.
//   Issue-to-output latency kIssueToOutput = 4 clocks; the issue stage needs one free output
//   FIFO entry per beat in flight (credit), so out_fifo_depth >= 5 sustains II = 1.
// Line buffer: four simple-dual-port RAMs (absolute row parity x column parity), each
//   ceil(max_line_rows / 2) slots of ceil(kMaxWidth / 2) words; row a lives in slot
//   (a >> 1) mod slots. One write (the input pixel) and at most one read (one tap of the 2x2
//   window) per RAM per clock: conflicts are impossible by construction and asserted.
//   Each slot carries a tag (row held, columns written), checked on every read the window rule
//   allows: the rule is what the hardware implements, the tag proves the rule is safe.
// Broken streams (status bits in hw::StatusBit and rtl::RtlStatusBit; docs/rtl-model.md):
//   early TLAST pads the line with the border; a missing TLAST ends the line at in_width and
//   drops beats up to the next TLAST; a SOF mid-frame or before in_height lines fills the cut
//   line and the missing rows with the border (holding the SOF beat meanwhile), then starts the
//   new frame with it; beats arriving while no frame is open are dropped until the next SOF.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ldc_config.h"
#include "ldc_types.h"
#include "rtl_config.h"
#include "rtl_coord_gen.h"
#include "rtl_datapath.h"
#include "rtl_ram.h"
#include "rtl_stats.h"
#include "rtl_vcd.h"

namespace ldc {
namespace rtl {

template <class Px, class Precision>
class RtlCore {
 public:
  using Pack = PixelPack<Px>;
  using Lut = LutFields<Precision>;
  using Word = typename Pack::Word;    ///< packed pixel, line-buffer storage
  using Tdata = typename Pack::Tdata;  ///< AXI4-Stream video TDATA (byte-padded samples)
  using LutData = typename UintOf<hw::LutFormat<Precision>::kWordBits>::type;
  static constexpr int kChannels = Px::kChannels;
  static constexpr int kB = Lut::kB;

  // ---- clock and reset: tick() is the rising edge of ap_clk ----
  std::uint8_t ap_rst_n = 1;  ///< in: active-low synchronous reset, sampled at tick()

  // ---- s_axis_video: AXI4-Stream video slave (UG934) ----
  std::uint8_t s_axis_video_tvalid = 0;  ///< in
  std::uint8_t s_axis_video_tready = 0;  ///< out: high unless a line start must wait
  Tdata s_axis_video_tdata = 0;          ///< in: sample c at [c*pad + bits-1 : c*pad]
  std::uint8_t s_axis_video_tuser = 0;   ///< in: TUSER[0], start of frame
  std::uint8_t s_axis_video_tlast = 0;   ///< in: end of line

  // ---- s_axis_lut: coordinate source, one hw::LutFormat word per output pixel ----
  std::uint8_t s_axis_lut_tvalid = 0;  ///< in
  std::uint8_t s_axis_lut_tready = 0;  ///< out: LUT prefetch FIFO not full
  LutData s_axis_lut_tdata = 0;        ///< in: x = [B-1:0], y = [2B-1:B], Q{I}.{F} each

  // ---- s_axis_mesh: mesh node stream (coord_source kMesh), row-major, refills the node rows ----
  std::uint8_t s_axis_mesh_tvalid = 0;  ///< in
  std::uint8_t s_axis_mesh_tready = 0;  ///< out: the next node row's buffer slot is free
  std::uint64_t s_axis_mesh_tdata = 0;  ///< in: dx = [17:0], dy = [35:18], Q12.6 each

  // ---- m_axis_video: AXI4-Stream video master ----
  std::uint8_t m_axis_video_tvalid = 0;  ///< out
  std::uint8_t m_axis_video_tready = 0;  ///< in
  Tdata m_axis_video_tdata = 0;          ///< out: padding bits zero
  std::uint8_t m_axis_video_tuser = 0;   ///< out: first pixel of a frame
  std::uint8_t m_axis_video_tlast = 0;   ///< out: last pixel of a line

  // ---- s_axi_ctrl: AXI4-Lite register slave (map in rtl_config.h) ----
  std::uint8_t s_axi_ctrl_awvalid = 0;  ///< in
  std::uint8_t s_axi_ctrl_awready = 0;  ///< out
  std::uint16_t s_axi_ctrl_awaddr = 0;  ///< in: byte address, 32-bit aligned
  std::uint8_t s_axi_ctrl_wvalid = 0;   ///< in
  std::uint8_t s_axi_ctrl_wready = 0;   ///< out
  std::uint32_t s_axi_ctrl_wdata = 0;   ///< in
  std::uint8_t s_axi_ctrl_wstrb = 0xF;  ///< in: byte enables
  std::uint8_t s_axi_ctrl_bvalid = 0;   ///< out
  std::uint8_t s_axi_ctrl_bready = 0;   ///< in
  std::uint8_t s_axi_ctrl_bresp = 0;    ///< out: kRespOkay / kRespSlvErr
  std::uint8_t s_axi_ctrl_arvalid = 0;  ///< in
  std::uint8_t s_axi_ctrl_arready = 0;  ///< out
  std::uint16_t s_axi_ctrl_araddr = 0;  ///< in
  std::uint8_t s_axi_ctrl_rvalid = 0;   ///< out
  std::uint8_t s_axi_ctrl_rready = 0;   ///< in
  std::uint32_t s_axi_ctrl_rdata = 0;   ///< out
  std::uint8_t s_axi_ctrl_rresp = 0;    ///< out

  /// Builds the RTL with the given parameters, in reset state; std::invalid_argument if a
  /// parameter is out of range.
  explicit RtlCore(const RtlParams& params = RtlParams());

  /// One rising clock edge.
  void tick();

  /// Starts a VCD trace of every port and the main internal registers (ldc::Error if the file
  /// cannot be opened); close_trace() finishes it (also done by the destructor, errors ignored).
  void open_trace(const std::string& path);
  void close_trace();

  /// Statistics so far (a snapshot).
  RtlStats stats() const {
    RtlStats s = stats_;
    s.periods = static_cast<std::uint64_t>(t_abs_);
    s.line_period = p_meas_;
    s.lut_fifo_hwm = lut_fifo_.high_water();
    s.out_fifo_hwm = out_fifo_.high_water();
    s.gen_latency = gen_.latency();
    return s;
  }
  std::uint32_t status_flags() const { return flags_; }
  const RtlParams& params() const { return params_; }
  std::uint64_t cycle() const { return cycle_; }
  /// No frame open or in flight, nothing buffered in the pipeline or the output FIFO.
  bool idle() const {
    return !in_frame_open_ && !hold_valid_ && fr_count_ == 0 && !push_pending_ && !s0_.valid &&
           !s1_.valid && !s2_.valid && !s3_.valid && !s4_.valid && out_fifo_.empty() &&
           gen_.idle();
  }

 private:
  /// One set of configuration registers (shadow or active, or a frame's copy).
  struct Config {
    int in_w = 0, in_h = 0, out_w = 0, out_h = 0, rows = 0, lat = 0;
    std::uint32_t border = 0;  ///< packed word
    GenRegWords gen;           ///< generator registers and radial table (empty for the LUT)
  };
  /// A frame in flight: its configuration travels with it, so frames with different settings
  /// can overlap in the pipeline.
  struct Frame {
    Config cfg;
    Word border = 0;
    std::int64_t base = 0;       ///< absolute period of source row 0
    std::uint32_t id = 0;        ///< sequence number (latency bookkeeping)
  };
  struct InBeat {
    Tdata data = 0;
    bool user = false, last = false;
  };
  enum class In : std::uint8_t {
    kWaitSof,    ///< no frame open: a SOF starts one, other beats are dropped
    kRow,        ///< a line is open and takes beats
    kPad,        ///< writing the border into the rest of a line (early TLAST or cut line)
    kGap,        ///< between lines of an open frame
    kFillGap,    ///< a cut frame: next fill row waits for its period
    kFillRow,    ///< a cut frame: writing a fill row
    kDropEol,    ///< dropping beats up to TLAST (the line was longer than in_width)
    kDropFrame,  ///< a frame refused for kStatusConfigError: dropping up to the next SOF
  };
  // Pipeline registers.
  struct S0Reg {  // coordinate
    bool valid = false;
    std::uint64_t word = 0;
    int u = 0, v = 0, frame = 0;  // output position, frame ring slot
  };
  struct S1Reg {  // address and bank select
    bool valid = false;
    int frame = 0, u = 0, v = 0;
    std::int64_t due = 0;          // absolute period in which the window is read
    int x0 = 0, y0 = 0;            // first tap (floor of the coordinate)
    std::uint32_t ax = 0, ay = 0;  // UQ1.B weights of the second column / row
    unsigned inside = 0;           // bit 2*dy+dx: tap (dy, dx) inside the source
    int n_inside = 0;
  };
  struct OutBeat {
    Tdata data = 0;
    bool user = false, last = false, eof = false;
    std::uint32_t id = 0;
  };
  struct S2Reg {  // taps
    bool valid = false;
    Word tap[2][2] = {{0, 0}, {0, 0}};  // [dy][dx]
    std::uint32_t ax = 0, ay = 0;
    bool border_out = false;
    Word border = 0;
    OutBeat beat;
  };
  struct S3Reg {  // horizontal pass, UQ{P}.{B} per channel
    bool valid = false;
    std::uint32_t top[static_cast<std::size_t>(kChannels)] = {};
    std::uint32_t bot[static_cast<std::size_t>(kChannels)] = {};
    std::uint32_t ay = 0;
    bool border_out = false;
    Word border = 0;
    OutBeat beat;
  };
  struct S4Reg {  // output register
    bool valid = false;
    OutBeat beat;
  };

  void reset_state();
  void drive_outputs();
  void trace();
  void observe_ports();
  // AXI4-Lite
  void axil_step();
  std::uint32_t reg_read(std::uint32_t addr, std::uint8_t& resp) const;
  std::uint8_t reg_write(std::uint32_t addr, std::uint32_t data, std::uint8_t strb);
  void clear_counters();
  bool config_ok(const Config& c) const;
  // input side
  void input_step(bool in_acc, bool rows_pending, bool& sol);
  void row_beat(const InBeat& b);
  void pixel_beat(const InBeat& b);
  void gap_beat(const InBeat& b, bool from_hold, bool can_row, bool& sol);
  void frame_beat(const InBeat& b, bool from_hold, bool can_row, bool& sol);
  void drop_eol_beat(const InBeat& b, bool can_row, bool& sol);
  void start_frame(const InBeat& b, bool& sol);
  void start_row(int row, bool real, bool& sol);
  void border_step();
  void finish_row();
  void hold(const InBeat& b) {
    hold_valid_ = true;
    hold_ = b;
  }
  void drop_beat();
  void write_pixel(int col, Word value);
  void stream_error(std::uint32_t bits) {
    flags_ |= bits;
    ++stats_.stream_errors;
  }
  // output side
  bool row_due(std::int64_t t) const {
    if (fr_count_ == 0) return false;
    const Frame& f = frames_[static_cast<std::size_t>(fr_head_)];
    return f.base + iss_v_ + f.cfg.lat <= t;
  }
  void output_step(std::int64_t t_next, bool lut_acc, bool out_acc);
  void generator_step(bool room, std::int64_t t_next);
  void decode();
  void issue(std::int64_t t);
  /// One tap: the read port of RAM (row parity rp, column parity col & 1).
  Word read_bank(unsigned rp, std::size_t slot, int col) {
    const unsigned cp = static_cast<unsigned>(col) & 1u;
    return banks_[rp * 2u + cp].read(slot * half_cols_ + (static_cast<std::size_t>(col) >> 1));
  }
  // Invariant failures (cold paths, kept out of line so the per-clock code stays small).
  [[noreturn]] [[gnu::cold]] [[gnu::noinline]] void tag_mismatch(std::int64_t row_abs,
                                                                 std::size_t slot, int col) const;
  [[noreturn]] [[gnu::cold]] [[gnu::noinline]] void order_mismatch() const;
  void on_out_beat(const OutBeat& b);
  std::size_t slot_of(std::int64_t row_abs) const {
    const std::size_t pair = static_cast<std::size_t>(static_cast<std::uint64_t>(row_abs) >> 1);
    return slot_mask_ != 0 ? (pair & slot_mask_) : pair % half_rows_;
  }

  RtlParams params_;
  std::size_t half_rows_ = 0, half_cols_ = 0;
  std::size_t slot_mask_ = 0;  ///< half_rows_ - 1 if a power of two (the usual build), else 0
  std::uint64_t cycle_ = 0;
  RtlStats stats_;

  // Line buffer: banks_[rp * 2 + cp], tags per (row parity, slot).
  std::vector<BankRam<Word>> banks_;
  std::vector<std::int64_t> tag_row_[2];
  std::vector<int> tag_cols_[2];

  // Register file.
  Config shadow_, active_;
  bool enable_ = false, commit_pending_ = false;
  std::uint32_t flags_ = 0;
  bool aw_full_ = false, w_full_ = false, b_valid_ = false, r_valid_ = false;
  std::uint32_t aw_addr_ = 0, w_data_ = 0, r_data_ = 0;
  std::uint8_t w_strb_ = 0, b_resp_ = 0, r_resp_ = 0;

  // Row periods.
  std::int64_t t_abs_ = 0;            ///< current absolute row period
  std::uint64_t since_period_ = 0;    ///< clocks since the current period started
  std::uint64_t p_meas_ = 0;          ///< measured input line period (0 = none yet)
  std::uint64_t last_sol_cycle_ = 0;  ///< clock of the last real line start
  bool last_start_real_ = false;

  // Input side.
  In in_ = In::kWaitSof;
  bool in_frame_open_ = false;
  Config in_cfg_;
  Word in_border_ = 0;
  std::int64_t in_base_ = 0;
  int in_row_ = 0, in_col_ = 0;  ///< open row and its next column
  unsigned w_rp_ = 0;
  std::size_t w_slot_ = 0;
  bool fill_rest_ = false;       ///< the frame was cut: fill its remaining rows
  bool drop_eol_ = false;        ///< the row ended at in_width without TLAST: drop to TLAST
  bool hold_valid_ = false;      ///< a line-start beat waits here (TREADY low while full)
  InBeat hold_;
  bool drop_run_ = false;        ///< dropping beats while no frame is open
  bool last_frame_valid_ = false;
  std::uint32_t next_id_ = 0;
  std::uint64_t last_sof_cycle_ = 0;
  bool push_pending_ = false;    ///< frame descriptor written at the end of the clock
  Frame pending_frame_;

  bool mesh_acc_ = false;  ///< s_axis_mesh handshake at this edge

  // Frame descriptor FIFO (ring), fetch and issue positions.
  std::array<Frame, kMaxFrameFifoDepth> frames_{};
  int fr_head_ = 0, fr_count_ = 0;
  int fetch_off_ = 0, fetch_u_ = 0, fetch_v_ = 0;  ///< next LUT word: frame (offset), pixel
  int iss_u_ = 0, iss_v_ = 0;                      ///< next pixel to issue (head frame)
  int gen_off_ = 0;                                ///< frames the generator has started (from head)
  std::array<std::uint64_t, 16> sof_cycle_of_{};   ///< by frame id mod 16

  // Pipeline.
  Fifo<LutData> lut_fifo_;
  Fifo<OutBeat> out_fifo_;
  CoordGen<Precision> gen_;  ///< coordinate generator (idle when coord_source is kLutStream)
  S0Reg s0_;
  S1Reg s1_;
  S2Reg s2_;
  S3Reg s3_;
  S4Reg s4_;

  // Output-side bookkeeping (statistics only).
  bool out_in_line_ = false;
  std::uint64_t out_line_first_ = 0, out_frame_first_ = 0, last_out_sof_ = 0;
  bool seen_out_sof_ = false;

  // Trace.
  std::unique_ptr<VcdWriter> vcd_;
  std::array<int, 48> sig_{};
};

// =================================================================================================
// Implementation
// =================================================================================================

template <class Px, class P>
RtlCore<Px, P>::RtlCore(const RtlParams& params)
    : params_(params),
      lut_fifo_("lut_fifo", params.lut_fifo_depth),
      out_fifo_("out_fifo", params.out_fifo_depth),
      gen_(params.coord_source) {
  if (params.max_line_rows < 2)
    throw std::invalid_argument("RtlParams::max_line_rows must be >= 2");
  if (params.frame_fifo_depth < 1 || params.frame_fifo_depth > kMaxFrameFifoDepth)
    throw std::invalid_argument("RtlParams::frame_fifo_depth must be 1.." +
                                std::to_string(kMaxFrameFifoDepth));
  half_rows_ = static_cast<std::size_t>((params.max_line_rows + 1) / 2);
  half_cols_ = static_cast<std::size_t>((hw::kMaxWidth + 1) / 2);
  if ((half_rows_ & (half_rows_ - 1)) == 0) slot_mask_ = half_rows_ - 1;
  static const char* const kBankNames[4] = {"r0c0", "r0c1", "r1c0", "r1c1"};
  banks_.reserve(4);
  for (int b = 0; b < 4; ++b) banks_.emplace_back(kBankNames[b], half_rows_ * half_cols_);
  for (int rp = 0; rp < 2; ++rp) {
    tag_row_[rp].assign(half_rows_, -1);
    tag_cols_[rp].assign(half_rows_, 0);
  }
  shadow_.gen.fields.assign(static_cast<std::size_t>(gen_.field_count()), 0u);
  shadow_.gen.table.assign(static_cast<std::size_t>(gen_.table_entries()), 0u);
  reset_state();
  drive_outputs();
}

template <class Px, class P>
void RtlCore<Px, P>::reset_state() {
  stats_ = RtlStats();
  for (int rp = 0; rp < 2; ++rp) {
    std::fill(tag_row_[rp].begin(), tag_row_[rp].end(), -1);
    std::fill(tag_cols_[rp].begin(), tag_cols_[rp].end(), 0);
  }
  {
    const std::size_t nf = static_cast<std::size_t>(gen_.field_count());
    const std::size_t nt = static_cast<std::size_t>(gen_.table_entries());
    shadow_ = active_ = Config();
    shadow_.gen.fields.assign(nf, 0u);
    shadow_.gen.table.assign(nt, 0u);
    active_.gen = shadow_.gen;
  }
  gen_.reset();
  gen_off_ = 0;
  enable_ = commit_pending_ = false;
  flags_ = 0;
  aw_full_ = w_full_ = b_valid_ = r_valid_ = false;
  aw_addr_ = w_data_ = r_data_ = 0;
  w_strb_ = b_resp_ = r_resp_ = 0;
  t_abs_ = 0;
  since_period_ = p_meas_ = last_sol_cycle_ = 0;
  last_start_real_ = false;
  in_ = In::kWaitSof;
  in_frame_open_ = fill_rest_ = drop_eol_ = hold_valid_ = drop_run_ = false;
  last_frame_valid_ = push_pending_ = false;
  in_row_ = in_col_ = 0;
  next_id_ = 0;
  fr_head_ = fr_count_ = fetch_off_ = fetch_u_ = fetch_v_ = iss_u_ = iss_v_ = 0;
  lut_fifo_.reset();
  out_fifo_.reset();
  s0_ = S0Reg();
  s1_ = S1Reg();
  s2_ = S2Reg();
  s3_ = S3Reg();
  s4_ = S4Reg();
  out_in_line_ = seen_out_sof_ = false;
}

template <class Px, class P>
void RtlCore<Px, P>::tick() {
  if (vcd_) trace();
  if (!ap_rst_n) {
    reset_state();
    drive_outputs();
    ++cycle_;
    return;
  }
  // Handshakes at this edge: both sides saw the registered outputs of the previous edge.
  const bool in_acc = s_axis_video_tvalid && s_axis_video_tready;
  const bool lut_acc = s_axis_lut_tvalid && s_axis_lut_tready;
  mesh_acc_ = s_axis_mesh_tvalid && s_axis_mesh_tready;
  const bool out_acc = m_axis_video_tvalid && m_axis_video_tready;
  observe_ports();
  axil_step();

  const bool rows_pending = row_due(t_abs_);
  const bool frame_was_open = in_frame_open_;  // a frame completing now still owns this clock
  bool period_start = false;
  input_step(in_acc, rows_pending, period_start);
  // Blank period (vertical blanking or flush): one per measured line period.
  if (!period_start && !frame_was_open && p_meas_ > 0 && since_period_ + 1 >= p_meas_ &&
      !rows_pending)
    period_start = true;
  const std::int64_t t_next = t_abs_ + (period_start ? 1 : 0);
  output_step(t_next, lut_acc, out_acc);

  // Registers written at the end of the clock.
  t_abs_ = t_next;
  since_period_ = period_start ? 0 : since_period_ + 1;
  if (push_pending_) {
    const int tail = (fr_head_ + fr_count_) % params_.frame_fifo_depth;
    frames_[static_cast<std::size_t>(tail)] = pending_frame_;
    ++fr_count_;
    stats_.frame_fifo_hwm = std::max(stats_.frame_fifo_hwm, fr_count_);
    push_pending_ = false;
  }
  for (BankRam<Word>& b : banks_) b.end_cycle();
  ++stats_.cycles;
  drive_outputs();
  ++cycle_;
}

template <class Px, class P>
void RtlCore<Px, P>::observe_ports() {
  if (s_axis_video_tvalid && !s_axis_video_tready) ++stats_.in_stall_cycles;
  if (m_axis_video_tvalid && !m_axis_video_tready) ++stats_.out_backpressure_cycles;
  if (out_in_line_ && !m_axis_video_tvalid) ++stats_.out_line_bubbles;
}

template <class Px, class P>
void RtlCore<Px, P>::drive_outputs() {
  s_axis_video_tready = (enable_ && !hold_valid_) ? 1 : 0;
  s_axis_lut_tready =
      (params_.coord_source == CoordSource::kLutStream && !lut_fifo_.full()) ? 1 : 0;
  s_axis_mesh_tready = gen_.mesh_ready() ? 1 : 0;
  if (out_fifo_.empty()) {
    m_axis_video_tvalid = 0;
  } else {
    const OutBeat& b = out_fifo_.front();
    m_axis_video_tvalid = 1;
    m_axis_video_tdata = b.data;
    m_axis_video_tuser = b.user ? 1 : 0;
    m_axis_video_tlast = b.last ? 1 : 0;
  }
  s_axi_ctrl_awready = aw_full_ ? 0 : 1;
  s_axi_ctrl_wready = w_full_ ? 0 : 1;
  s_axi_ctrl_bvalid = b_valid_ ? 1 : 0;
  s_axi_ctrl_bresp = b_resp_;
  s_axi_ctrl_arready = r_valid_ ? 0 : 1;
  s_axi_ctrl_rvalid = r_valid_ ? 1 : 0;
  s_axi_ctrl_rdata = r_data_;
  s_axi_ctrl_rresp = r_resp_;
}

// ---- AXI4-Lite register file ----------------------------------------------------------------

template <class Px, class P>
void RtlCore<Px, P>::axil_step() {
  if (s_axi_ctrl_bvalid && s_axi_ctrl_bready) b_valid_ = false;
  if (s_axi_ctrl_rvalid && s_axi_ctrl_rready) r_valid_ = false;
  if (s_axi_ctrl_awvalid && s_axi_ctrl_awready) {
    aw_full_ = true;
    aw_addr_ = s_axi_ctrl_awaddr;
  }
  if (s_axi_ctrl_wvalid && s_axi_ctrl_wready) {
    w_full_ = true;
    w_data_ = s_axi_ctrl_wdata;
    w_strb_ = s_axi_ctrl_wstrb;
  }
  if (aw_full_ && w_full_ && !b_valid_) {
    b_resp_ = reg_write(aw_addr_, w_data_, w_strb_);
    b_valid_ = true;
    aw_full_ = w_full_ = false;
  }
  if (s_axi_ctrl_arvalid && s_axi_ctrl_arready) {
    r_data_ = reg_read(s_axi_ctrl_araddr, r_resp_);
    r_valid_ = true;
  }
}

template <class Px, class P>
std::uint32_t RtlCore<Px, P>::reg_read(std::uint32_t addr, std::uint8_t& resp) const {
  auto sat = [](std::uint64_t v) {
    return static_cast<std::uint32_t>(std::min<std::uint64_t>(v, 0xFFFFFFFFull));
  };
  auto cfg_field = [](const Config& c, std::uint32_t k) -> std::uint32_t {
    switch (k) {
      case 0: return static_cast<std::uint32_t>(c.in_w);
      case 1: return static_cast<std::uint32_t>(c.in_h);
      case 2: return static_cast<std::uint32_t>(c.out_w);
      case 3: return static_cast<std::uint32_t>(c.out_h);
      case 4: return static_cast<std::uint32_t>(c.rows);
      case 5: return static_cast<std::uint32_t>(c.lat);
      default: return c.border;
    }
  };
  resp = kRespOkay;
  if ((addr & 3u) == 0) {
    if (addr >= kRegInWidth && addr < kRegInWidth + 4u * kConfigRegs)
      return cfg_field(shadow_, (addr - kRegInWidth) / 4u);
    if (addr >= kRegActiveBase && addr < kRegActiveBase + 4u * kConfigRegs)
      return cfg_field(active_, (addr - kRegActiveBase) / 4u);
    const std::uint32_t n_gen = static_cast<std::uint32_t>(shadow_.gen.fields.size());
    const std::uint32_t n_tab = static_cast<std::uint32_t>(shadow_.gen.table.size());
    if (addr >= kRegGenBase && addr < kRegGenBase + 4u * n_gen)
      return shadow_.gen.fields[(addr - kRegGenBase) / 4u];
    if (addr >= kRegGenActiveBase && addr < kRegGenActiveBase + 4u * n_gen)
      return active_.gen.fields[(addr - kRegGenActiveBase) / 4u];
    if (addr >= kRegTableBase && addr < kRegTableBase + 4u * n_tab)
      return shadow_.gen.table[(addr - kRegTableBase) / 4u];
    switch (addr) {
      case kRegControl: return (enable_ ? kControlEnable : 0u) | (commit_pending_ ? kControlCommit : 0u);
      case kRegStatus: return flags_;
      case kRegMaxWidth: return static_cast<std::uint32_t>(hw::kMaxWidth);
      case kRegMaxHeight: return static_cast<std::uint32_t>(hw::kMaxHeight);
      case kRegMaxLineRows: return static_cast<std::uint32_t>(params_.max_line_rows);
      case kRegPixelFormat:
        return static_cast<std::uint32_t>(Px::kBits) | static_cast<std::uint32_t>(Px::kChannels) << 8;
      case kRegLutFormat:
        return static_cast<std::uint32_t>(Lut::kF) | static_cast<std::uint32_t>(Lut::kB) << 8 |
               static_cast<std::uint32_t>(Lut::kCoordBits) << 16;
      case kRegScheduleViolations: return sat(stats_.schedule_violations);
      case kRegOutsidePixels: return sat(stats_.outside_pixels);
      case kRegPartialPixels: return sat(stats_.partial_pixels);
      case kRegStreamErrors: return sat(stats_.stream_errors);
      case kRegInPixels: return sat(stats_.in_pixels);
      case kRegOutPixels: return sat(stats_.out_pixels);
      case kRegCycles: return sat(stats_.cycles);
      case kRegDroppedBeats: return sat(stats_.dropped_beats);
      case kRegFramesIn: return sat(stats_.frames_in);
      case kRegFramesOut: return sat(stats_.frames_out);
      case kRegReadsEarly: return sat(stats_.reads_not_written);
      case kRegReadsLate: return sat(stats_.reads_overwritten);
      case kRegInputStallCycles: return sat(stats_.in_stall_cycles);
      case kRegLatencyCycles: return sat(stats_.latency_last);
      case kRegLinePeriod: return sat(p_meas_);
      case kRegLineRowsHwm: return static_cast<std::uint32_t>(stats_.line_rows_hwm);
      case kRegLutFifoHwm: return static_cast<std::uint32_t>(lut_fifo_.high_water());
      case kRegOutFifoHwm: return static_cast<std::uint32_t>(out_fifo_.high_water());
      case kRegFrameFifoHwm: return static_cast<std::uint32_t>(stats_.frame_fifo_hwm);
      case kRegMeshRowsHwm: return static_cast<std::uint32_t>(stats_.mesh_rows_hwm);
      case kRegGenLatency: return static_cast<std::uint32_t>(gen_.latency());
      case kRegMeshUnderrun: return sat(stats_.mesh_underrun_cycles);
      case kRegMeshNodeWait: return sat(stats_.mesh_node_wait_cycles);
      case kRegMeshNodes: return sat(stats_.mesh_nodes);
      default: break;
    }
  }
  resp = kRespSlvErr;
  return 0;
}

template <class Px, class P>
std::uint8_t RtlCore<Px, P>::reg_write(std::uint32_t addr, std::uint32_t data, std::uint8_t strb) {
  std::uint32_t mask = 0;
  for (int b = 0; b < 4; ++b)
    if (strb & (1u << b)) mask |= 0xFFu << (8 * b);
  auto merge = [&](std::uint32_t old) { return (old & ~mask) | (data & mask); };
  if ((addr & 3u) != 0) return kRespSlvErr;
  if (addr >= kRegInWidth && addr < kRegInWidth + 4u * kConfigRegs) {
    constexpr std::uint32_t kDimMask = (1u << hw::kDimBits) - 1u;
    constexpr std::uint32_t kRowsMask = (1u << hw::kRowsBits) - 1u;
    constexpr std::uint32_t kWordMask =
        Px::kWordBits >= 32 ? 0xFFFFFFFFu : (1u << Px::kWordBits) - 1u;
    Config& c = shadow_;
    switch ((addr - kRegInWidth) / 4u) {
      case 0: c.in_w = static_cast<int>(merge(static_cast<std::uint32_t>(c.in_w)) & kDimMask); break;
      case 1: c.in_h = static_cast<int>(merge(static_cast<std::uint32_t>(c.in_h)) & kDimMask); break;
      case 2: c.out_w = static_cast<int>(merge(static_cast<std::uint32_t>(c.out_w)) & kDimMask); break;
      case 3: c.out_h = static_cast<int>(merge(static_cast<std::uint32_t>(c.out_h)) & kDimMask); break;
      case 4: c.rows = static_cast<int>(merge(static_cast<std::uint32_t>(c.rows)) & kRowsMask); break;
      case 5: c.lat = static_cast<int>(merge(static_cast<std::uint32_t>(c.lat)) & kDimMask); break;
      default: c.border = merge(c.border) & kWordMask; break;
    }
    return kRespOkay;
  }
  const std::uint32_t n_gen = static_cast<std::uint32_t>(shadow_.gen.fields.size());
  const std::uint32_t n_tab = static_cast<std::uint32_t>(shadow_.gen.table.size());
  if (addr >= kRegGenBase && addr < kRegGenBase + 4u * n_gen) {
    std::uint32_t& f = shadow_.gen.fields[(addr - kRegGenBase) / 4u];
    f = merge(f);
    return kRespOkay;
  }
  if (addr >= kRegTableBase && addr < kRegTableBase + 4u * n_tab) {
    std::uint32_t& e = shadow_.gen.table[(addr - kRegTableBase) / 4u];
    e = merge(e);
    return kRespOkay;
  }
  if (addr == kRegControl) {
    const std::uint32_t v = data & mask;
    if (mask & 0xFFu) {
      enable_ = (v & kControlEnable) != 0;
      if (v & kControlCommit) commit_pending_ = true;
      if (v & kControlClear) clear_counters();
    }
    return kRespOkay;
  }
  if (addr == kRegStatus) {
    flags_ &= ~(data & mask);
    return kRespOkay;
  }
  return kRespSlvErr;
}

template <class Px, class P>
void RtlCore<Px, P>::clear_counters() {
  stats_ = RtlStats();
  lut_fifo_.clear_high_water();
  out_fifo_.clear_high_water();
  stats_.frame_fifo_hwm = fr_count_;
}

template <class Px, class P>
bool RtlCore<Px, P>::config_ok(const Config& c) const {
  return c.in_w >= 2 && c.in_w <= hw::kMaxWidth && c.in_h >= 2 && c.in_h <= hw::kMaxHeight &&
         c.out_w >= 1 && c.out_w <= hw::kMaxWidth && c.out_h >= 1 && c.out_h <= hw::kMaxHeight &&
         c.rows >= 2 && c.rows <= params_.max_line_rows && c.lat <= hw::kMaxHeight;
}

// ---- input side -----------------------------------------------------------------------------

template <class Px, class P>
void RtlCore<Px, P>::input_step(bool in_acc, bool rows_pending, bool& sol) {
  InBeat port;
  if (in_acc) {
    ++stats_.in_beats;
    port.data = s_axis_video_tdata;
    port.user = s_axis_video_tuser != 0;
    port.last = s_axis_video_tlast != 0;
  }
  const bool can_row = !rows_pending;
  switch (in_) {
    case In::kRow:
      if (in_acc) row_beat(port);
      break;
    case In::kPad:
      border_step();
      if (in_acc) hold(port);
      break;
    case In::kFillRow:
      border_step();
      break;
    case In::kFillGap:
      if (can_row) {
        start_row(in_row_ + 1, false, sol);
        border_step();
      }
      break;
    case In::kGap:
      if (hold_valid_) gap_beat(hold_, true, can_row, sol);
      else if (in_acc) gap_beat(port, false, can_row, sol);
      break;
    case In::kWaitSof:
    case In::kDropFrame:
      if (hold_valid_) frame_beat(hold_, true, can_row, sol);
      else if (in_acc) frame_beat(port, false, can_row, sol);
      break;
    case In::kDropEol:
      if (in_acc) drop_eol_beat(port, can_row, sol);
      break;
  }
}

template <class Px, class P>
void RtlCore<Px, P>::row_beat(const InBeat& b) {
  if (b.user) {
    // SOF inside a line: this frame is cut here. Pad the line, fill the missing rows, then
    // start the new frame with the held SOF beat.
    stream_error(std::uint32_t{hw::kStatusSofUnexpected} |
                 (in_row_ < in_cfg_.in_h - 1 ? std::uint32_t{kStatusLinesMissing} : 0u));
    hold(b);
    fill_rest_ = true;
    in_ = In::kPad;
    return;
  }
  pixel_beat(b);
}

template <class Px, class P>
void RtlCore<Px, P>::pixel_beat(const InBeat& b) {
  const int c = in_col_;
  write_pixel(c, Pack::unpack(b.data));
  ++stats_.in_pixels;
  if (c == in_cfg_.in_w - 1) {
    if (!b.last) {
      stream_error(hw::kStatusEolMissing);
      drop_eol_ = true;
    }
    finish_row();
  } else if (b.last) {
    stream_error(hw::kStatusEolEarly);
    in_col_ = c + 1;
    in_ = In::kPad;
  } else {
    in_col_ = c + 1;
    in_ = In::kRow;
  }
}

template <class Px, class P>
void RtlCore<Px, P>::gap_beat(const InBeat& b, bool from_hold, bool can_row, bool& sol) {
  if (b.user) {
    // A SOF at a line start before in_height lines: fill the rest of the frame first.
    stream_error(kStatusLinesMissing);
    if (!from_hold) hold(b);
    fill_rest_ = true;
    in_ = In::kFillGap;
    return;
  }
  if (!can_row) {
    if (!from_hold) {
      hold(b);
      flags_ |= kStatusInputStalled;
      ++stats_.held_row_starts;
    }
    return;
  }
  if (from_hold) hold_valid_ = false;
  start_row(in_row_ + 1, true, sol);
  pixel_beat(b);
}

template <class Px, class P>
void RtlCore<Px, P>::frame_beat(const InBeat& b, bool from_hold, bool can_row, bool& sol) {
  if (!b.user) {
    if (from_hold) hold_valid_ = false;
    drop_beat();
    if (in_ == In::kWaitSof && !drop_run_) {
      // Classify the run of beats without a frame: right after a frame's last line (within two
      // line periods of its start) they are extra lines, otherwise a frame without its SOF.
      drop_run_ = true;
      const bool extra = last_frame_valid_ && cycle_ - last_sol_cycle_ < 2 * p_meas_;
      stream_error(extra ? std::uint32_t{kStatusLinesExtra} : std::uint32_t{hw::kStatusSofMissing});
    }
    return;
  }
  if (!can_row || fr_count_ >= params_.frame_fifo_depth || !enable_) {
    if (!from_hold) {
      hold(b);
      flags_ |= kStatusInputStalled;
      ++stats_.held_row_starts;
    }
    return;
  }
  if (from_hold) hold_valid_ = false;
  start_frame(b, sol);
}

template <class Px, class P>
void RtlCore<Px, P>::drop_eol_beat(const InBeat& b, bool can_row, bool& sol) {
  if (b.user) {
    drop_eol_ = false;
    if (in_frame_open_) {
      stream_error(kStatusLinesMissing);
      hold(b);
      fill_rest_ = true;
      in_ = In::kFillGap;
    } else {
      in_ = In::kWaitSof;
      frame_beat(b, false, can_row, sol);
    }
    return;
  }
  drop_beat();
  if (b.last) {
    drop_eol_ = false;
    in_ = in_frame_open_ ? In::kGap : In::kWaitSof;
  }
}

template <class Px, class P>
void RtlCore<Px, P>::drop_beat() {
  ++stats_.dropped_beats;
}

template <class Px, class P>
void RtlCore<Px, P>::start_frame(const InBeat& b, bool& sol) {
  drop_run_ = false;
  if (commit_pending_) {
    active_ = shadow_;
    commit_pending_ = false;
  }
  if (!config_ok(active_)) {
    flags_ |= hw::kStatusConfigError;
    drop_beat();
    in_ = In::kDropFrame;
    return;
  }
  in_cfg_ = active_;
  in_border_ = static_cast<Word>(active_.border);
  in_base_ = t_abs_ + 1;
  if (p_meas_ == 0) p_meas_ = static_cast<std::uint64_t>(std::max(in_cfg_.in_w, in_cfg_.out_w));
  pending_frame_.cfg = in_cfg_;
  pending_frame_.border = in_border_;
  pending_frame_.base = in_base_;
  pending_frame_.id = next_id_;
  sof_cycle_of_[next_id_ % sof_cycle_of_.size()] = cycle_;
  ++next_id_;
  push_pending_ = true;
  if (stats_.frames_in > 0) stats_.in_frame_period = cycle_ - last_sof_cycle_;
  last_sof_cycle_ = cycle_;
  ++stats_.frames_in;
  last_frame_valid_ = true;
  in_frame_open_ = true;
  fill_rest_ = drop_eol_ = false;
  start_row(0, true, sol);
  pixel_beat(b);
}

template <class Px, class P>
void RtlCore<Px, P>::start_row(int row, bool real, bool& sol) {
  sol = true;
  in_row_ = row;
  in_col_ = 0;
  const std::int64_t a = in_base_ + row;
  w_rp_ = static_cast<unsigned>(a & 1);
  w_slot_ = slot_of(a);
  tag_row_[w_rp_][w_slot_] = a;
  tag_cols_[w_rp_][w_slot_] = 0;
  if (real) {
    if (row > 0 && last_start_real_) p_meas_ = cycle_ - last_sol_cycle_;
    last_sol_cycle_ = cycle_;
  }
  last_start_real_ = real;
  in_ = real ? In::kRow : In::kFillRow;
}

template <class Px, class P>
void RtlCore<Px, P>::border_step() {
  write_pixel(in_col_, in_border_);
  if (++in_col_ == in_cfg_.in_w) finish_row();
}

template <class Px, class P>
void RtlCore<Px, P>::finish_row() {
  if (in_row_ == in_cfg_.in_h - 1) {
    in_frame_open_ = false;
    fill_rest_ = false;
    in_ = drop_eol_ ? In::kDropEol : In::kWaitSof;
  } else if (fill_rest_) {
    in_ = In::kFillGap;
  } else {
    in_ = drop_eol_ ? In::kDropEol : In::kGap;
  }
}

template <class Px, class P>
void RtlCore<Px, P>::write_pixel(int col, Word value) {
  const unsigned cp = static_cast<unsigned>(col) & 1u;
  banks_[w_rp_ * 2u + cp].write(w_slot_ * half_cols_ + (static_cast<std::size_t>(col) >> 1),
                                value);
  tag_cols_[w_rp_][w_slot_] = col + 1;
}

// ---- output side ----------------------------------------------------------------------------

template <class Px, class P>
void RtlCore<Px, P>::output_step(std::int64_t t_next, bool lut_acc, bool out_acc) {
  const bool gen_room = !lut_fifo_.full();  // registered "not full", as s_axis_lut_tready
  // Credit: one free output FIFO entry per beat in flight behind the issue stage.
  const int in_flight = (s2_.valid ? 1 : 0) + (s3_.valid ? 1 : 0) + (s4_.valid ? 1 : 0);
  const bool credit = out_fifo_.size() + in_flight < out_fifo_.depth();

  // Output FIFO -> m_axis_video.
  if (out_acc) {
    on_out_beat(out_fifo_.front());
    out_fifo_.pop();
  }
  // S4 -> output FIFO.
  if (s4_.valid) out_fifo_.push(s4_.beat);
  // S3 -> S4: vertical pass and the one rounding.
  s4_.valid = s3_.valid;
  if (s3_.valid) {
    std::uint32_t w = 0;
    for (int c = 0; c < kChannels; ++c)
      w |= lerp_round<kB>(s3_.top[c], s3_.bot[c], s3_.ay) << (c * Px::kBits);
    const Word px = s3_.border_out ? s3_.border : static_cast<Word>(w);
    s4_.beat = s3_.beat;
    s4_.beat.data = Pack::pack(px);
  }
  // S2 -> S3: horizontal pass.
  s3_.valid = s2_.valid;
  if (s2_.valid) {
    for (int c = 0; c < kChannels; ++c) {
      s3_.top[c] = lerp_exact<kB>(Pack::sample(s2_.tap[0][0], c), Pack::sample(s2_.tap[0][1], c),
                                  s2_.ax);
      s3_.bot[c] = lerp_exact<kB>(Pack::sample(s2_.tap[1][0], c), Pack::sample(s2_.tap[1][1], c),
                                  s2_.ax);
    }
    s3_.ay = s2_.ay;
    s3_.border_out = s2_.border_out;
    s3_.border = s2_.border;
    s3_.beat = s2_.beat;
  }
  // S1 -> S2: issue the bank reads once the window's row period has come.
  const bool issue_now = s1_.valid && s1_.due <= t_next && credit;
  s2_.valid = issue_now;
  if (issue_now) {
    issue(t_next);
  } else if (!s1_.valid && row_due(t_next)) {
    ++stats_.lut_starved_cycles;
  }
  // S0 -> S1: decode.
  if (!s1_.valid && s0_.valid) decode();
  // LUT FIFO -> S0, once the frame the word belongs to has started.
  if (!s0_.valid && !lut_fifo_.empty() && fetch_off_ < fr_count_) {
    const int slot = (fr_head_ + fetch_off_) % params_.frame_fifo_depth;
    const Config& c = frames_[static_cast<std::size_t>(slot)].cfg;
    s0_.valid = true;
    s0_.word = static_cast<std::uint64_t>(lut_fifo_.front());
    s0_.u = fetch_u_;
    s0_.v = fetch_v_;
    s0_.frame = slot;
    lut_fifo_.pop();
    if (++fetch_u_ == c.out_w) {
      fetch_u_ = 0;
      if (++fetch_v_ == c.out_h) {
        fetch_v_ = 0;
        ++fetch_off_;
      }
    }
  }
  // s_axis_lut -> LUT FIFO (TREADY was "not full").
  if (lut_acc) {
    lut_fifo_.push(s_axis_lut_tdata);
    ++stats_.lut_words;
  }
  if (params_.coord_source != CoordSource::kLutStream) generator_step(gen_room, t_next);
}

template <class Px, class P>
void RtlCore<Px, P>::generator_step(bool room, std::int64_t t_next) {
  // A frame starts in the generator once its descriptor exists and the previous frame has
  // entered the generator pipeline.
  if (!gen_.active() && gen_off_ < fr_count_) {
    const int slot = (fr_head_ + gen_off_) % params_.frame_fifo_depth;
    const Config& c = frames_[static_cast<std::size_t>(slot)].cfg;
    if (!gen_.start_frame({c.in_w, c.in_h, c.out_w, c.out_h}, c.gen))
      flags_ |= hw::kStatusConfigError;
    ++gen_off_;
  }
  const bool was_stalled_full = !room && !gen_.idle();
  std::uint64_t word = 0;
  if (mesh_acc_) ++stats_.mesh_nodes;
  if (gen_.step(room, mesh_acc_, s_axis_mesh_tdata, word)) {
    lut_fifo_.push(static_cast<LutData>(word));
    ++stats_.gen_words;
  } else if (was_stalled_full) {
    ++stats_.gen_stall_cycles;
  }
  stats_.mesh_rows_hwm = std::max(stats_.mesh_rows_hwm, gen_.rows_buffered());
  if (gen_.node_wait()) {
    ++stats_.mesh_node_wait_cycles;
    if (lut_fifo_.empty() && !s0_.valid && !s1_.valid && row_due(t_next)) {
      flags_ |= kStatusMeshUnderrun;
      ++stats_.mesh_underrun_cycles;
    }
  }
}

template <class Px, class P>
void RtlCore<Px, P>::decode() {
  const Frame& f = frames_[static_cast<std::size_t>(s0_.frame)];
  const std::int64_t xr = Lut::x_raw(s0_.word);
  const std::int64_t yr = Lut::y_raw(s0_.word);
  s1_.valid = true;
  s1_.frame = s0_.frame;
  s1_.u = s0_.u;
  s1_.v = s0_.v;
  s1_.due = f.base + s0_.v + f.cfg.lat;
  s1_.x0 = static_cast<int>(Lut::floor_pos(xr));
  s1_.y0 = static_cast<int>(Lut::floor_pos(yr));
  s1_.ax = Lut::weight(Lut::frac(xr));
  s1_.ay = Lut::weight(Lut::frac(yr));
  const unsigned row0 = s1_.y0 >= 0 && s1_.y0 < f.cfg.in_h;
  const unsigned row1 = s1_.y0 + 1 >= 0 && s1_.y0 + 1 < f.cfg.in_h;
  const unsigned col0 = s1_.x0 >= 0 && s1_.x0 < f.cfg.in_w;
  const unsigned col1 = s1_.x0 + 1 >= 0 && s1_.x0 + 1 < f.cfg.in_w;
  s1_.inside = (row0 & col0) | (row0 & col1) << 1 | (row1 & col0) << 2 | (row1 & col1) << 3;
  s1_.n_inside = static_cast<int>((row0 + row1) * (col0 + col1));
  s0_.valid = false;
}

template <class Px, class P>
void RtlCore<Px, P>::issue(std::int64_t t) {
  const Frame& f = frames_[static_cast<std::size_t>(s1_.frame)];
  const Config& c = f.cfg;
  if (s1_.u != iss_u_ || s1_.v != iss_v_ || s1_.frame != fr_head_) order_mismatch();
  bool late = false;
  const int n_inside = s1_.n_inside;
  int depth = 0;
  for (int dy = 0; dy < 2; ++dy) {
    const std::int64_t a = f.base + s1_.y0 + dy;  // absolute row of this tap row
    const std::int64_t distance = t - a;
    const unsigned row_taps = (s1_.inside >> (2 * dy)) & 3u;
    s2_.tap[dy][0] = s2_.tap[dy][1] = f.border;
    if (row_taps == 0) continue;
    const RowWindow win = row_window(distance, c.rows);
    if (win != RowWindow::kReadable) {
      late = true;
      const std::uint64_t taps = row_taps == 3u ? 2u : 1u;
      if (win == RowWindow::kNotWritten) stats_.reads_not_written += taps;
      else stats_.reads_overwritten += taps;
      continue;
    }
    // The rule allows the row: its slot must hold it, written at least up to the last tap.
    const std::size_t slot = slot_of(a);
    const unsigned rp = static_cast<unsigned>(a & 1);
    const int last_col = s1_.x0 + (row_taps == 1u ? 0 : 1);
    if (tag_row_[rp][slot] != a || last_col >= tag_cols_[rp][slot]) tag_mismatch(a, slot, last_col);
    if (row_taps & 1u) s2_.tap[dy][0] = read_bank(rp, slot, s1_.x0);
    if (row_taps & 2u) s2_.tap[dy][1] = read_bank(rp, slot, s1_.x0 + 1);
    depth = std::max(depth, static_cast<int>(distance) + 1);
  }
  if (late) {
    flags_ |= hw::kStatusScheduleViolation;
    ++stats_.schedule_violations;
  } else if (n_inside == 0) {
    flags_ |= hw::kStatusOutside;
    ++stats_.outside_pixels;
  } else {
    if (n_inside < 4) {
      flags_ |= hw::kStatusPartialBorder;
      ++stats_.partial_pixels;
    }
    stats_.line_rows_hwm = std::max(stats_.line_rows_hwm, depth);
  }
  s2_.ax = s1_.ax;
  s2_.ay = s1_.ay;
  s2_.border_out = late || n_inside == 0;
  s2_.border = f.border;
  s2_.beat.user = s1_.u == 0 && s1_.v == 0;
  s2_.beat.last = s1_.u == c.out_w - 1;
  s2_.beat.eof = s2_.beat.last && s1_.v == c.out_h - 1;
  s2_.beat.id = f.id;
  s1_.valid = false;
  if (++iss_u_ == c.out_w) {
    iss_u_ = 0;
    if (++iss_v_ == c.out_h) {
      iss_v_ = 0;
      fr_head_ = (fr_head_ + 1) % params_.frame_fifo_depth;
      --fr_count_;
      --fetch_off_;
      if (params_.coord_source != CoordSource::kLutStream) --gen_off_;
    }
  }
}


template <class Px, class P>
void RtlCore<Px, P>::tag_mismatch(std::int64_t row_abs, std::size_t slot, int col) const {
  const unsigned rp = static_cast<unsigned>(row_abs & 1);
  throw InvariantError("the window rule allowed row " + std::to_string(row_abs) + " column " +
                       std::to_string(col) + " but its slot holds row " +
                       std::to_string(tag_row_[rp][slot]) + " with " +
                       std::to_string(tag_cols_[rp][slot]) + " columns");
}

template <class Px, class P>
void RtlCore<Px, P>::order_mismatch() const {
  throw InvariantError("issue order: pixel (" + std::to_string(s1_.u) + ", " +
                       std::to_string(s1_.v) + ") is not the next one of the head frame");
}

template <class Px, class P>
void RtlCore<Px, P>::on_out_beat(const OutBeat& b) {
  ++stats_.out_pixels;
  if (b.user) {
    const std::uint64_t lat = cycle_ - sof_cycle_of_[b.id % sof_cycle_of_.size()];
    if (stats_.frames_out == 0 && !seen_out_sof_) stats_.latency_first = lat;
    stats_.latency_min = seen_out_sof_ ? std::min(stats_.latency_min, lat) : lat;
    stats_.latency_max = std::max(stats_.latency_max, lat);
    stats_.latency_last = lat;
    if (seen_out_sof_) stats_.out_frame_period = cycle_ - last_out_sof_;
    last_out_sof_ = cycle_;
    out_frame_first_ = cycle_;
    seen_out_sof_ = true;
  }
  if (!out_in_line_) {
    out_in_line_ = true;
    out_line_first_ = cycle_;
  }
  if (b.last) {
    out_in_line_ = false;
    stats_.out_line_span_max = std::max(stats_.out_line_span_max, cycle_ - out_line_first_ + 1);
  }
  if (b.eof) {
    ++stats_.frames_out;
    stats_.out_frame_span = cycle_ - out_frame_first_ + 1;
  }
}

// ---- trace ------------------------------------------------------------------------------------

template <class Px, class P>
void RtlCore<Px, P>::open_trace(const std::string& path) {
  vcd_.reset();
  auto w = std::make_unique<VcdWriter>(path, "ldc_core");
  int k = 0;
  auto add = [&](const char* name, int width) { sig_[static_cast<std::size_t>(k++)] = w->add(name, width); };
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
