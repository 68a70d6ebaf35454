// granvisc CLI: scenes on the command line. Every key of a subcommand's scene schema that has a
// flag becomes a command-line option; --scene FILE reads a scene; --print-scene prints the fully
// resolved scene and exits; --dry-run checks every input and output target and exits before any
// computation. Flags given on the command line override the file, which overrides the defaults.
// Every flag's text, switches included (--json=2 is refused), is converted by the scene's one
// parser (scene::parse_flag_value).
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
    bool dry_run = false;                      ///< --dry-run: check everything, compute nothing
    std::map<std::string, std::string> given;  ///< path -> text of the flag (only set ones count)
    std::map<std::string, CLI::Option*> options;
    /// the switches --print-scene, --scene-keys, --dry-run: their text, and the option
    std::map<std::string, std::pair<std::string, CLI::Option*>> actions;
    CLI::Option* scene_option = nullptr;
};

/// The value's type as --help shows it: FLOAT, INT, FILE, DIR, TEXT, {choice,...}, and ",..." for
/// lists; bash completion (completion.cpp) reads the same names.
std::string value_type_name(const scene::Key& key);

/// Declare --scene, --print-scene, --scene-keys, --dry-run and one option per flagged key of `schema`.
void add_scene_options(CLI::App* sub, const scene::Schema& schema, SceneCli& cli);

/// The resolved scene: defaults < file < flags that were given. Throws scene::SceneError (exit 2).
/// Sets cli.print, cli.keys and cli.dry_run from their switches (checked like every flag).
nlohmann::json resolve_scene(const scene::Schema& schema, SceneCli& cli);

/// Read the switches --print-scene, --scene-keys, --dry-run (called by resolve_scene; call it
/// first where --scene-keys must work without a scene).
void read_actions(SceneCli& cli);

/// Handle --print-scene and --scene-keys: print and return true (the caller then stops).
bool scene_info_requested(const scene::Schema& schema, const SceneCli& cli, const nlohmann::json& resolved);

/// --dry-run: say on stderr that everything was checked, and return true (the caller then stops
/// before any computation).
bool dry_run_stop(bool dry_run);

/// Print the resolved scene (for --print-scene) as one JSON document on stdout.
void print_scene(const nlohmann::json& scene);

}  // namespace granvisc::app
