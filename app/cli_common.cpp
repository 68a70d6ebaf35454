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
    if (rheology::low_branch_well_posed(f)) return;
    warn("alpha_reg = " + fmt(f.alpha_reg) + ": the regularised mu(I) is ill-posed (C(I) > 0) below I_1^N = " +
         fmt(f.i_1n) + "; a well-posed low-I branch needs alpha_reg < 2 (Barker & Gray: 1.9)");
}

std::string fmt(double value, int digits) { return io::significant(value, digits); }

nlohmann::json number_or_null(double v) {
    if (!std::isfinite(v)) return nullptr;
    return v;
}

void print_json(const nlohmann::json& doc) { std::cout << doc.dump(2) << '\n'; }

bool stderr_is_terminal() { return ::isatty(2) == 1; }

}  // namespace granvisc::app
