// SPDX-License-Identifier: Apache-2.0
// core.json: versioned description of a generated core (sizes, formats, N, L, ROM hashes).
#include "core_config.h"

#include <cmath>
#include <filesystem>

#include "error.h"
#include "external_map.h"
#include "file_util.h"
#include "fit_mesh.h"
#include "fit_poly.h"
#include "fit_radial.h"
#include "ldc_config.h"
#include "lens_io.h"
#include "regmap.h"
#include "rom_files.h"
#include "sha256.h"

namespace ldc {
namespace fs = std::filesystem;
using nlohmann::json;

std::pair<int, int> parse_size(const std::string& text, const std::string& option) {
  const auto x = text.find_first_of("xX");
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t n1 = 0, n2 = 0;
    const int w = std::stoi(text.substr(0, x), &n1);
    const int h = std::stoi(text.substr(x + 1), &n2);
    if (n1 != x || n2 != text.size() - x - 1 || w < 1 || h < 1) throw std::invalid_argument("bad");
    return {w, h};
  } catch (const std::exception&) {
    throw Error(option + ": expected WxH with positive integers, got '" + text + "'", Error::kUsage);
  }
}

namespace {

json camera_json(const CameraMatrix& k) {
  return json{{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}};
}

CameraMatrix camera_from(const json& j) {
  return CameraMatrix{j.at("fx").get<double>(), j.at("fy").get<double>(), j.at("cx").get<double>(),
                      j.at("cy").get<double>()};
}

json format_json(const LutFormatInfo& f) {
  return json{{"coord_int_bits", f.int_bits},
              {"coord_frac_bits", f.frac_bits},
              {"weight_bits", f.weight_bits},
              {"coord_bits", f.coord_bits},
              {"word_bits", f.word_bits},
              {"outside_code", f.outside_raw},
              {"layout", "x = bits[" + std::to_string(f.coord_bits - 1) + ":0], y = bits[" +
                             std::to_string(f.word_bits - 1) + ":" + std::to_string(f.coord_bits) +
                             "], each signed two's complement Q" + std::to_string(f.int_bits) +
                             "." + std::to_string(f.frac_bits) + " source pixels"}};
}


const std::vector<std::string>& all_rom_formats() {
  static const std::vector<std::string> kAll = {"mem", "coe", "mif", "h", "bin"};
  return kAll;
}

bool has_format(const std::vector<std::string>& formats, const std::string& f) {
  for (const std::string& x : formats)
    if (x == f) return true;
  return false;
}

std::string rom_format_name(const std::string& ext) {
  if (ext == "mem") return "readmemh";
  if (ext == "coe") return "coe";
  if (ext == "mif") return "mif";
  if (ext == "h") return "c-header";
  return "binary-le";
}

// Writes `rom` as DIR/<base>.<ext> for each format (bin always) and returns the "roms" entries.
json write_rom_set(const std::string& dir, const std::string& base, const RomImage& rom,
                   const std::vector<std::string>& formats) {
  json entries = json::array();
  for (const std::string& ext : all_rom_formats()) {
    if (ext != "bin" && !has_format(formats, ext)) continue;
    const std::string file = base + "." + ext;
    const std::string path = (fs::path(dir) / file).string();
    std::string sha;
    if (ext == "bin") {
      const std::vector<std::uint8_t> bytes = rom_to_bin(rom);
      atomic_write_bytes(path, bytes);
      sha = sha256_hex(bytes);
    } else {
      const std::string text = ext == "mem"   ? rom_to_mem(rom)
                               : ext == "coe" ? rom_to_coe(rom)
                               : ext == "mif" ? rom_to_mif(rom)
                                              : rom_to_c_header(rom, rom.name);
      atomic_write_text(path, text);
      sha = sha256_hex_string(text);
    }
    json e{{"name", base}, {"file", file}, {"format", rom_format_name(ext)},
           {"words", rom.words.size()}, {"bits", rom.bits}, {"sha256", sha}};
    if (ext == "bin") e["bytes_per_word"] = (rom.bits + 7) / 8;
    entries.push_back(e);
  }
  return entries;
}

void check_rom_formats(const std::vector<std::string>& formats) {
  for (const std::string& f : formats)
    if (!has_format(all_rom_formats(), f))
      throw Error("unknown ROM format '" + f + "' (expected mem, coe, mif, h or bin)",
                  Error::kUsage);
}

CoreRegisterValues core_values(const GeneratedCore& core, std::uint32_t border) {
  CoreRegisterValues c;
  c.in_width = core.src_width;
  c.in_height = core.src_height;
  c.out_width = core.lut.width;
  c.out_height = core.lut.height;
  c.line_rows = core.plan.line_rows;
  c.latency_rows = core.plan.latency_rows;
  c.border = border;
  return c;
}

RegisterMap register_map_of(const GeneratedCore& core, std::uint32_t border) {
  return generator_register_map(core.mode, core.gen_format, core_values(core, border),
                                &core.radial, &core.mesh);
}

json widths_json(CoordMode mode, int coef_frac) {
  if (mode == CoordMode::kMesh) {
    const MeshWidths w = mesh_widths(coef_frac);
    return json{{"offset_int_bits", w.offset_int}, {"offset_frac_bits", w.offset_frac},
                {"node_bits", w.node_bits}, {"weight_frac_bits", w.weight_frac},
                {"min_log2_spacing", w.min_log2}, {"max_log2_spacing", w.max_log2},
                {"max_cols", w.max_cols}, {"buffer_rows", w.buffer_rows}};
  }
  const RadialWidths w = radial_widths(mode, coef_frac);
  json j{{"centre", "Q" + std::to_string(w.centre_int) + "." + std::to_string(w.centre_frac)},
         {"gain", "UQ1." + std::to_string(w.gain_bits - 1)},
         {"shift_bits", w.shift_bits},
         {"norm", "Q" + std::to_string(w.norm_int) + "." + std::to_string(w.norm_frac)},
         {"s", "UQ" + std::to_string(w.s_int) + "." + std::to_string(w.s_frac)},
         {"tangential", "Q" + std::to_string(w.tang_int) + "." + std::to_string(w.tang_frac)},
         {"basis", "Q" + std::to_string(w.basis_int) + "." + std::to_string(w.basis_frac)},
         {"displacement", "Q" + std::to_string(w.disp_int) + "." + std::to_string(w.disp_frac)},
         {"scale", "UQ" + std::to_string(w.scale_int) + "." + std::to_string(w.scale_frac)},
         {"offset", "Q" + std::to_string(w.offset_int) + "." + std::to_string(w.offset_frac)},
         {"tangential_terms", w.tangential}};
  if (mode == CoordMode::kPoly) {
    j["coefficient"] = "Q" + std::to_string(w.coef_int) + "." + std::to_string(w.coef_frac);
    j["max_degree"] = w.max_degree;
  } else {
    j["table_entry"] = "Q" + std::to_string(w.table_int) + "." + std::to_string(w.table_frac);
    j["table_entries"] = w.entries;
    j["table_log2_intervals"] = w.table_log2;
    j["interpolation_fraction_bits"] = w.interp_frac;
  }
  return j;
}

json fit_json(const FitReport& r, double bound) {
  return json{{"max_coord_error_px", r.quantized.stats.max},
              {"mean_coord_error_px", r.quantized.stats.mean},
              {"worst_u", r.quantized.stats.worst_u},
              {"worst_v", r.quantized.stats.worst_v},
              {"pixels_compared", r.quantized.stats.count},
              {"outside_mismatch", r.quantized.outside_mismatch},
              {"bound_px", bound},
              {"unquantized_max_px", r.fit_max},
              {"unquantized_mean_px", r.fit_mean},
              {"used_pixels", r.used_pixels},
              {"fit_samples", r.samples},
              {"minimax_iterations", r.iterations},
              {"kept_iteration", r.best_iteration},
              {"notes", r.notes}};
}

json cost_json(const ModeCost& c) {
  json mults = json::array();
  for (const MultiplierCost& m : c.multipliers)
    mults.push_back(json{{"stage", m.stage}, {"a_bits", m.a_bits}, {"b_bits", m.b_bits},
                         {"count", m.count}, {"dsp48", m.dsp48}});
  return json{{"map_bits", c.map_bits}, {"onchip_bits", c.onchip_bits}, {"bram18", c.bram18},
              {"dsp48", c.dsp48}, {"multipliers", mults}};
}

// Fits the generator of req.mode to core.exact and fills core.lut with its bit-accurate output.
void fit_generator(GeneratedCore& core, const GenerateRequest& req, const LensModel* lens,
                   const OutputGeometry* geo) {
  core.gen_format = default_gen_format(req.mode, req.preset);
  if (req.coef_frac_bits != 0) core.gen_format.coef_frac_bits = req.coef_frac_bits;
  check_generator_compiled(req.mode, core.gen_format);
  const int w = core.src_width, h = core.src_height;
  if ((req.mode == CoordMode::kPoly || req.mode == CoordMode::kRadial) && lens == nullptr)
    throw Error("--mode " + coord_mode_name(req.mode) +
                    " fits a radial evaluator to a lens model: give --lens (an external map has "
                    "no radial structure; use --mode mesh)",
                Error::kUsage);
  switch (req.mode) {
    case CoordMode::kLut:
      break;
    case CoordMode::kPoly: {
      PolyFitOptions po;
      po.degree = req.poly_degree;
      po.tangential = req.tangential;
      const PolyModel m = fit_poly_model(core.exact, evaluator_input_camera(*lens), geo->camera,
                                         w, h, po);
      RadialFit f = quantize_poly(m, core.exact, core.gen_format, req.max_coord_error);
      core.radial = f.params;
      core.lut = std::move(f.lut);
      core.fit = f.report;
      break;
    }
    case CoordMode::kRadial: {
      RadialFitOptions ro;
      ro.tangential = req.tangential;
      const RadialModel m = fit_radial_model(core.exact, evaluator_input_camera(*lens),
                                             geo->camera, w, h, ro);
      RadialFit f = quantize_radial(m, core.exact, core.gen_format, req.max_coord_error);
      core.radial = f.params;
      core.lut = std::move(f.lut);
      core.fit = f.report;
      break;
    }
    case CoordMode::kMesh: {
      MeshFitOptions mo;
      mo.log2_spacing = req.mesh_log2;
      mo.fitted = !req.mesh_sampled;
      if (lens != nullptr) {
        const LensModel l = *lens;
        const CameraMatrix k = geo->camera;
        mo.exact_at = [l, k](double u, double v, double* x, double* y) {
          return distort_point(l, (u - k.cx) / k.fx, (v - k.cy) / k.fy, x, y);
        };
      }
      const MeshModel m = fit_mesh_model(core.exact, w, h, mo);
      MeshFit f = quantize_mesh(m, core.exact, core.gen_format, req.max_coord_error);
      core.mesh = f.params;
      core.lut = std::move(f.lut);
      core.fit = f.report;
      break;
    }
  }
}

}  // namespace

void apply_generate_options(const json& o, GenerateRequest& req) {
  try {
    if (o.contains("mode")) req.mode = coord_mode_from_name(o.at("mode").get<std::string>());
    if (o.contains("poly_degree")) req.poly_degree = o.at("poly_degree").get<int>();
    if (o.contains("tangential")) req.tangential = o.at("tangential").get<bool>();
    if (o.contains("mesh_spacing")) {
      const int sp = o.at("mesh_spacing").get<int>();
      int m = 0;
      while ((1 << m) < sp && m < 30) ++m;
      if ((1 << m) != sp)
        throw Error("mesh_spacing " + std::to_string(sp) + " is not a power of two", Error::kUsage);
      req.mesh_log2 = m;
    }
    if (o.contains("mesh_sampled")) req.mesh_sampled = o.at("mesh_sampled").get<bool>();
    if (o.contains("coef_frac_bits")) req.coef_frac_bits = o.at("coef_frac_bits").get<int>();
    if (o.contains("max_coord_error")) req.max_coord_error = o.at("max_coord_error").get<double>();
    if (o.contains("rom_formats")) {
      req.rom_formats = o.at("rom_formats").get<std::vector<std::string>>();
      check_rom_formats(*req.rom_formats);
    }
  } catch (const json::exception& e) {
    throw Error(std::string("generator options: ") + e.what(), Error::kInput);
  }
}

MapSource prepare_map_source(const GenerateRequest& req) {
  MapSource ms;
  if ((req.lens_path || req.lens_model) && (req.map_x || req.map_y))
    throw Error("give either --lens or --map-x/--map-y, not both", Error::kUsage);
  if (req.lens_path && req.lens_model)
    throw Error("internal: both a lens file and an in-memory lens model", Error::kUsage);
  if (req.lens_path || req.lens_model) {
    LensModel lens = req.lens_model ? *req.lens_model : load_lens(*req.lens_path, req.force_kind);
    const std::string origin = req.lens_path ? *req.lens_path : std::string("lens model");
    if (req.in_width) {
      lens.image_width = *req.in_width;
      lens.image_height = *req.in_height;
    }
    if (lens.image_width <= 0 || lens.image_height <= 0)
      throw Error(origin + ": the lens file does not give the image size; pass --in-size WxH",
                  Error::kUsage);
    const OutputGeometry geo = make_output_geometry(lens, req.geometry);
    ms.exact = compute_backward_map(lens, geo, req.map_options);
    ms.src_width = lens.image_width;
    ms.src_height = lens.image_height;
    ms.source = json{{"kind", "lens"},
                     {"lens", lens_to_json(lens)},
                     {"lens_file", req.lens_path ? fs::path(*req.lens_path).filename().string()
                                                 : std::string("(in memory)")},
                     {"geometry", {{"width", geo.width}, {"height", geo.height},
                                   {"camera", camera_json(geo.camera)}}},
                     {"clip", req.map_options.clip_invalid}};
    ms.lens = lens;
    ms.geometry = geo;
  } else if (req.map_x && req.map_y) {
    ms.exact = load_external_map(*req.map_x, *req.map_y);
    ms.src_width = req.in_width ? *req.in_width : ms.exact.width;
    ms.src_height = req.in_height ? *req.in_height : ms.exact.height;
    ms.source = json{{"kind", "external_map"},
                     {"map_x", fs::absolute(*req.map_x).lexically_normal().string()},
                     {"map_y", fs::absolute(*req.map_y).lexically_normal().string()},
                     {"map_x_sha256", sha256_hex_file(*req.map_x)},
                     {"map_y_sha256", sha256_hex_file(*req.map_y)}};
  } else {
    throw Error("give --lens FILE, or both --map-x FILE and --map-y FILE", Error::kUsage);
  }
  return ms;
}

GeneratedCore build_core(const GenerateRequest& req) {
  GeneratedCore core;
  MapSource ms = prepare_map_source(req);
  core.exact = std::move(ms.exact);
  core.src_width = ms.src_width;
  core.src_height = ms.src_height;
  const json source = ms.source;
  const std::optional<LensModel>& used_lens = ms.lens;
  const std::optional<OutputGeometry>& used_geo = ms.geometry;

  core.mode = req.mode;
  if (req.rom_formats) check_rom_formats(*req.rom_formats);
  core.rom_formats = req.rom_formats ? *req.rom_formats
                     : req.mode == CoordMode::kLut ? std::vector<std::string>{"mem", "bin"}
                                                   : all_rom_formats();
  if (req.mode == CoordMode::kLut) {
    core.lut = quantize_map(core.exact, req.preset, core.src_width, core.src_height);
  } else {
    fit_generator(core, req, used_lens ? &*used_lens : nullptr, used_geo ? &*used_geo : nullptr);
  }
  core.plan = plan_line_buffer(core.lut, core.src_width, core.src_height);
  check_capacity(core.plan);

  const LutFormatInfo& fmt = core.lut.format;
  const std::int64_t lut_bits = static_cast<std::int64_t>(core.lut.size()) * fmt.word_bits;
  json memory{{"lut_bits", lut_bits}, {"lut_bits_per_pixel", fmt.word_bits}};
  if (req.pixel) {
    const int bpp = pixel_bits(*req.pixel) * pixel_channels(*req.pixel);
    memory["line_buffer_bits"] = core.plan.buffer_bits(bpp, hw::kMaxWidth);
    memory["line_buffer_bits_at_input_width"] = core.plan.buffer_bits(bpp, core.src_width);
  } else {
    memory["line_buffer_bits_per_sample_bit"] = core.plan.buffer_bits(1, hw::kMaxWidth);
    memory["line_buffer_bits_per_sample_bit_at_input_width"] =
        core.plan.buffer_bits(1, core.src_width);
  }
  core.config = json{
      {"format", "ldc-core"},
      {"version", kCoreFileVersion},
      {"mode", coord_mode_name(req.mode)},
      {"precision", preset_name(req.preset)},
      {"pixel_format", req.pixel ? json(pixel_kind_name(*req.pixel)) : json(nullptr)},
      {"input", {{"width", core.src_width}, {"height", core.src_height}}},
      {"output", {{"width", core.lut.width}, {"height", core.lut.height}}},
      {"border", req.border},
      {"lut_format", format_json(fmt)},
      {"line_buffer",
       {{"rows", core.plan.line_rows},
        {"latency_rows", core.plan.latency_rows},
        {"max_row_span", core.plan.max_row_span},
        {"row_setting_n", core.plan.row_for_n},
        {"row_setting_l", core.plan.row_for_l},
        {"capacity_rows", hw::kMaxLineRows}}},
      {"schedule",
       {{"period_rows", core.plan.period_rows},
        {"period_cols", core.plan.period_cols},
        {"cycles_per_frame", core.plan.cycles_per_frame()}}},
      {"memory", memory},
      {"hw", {{"max_width", hw::kMaxWidth}, {"max_height", hw::kMaxHeight},
              {"max_line_rows", hw::kMaxLineRows}}},
      {"source", source},
      {"generator", "ldc 0.1.0"}};
  if (req.mode == CoordMode::kLut) return core;

  // Generator modes: the fitted registers, the fit's report and the cost estimate.
  const int log2 = req.mode == CoordMode::kMesh ? core.mesh.log2_spacing : 0;
  const ModeCost cost = generator_cost(req.mode, core.gen_format, core.lut.width, core.lut.height,
                                       log2);
  core.config["memory"]["map_bits"] = cost.map_bits;
  core.config["memory"]["full_lut_bits"] = lut_bits;
  core.config["memory"]["generator_onchip_bits"] = cost.onchip_bits;
  json gen{{"mode", coord_mode_name(req.mode)},
           {"coef_frac_bits", core.gen_format.coef_frac_bits},
           {"widths", widths_json(req.mode, core.gen_format.coef_frac_bits)},
           {"fit", fit_json(core.fit, req.max_coord_error)},
           {"cost", cost_json(cost)}};
  if (req.mode == CoordMode::kPoly) {
    gen["degree"] = req.poly_degree;
    gen["tangential_fitted"] = req.tangential;
  } else if (req.mode == CoordMode::kRadial) {
    gen["tangential_fitted"] = req.tangential;
  } else {
    gen["log2_spacing"] = core.mesh.log2_spacing;
    gen["spacing"] = 1 << core.mesh.log2_spacing;
    gen["cols"] = core.mesh.cols;
    gen["rows"] = core.mesh.rows;
    gen["nodes_fitted"] = !req.mesh_sampled;
  }
  json regs = json::object();
  for (const RegField& f : register_map_of(core, req.border).fields) regs[f.name] = f.value;
  gen["registers"] = regs;
  core.config["coord_generator"] = gen;
  return core;
}

void write_core(GeneratedCore& core, const std::string& out_dir) {
  make_directories(out_dir);
  if (core.mode == CoordMode::kLut) {
    RomImage rom;
    rom.bits = core.lut.format.word_bits;
    rom.words = lut_words(core.lut);
    rom.name = "lut";
    const std::string mem_text = rom_to_mem(rom);
    const std::vector<std::uint8_t> bin = rom_to_bin(rom);
    atomic_write_text((fs::path(out_dir) / "lut.mem").string(), mem_text);
    atomic_write_bytes((fs::path(out_dir) / "lut.bin").string(), bin);
    core.config["roms"] = json::array(
        {json{{"name", "lut"}, {"file", "lut.mem"}, {"format", "readmemh"}, {"words", rom.words.size()},
              {"bits", rom.bits}, {"sha256", sha256_hex_string(mem_text)}},
         json{{"name", "lut"}, {"file", "lut.bin"}, {"format", "binary-le"},
              {"words", rom.words.size()}, {"bits", rom.bits}, {"bytes_per_word", (rom.bits + 7) / 8},
              {"sha256", sha256_hex(bin)}}});
    std::vector<std::string> extra;
    for (const std::string& f : core.rom_formats)
      if (f != "mem" && f != "bin") extra.push_back(f);
    if (!extra.empty())
      for (const json& e : write_rom_set(out_dir, "lut", rom, extra))
        if (e.at("format") != "binary-le") core.config["roms"].push_back(e);
    atomic_write_text((fs::path(out_dir) / "core.json").string(), core.config.dump(2) + "\n");
    return;
  }
  const std::uint32_t border = core.config.at("border").get<std::uint32_t>();
  const RegisterMap map = register_map_of(core, border);
  const std::string mode = coord_mode_name(core.mode);
  json roms = json::array();
  RomImage regs;
  regs.bits = 32;
  regs.words = regmap_words(map);
  regs.name = "ldc_" + mode + "_regs";
  for (const json& e : write_rom_set(out_dir, "regs", regs, core.rom_formats)) roms.push_back(e);
  if (core.mode == CoordMode::kRadial) {
    const RegMemory& mem = map.memories.at(0);
    RomImage table;
    table.bits = mem.width;
    table.name = "ldc_radial_table";
    for (const std::int64_t v : core.radial.table)
      table.words.push_back(static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << mem.width) - 1));
    for (const json& e : write_rom_set(out_dir, "table", table, core.rom_formats)) roms.push_back(e);
  } else if (core.mode == CoordMode::kMesh) {
    const MeshWidths w = mesh_widths(core.gen_format.coef_frac_bits);
    RomImage nodes;
    nodes.bits = w.node_bits;
    nodes.name = "ldc_mesh_nodes";
    nodes.words = mesh_node_words(core.mesh, w);
    for (const json& e : write_rom_set(out_dir, "mesh", nodes, core.rom_formats)) roms.push_back(e);
  }
  const std::string map_text = regmap_to_json(map).dump(2) + "\n";
  const std::string map_header = regmap_to_c_header(map);
  atomic_write_text((fs::path(out_dir) / "regmap.json").string(), map_text);
  atomic_write_text((fs::path(out_dir) / "regmap.h").string(), map_header);
  roms.push_back(json{{"name", "regmap"}, {"file", "regmap.json"}, {"format", "ldc-regmap"},
                      {"sha256", sha256_hex_string(map_text)}});
  roms.push_back(json{{"name", "regmap"}, {"file", "regmap.h"}, {"format", "c-regmap"},
                      {"sha256", sha256_hex_string(map_header)}});
  core.config["roms"] = roms;
  atomic_write_text((fs::path(out_dir) / "core.json").string(), core.config.dump(2) + "\n");
}

namespace {

// The verified contents of the binary ROM `name` listed in core.json.
RomImage load_bin_rom(const json& c, const std::string& path, const std::string& name, int bits) {
  const json* entry = nullptr;
  for (const json& r : c.at("roms"))
    if (r.at("name") == name && r.at("format") == "binary-le") entry = &r;
  if (!entry) throw Error(path + ": no binary '" + name + "' ROM listed under \"roms\"", Error::kInput);
  const std::string rom_path =
      (fs::path(path).parent_path() / entry->at("file").get<std::string>()).string();
  const std::vector<std::uint8_t> bytes = read_file_bytes(rom_path);
  const std::string sha = sha256_hex(bytes);
  if (sha != entry->at("sha256").get<std::string>())
    throw Error(rom_path + ": SHA-256 " + sha + " does not match core.json (" +
                entry->at("sha256").get<std::string>() + "): the ROM was modified", Error::kInput);
  try {
    return rom_from_bin(bytes, bits);
  } catch (const Error& e) {
    throw Error(rom_path + ": " + e.what(), Error::kInput);
  }
}

// Generator core: registers from regs.bin (checked against core.json), tables/nodes from their
// ROMs, then the generator in C simulation.
void load_generator(LoadedCore& core, const json& c, const std::string& path, Preset preset) {
  const json& g = c.at("coord_generator");
  core.gen_format = default_gen_format(core.mode, preset);
  core.gen_format.coef_frac_bits = g.at("coef_frac_bits").get<int>();
  if (!generator_compiled(core.mode, core.gen_format))
    throw Error(path + ": this ldc has no " + coord_mode_name(core.mode) + " generator with " +
                std::to_string(core.gen_format.coef_frac_bits) + " coefficient fraction bits",
                Error::kInput);
  RegisterMap map = generator_register_map(core.mode, core.gen_format, CoreRegisterValues{},
                                           &core.radial, &core.mesh);
  regmap_load_words(map, load_bin_rom(c, path, "regs", 32).words);
  for (const RegField& f : map.fields)
    if (!g.at("registers").contains(f.name) ||
        g.at("registers").at(f.name).get<std::int64_t>() != f.value)
      throw Error(path + ": register '" + f.name + "' of regs.bin (" + std::to_string(f.value) +
                  ") does not match core.json", Error::kInput);
  const CoreRegisterValues cv = core_values_of(map);
  if (cv.in_width != core.src_width || cv.in_height != core.src_height ||
      cv.line_rows != core.regs.line_rows || cv.latency_rows != core.regs.latency_rows)
    throw Error(path + ": registers of regs.bin contradict core.json's sizes or line buffer",
                Error::kInput);
  if (core.mode == CoordMode::kMesh) {
    core.mesh = mesh_params_of(map);
    const MeshWidths w = mesh_widths(core.gen_format.coef_frac_bits);
    mesh_nodes_from_words(load_bin_rom(c, path, "mesh", w.node_bits).words, w, core.mesh);
    bool ok = true;
    core.lut = run_mesh_generator(core.mesh, core.gen_format, &ok);
    if (!ok)
      throw Error(path + ": mesh log2 spacing " + std::to_string(core.mesh.log2_spacing) +
                  " is outside the generator's range", Error::kInput);
    return;
  }
  core.radial = radial_params_of(map, core.gen_format);
  if (core.mode == CoordMode::kRadial) {
    const RadialWidths w = radial_widths(CoordMode::kRadial, core.gen_format.coef_frac_bits);
    const int bits = w.table_int + w.table_frac;
    const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
    for (const std::uint64_t v : load_bin_rom(c, path, "table", bits).words)
      core.radial.table.push_back(static_cast<std::int64_t>(v ^ sign) - static_cast<std::int64_t>(sign));
    core.lut = run_radial_generator(core.radial, core.gen_format);
  } else {
    core.lut = run_poly_generator(core.radial, core.gen_format);
  }
}

}  // namespace

LoadedCore load_core(const std::string& path) {
  LoadedCore core;
  core.path = path;
  try {
    core.config = json::parse(read_file_text(path));
  } catch (const json::parse_error& e) {
    throw Error(path + ": not valid JSON: " + e.what(), Error::kInput);
  }
  const json& c = core.config;
  try {
    if (c.value("format", "") != "ldc-core")
      throw Error(path + ": not an ldc core file (\"format\" is not \"ldc-core\")", Error::kInput);
    const int version = c.at("version").get<int>();
    if (version != kCoreFileVersion)
      throw Error(path + ": core file version " + std::to_string(version) +
                  " is not supported (this ldc reads version " +
                  std::to_string(kCoreFileVersion) + ")", Error::kInput);
    const std::string mode = c.at("mode").get<std::string>();
    if (mode != "lut" && mode != "poly" && mode != "radial" && mode != "mesh")
      throw Error(path + ": mode '" + mode + "' is not supported by this ldc", Error::kInput);
    core.mode = coord_mode_from_name(mode);
    const Preset preset = preset_from_name(c.at("precision").get<std::string>());
    const LutFormatInfo fmt = lut_format(preset);
    if (c.at("lut_format").at("word_bits").get<int>() != fmt.word_bits ||
        c.at("lut_format").at("coord_frac_bits").get<int>() != fmt.frac_bits)
      throw Error(path + ": LUT format does not match this build's '" + preset_name(preset) +
                  "' preset (hls/ldc_config.h changed since the core was generated?)",
                  Error::kInput);
    core.src_width = c.at("input").at("width").get<int>();
    core.src_height = c.at("input").at("height").get<int>();
    const int ow = c.at("output").at("width").get<int>();
    const int oh = c.at("output").at("height").get<int>();
    core.regs.line_rows = c.at("line_buffer").at("rows").get<int>();
    core.regs.latency_rows = c.at("line_buffer").at("latency_rows").get<int>();
    core.regs.border = c.at("border").get<std::uint32_t>();
    if (!c.at("pixel_format").is_null())
      core.pixel = pixel_kind_from_name(c.at("pixel_format").get<std::string>());
    if (core.mode != CoordMode::kLut) {
      load_generator(core, c, path, preset);
      if (core.lut.width != ow || core.lut.height != oh)
        throw Error(path + ": generator registers give a " + std::to_string(core.lut.width) + "x" +
                    std::to_string(core.lut.height) + " output, core.json says " +
                    std::to_string(ow) + "x" + std::to_string(oh), Error::kInput);
      return core;
    }
    const fs::path dir = fs::path(path).parent_path();
    const json* bin_rom = nullptr;
    for (const json& r : c.at("roms"))
      if (r.at("format") == "binary-le") bin_rom = &r;
    if (!bin_rom) throw Error(path + ": no binary LUT ROM listed under \"roms\"", Error::kInput);
    const std::string rom_path = (dir / bin_rom->at("file").get<std::string>()).string();
    const std::vector<std::uint8_t> bytes = read_file_bytes(rom_path);
    const std::string sha = sha256_hex(bytes);
    if (sha != bin_rom->at("sha256").get<std::string>())
      throw Error(rom_path + ": SHA-256 " + sha + " does not match core.json (" +
                  bin_rom->at("sha256").get<std::string>() + "): the ROM was modified",
                  Error::kInput);
    const RomImage rom = rom_from_bin(bytes, fmt.word_bits);
    core.lut = lut_from_words(rom.words, ow, oh, preset);
  } catch (const json::exception& e) {
    throw Error(path + ": malformed core file: " + e.what(), Error::kInput);
  }
  return core;
}

DenseMap exact_map_of(const LoadedCore& core) {
  const json& src = core.config.at("source");
  const std::string kind = src.at("kind").get<std::string>();
  if (kind == "lens") {
    const LensModel lens = lens_from_json(src.at("lens"), core.path + " (embedded lens)");
    OutputGeometry geo;
    geo.width = src.at("geometry").at("width").get<int>();
    geo.height = src.at("geometry").at("height").get<int>();
    geo.camera = camera_from(src.at("geometry").at("camera"));
    MapOptions mo;
    mo.clip_invalid = src.value("clip", false);
    return compute_backward_map(lens, geo, mo);
  }
  const std::string mx = src.at("map_x").get<std::string>();
  const std::string my = src.at("map_y").get<std::string>();
  if (sha256_hex_file(mx) != src.at("map_x_sha256").get<std::string>() ||
      sha256_hex_file(my) != src.at("map_y_sha256").get<std::string>())
    throw Error(core.path + ": external map files changed since the core was generated (" + mx +
                ", " + my + ")", Error::kInput);
  return load_external_map(mx, my);
}

}  // namespace ldc
