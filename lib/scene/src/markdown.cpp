// granvisc scenes: the table of a schema's keys (--scene-keys, lib/scene/README.md).
#include <sstream>

#include "granvisc/rheology/registry.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::scene {

namespace {

const char* type_name(ParamKind t) {
    switch (t) {
        case ParamKind::number: return "number";
        case ParamKind::integer: return "integer";
        case ParamKind::boolean: return "boolean";
        case ParamKind::text: return "string";
        case ParamKind::numbers: return "list of numbers";
        case ParamKind::names: return "list of strings";
    }
    return "?";
}

}  // namespace

std::string markdown_table(const Schema& schema) {
    std::ostringstream o;
    o << "| key | type | unit | default | range | flag | meaning |\n|---|---|---|---|---|---|---|\n";
    for (const auto& k : schema.keys) {
        const nlohmann::json def = default_json(k);
        const std::string range = k.choices.empty() ? rheology::range_text(k) : rheology::join_names(k.choices);
        o << "| `" << key_path(k) << "` | " << type_name(k.kind) << " | " << k.unit << " | `"
          << (def.is_null() ? std::string("-") : def.dump()) << "` | " << range << " | `" << flag(k) << "` | " << k.help
          << " |\n";
    }
    return o.str();
}

}  // namespace granvisc::scene
