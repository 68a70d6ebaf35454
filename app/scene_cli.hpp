// granvisc CLI: scenes on the command line. Every key of a subcommand's scene schema that has a
// flag becomes a command-line option; --scene FILE reads a scene; --print-scene prints the fully
// resolved scene and exits. Flags given on the command line override the file, which overrides
// the defaults.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "granvisc/scene/scene.hpp"

namespace granvisc::app {

struct SceneCli {
    std::string file;                          ///< --scene FILE
    bool print = false;                        ///< --print-scene
    bool keys = false;                         ///< --scene-keys: the schema as a Markdown table
    std::map<std::string, std::string> given;  ///< path -> text of the flag (only set ones count)
    std::map<std::string, bool> switches;      ///< boolean keys: a flag without a value sets true
    std::map<std::string, CLI::Option*> options;
};

/// The value's type as --help shows it: FLOAT, INT, FILE, DIR, TEXT, {choice,...}, and ",..." for
/// lists; bash completion (completion.cpp) reads the same names.
std::string value_type_name(const scene::Key& key);

/// Declare --scene, --print-scene and one option per flagged key of `schema`.
void add_scene_options(CLI::App* sub, const scene::Schema& schema, SceneCli& cli);

/// The resolved scene: defaults < file < flags that were given. Throws scene::SceneError (exit 2).
nlohmann::json resolve_scene(const scene::Schema& schema, const SceneCli& cli);

/// Handle --print-scene and --scene-keys: print and return true (the caller then stops).
bool scene_info_requested(const scene::Schema& schema, const SceneCli& cli, const nlohmann::json& resolved);

/// Print the resolved scene (for --print-scene) as one JSON document on stdout.
void print_scene(const nlohmann::json& scene);

}  // namespace granvisc::app
