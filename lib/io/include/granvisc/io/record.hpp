// granvisc I/O: a JSON record whose numbers carry their units, as OpenFOAM's dimensionedScalar
// carries its dimensions: the writer gives the unit where it writes the number, and the record
// keeps the unit of every number it holds by the number's path ("runs[].snapshots[].t": "[]"
// for every element of an array). Units: SI ("m", "s", "m^2/s", "Pa", "kg/m^3", ...), "deg"
// for angles, "1" for a dimensionless number, "count" for a count. A document (every --json
// output, summary.json) is a record; its "units" object lists exactly the numbers it holds.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace granvisc::io {

class Record {
public:
    Record() = default;

    /// A number, or a JSON value whose every number (at any depth of lists) has `unit`; a
    /// non-finite number is written null, its unit kept (a number slot with nothing to say).
    Record& put(const std::string& key, const nlohmann::json& value, const std::string& unit);
    Record& put(const std::string& key, double value, const std::string& unit);
    /// A count (unit "count").
    Record& count(const std::string& key, long long n);
    /// A value that holds no number (text, a switch, null, a list of names); a number in it is a
    /// programming error (std::logic_error: it has no unit).
    Record& put(const std::string& key, const nlohmann::json& value);
    Record& put(const std::string& key, const char* text) { return put(key, nlohmann::json(text)); }
    Record& put(const std::string& key, const std::string& text) { return put(key, nlohmann::json(text)); }
    Record& put(const std::string& key, bool flag) { return put(key, nlohmann::json(flag)); }
    /// A nested record (its units under "key.") and a list of records ("key[].").
    Record& put(const std::string& key, const Record& r);
    Record& put(const std::string& key, const std::vector<Record>& rs);

    const nlohmann::json& json() const { return json_; }
    /// path -> unit of every number (or number slot written null) the record holds.
    const std::map<std::string, std::string>& units() const { return units_; }
    nlohmann::json units_json() const;

    /// Read access, as to the JSON object.
    const nlohmann::json& operator[](const std::string& key) const { return json_.at(key); }
    bool contains(const std::string& key) const { return json_.contains(key); }
    operator const nlohmann::json&() const { return json_; }

private:
    void unit_at(const std::string& path, const std::string& unit);
    nlohmann::json json_ = nlohmann::json::object();
    std::map<std::string, std::string> units_;
};

}  // namespace granvisc::io
