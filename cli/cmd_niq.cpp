// SPDX-License-Identifier: Apache-2.0
// `ldc niq`: Cho's NIQ table (rows = NLD and NCD per block size, columns = gamma), the layout of
// the chapter's Tables 2.5 and 2.6, optionally as JSON.
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "host/analysis/niq.h"
#include "host/util/error.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"

namespace ldc {
namespace cli {

namespace {

struct NiqArgs {
  std::string image, json_out, resize;
  std::string gammas = "0.1,0.5,1,1.5,2,2.5,3";
  std::string blocks = "global,4,8,16";
  int bits = 0;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

double parse_gamma(const std::string& s) {
  std::size_t used = 0;
  double g = 0.0;
  try {
    g = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !(g > 0.0) || !std::isfinite(g))
    throw Error("--gamma: '" + s + "' is not a positive number", Error::kUsage);
  return g;
}

int parse_block(const std::string& s) {
  if (s == "global") return 0;
  for (const int b : kNiqBlockSizes)
    if (s == std::to_string(b)) return b;
  throw Error("--blocks: '" + s + "' is not one of global, 4, 8, 16", Error::kUsage);
}

void run(const NiqArgs& a) {
  std::vector<double> gammas;
  for (const auto& g : split(a.gammas)) gammas.push_back(parse_gamma(g));
  std::vector<int> blocks;
  for (const auto& b : split(a.blocks)) blocks.push_back(parse_block(b));
  if (gammas.empty() || blocks.empty())
    throw Error("--gamma and --blocks need at least one value", Error::kUsage);
  int w = 0, h = 0;
  if (!a.resize.empty()) {
    char x = 0;
    std::istringstream in(a.resize);
    if (!(in >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0 || !in.eof())
      throw Error("--resize: expected WxH, got '" + a.resize + "'", Error::kUsage);
  }
  const cv::Mat src = read_image(a.image);
  const int bits = a.bits != 0 ? a.bits : (src.depth() == CV_8U ? 8 : 16);
  const cv::Mat luma = niq_prepare(src, w, h);
  const std::vector<NiqRow> rows = niq_table(luma, bits, gammas, blocks);

  std::printf("%s: %dx%d luma (eq. 2.21), L = %d\n", a.image.c_str(), luma.cols, luma.rows,
              (1 << bits) - 1);
  std::printf("%-12s", "gamma");
  for (const double g : gammas) std::printf(" %7.2f", g);
  std::printf("\n%-12s", "NLD");
  for (std::size_t gi = 0; gi < gammas.size(); ++gi)
    std::printf(" %7.4f", rows[gi * blocks.size()].nld);
  std::printf("\n");
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const std::string name =
        blocks[bi] == 0 ? std::string("NCD global")
                        : "NCD " + std::to_string(blocks[bi]) + "x" + std::to_string(blocks[bi]);
    std::printf("%-12s", name.c_str());
    for (std::size_t gi = 0; gi < gammas.size(); ++gi)
      std::printf(" %7.4f", rows[gi * blocks.size() + bi].ncd);
    std::printf("\n");
  }
  if (!a.json_out.empty()) {
    nlohmann::json j{{"image", a.image},
                     {"width", luma.cols},
                     {"height", luma.rows},
                     {"bits", bits},
                     {"rows", nlohmann::json::array()}};
    for (const NiqRow& r : rows)
      j["rows"].push_back({{"gamma", r.gamma}, {"block", r.block}, {"nld", r.nld}, {"ncd", r.ncd}});
    atomic_write_text(a.json_out, j.dump(2) + "\n");
  }
}

}  // namespace

void add_niq_command(CLI::App& app) {
  auto a = std::make_shared<NiqArgs>();
  CLI::App* cmd = app.add_subcommand(
      "niq", "Cho's image-quality descriptors (NLD, NCD) of an image under test gammas");
  cmd->add_option("--image", a->image, "Image (RGB is converted with eq. 2.21)")->required();
  cmd->add_option("--gamma", a->gammas, "Comma-separated gammas: out = round(L (in/L)^g)")
      ->capture_default_str();
  cmd->add_option("--blocks", a->blocks, "Comma-separated NCD block sizes: global, 4, 8, 16")
      ->capture_default_str();
  cmd->add_option("--resize", a->resize,
                  "Resize to WxH with INTER_AREA first (Table 2.5: 200x200)");
  cmd->add_option("--bits", a->bits, "Sample bits (default: 8 for 8-bit files, 16 otherwise)");
  cmd->add_option("--json", a->json_out, "Write the rows as JSON");
  cmd->callback([a]() { run(*a); });
}

}  // namespace cli
}  // namespace ldc
