// SPDX-License-Identifier: Apache-2.0
// Register maps and coefficient ROM files (host/regmap, core_config): the documented layout, JSON
// and C-header round trips, register ROM words, every ROM format ldc generate writes parsed back to
// the same bits, load_core rebuilding the same LUT, and tamper detection.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "host/artifacts/rom_files.h"
#include "host/flows/generate.h"
#include "host/hw/regmap.h"
#include "host/lens/lens_model.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

RadialParams sample_params() {
  RadialParams p;
  p.cu = 245632;  // 959.5 in Q13.8
  p.cv = 138112;  // 539.5
  p.gx = p.gy = 122880;
  p.shx = p.shy = 11;
  p.s_limit = 16000000;
  p.q1 = -4096;
  p.q2 = 77;
  p.fx = p.fy = 2283520;
  p.ox = 982528;
  p.oy = -1025;
  p.coef = {4194304, -1526000, 640000, -3, 0};
  return p;
}

CoreRegisterValues sample_core() {
  return CoreRegisterValues{1920, 1080, 1920, 1080, 40, 22, 16};
}

TEST(Regmap, PolyLayout) {
  const RadialParams p = sample_params();
  const RegisterMap m = generator_register_map(
      CoordMode::kPoly, default_gen_format(CoordMode::kPoly, Preset::kDefault), sample_core(), &p,
      nullptr);
  ASSERT_EQ(m.fields.size(), 25u);  // 7 core + 13 evaluator + 5 coefficients
  EXPECT_EQ(m.fields[0].name, "in_width");
  EXPECT_EQ(m.fields[0].offset, 0x10u);
  EXPECT_EQ(m.fields[0].qformat, "U12");
  const RegField& cu = m.field("cu");
  EXPECT_EQ(cu.offset, 0x2Cu);
  EXPECT_EQ(cu.width, 21);
  EXPECT_EQ(cu.qformat, "Q13.8");
  EXPECT_TRUE(cu.is_signed);
  EXPECT_EQ(cu.value, 245632);
  EXPECT_EQ(cu.reset, 0);
  EXPECT_EQ(m.field("gx").qformat, "UQ1.17");
  EXPECT_EQ(m.field("s_limit").qformat, "UQ3.24");
  EXPECT_EQ(m.field("fx").qformat, "UQ13.11");
  EXPECT_EQ(m.field("oy").qformat, "Q14.10");
  EXPECT_EQ(m.field("c0").offset, 0x60u);
  EXPECT_EQ(m.field("c0").qformat, "Q4.22");
  EXPECT_EQ(m.field("c4").offset, 0x70u);
  EXPECT_TRUE(m.memories.empty());
}

TEST(Regmap, RadialTableAndMeshStream) {
  RadialParams p = sample_params();
  const RegisterMap r = generator_register_map(
      CoordMode::kRadial, default_gen_format(CoordMode::kRadial, Preset::kDefault), sample_core(),
      &p, nullptr);
  EXPECT_EQ(r.fields.size(), 20u);
  ASSERT_EQ(r.memories.size(), 1u);
  EXPECT_EQ(r.memories[0].offset, 0x1000u);
  EXPECT_EQ(r.memories[0].depth, 257);
  EXPECT_EQ(r.memories[0].qformat, "Q3.21");
  MeshParams mesh;
  mesh.log2_spacing = 4;
  mesh.cols = 121;
  mesh.rows = 69;
  const RegisterMap g = generator_register_map(
      CoordMode::kMesh, default_gen_format(CoordMode::kMesh, Preset::kDefault), sample_core(),
      nullptr, &mesh);
  ASSERT_EQ(g.fields.size(), 8u);
  EXPECT_EQ(g.field("log2_spacing").offset, 0x2Cu);
  EXPECT_EQ(g.field("log2_spacing").value, 4);
  EXPECT_NE(g.stream.find("36-bit node words, row-major, 69 rows of 121 nodes"), std::string::npos)
      << g.stream;
  EXPECT_NE(g.stream.find("Q12.6"), std::string::npos);
}

TEST(Regmap, JsonRoundTripAndStrictReader) {
  const RadialParams p = sample_params();
  const RegisterMap m = generator_register_map(
      CoordMode::kRadial, default_gen_format(CoordMode::kRadial, Preset::kDefault), sample_core(),
      &p, nullptr);
  const json doc = regmap_to_json(m);
  const RegisterMap back = regmap_from_json(json::parse(doc.dump()), "test");
  ASSERT_EQ(back.fields.size(), m.fields.size());
  for (std::size_t i = 0; i < m.fields.size(); ++i) {
    EXPECT_EQ(back.fields[i].name, m.fields[i].name);
    EXPECT_EQ(back.fields[i].offset, m.fields[i].offset);
    EXPECT_EQ(back.fields[i].width, m.fields[i].width);
    EXPECT_EQ(back.fields[i].frac_bits, m.fields[i].frac_bits);
    EXPECT_EQ(back.fields[i].is_signed, m.fields[i].is_signed);
    EXPECT_EQ(back.fields[i].value, m.fields[i].value);
  }
  EXPECT_EQ(back.memories.at(0).depth, 257);
  json bad = doc;
  bad["version"] = 2;
  EXPECT_THROW(regmap_from_json(bad, "test"), Error);
  bad = doc;
  bad["fields"][7]["qformat"] = "Q12.9";
  EXPECT_THROW(regmap_from_json(bad, "test"), Error);
  bad = doc;
  bad["fields"][7]["value"] = 1 << 21;  // cu does not hold 2^21
  EXPECT_THROW(regmap_from_json(bad, "test"), Error);
}

/// Every "#define NAME VALUE" of a C header.
// Plain string scanning (std::regex trips GCC 12 -Wmaybe-uninitialized in the sanitizer build).
std::map<std::string, std::uint64_t> defines(const std::string& text) {
  std::map<std::string, std::uint64_t> d;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream t(line);
    std::string directive, name, value, rest;
    if (!(t >> directive >> name >> value) || directive != "#define" || (t >> rest)) continue;
    if (value.size() < 2 || value.back() != 'u') continue;
    value.pop_back();
    const bool hex = value.rfind("0x", 0) == 0;
    const std::string digits = hex ? value.substr(2) : value;
    if (digits.empty() ||
        digits.find_first_not_of(hex ? "0123456789abcdef" : "0123456789") != std::string::npos)
      continue;
    d[name] = std::stoull(digits, nullptr, hex ? 16 : 10);
  }
  return d;
}

TEST(Regmap, CHeaderHasEveryFieldWithItsBitPattern) {
  const RadialParams p = sample_params();
  const RegisterMap m = generator_register_map(
      CoordMode::kPoly, default_gen_format(CoordMode::kPoly, Preset::kDefault), sample_core(), &p,
      nullptr);
  const std::string h = regmap_to_c_header(m);
  EXPECT_NE(h.find("/* cu: Q13.8, evaluator centre x (output principal point) */\n"
                   "#define LDC_POLY_CU_OFFSET 0x002cu\n"
                   "#define LDC_POLY_CU_WIDTH 21u\n"
                   "#define LDC_POLY_CU_FRAC_BITS 8u\n"
                   "#define LDC_POLY_CU_SIGNED 1u\n"
                   "#define LDC_POLY_CU_RESET 0x00000000u\n"
                   "#define LDC_POLY_CU_VALUE 0x0003bf80u\n"),
            std::string::npos)
      << h;
  // oy = -1025 in a 24-bit field: 0xfffbff.
  EXPECT_NE(h.find("#define LDC_POLY_OY_VALUE 0x00fffbffu\n"), std::string::npos);
  const auto d = defines(h);
  for (const RegField& f : m.fields) {
    const std::string p2 = "LDC_POLY_" + [&] {
      std::string u = f.name;
      for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      return u;
    }();
    EXPECT_EQ(d.at(p2 + "_OFFSET"), f.offset) << f.name;
    EXPECT_EQ(d.at(p2 + "_WIDTH"), static_cast<std::uint64_t>(f.width)) << f.name;
    EXPECT_EQ(d.at(p2 + "_VALUE"),
              static_cast<std::uint64_t>(f.value) & ((std::uint64_t{1} << f.width) - 1))
        << f.name;
  }
}

TEST(Regmap, RegisterWordsRoundTripWithSignExtension) {
  const RadialParams p = sample_params();
  const GenFormat f = default_gen_format(CoordMode::kPoly, Preset::kDefault);
  const RegisterMap m = generator_register_map(CoordMode::kPoly, f, sample_core(), &p, nullptr);
  const std::vector<std::uint64_t> words = regmap_words(m);
  EXPECT_EQ(words[m.fields.size() - 4], 0x3e8b710u);  // c1 = -1526000 in 26 bits
  RegisterMap back = generator_register_map(CoordMode::kPoly, f, CoreRegisterValues{}, &p, nullptr);
  regmap_load_words(back, words);
  const RadialParams q = radial_params_of(back, f);
  EXPECT_EQ(q.oy, -1025);
  EXPECT_EQ(q.q1, -4096);
  EXPECT_EQ(q.coef, p.coef);
  EXPECT_EQ(core_values_of(back).line_rows, 40);
  std::vector<std::uint64_t> bad = words;
  bad[0] |= 1u << 12;  // above in_width's 12 bits
  EXPECT_THROW(regmap_load_words(back, bad), Error);
}

// ----- files written by ldc generate
// --------------------------------------------------------------

std::string lens_json_path(const fs::path& dir, const std::string& model) {
  fs::create_directories(dir);
  const std::string path = (dir / "lens.json").string();
  const std::string body =
      model == "fisheye"
          ? R"({"format": "ldc-lens", "version": 1, "model": "fisheye", "direction": "undistorted_to_distorted",
               "image_size": [96, 72], "camera_matrix": {"fx": 36.0, "fy": 36.0, "cx": 47.5, "cy": 35.5},
               "distortion": {"k1": -0.013, "k2": 0.0011, "k3": -0.0017, "k4": 0.0003}})"
          : R"({"format": "ldc-lens", "version": 1, "model": "brown", "direction": "undistorted_to_distorted",
               "image_size": [96, 72], "camera_matrix": {"fx": 80.0, "fy": 80.0, "cx": 47.5, "cy": 35.5},
               "distortion": {"k1": -0.32, "k2": 0.09, "p1": 0.001, "p2": -0.0015, "k3": 0.0}})";
  atomic_write_text(path, body);
  return path;
}

/// Parses rom_to_c_header's array back.
std::vector<std::uint64_t> c_array_words(const std::string& text) {
  std::vector<std::uint64_t> w;
  const std::size_t open = text.find("] = {");
  const std::size_t close = text.find("};", open);
  const std::string body = text.substr(open, close - open);
  // Every "0x<hex>[u|ull]," entry.
  for (std::size_t at = body.find("0x"); at != std::string::npos; at = body.find("0x", at)) {
    const std::size_t first = at + 2;
    std::size_t end = body.find_first_not_of("0123456789abcdef", first);
    if (end == std::string::npos || end == first) break;
    const std::string digits = body.substr(first, end - first);
    if (body.compare(end, 3, "ull") == 0)
      end += 3;
    else if (body.compare(end, 1, "u") == 0)
      end += 1;
    if (end < body.size() && body[end] == ',') w.push_back(std::stoull(digits, nullptr, 16));
    at = end;
  }
  return w;
}

/// Every ROM listed in core.json, parsed back from its file, equals the binary ROM.
void expect_roms_agree(const fs::path& dir, const json& config, std::size_t want_files) {
  std::map<std::string, std::vector<std::uint64_t>> bins;
  std::map<std::string, int> bits;
  for (const json& r : config.at("roms"))
    if (r.at("format") == "binary-le") {
      const std::string name = r.at("name");
      bits[name] = r.at("bits");
      bins[name] =
          read_rom_file((dir / r.at("file").get<std::string>()).string(), bits[name]).words;
    }
  std::size_t checked = 0;
  for (const json& r : config.at("roms")) {
    const std::string name = r.at("name"), format = r.at("format");
    const fs::path file = dir / r.at("file").get<std::string>();
    ASSERT_TRUE(fs::exists(file)) << file;
    ++checked;
    if (format == "ldc-regmap" || format == "c-regmap" || format == "binary-le") continue;
    const std::vector<std::uint64_t> words =
        format == "c-header" ? c_array_words(read_file_text(file.string()))
                             : read_rom_file(file.string(), bits.at(name)).words;
    EXPECT_EQ(words, bins.at(name)) << file;
  }
  EXPECT_EQ(checked, want_files);
}

class GeneratedFiles : public ::testing::TestWithParam<const char*> {};

TEST_P(GeneratedFiles, EveryFormatParsesBackToTheSameBits) {
  const std::string mode = GetParam();
  const fs::path dir = fs::path(LDC_BINARY_DIR) / "test_regmap" / mode;
  fs::remove_all(dir);
  GenerateRequest req;
  req.lens_path = lens_json_path(dir / "in", mode == std::string("radial") ? "fisheye" : "brown");
  if (mode == std::string("radial")) req.geometry.camera = CameraMatrix{30, 30, 47.5, 35.5};
  req.mode = coord_mode_from_name(mode);
  req.mesh_log2 = 3;
  req.pixel = PixelKind::kMono8;
  GeneratedCore core = build_core(req);
  write_core(core, dir.string());
  const json config = json::parse(read_file_text((dir / "core.json").string()));
  // regs.* (5 formats) + table.* or mesh.* (5) + regmap.json + regmap.h.
  expect_roms_agree(dir, config, mode == std::string("poly") ? 7u : 12u);
  // The register ROM holds regmap.json's values in map order.
  const RegisterMap map =
      regmap_from_json(json::parse(read_file_text((dir / "regmap.json").string())), "regmap.json");
  const std::vector<std::uint64_t> regs = read_rom_file((dir / "regs.mem").string(), 32).words;
  EXPECT_EQ(regs, regmap_words(map));
  for (const RegField& f : map.fields)
    EXPECT_EQ(config.at("coord_generator").at("registers").at(f.name).get<std::int64_t>(), f.value);
  // regmap.h carries the same values.
  const auto d = defines(read_file_text((dir / "regmap.h").string()));
  EXPECT_EQ(d.size(), map.fields.size() * 6 + map.memories.size() * 5);
  // load_core rebuilds the generator's LUT from the ROMs, bit for bit.
  const LoadedCore loaded = load_core((dir / "core.json").string());
  EXPECT_EQ(loaded.mode, req.mode);
  EXPECT_EQ(loaded.lut.x, core.lut.x);
  EXPECT_EQ(loaded.lut.y, core.lut.y);
  EXPECT_EQ(loaded.regs.line_rows, core.plan.line_rows);
}

INSTANTIATE_TEST_SUITE_P(Modes, GeneratedFiles, ::testing::Values("poly", "radial", "mesh"));

// One owner of the default ROM set (artifacts/core_file.h): the library and `ldc generate` both
// write every format unless asked for fewer; the golden vectors ask for mem + bin.
TEST(GeneratedFiles, LutCoreWritesTheDefaultRomSetUnlessAsked) {
  const fs::path dir = fs::path(LDC_BINARY_DIR) / "test_regmap" / "lut";
  fs::remove_all(dir);
  EXPECT_EQ(default_rom_formats(), (std::vector<std::string>{"mem", "coe", "mif", "h", "bin"}));
  GenerateRequest req;
  req.lens_path = lens_json_path(dir / "in", "brown");
  GeneratedCore core = build_core(req);
  write_core(core, (dir / "all").string());
  json config = json::parse(read_file_text((dir / "all" / "core.json").string()));
  EXPECT_FALSE(config.contains("coord_generator"));
  expect_roms_agree(dir / "all", config, 5u);
  req.rom_formats = std::vector<std::string>{"mem", "bin"};
  core = build_core(req);
  write_core(core, (dir / "two").string());
  config = json::parse(read_file_text((dir / "two" / "core.json").string()));
  EXPECT_EQ(config.at("roms").size(), 2u);
  EXPECT_FALSE(fs::exists(dir / "two" / "lut.coe"));
}

TEST(GeneratedFiles, LoadCoreDetectsTamperedRegisters) {
  const fs::path dir = fs::path(LDC_BINARY_DIR) / "test_regmap" / "tamper";
  fs::remove_all(dir);
  GenerateRequest req;
  req.lens_path = lens_json_path(dir / "in", "brown");
  req.mode = CoordMode::kPoly;
  GeneratedCore core = build_core(req);
  write_core(core, dir.string());
  std::vector<std::uint8_t> bytes = read_file_bytes((dir / "regs.bin").string());
  bytes[4 * 8] ^= 1;  // cu
  atomic_write_bytes((dir / "regs.bin").string(), bytes);
  try {
    load_core((dir / "core.json").string());
    ADD_FAILURE() << "a modified regs.bin must be rejected";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not match core.json"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ldc
