// Barker & Gray's (2017, J. Fluid Mech. 828:5-32) glass-bead coefficients of the partially
// regularised mu(I), for the tests of the friction laws (I_1^N left to the caller).
#pragma once

#include "granvisc/rheology/friction.hpp"

namespace granvisc::test {

inline rheology::FrictionParams barker_gray() {
    rheology::FrictionParams f;
    f.law = rheology::FrictionLaw::mu_i_regularised;
    f.mu_s = 0.342;
    f.mu_d = 0.557;
    f.mu_inf = 0.05;
    f.i_0 = 0.069;
    f.alpha_reg = 1.9;
    return f;
}

}  // namespace granvisc::test
