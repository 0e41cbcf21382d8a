// SPDX-License-Identifier: Apache-2.0
// Golden vectors (vectors/): manifest integrity, byte-identical regeneration, and both the HLS
// core and the cycle-level RTL model reproducing every expected output with zero differing pixels.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "host/flows/generate.h"
#include "host/flows/vectors.h"
#include "host/sim/hls_model.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"
#include "host/util/sha256.h"
#include "rtl_model/rtl_runner.h"

namespace ldc {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kVectors = fs::path(LDC_SOURCE_DIR) / "vectors";

json manifest() {
  return json::parse(read_file_text((kVectors / "manifest.json").string()));
}

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  const json m = manifest();  // keep the document alive while iterating it
  for (const auto& n : m.at("cases")) names.push_back(n.get<std::string>());
  return names;
}

TEST(GoldenVectors, ManifestMatchesCommittedFiles) {
  const json m = manifest();
  ASSERT_EQ(m.at("format"), "ldc-vectors");
  ASSERT_EQ(m.at("version"), kVectorFormatVersion);
  EXPECT_EQ(m.at("recipe_sha256"), sha256_hex_file((kVectors / "recipe.json").string()));
  std::size_t n = 0;
  for (const auto& [rel, sha] : m.at("files").items()) {
    EXPECT_EQ(sha256_hex_file((kVectors / rel).string()), sha.get<std::string>()) << rel;
    ++n;
  }
  EXPECT_GE(n, 11u * 9u);
}

TEST(GoldenVectors, RegenerationIsByteIdentical) {
  const fs::path out = fs::path(LDC_BINARY_DIR) / "vectors_regen";
  fs::remove_all(out);
  generate_vectors((kVectors / "recipe.json").string(), out.string());
  const json committed = manifest();
  const json regen = json::parse(read_file_text((out / "manifest.json").string()));
  std::size_t differing = 0;
  for (const auto& [rel, sha] : committed.at("files").items()) {
    ASSERT_TRUE(regen.at("files").contains(rel)) << rel << " not regenerated";
    if (regen.at("files").at(rel) != sha) {
      ++differing;
      ADD_FAILURE() << rel << " differs after regeneration (" << regen.at("files").at(rel)
                    << " vs committed " << sha << ")";
    }
  }
  EXPECT_EQ(regen.at("files").size(), committed.at("files").size());
  EXPECT_EQ(differing, 0u);
}

class VectorCase : public ::testing::TestWithParam<std::string> {};

using Runner = HlsRun (*)(const cv::Mat&, PixelKind, const QuantizedLut&, const CoreRegisters&);

// Runs the case through `runner` and compares every sample with expected.hex.
void expect_case_reproduced(const std::string& name, Runner runner, const char* model) {
  const fs::path dir = kVectors / name;
  const LoadedCore core = load_core((dir / "core.json").string());
  ASSERT_TRUE(core.pixel.has_value());
  const std::string fmt = pixel_kind_name(*core.pixel);
  const cv::Mat input = read_image((dir / "input.png").string());
  const HlsRun run = runner(input, *core.pixel, core.lut, core.regs);
  const cv::Mat want = frame_from_hex(read_file_text((dir / "expected.hex").string()),
                                      core.lut.width, core.lut.height, fmt);
  EXPECT_EQ(run.status.flags & ~(hw::kStatusOutside | hw::kStatusPartialBorder), 0u)
      << model << ": " << status_flag_names(run.status.flags);
  EXPECT_EQ(run.lut_words_left, 0u) << model;
  EXPECT_EQ(run.video_beats_left, 0u) << model;
  ASSERT_EQ(run.image.size(), want.size()) << model;
  ASSERT_EQ(run.image.type(), want.type()) << model;
  std::ostringstream first;
  std::size_t bad = 0;
  const int ch = want.channels();
  for (int v = 0; v < want.rows; ++v)
    for (int u = 0; u < want.cols; ++u)
      for (int c = 0; c < ch; ++c) {
        const int a = want.depth() == CV_16U ? run.image.ptr<std::uint16_t>(v)[u * ch + c]
                                             : run.image.ptr<std::uint8_t>(v)[u * ch + c];
        const int b = want.depth() == CV_16U ? want.ptr<std::uint16_t>(v)[u * ch + c]
                                             : want.ptr<std::uint8_t>(v)[u * ch + c];
        if (a != b && bad++ < 8)
          first << "  (" << u << "," << v << ") ch" << c << ": " << model << " " << a
                << " expected " << b << "\n";
      }
  EXPECT_EQ(bad, 0u) << name << " (" << model << "): " << bad << " differing samples; first:\n"
                     << first.str();
}

TEST_P(VectorCase, HlsCoreReproducesExpectedOutput) {
  expect_case_reproduced(
      GetParam(),
      [](const cv::Mat& src, PixelKind kind, const QuantizedLut& lut, const CoreRegisters& regs) {
        return run_hls_model(src, kind, lut, regs);
      },
      "hls");
}

TEST_P(VectorCase, RtlModelReproducesExpectedOutput) {
  expect_case_reproduced(GetParam(), run_rtl_model, "rtl");
}

INSTANTIATE_TEST_SUITE_P(AllCases, VectorCase, ::testing::ValuesIn(case_names()));

TEST(GoldenVectors, CoverParitiesBordersFormatsAndPresets) {
  std::set<std::string> formats, presets;
  int parity_fractional[2][2] = {{0, 0}, {0, 0}};
  bool wholly_outside = false, partly_outside = false;
  for (const std::string& name : case_names()) {
    const LoadedCore core = load_core((kVectors / name / "core.json").string());
    formats.insert(pixel_kind_name(*core.pixel));
    presets.insert(core.config.at("precision").get<std::string>());
    const int f = core.lut.format.frac_bits;
    const std::int64_t mask = (std::int64_t{1} << f) - 1;
    for (std::size_t i = 0; i < core.lut.size(); ++i) {
      if (core.lut.x[i] == core.lut.format.outside_raw) {
        wholly_outside = true;
        continue;
      }
      const std::int64_t x0 = core.lut.x[i] >> f, y0 = core.lut.y[i] >> f;
      if ((core.lut.x[i] & mask) != 0 && (core.lut.y[i] & mask) != 0)
        ++parity_fractional[y0 & 1][x0 & 1];
      if (x0 < 0 || y0 < 0 || x0 + 1 >= core.src_width || y0 + 1 >= core.src_height)
        partly_outside = true;
    }
  }
  EXPECT_TRUE(formats.count("mono8") && formats.count("rgb8") && formats.count("mono12"));
  EXPECT_TRUE(presets.count("opencv") && presets.count("default"));
  for (int ry = 0; ry < 2; ++ry)
    for (int rx = 0; rx < 2; ++rx)
      EXPECT_GT(parity_fractional[ry][rx], 100) << "row parity " << ry << " col parity " << rx;
  EXPECT_TRUE(wholly_outside);
  EXPECT_TRUE(partly_outside);
}

}  // namespace
}  // namespace ldc
