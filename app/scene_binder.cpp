#include "scene_binder.hpp"

namespace granvisc::app {

using nlohmann::json;

void SceneBinder::bind(scene::Key key, Target target, bool keep_null) {
    if (!keep_null) {
        std::visit([&](auto* p) { key.value = *p; }, target);
    } else {
        key.value = nullptr;
    }
    targets_.emplace_back(key.path, target);
    schema_.add(std::move(key));
}

void SceneBinder::bind_material(rheology::ViscosityParams& v, const std::vector<std::string>& names) {
    scene::add_material_keys(schema_, v, names);
    materials_.push_back(&v);
}

void SceneBinder::apply(const json& resolved) const {
    for (rheology::ViscosityParams* v : materials_) scene::material_from_scene(resolved, *v);
    for (const auto& [path, target] : targets_) {
        const json& v = scene::at(resolved, path);
        if (v.is_null()) continue;
        std::visit([&](auto* p) { *p = v.get<std::remove_pointer_t<decltype(p)>>(); }, target);
    }
}

bool resolve_into(const SceneBinder& binder, SceneCli& cli, json& scene) {
    read_actions(cli);
    if (cli.keys) {  // the schema alone: no scene needed
        scene_info_requested(binder.schema(), cli, nullptr);
        return false;
    }
    const json sc = resolve_scene(binder.schema(), cli);
    if (scene_info_requested(binder.schema(), cli, sc)) return false;
    binder.apply(sc);
    scene = sc;
    return true;
}

bool SceneBinder::is_set(const json& resolved, const std::string& path) { return !scene::at(resolved, path).is_null(); }

}  // namespace granvisc::app

namespace granvisc::app {

bool SceneBinder::changed(const json& resolved, const std::string& path) const {
    const scene::Key* k = schema_.find(path);
    return k && scene::at(resolved, path) != k->value;
}

}  // namespace granvisc::app
