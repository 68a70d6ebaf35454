// granvisc I/O: a JSON record whose numbers carry their units (see record.hpp).
#include "granvisc/io/record.hpp"

#include <cmath>
#include <stdexcept>

namespace granvisc::io {

using Json = nlohmann::json;

namespace {

/// `v` with every non-finite number null; every number (and null) leaf's path into `paths`.
Json with_leaves(const Json& v, const std::string& path, std::vector<std::string>& paths) {
    if (v.is_array()) {
        Json out = Json::array();
        for (const auto& x : v) out.push_back(with_leaves(x, path + "[]", paths));
        return out;
    }
    if (v.is_object()) throw std::logic_error(path + ": an object: write it as a Record");
    if (v.is_number() || v.is_null()) {
        paths.push_back(path);
        if (v.is_number_float() && !std::isfinite(v.get<double>())) return nullptr;
    }
    return v;
}

bool holds_number(const Json& v) {
    if (v.is_number()) return true;
    if (v.is_structured())
        for (const auto& x : v)
            if (holds_number(x)) return true;
    return false;
}

}  // namespace

void Record::unit_at(const std::string& path, const std::string& unit) {
    const auto [it, added] = units_.emplace(path, unit);
    if (!added && it->second != unit) throw std::logic_error(path + ": written in " + it->second + " and in " + unit);
}

Record& Record::put(const std::string& key, const Json& value, const std::string& unit) {
    std::vector<std::string> paths;
    json_[key] = with_leaves(value, key, paths);
    for (const auto& p : paths) unit_at(p, unit);
    return *this;
}

Record& Record::put(const std::string& key, double value, const std::string& unit) {
    return put(key, Json(value), unit);
}

Record& Record::count(const std::string& key, long long n) { return put(key, Json(n), "count"); }

Record& Record::put(const std::string& key, const Json& value) {
    if (holds_number(value)) throw std::logic_error(key + ": a number without its unit");
    json_[key] = value;
    return *this;
}

Record& Record::put(const std::string& key, const Record& r) {
    json_[key] = r.json_;
    for (const auto& [p, u] : r.units_) unit_at(key + "." + p, u);
    return *this;
}

Record& Record::put(const std::string& key, const std::vector<Record>& rs) {
    Json a = Json::array();
    for (const Record& r : rs) {
        a.push_back(r.json_);
        for (const auto& [p, u] : r.units_) unit_at(key + "[]." + p, u);
    }
    json_[key] = a;
    return *this;
}

Json Record::units_json() const {
    Json u = Json::object();
    for (const auto& [p, unit] : units_) u[p] = unit;
    return u;
}

}  // namespace granvisc::io
