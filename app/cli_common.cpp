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

void print_json(const nlohmann::json& doc) { std::cout << doc.dump(2) << '\n'; }

bool stderr_is_terminal() { return ::isatty(2) == 1; }

}  // namespace granvisc::app
