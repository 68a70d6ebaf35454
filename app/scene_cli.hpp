// granvisc CLI: scenes on the command line. Every parameter of a subcommand's schema becomes a
// command-line option (its flag, type and help from the declaration, listed under its group in
// --help; a renamed flag's old spelling is still accepted, hidden); --scene FILE reads a scene;
// --print-scene prints the fully resolved scene and exits; --scene-keys prints the table of
// keys; --dry-run checks every input and output target and exits before any computation. Flags
// given on the command line override the file, which overrides the defaults; every flag's text,
// switches included (--json=2 is refused), is converted by the scene's one parser
// (scene::parse_flag_value), and the resolved values are written into the parameters' fields.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "granvisc/scene/scene.hpp"

namespace granvisc::app {

struct SceneCli {
    std::string file;                                          ///< --scene FILE
    bool print = false;                                        ///< --print-scene
    bool keys = false;                                         ///< --scene-keys: the schema as a Markdown table
    bool dry_run = false;                                      ///< --dry-run: check everything, compute nothing
    std::map<std::string, std::string> given;                  ///< path -> text of the flag (only set ones count)
    std::map<std::string, std::vector<CLI::Option*>> options;  ///< path -> its flag and old spellings
    std::map<const CLI::Option*, std::string> old_flags;       ///< the hidden options: their old spelling
    std::vector<std::pair<std::string, CLI::Option*>> warned;  ///< old spellings that warn: the new flag
    /// the switches --print-scene, --scene-keys, --dry-run: their text, and the option
    std::map<std::string, std::pair<std::string, CLI::Option*>> actions;
    CLI::Option* scene_option = nullptr;
};

/// The value's type as --help shows it: FLOAT, INT, FILE, DIR, TEXT, {choice,...}, and ",..." for
/// lists; bash completion (completion.cpp) reads the same names.
std::string value_type_name(const scene::Parameter& p);

/// Declare --scene, --print-scene, --scene-keys, --dry-run and one option per parameter of
/// `schema`, each in its group; the help wrapped to the terminal's width.
void add_scene_options(CLI::App* sub, const scene::Schema& schema, SceneCli& cli);

/// The callback's first half for a subcommand: handle --scene-keys and --print-scene (printing,
/// returning false), or resolve the scene into the parameters' fields, put the resolution in
/// `out` and return true: the subcommand then runs. `base`: a scene that takes --scene's place
/// (a resumed run's). Throws scene::SceneError (exit 2).
bool resolve_into(const scene::Schema& schema, SceneCli& cli, scene::Resolution& out,
                  const nlohmann::json* base = nullptr);

/// --dry-run: say on stderr that everything was checked, and return true (the caller then stops
/// before any computation).
bool dry_run_stop(bool dry_run);

/// "--models [\"mc\"]": a key's flag and its value, for messages.
std::string flag_and_value(const scene::Resolution& r, const std::string& path);

/// A formatter for --help: the option's help wrapped to the terminal's width ($COLUMNS, else the
/// terminal's, else 100 columns).
std::shared_ptr<CLI::Formatter> wrapping_formatter();

}  // namespace granvisc::app
