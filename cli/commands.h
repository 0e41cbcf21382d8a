// SPDX-License-Identifier: Apache-2.0
// Registration functions of the ldc subcommands (one file each under host/cli/).
#pragma once

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace cli {

/// Output-path validators for every output option (README "Output paths"): they run while the
/// command line is parsed, before any work, and throw ldc::Error (exit 8) naming the path.
inline CLI::Validator output_file() {
  return CLI::Validator(
      [](std::string& path) {
        check_output_file(path);
        return std::string();
      },
      "FILE");
}
/// output_file() for an image, whose format must also follow from a writable extension.
inline CLI::Validator output_image() {
  return CLI::Validator(
      [](std::string& path) {
        check_output_file(path);
        if (!cv::haveImageWriter(path))
          throw Error(path + ": no image format for this extension (use .png, .tif, .pgm, ...)",
                      Error::kOutput);
        return std::string();
      },
      "IMAGE");
}
inline CLI::Validator output_dir() {
  return CLI::Validator(
      [](std::string& path) {
        check_output_dir(path);
        return std::string();
      },
      "DIR");
}

void add_generate_command(CLI::App& app);
void add_correct_command(CLI::App& app);
void add_coords_command(CLI::App& app);
void add_vectors_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_sweep_command(CLI::App& app);         // cmd_sweep.cpp (issue 3)
void add_modes_report_command(CLI::App& app);  // cmd_modes_report.cpp (issue 3)
void add_render_target_command(CLI::App& app);
void add_niq_command(CLI::App& app);   // cmd_niq.cpp (issue 12)
void add_tone_command(CLI::App& app);  // cmd_tone.cpp (issue 12)
// `calibrate` subcommands, each added to the `calibrate` app.
void add_calibrate_chessboard_command(CLI::App& calibrate);
void add_calibrate_dots_command(CLI::App& calibrate);
void add_calibrate_lines_command(CLI::App& calibrate);

}  // namespace cli
}  // namespace ldc
