// SPDX-License-Identifier: Apache-2.0
// `ldc vectors`: regenerate the golden-vector set from its recipe.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "host/flows/vectors.h"

namespace ldc {
namespace cli {

void add_vectors_command(CLI::App& app) {
  auto recipe = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "vectors", "Regenerate golden vectors (inputs, core.json, ROMs, expected outputs, manifest)");
  cmd->add_option("--recipe", *recipe, "Recipe JSON (vectors/recipe.json)")->required();
  cmd->add_option("--out", *out, "Output directory")->required()->check(output_dir());
  cmd->callback([recipe, out]() {
    const auto names = generate_vectors(*recipe, *out);
    std::cout << "ldc vectors: " << names.size() << " cases -> " << *out << "/manifest.json\n";
  });
}

}  // namespace cli
}  // namespace ldc
