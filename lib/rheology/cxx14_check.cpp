// Compiled with -std=c++14 -Werror: proves the kernel builds the way wmake builds the plug-in.
#include "granvisc/rheology/rheology.hpp"

double granvisc_cxx14_check(double dxx, double p) {
    using namespace granvisc::rheology;
    ViscosityParams prm;
    prm.surface = Surface::matsuoka_nakai;
    return kinematic_viscosity(prm, Sym3::diagonal(dxx, -0.5 * dxx, -0.5 * dxx), p);
}
