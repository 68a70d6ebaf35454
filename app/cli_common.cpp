#include "cli_common.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "granvisc/io/number.hpp"
#include "granvisc/rheology/well_posedness.hpp"

namespace granvisc::app {

void warn(const std::string& message) { std::cerr << "granvisc: warning: " << message << '\n'; }

void warn_if_low_branch_ill_posed(const rheology::FrictionParams& f) {
    const std::string w = rheology::low_branch_warning(f);
    if (!w.empty()) warn(w);
}

std::string fmt(double value, int digits) { return io::significant(value, digits); }

nlohmann::json number_or_null(double v) {
    if (!std::isfinite(v)) return nullptr;
    return v;
}

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : text) {
        if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == ';') {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

double parse_finite(const std::string& text, const std::string& what) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        throw UsageError(what + " '" + text + "' is not a number");
    }
    if (used != text.size()) throw UsageError(what + " '" + text + "' is not a number");
    if (!std::isfinite(v)) throw UsageError(what + " '" + text + "' is not a finite number");
    return v;
}

void print_json(const nlohmann::json& doc) { std::cout << doc.dump(2) << '\n'; }

bool stderr_is_terminal() { return ::isatty(2) == 1; }

}  // namespace granvisc::app
