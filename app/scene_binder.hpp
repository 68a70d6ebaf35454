// granvisc CLI: a subcommand's scene keys bound to the fields of its options struct.
//
// A subcommand declares each knob once: its scene key (path, unit, range, flag, help) and the
// field it fills. The default is the field's own initial value, so the schema, --print-scene and
// the table in lib/scene/README.md can never disagree with the code. After the scene is resolved (defaults <
// --scene FILE < flags), apply() writes every non-null value into its field; a key whose
// default is null ("take it from elsewhere", e.g. the preset of a collapse case) leaves its
// field alone unless the scene or a flag sets it, and is_set() tells which.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "granvisc/scene/material_keys.hpp"
#include "granvisc/scene/scene.hpp"
#include "scene_cli.hpp"

namespace granvisc::app {

class SceneBinder {
public:
    using Target =
        std::variant<double*, int*, long*, bool*, std::string*, std::vector<double>*, std::vector<std::string>*>;

    explicit SceneBinder(std::string command) { schema_.command = std::move(command); }

    /// Bind a key to a field; with `keep_null`, the default is null (the field's value is not
    /// written unless the scene sets the key).
    void bind(scene::Key key, Target target, bool keep_null = false);

    /// Bind the material keys named (rheology/material.hpp: "phi", "rho", ...), in that order, to
    /// the fields of v; each default is v's value. Their ranges are v's validation's.
    void bind_material(rheology::ViscosityParams& v, const std::vector<std::string>& names);

    /// Add a range check run when the scene is resolved (scene::Schema::checks).
    void add_check(std::function<void(const nlohmann::json& resolved)> check) {
        schema_.checks.push_back(std::move(check));
    }

    const scene::Schema& schema() const { return schema_; }

    /// Write the resolved scene's values into the fields (null values are skipped).
    void apply(const nlohmann::json& resolved) const;

    /// Was this key given a non-null value by the scene or a flag?
    static bool is_set(const nlohmann::json& resolved, const std::string& path);

    /// Does the resolved value differ from the key's default (a setting that matters)?
    bool changed(const nlohmann::json& resolved, const std::string& path) const;

private:
    scene::Schema schema_;
    std::vector<std::pair<std::string, Target>> targets_;
    std::vector<rheology::ViscosityParams*> materials_;
};

/// The callback's first half for a bound subcommand: handle --scene-keys and --print-scene
/// (printing, returning false), or resolve the scene, write it into the bound fields and into
/// `scene` (recorded in the outputs) and return true: the subcommand then runs.
bool resolve_into(const SceneBinder& binder, SceneCli& cli, nlohmann::json& scene);

}  // namespace granvisc::app
