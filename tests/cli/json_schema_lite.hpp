// A small JSON Schema validator for tests (the subset granvisc's schemas in app/schemas use):
// type (a name or a list, "integer" for whole numbers), const, enum, properties, required,
// additionalProperties (false or a schema), items, minItems, maxItems, minimum, maximum,
// if/then/else, the schemas true and false, and $ref to "#/$defs/<name>". Returns the
// violations, each with its JSON path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace granvisc::test {

class SchemaValidator {
public:
    explicit SchemaValidator(nlohmann::json root) : root_(std::move(root)) {}

    std::vector<std::string> validate(const nlohmann::json& doc) const {
        std::vector<std::string> errors;
        check(doc, root_, "$", errors);
        return errors;
    }

private:
    static bool has_type(const nlohmann::json& v, const std::string& t) {
        if (t == "null") return v.is_null();
        if (t == "boolean") return v.is_boolean();
        if (t == "object") return v.is_object();
        if (t == "array") return v.is_array();
        if (t == "string") return v.is_string();
        if (t == "number") return v.is_number();
        if (t == "integer")
            return v.is_number_integer() ||
                   (v.is_number_float() &&
                    v.get<double>() == static_cast<double>(static_cast<long long>(v.get<double>())));
        return false;
    }

    void check(const nlohmann::json& v, const nlohmann::json& s, const std::string& path,
               std::vector<std::string>& err) const {
        if (s.is_boolean()) {
            if (!s.get<bool>()) err.push_back(path + ": not allowed");
            return;
        }
        if (s.contains("$ref")) {
            const std::string ref = s["$ref"];
            const std::string prefix = "#/$defs/";
            if (ref.rfind(prefix, 0) != 0 || !root_["$defs"].contains(ref.substr(prefix.size()))) {
                err.push_back(path + ": unresolved $ref " + ref);
                return;
            }
            check(v, root_["$defs"][ref.substr(prefix.size())], path, err);
        }
        if (s.contains("type")) {
            bool ok = false;
            if (s["type"].is_array()) {
                for (const auto& t : s["type"]) ok = ok || has_type(v, t.get<std::string>());
            } else {
                ok = has_type(v, s["type"].get<std::string>());
            }
            if (!ok) {
                err.push_back(path + ": " + v.dump().substr(0, 60) + " is not of type " + s["type"].dump());
                return;
            }
        }
        if (s.contains("const") && v != s["const"])
            err.push_back(path + ": expected " + s["const"].dump() + ", got " + v.dump());
        if (s.contains("enum")) {
            bool found = false;
            for (const auto& e : s["enum"]) found = found || e == v;
            if (!found) err.push_back(path + ": " + v.dump() + " is not one of " + s["enum"].dump());
        }
        if (s.contains("if")) {  // then where v meets if, else otherwise
            std::vector<std::string> unmet;
            check(v, s["if"], path, unmet);
            const char* branch = unmet.empty() ? "then" : "else";
            if (s.contains(branch)) check(v, s[branch], path, err);
        }
        if (v.is_number()) {
            if (s.contains("minimum") && v.get<double>() < s["minimum"].get<double>())
                err.push_back(path + ": below the minimum");
            if (s.contains("maximum") && v.get<double>() > s["maximum"].get<double>())
                err.push_back(path + ": above the maximum");
        }
        if (v.is_object()) {
            if (s.contains("required"))
                for (const auto& k : s["required"])
                    if (!v.contains(k.get<std::string>()))
                        err.push_back(path + ": required key " + k.dump() + " missing");
            const nlohmann::json props = s.value("properties", nlohmann::json::object());
            for (const auto& [k, x] : v.items()) {
                if (props.contains(k)) check(x, props[k], path + "." + k, err);
                else if (s.contains("additionalProperties")) check(x, s["additionalProperties"], path + "." + k, err);
            }
        }
        if (v.is_array()) {
            if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>())
                err.push_back(path + ": too few items");
            if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>())
                err.push_back(path + ": too many items");
            if (s.contains("items"))
                for (std::size_t i = 0; i < v.size(); ++i)
                    check(v[i], s["items"], path + "[" + std::to_string(i) + "]", err);
        }
    }

    nlohmann::json root_;
};

}  // namespace granvisc::test
