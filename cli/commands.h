// SPDX-License-Identifier: Apache-2.0
// Registration functions of the ldc subcommands (one file each under host/cli/).
#pragma once

#include <CLI/CLI.hpp>

namespace ldc {
namespace cli {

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
