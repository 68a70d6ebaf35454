#include "scene_cli.hpp"

#include <iostream>

#include "granvisc/io/quote.hpp"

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
    if (p == "geometry.batch" || p == "output.out" || p == "output.svg" || p.find("svg") != std::string::npos)
        return "FILE";
    return "TEXT";
}

namespace {
/// A switch's text ("true" when given bare) through the scene's boolean parser.
bool switch_value(const std::string& flag, const std::string& text) {
    scene::Key k = scene::boolean_key("", false, "", flag);
    return scene::parse_flag_value(k, text).get<bool>();
}
}  // namespace

void add_scene_options(CLI::App* sub, const scene::Schema& schema, SceneCli& cli) {
    cli.scene_option = sub->add_option("--scene", cli.file,
                                       "read the study from this JSON scene file (flags given here override its keys)")
                           ->type_name("FILE");
    const std::pair<const char*, const char*> actions[] = {
        {"--print-scene", "print the fully resolved scene (every default filled in) as JSON and exit"},
        {"--scene-keys", "print every scene key (type, unit, default, range, flag) as a Markdown table and exit"},
        {"--dry-run", "check every input and output target, then exit (0, nothing written) before any computation"}};
    for (const auto& [flag, help] : actions) {
        auto& slot = cli.actions[flag];
        slot.second = sub->add_flag(flag, slot.first, help);
    }
    for (const auto& k : schema.keys) {
        if (k.flag.empty()) continue;
        std::string help = k.help;
        if (!k.unit.empty()) help += " [" + k.unit + "]";
        if (!k.value.is_null()) help += " (default " + k.value.dump() + ")";
        help += "; scene key " + k.path;
        if (k.type == scene::Type::boolean) cli.options[k.path] = sub->add_flag(k.flag, cli.given[k.path], help);
        else cli.options[k.path] = sub->add_option(k.flag, cli.given[k.path], help)->type_name(value_type_name(k));
    }
}

void read_actions(SceneCli& cli) {
    auto value = [&](const char* flag) {
        const auto& [text, opt] = cli.actions.at(flag);
        return opt->count() > 0 && switch_value(flag, text);
    };
    cli.print = value("--print-scene");
    cli.keys = value("--scene-keys");
    cli.dry_run = value("--dry-run");
}

nlohmann::json resolve_scene(const scene::Schema& schema, SceneCli& cli) {
    read_actions(cli);
    nlohmann::json file = nullptr;
    if (cli.scene_option && cli.scene_option->count() > 0) {
        if (cli.file.empty()) throw scene::SceneError("--scene '': expected a JSON scene file");
        file = scene::read_scene_file(cli.file);
    }
    nlohmann::json overrides = nlohmann::json::object(), typed = nlohmann::json::object();
    for (const auto& [path, opt] : cli.options) {
        if (opt->count() == 0) continue;
        const scene::Key& key = *schema.find(path);
        overrides[path] = scene::parse_flag_value(key, cli.given.at(path));
        if (key.type == scene::Type::number || key.type == scene::Type::integer) typed[path] = cli.given.at(path);
    }
    return scene::resolve(schema, file, overrides, typed);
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

bool dry_run_stop(bool dry_run) {
    if (!dry_run) return false;
    std::cerr << "granvisc: dry run: every input and output target is valid; nothing computed\n";
    return true;
}

}  // namespace granvisc::app
