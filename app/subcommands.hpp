// granvisc CLI: the subcommands. Each setup_<name> adds the subcommand to the app, with its
// options and a callback that runs it (defined in <name>.cpp).
#pragma once

#include <CLI/CLI.hpp>

namespace granvisc::app {

void setup_element(CLI::App& app);
void setup_collapse(CLI::App& app);
void setup_shallow(CLI::App& app);
/// `granvisc completion bash`: the completion script, from the options of every subcommand (last).
void setup_completion(CLI::App& app);

}  // namespace granvisc::app
