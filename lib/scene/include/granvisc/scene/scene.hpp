// granvisc scenes: one JSON description of a study, for every subcommand.
//
// A scene is a JSON object with the sections
//   "command"   "element" | "shallow" | "collapse"
//   "material"  phi, densities, grain size, mu(I) parameters, the viscosity cap
//   "geometry"  the element tensor, the inclined layer, or the collapse case
//   "numerics"  resolution, tolerances, end time, CFL
//   "effects"   yield surface (dp|mc|mn|vm|auto), friction law, cap, air phase, diagnostics
//   "output"    folder, formats
// Each subcommand declares its keys once, in a Schema: path, type, unit, default, range, the
// command-line flag that overrides it, and a description. From the schema come the command-line
// options, the validation (unknown keys, wrong types, out-of-range values are refused with the
// key's path), the fully resolved scene (every default filled in, printed by --print-scene and
// recorded in every output) and the table of keys in lib/scene/README.md.
//
// Resolution order: schema defaults < scene file (--scene FILE) < flags given on the command line.
// The material keys are declared once, in rheology/material.hpp (material_keys.hpp makes them
// scene keys); their ranges are checked by the parameter struct's validation, worded here.
#pragma once

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace granvisc::scene {

/// A scene value that is wrong: the message starts with the key's path. Exit code 2.
struct SceneError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

enum class Type { number, integer, boolean, string, number_list, string_list };

struct Key {
    std::string path;  ///< "section.name", e.g. "material.phi_deg"
    Type type = Type::number;
    nlohmann::json value;  ///< default (null: no default; the key is optional)
    std::string unit;      ///< "deg", "Pa", "m", "1/s", "" ...
    std::string help;      ///< one line: meaning, and reference where it has one
    std::string flag;      ///< command-line flag, e.g. "--phi"; empty: scene file only
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false, max_open = false;  ///< exclusive bounds
    std::vector<std::string> choices;         ///< allowed strings (each item, for lists)
    /// The range is a parameter struct's, checked by its validate() (material_keys.hpp): shown in
    /// the schema, not checked again by resolve().
    bool validated = false;
};

/// Key builders (readable schema tables). Bounds: lo/hi with open (exclusive) flags.
inline Key number_key(std::string path, nlohmann::json def, std::string unit, std::string help, std::string flag,
                      double lo, double hi, bool lo_open = false, bool hi_open = false) {
    Key k;
    k.path = std::move(path);
    k.type = Type::number;
    k.value = std::move(def);
    k.unit = std::move(unit);
    k.help = std::move(help);
    k.flag = std::move(flag);
    k.min = lo;
    k.max = hi;
    k.min_open = lo_open;
    k.max_open = hi_open;
    return k;
}
inline Key integer_key(std::string path, nlohmann::json def, std::string help, std::string flag, double lo, double hi) {
    Key k = number_key(std::move(path), std::move(def), "", std::move(help), std::move(flag), lo, hi);
    k.type = Type::integer;
    return k;
}
inline Key boolean_key(std::string path, bool def, std::string help, std::string flag) {
    Key k;
    k.path = std::move(path);
    k.type = Type::boolean;
    k.value = def;
    k.help = std::move(help);
    k.flag = std::move(flag);
    return k;
}
inline Key string_key(std::string path, nlohmann::json def, std::string help, std::string flag,
                      std::vector<std::string> choices = {}) {
    Key k;
    k.path = std::move(path);
    k.type = Type::string;
    k.value = std::move(def);
    k.help = std::move(help);
    k.flag = std::move(flag);
    k.choices = std::move(choices);
    return k;
}
inline Key numbers_key(std::string path, nlohmann::json def, std::string unit, std::string help, std::string flag,
                       double lo, double hi, bool lo_open = false) {
    Key k =
        number_key(std::move(path), std::move(def), std::move(unit), std::move(help), std::move(flag), lo, hi, lo_open);
    k.type = Type::number_list;
    return k;
}
inline Key names_key(std::string path, nlohmann::json def, std::string help, std::string flag,
                     std::vector<std::string> choices) {
    Key k = string_key(std::move(path), std::move(def), std::move(help), std::move(flag), std::move(choices));
    k.type = Type::string_list;
    return k;
}

struct Schema {
    std::string command;
    std::vector<Key> keys;
    /// Range checks of validated keys other than the material ones: each fills its parameter
    /// struct from the resolved scene and validates its ranges, throwing rheology::ParameterError,
    /// which resolve() words as a scene refusal (material_keys.hpp: check_material).
    std::vector<std::function<void(const nlohmann::json& resolved)>> checks;

    /// Add a key; returns it for chained settings.
    Key& add(Key k) {
        keys.push_back(std::move(k));
        return keys.back();
    }
    const Key* find(const std::string& path) const;
};

/// Limits of a scene file: a scene is sections of keys with values and lists, a few kilobytes.
constexpr long max_scene_bytes = 16L << 20;  ///< 16 MiB
constexpr int max_scene_depth = 32;          ///< nesting of objects and lists

/// Read a scene file (JSON, // comments allowed). Refused before reading (SceneError naming the
/// file): a folder, a FIFO, a device or socket, a file above max_scene_bytes. Refused while
/// reading, with the key's path: nesting deeper than max_scene_depth, a key given twice in one
/// object, a number beyond the double range (1e400); and a read error or a syntax error.
nlohmann::json read_scene_file(const std::string& path);

/// Defaults < file < overrides, validated against the schema. `file` may be null (no scene);
/// `overrides` maps paths to values (from command-line flags), `typed` paths to the flags' text
/// (named in a range error as typed). Throws SceneError with the path.
nlohmann::json resolve(const Schema& schema, const nlohmann::json& file, const nlohmann::json& overrides,
                       const nlohmann::json& typed = nlohmann::json::object());

/// The refusal of a number out of k's range: "material.rho: 0.001 kg/m^3 is out of range: expected
/// [0.01, 30000]", with `typed` (the flag's text) instead of v when given.
std::string out_of_range_message(const Key& k, double v, const std::string& where, const std::string& typed = "");

/// What the names of a key with choices are called in its refusal, "<path>: unknown <what> 'xx'
/// (known: a, b)" (rheology::unknown_name_message): the registry's kind for the keys that take
/// registered names (yield_surface, openfoam_model, friction, mn_calibration), else the key's
/// last path component in words ("geometry.width_shape": "width shape").
std::string choice_kind(const std::string& path);

/// The value at "section.name" of a resolved scene.
const nlohmann::json& at(const nlohmann::json& scene, const std::string& path);

/// Convert a command-line string to the key's type (lists: separated by commas or white space); numbers
/// by parse_number_text (number_text.hpp), integers as whole numbers range-checked by resolve()
/// before they are converted. Throws SceneError naming the flag on a bad value.
nlohmann::json parse_flag_value(const Key& key, const std::string& text);

/// The schema as a Markdown table (key, type, unit, default, range, flag, meaning).
std::string markdown_table(const Schema& schema);

}  // namespace granvisc::scene
