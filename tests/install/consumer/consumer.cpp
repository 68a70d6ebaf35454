// A user's program: the kinematic viscosity of one strain-rate tensor for DP, MC and MN, per
// cell (ViscosityModel) and through the vector loop (ViscosityBatch), as "model nu nu_batch".
// Usage: consumer Dxx Dyy Dzz Dxy Dxz Dyz p   (SI units; ||D|| of eq. 8)
#include <cstdio>
#include <cstdlib>

#include "granvisc/rheology/rheology.hpp"

int main(int argc, char** argv) {
    namespace rh = granvisc::rheology;
    if (argc != 8) {
        std::fprintf(stderr, "usage: consumer Dxx Dyy Dzz Dxy Dxz Dyz p\n");
        return 2;
    }
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = std::strtod(argv[i + 1], nullptr);
    const rh::Sym3 d{v[0], v[1], v[2], v[3], v[4], v[5]};
    for (const rh::Surface s : {rh::Surface::drucker_prager, rh::Surface::mohr_coulomb, rh::Surface::matsuoka_nakai}) {
        rh::ViscosityParams prm;  // the element command's defaults: phi 36.5 deg, rho 1430 kg/m^3
        prm.surface = s;
        rh::validate(prm);
        const rh::ViscosityModel model(prm);
        double nu_batch = 0;
        const rh::ViscosityBatch batch(model);
        batch(&d, &v[6], &nu_batch, 1);
        std::printf("%s %.17g %.17g\n", rh::short_name(s), model.kinematic_viscosity(d, v[6]), nu_batch);
    }
    return 0;
}
