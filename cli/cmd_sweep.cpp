// SPDX-License-Identifier: Apache-2.0
// `ldc sweep`: precision regression over word lengths -> CSV, JSON, PNG and the cheapest format.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "host/flows/generate.h"
#include "host/flows/sweep.h"
#include "host/util/error.h"

namespace ldc {
namespace cli {

namespace {

struct SweepArgs {
  std::string lens, map_x, map_y, mode = "lut", out, out_size, in_size, coord_frac, weight_bits,
                                  coef_bits;
  double alpha = -1, max_coord_error = -1, max_pixel_error = -1;
  int mesh_spacing = 1 << kDefaultMeshLog2;
  int poly_degree = hw::PolyFormatDefault::kMaxDegree;
  bool no_tangential = false, mesh_sampled = false;
  std::uint32_t border = 0, seed = 1;
  int threads = 0;
};

/// "A..B" or "A" -> [A, B].
BitRange parse_range(const std::string& text, const std::string& option) {
  try {
    const auto dots = text.find("..");
    std::size_t n1 = 0, n2 = 0;
    if (dots == std::string::npos) {
      const int v = std::stoi(text, &n1);
      if (n1 != text.size()) throw std::invalid_argument("junk");
      return BitRange{v, v};
    }
    const int a = std::stoi(text.substr(0, dots), &n1);
    const int b = std::stoi(text.substr(dots + 2), &n2);
    if (n1 != dots || n2 != text.size() - dots - 2 || b < a) throw std::invalid_argument("bad");
    return BitRange{a, b};
  } catch (const std::exception&) {
    throw Error(option + ": expected A..B (A <= B) or a single number, got '" + text + "'",
                Error::kUsage);
  }
}

int log2_of(int spacing) {
  for (int m = hw::kMeshMinLog2; m <= hw::kMeshMaxLog2; ++m)
    if ((1 << m) == spacing) return m;
  throw Error("--mesh-spacing " + std::to_string(spacing) + ": expected a power of two from " +
                  std::to_string(1 << hw::kMeshMinLog2) + " to " +
                  std::to_string(1 << hw::kMeshMaxLog2),
              Error::kUsage);
}

void run(const SweepArgs& a) {
  SweepRequest rq;
  GenerateRequest& g = rq.generate;
  if (!a.lens.empty()) g.lens_path = a.lens;
  if (!a.map_x.empty()) g.map_x = a.map_x;
  if (!a.map_y.empty()) g.map_y = a.map_y;
  g.mode = coord_mode_from_name(a.mode);
  if (!a.out_size.empty()) {
    const auto [w, h] = parse_size(a.out_size, "--out-size");
    g.geometry.width = w;
    g.geometry.height = h;
  }
  if (!a.in_size.empty()) {
    const auto [w, h] = parse_size(a.in_size, "--in-size");
    g.in_width = w;
    g.in_height = h;
  }
  if (a.alpha != -1) g.geometry.alpha = a.alpha;
  g.mesh_log2 = log2_of(a.mesh_spacing);
  g.mesh_sampled = a.mesh_sampled;
  g.poly_degree = a.poly_degree;
  g.tangential = !a.no_tangential;
  g.border = a.border;
  if (!a.coord_frac.empty()) rq.coord_frac = parse_range(a.coord_frac, "--coord-frac");
  if (!a.weight_bits.empty()) rq.weight_bits = parse_range(a.weight_bits, "--weight-bits");
  if (!a.coef_bits.empty()) rq.coef_bits = parse_range(a.coef_bits, "--coef-bits");
  if (a.max_coord_error >= 0) rq.max_coord_error = a.max_coord_error;
  if (a.max_pixel_error >= 0) rq.max_pixel_error = a.max_pixel_error;
  rq.image_seed = a.seed;
  rq.threads = a.threads;
  rq.progress = [&a](std::size_t done, std::size_t total, const SweepPoint& p) {
    if (!p.ran) {
      std::fprintf(stderr, "[%zu/%zu] %s F=%d B=%d coef=%d: failed: %s\n", done, total,
                   a.mode.c_str(), p.format.coord_frac_bits, p.format.weight_bits,
                   p.format.coef_frac_bits, p.failure.c_str());
      return;
    }
    std::fprintf(stderr,
                 "[%zu/%zu] %s F=%d B=%d coef=%d: coord max %.5f px, pixel max %.3f, %.3f %% not "
                 "correctly rounded%s\n",
                 done, total, a.mode.c_str(), p.format.coord_frac_bits, p.format.weight_bits,
                 p.format.coef_frac_bits, p.coord.stats.max, p.pixel.max_abs,
                 100.0 * p.pixel.frac_not_correctly_rounded, p.meets ? "" : "  (outside bounds)");
  };
  const SweepResult r = run_sweep(rq);
  write_sweep(r, a.out);
  std::cout << "ldc sweep: " << r.points.size() << " formats -> " << a.out
            << "/sweep.csv, sweep.json, sweep.png\n";
  // The verdict is printed once: as the error message when no format meets the bounds (exit 6).
  if (r.cheapest < 0 && (rq.max_coord_error || rq.max_pixel_error))
    throw Error(r.verdict, Error::kBound);
  std::cout << "  " << r.verdict << "\n";
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Precision sweep: run the quantized generator and the bit-accurate pixel datapath over word "
      "lengths; CSV, JSON, PNG plot and the cheapest format meeting the bounds");
  cmd->add_option("--lens", a->lens, "Lens file (as ldc generate)");
  cmd->add_option("--map-x", a->map_x, "External map x (lut and mesh modes)");
  cmd->add_option("--map-y", a->map_y, "External map y");
  cmd->add_option("--mode", a->mode, "lut | poly | radial | mesh")
      ->check(CLI::IsMember(enum_names(kCoordModeNames)))
      ->capture_default_str();
  cmd->add_option("--coord-frac", a->coord_frac,
                  "Coordinate fraction bits F, A..B (default 11; B = F unless --weight-bits)");
  cmd->add_option("--weight-bits", a->weight_bits, "Interpolation weight bits B, A..B (B <= F)");
  cmd->add_option("--coef-bits", a->coef_bits,
                  "Generator coefficient fraction bits, A..B (poly coefficients, radial table "
                  "entries, mesh offsets)");
  cmd->add_option("--max-coord-error", a->max_coord_error, "Bound on the max coordinate error, px");
  cmd->add_option("--max-pixel-error", a->max_pixel_error,
                  "Bound on the max pixel error against the f64 reference, grey levels");
  cmd->add_option("--out-size", a->out_size, "Output size WxH");
  cmd->add_option("--in-size", a->in_size, "Source size WxH (lens files without one)");
  cmd->add_option("--alpha", a->alpha, "Free scaling in [0,1] (as ldc generate)");
  cmd->add_option("--mesh-spacing", a->mesh_spacing, "mesh: node spacing, px")
      ->capture_default_str();
  cmd->add_flag("--mesh-sampled", a->mesh_sampled, "mesh: sampled instead of fitted nodes");
  cmd->add_option("--poly-degree", a->poly_degree, "poly: degree")->capture_default_str();
  cmd->add_flag("--no-tangential", a->no_tangential, "poly/radial: no tangential terms");
  cmd->add_option("--border", a->border, "Border value")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Formats swept in parallel (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the synthetic mono8 test frame")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Output directory")->required()->check(output_dir());
  cmd->callback([a]() { run(*a); });
}

}  // namespace cli
}  // namespace ldc
