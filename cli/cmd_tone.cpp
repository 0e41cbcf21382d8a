// SPDX-License-Identifier: Apache-2.0
// `ldc tone`: writes a tone-curve ROM (Cho / gamma:G / srgb / bt709) in every format.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "host/flows/tone_rom.h"

namespace ldc {
namespace cli {

void add_tone_command(CLI::App& app) {
  auto a = std::make_shared<ToneRomRequest>();
  CLI::App* cmd = app.add_subcommand(
      "tone", "Tone-curve ROM (.mem .coe .mif .h .bin + manifest), plot and NIQ before/after");
  cmd->add_option("--image", a->image, "Image to measure (Cho's operator uses its histogram)");
  cmd->add_option("--stats", a->stats_json, "Statistics file (stats.json from a previous run)");
  cmd->add_option("--method", a->method, "cho, gamma:G, srgb or bt709")->capture_default_str();
  cmd->add_option("--in-bits", a->in_bits, "Input sample bits: 8, 10, 12")->capture_default_str();
  cmd->add_option("--out-bits", a->out_bits, "Output sample bits: 8..12")->capture_default_str();
  cmd->add_option("--out", a->out_dir, "Output directory")->required();
  cmd->callback([a]() {
    const ToneRomResult r = write_tone_rom(*a);
    std::printf("%s %d -> %d bits", r.curve.method.c_str(), r.curve.in_bits, r.curve.out_bits);
    if (r.curve.method == "cho")
      std::printf(" (Cf %.1f, Min %d, Max %d)", r.curve.cf, r.curve.min_level, r.curve.max_level);
    std::printf("\n%s", r.summary.c_str());
    for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
  });
}

}  // namespace cli
}  // namespace ldc
