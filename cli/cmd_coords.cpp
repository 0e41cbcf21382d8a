// SPDX-License-Identifier: Apache-2.0
// `ldc coords`: the bit-accurate source coordinate of every output pixel, as float TIFFs.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "host/flows/generate.h"
#include "host/util/error.h"
#include "host/util/image_io.h"

namespace ldc {
namespace cli {

void add_coords_command(CLI::App& app) {
  auto cfg = std::make_shared<std::string>();
  auto ox = std::make_shared<std::string>();
  auto oy = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "coords",
      "Write the source coordinate the coordinate generator produces for every output pixel "
      "(exact fixed-point values; the far-outside code appears as its value -2^(I-1))");
  cmd->add_option("--config", *cfg, "core.json")->required();
  cmd->add_option("--out-x", *ox, "x coordinates, 32-bit float TIFF")
      ->required()
      ->check(output_image());
  cmd->add_option("--out-y", *oy, "y coordinates, 32-bit float TIFF")
      ->required()
      ->check(output_image());
  cmd->callback([cfg, ox, oy]() {
    const LoadedCore core = load_core(*cfg);
    const DenseMap m = lut_values(core.lut);
    cv::Mat mx(m.height, m.width, CV_32FC1), my(m.height, m.width, CV_32FC1);
    for (int v = 0; v < m.height; ++v)
      for (int u = 0; u < m.width; ++u) {
        // Exact: I + F <= 24 bits fit a float's significand (checked below).
        mx.at<float>(v, u) = static_cast<float>(m.x[m.index(u, v)]);
        my.at<float>(v, u) = static_cast<float>(m.y[m.index(u, v)]);
      }
    if (core.lut.format.coord_bits > 24)
      throw Error("coordinates of " + std::to_string(core.lut.format.coord_bits) +
                      " bits do not fit a float exactly",
                  Error::kOutput);
    write_float_tiff(*ox, mx);
    write_float_tiff(*oy, my);
    std::cout << "ldc coords: " << m.width << "x" << m.height << " -> " << *ox << ", " << *oy
              << "\n";
  });
}

}  // namespace cli
}  // namespace ldc
