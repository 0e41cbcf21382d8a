// SPDX-License-Identifier: Apache-2.0
// `ldc generate` as a library: lens or external map -> exact map -> LUT -> plan -> core.json + ROMs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backward_map.h"
#include "coord_modes.h"
#include "dense_map.h"
#include "fit_common.h"
#include "hls_model.h"
#include "ldc_config.h"
#include "lens_model.h"
#include "line_plan.h"
#include "lut.h"

namespace ldc {

/// core.json version. Version 1 covers every mode: a lut core is unchanged from the original
/// version 1 layout, and readers that predate the generator modes reject their "mode" clearly.
constexpr int kCoreFileVersion = 1;

/// Default --max-coord-error of the generator modes: a core whose quantized generator is worse
/// than this (px, against the exact map) is refused.
constexpr double kDefaultMaxCoordError = 0.125;
/// Default mesh spacing: nodes every 2^4 = 16 output pixels.
constexpr int kDefaultMeshLog2 = 4;

/// Everything `ldc generate` takes.
struct GenerateRequest {
  std::optional<std::string> lens_path;      ///< --lens (exclusive with map_x/map_y)
  std::optional<LensModel> lens_model;       ///< an in-memory lens instead of lens_path
  std::optional<LensKind> force_kind;        ///< --model fisheye|brown|radial
  std::optional<std::string> map_x, map_y;   ///< --map-x/--map-y external dense map
  std::optional<int> in_width, in_height;    ///< --in-size: source size (discorpy files, maps)
  Preset preset = Preset::kDefault;          ///< --precision
  GeometryOptions geometry;                  ///< --out-size, --alpha, --new-camera
  MapOptions map_options;                    ///< --clip
  std::uint32_t border = 0;                  ///< --border
  std::optional<PixelKind> pixel;            ///< --pixel: pin the pixel format
  // Coordinate generator (issue 3). Every field keeps a lut core exactly as before.
  CoordMode mode = CoordMode::kLut;           ///< --mode lut|poly|radial|mesh
  int poly_degree = hw::PolyFormatDefault::kMaxDegree;  ///< --poly-degree
  bool tangential = true;                     ///< --no-tangential: poly/radial without p1, p2
  int mesh_log2 = kDefaultMeshLog2;           ///< --mesh-spacing 2^m
  bool mesh_sampled = false;                  ///< --mesh-sampled: nodes sampled, not fitted
  int coef_frac_bits = 0;                     ///< --coef-bits; 0 = the mode's default
  double max_coord_error = kDefaultMaxCoordError;  ///< --max-coord-error (generator modes)
  /// ROM image formats of the coordinate data (mem, coe, mif, h, bin). Unset: a lut core writes
  /// lut.mem and lut.bin (the original set), a generator core every format.
  std::optional<std::vector<std::string>> rom_formats;
};

/// Reads the generator fields of a GenerateRequest from JSON (a vector recipe case or similar):
/// optional "mode", "poly_degree", "tangential", "mesh_spacing" (px, a power of two),
/// "mesh_sampled", "coef_frac_bits", "max_coord_error", "rom_formats". Absent keys keep `req`.
void apply_generate_options(const nlohmann::json& options, GenerateRequest& req);

/// A generated core, in memory.
struct GeneratedCore {
  nlohmann::json config;   ///< core.json contents (ROM hashes filled by write_core)
  DenseMap exact;          ///< the exact double-precision backward map
  QuantizedLut lut;
  LinePlan plan;
  int src_width = 0, src_height = 0;
  // Generator modes: the fitted registers and their report (empty for lut).
  CoordMode mode = CoordMode::kLut;
  GenFormat gen_format;
  RadialParams radial;  ///< poly, radial
  MeshParams mesh;      ///< mesh
  FitReport fit;
  std::vector<std::string> rom_formats;
};

/// The exact map of a request and where it came from (the first stage of build_core).
struct MapSource {
  DenseMap exact;
  int src_width = 0, src_height = 0;
  std::optional<LensModel> lens;           ///< lens sources
  std::optional<OutputGeometry> geometry;  ///< lens sources
  nlohmann::json source;                   ///< core.json "source"
};
MapSource prepare_map_source(const GenerateRequest& request);

/// Builds the core without writing anything. ldc::Error on bad input, a folding model, or a plan
/// that exceeds the compiled capacity.
GeneratedCore build_core(const GenerateRequest& request);

/// Writes the ROM files and core.json, each atomically, core.json last with the SHA-256 of every
/// file. lut: DIR/lut.mem ($readmemh) and DIR/lut.bin (little-endian words), plus lut.coe/.mif/.h
/// when asked for. poly/radial/mesh: regs.{mem,coe,mif,h,bin} (the register words in map order),
/// table.* (radial) or mesh.* (mesh), regmap.json and regmap.h.
void write_core(GeneratedCore& core, const std::string& out_dir);

/// A core read back from core.json, ROMs verified against their SHA-256. For a generator mode
/// `lut` is the generator's output (the HLS generator run in C simulation on the ROM contents).
struct LoadedCore {
  nlohmann::json config;
  std::string path;        ///< core.json path
  QuantizedLut lut;
  CoreRegisters regs;
  std::optional<PixelKind> pixel;  ///< pinned pixel format, if any
  int src_width = 0, src_height = 0;
  CoordMode mode = CoordMode::kLut;
  GenFormat gen_format;
  RadialParams radial;  ///< poly, radial
  MeshParams mesh;      ///< mesh
};
LoadedCore load_core(const std::string& core_json_path);

/// Recomputes the exact map a loaded core was generated from (embedded lens + geometry, or the
/// external map files, verified by hash).
DenseMap exact_map_of(const LoadedCore& core);

/// "WxH" -> (w, h); ldc::Error(kUsage) naming the option otherwise.
std::pair<int, int> parse_size(const std::string& text, const std::string& option);

}  // namespace ldc
