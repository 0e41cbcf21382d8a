// SPDX-License-Identifier: Apache-2.0
// The ldc command-line tool: a thin driver over ldc_host / ldc_calib / ldc_rtl.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "host/util/error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "ldc: lens-distortion-correction core tools.\n"
      "Exit codes: 0 ok, 1 internal error, 2 usage, 3 bad input file, 4 impossible model/map,\n"
      "5 exceeds compiled capacity, 6 error bound not met, 7 core status error, 8 cannot write"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for all subcommands");
  ldc::cli::add_generate_command(app);
  ldc::cli::add_correct_command(app);
  ldc::cli::add_coords_command(app);
  ldc::cli::add_vectors_command(app);
  ldc::cli::add_report_command(app);
  ldc::cli::add_simulate_command(app);
  ldc::cli::add_sweep_command(app);
  ldc::cli::add_modes_report_command(app);
  ldc::cli::add_render_target_command(app);
  ldc::cli::add_niq_command(app);
  ldc::cli::add_tone_command(app);
  CLI::App* calibrate =
      app.add_subcommand("calibrate", "Calibrate a lens from target images -> ldc lens JSON");
  calibrate->require_subcommand(1);
  ldc::cli::add_calibrate_chessboard_command(*calibrate);
  ldc::cli::add_calibrate_dots_command(*calibrate);
  ldc::cli::add_calibrate_lines_command(*calibrate);
  // A mistyped command word: name it (CLI11 alone says only that a subcommand is required).
  for (int i = 1; i < argc && i < 3; ++i) {
    const std::string word = argv[i];
    const CLI::App& parent = i == 1 ? app : *calibrate;
    if (i == 2 && std::string(argv[1]) != "calibrate") break;
    if (word.empty() || word[0] == '-') break;
    bool known = false;
    std::string names;
    for (const CLI::App* sub : parent.get_subcommands({})) {
      known = known || sub->get_name() == word;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "ldc: error: unknown command '" << word << "' (commands"
                << (i == 2 ? " of calibrate" : "") << ": " << names << ")\n";
      return ldc::Error::kUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return ldc::Error::kUsage;
  } catch (const ldc::Error& e) {
    std::cerr << "ldc: error: " << e.what() << "\n";
    return e.code();
  } catch (const std::exception& e) {
    std::cerr << "ldc: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
