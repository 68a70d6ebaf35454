#include "scene_cli.hpp"

#include <iostream>

namespace granvisc::app {

std::string value_type_name(const scene::Key& k) {
    std::string choices;
    for (const auto& c : k.choices) choices += (choices.empty() ? "{" : ",") + c;
    if (!choices.empty()) choices += "}";
    switch (k.type) {
        case scene::Type::number: return "FLOAT";
        case scene::Type::integer: return "INT";
        case scene::Type::number_list: return "FLOAT,...";
        case scene::Type::string_list: return choices.empty() ? "TEXT,..." : choices + ",...";
        case scene::Type::boolean: return "";
        case scene::Type::string: break;
    }
    if (!choices.empty()) return choices;
    const std::string& p = k.path;
    if (p == "output.folder" || p == "output.openfoam") return "DIR";
    if (p == "geometry.batch" || p == "output.out" || p == "output.svg" || p.find("svg") != std::string::npos) return "FILE";
    return "TEXT";
}

void add_scene_options(CLI::App* sub, const scene::Schema& schema, SceneCli& cli) {
    sub->add_option("--scene", cli.file, "read the study from this JSON scene file (flags given here override its keys)")
        ->type_name("FILE");
    sub->add_flag("--print-scene", cli.print, "print the fully resolved scene (every default filled in) as JSON and exit");
    sub->add_flag("--scene-keys", cli.keys, "print every scene key (type, unit, default, range, flag) as a Markdown table and exit");
    for (const auto& k : schema.keys) {
        if (k.flag.empty()) continue;
        std::string help = k.help;
        if (!k.unit.empty()) help += " [" + k.unit + "]";
        if (!k.value.is_null()) help += " (default " + k.value.dump() + ")";
        help += "; scene key " + k.path;
        if (k.type == scene::Type::boolean)
            cli.options[k.path] = sub->add_flag(k.flag, cli.switches[k.path], help);
        else
            cli.options[k.path] = sub->add_option(k.flag, cli.given[k.path], help)->type_name(value_type_name(k));
    }
}

nlohmann::json resolve_scene(const scene::Schema& schema, const SceneCli& cli) {
    nlohmann::json file = nullptr;
    if (!cli.file.empty()) file = scene::read_scene_file(cli.file);
    nlohmann::json overrides = nlohmann::json::object();
    for (const auto& [path, opt] : cli.options) {
        if (opt->count() == 0) continue;
        const scene::Key& key = *schema.find(path);
        overrides[path] = key.type == scene::Type::boolean ? nlohmann::json(cli.switches.at(path))
                                                           : scene::parse_flag_value(key, cli.given.at(path));
    }
    return scene::resolve(schema, file, overrides);
}

void print_scene(const nlohmann::json& scene) { std::cout << scene.dump(2) << '\n'; }

bool scene_info_requested(const scene::Schema& schema, const SceneCli& cli, const nlohmann::json& resolved) {
    if (cli.keys) {
        std::cout << scene::markdown_table(schema);
        return true;
    }
    if (cli.print) {
        print_scene(resolved);
        return true;
    }
    return false;
}

}  // namespace granvisc::app
