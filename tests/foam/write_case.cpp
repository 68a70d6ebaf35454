// granvisc foam test driver: write an OpenFOAM collapse case through the library API
// (what `granvisc collapse --openfoam` calls), for manual runs and the OpenFOAM tests.
//   granvisc_foam_write_case DIR [case=cylinder-low] [model=dp|mc|mn] [cell=0.005]
//                            [solver=interFoam] [procs=1] [write_inputs=0|1] [force=0|1]
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "granvisc/rheology/registry.hpp"
#include "granvisc/foam/case_writer.hpp"

int main(int argc, char** argv) {
    using namespace granvisc;
    if (argc < 2) {
        std::cerr
            << "usage: granvisc_foam_write_case DIR [case] [dp|mc|mn] [cell] [solver] [procs] [write_inputs] [force]\n";
        return 2;
    }
    try {
        collapse::CollapseCase c = collapse::preset(argc > 2 ? argv[2] : "cylinder-low");
        const std::string model = argc > 3 ? argv[3] : "dp";
        c.sand.surface = rheology::surface_from_name(model, true);
        c.numerics.cell = argc > 4 ? std::stod(argv[4]) : 0.005;
        foam::OpenfoamOptions o;
        if (argc > 5) o.solver = rheology::from_name<foam::Solver>(argv[5]);
        if (argc > 6) o.procs = std::stoi(argv[6]);
        o.write_inputs = argc > 7 && std::string(argv[7]) == "1";
        const bool force = argc > 8 && std::string(argv[8]) == "1";
        const foam::WrittenCase w = foam::write_case(c, o, argv[1], force);
        std::cout << w.dir.string() << ": " << w.model << ", " << w.solver << ", " << w.cells_r << " x " << w.cells_z
                  << " cells, " << w.files.size() << " files\n";
    } catch (const std::invalid_argument& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
