// granvisc foam: write a complete OpenFOAM case for a collapse (granvisc collapse --openfoam).
//
// The case (OpenFOAM v1912 syntax, every dictionary readable by foamDictionary):
//   system/    blockMeshDict (the symmetric wedge, wedge.hpp, or the 3D quarter or slope box,
//              box.hpp; OpenfoamOptions::domain), controlDict (with the granularDiagnostics
//              function object), fvSchemes, fvSolution, setFieldsDict, decomposeParDict
//   constant/  transportProperties (sand: the plug-in with kinematic coefficients; air), g, hRef,
//              turbulenceProperties
//   0.orig/    U, p_rgh, alpha.sand (and alpha.air for multiphaseInterFoam), copied to 0/ too
//   case.foam  empty, for ParaView
//   plugin/    the viscosity plug-in's sources with granvisc's rheology kernel (Make/, *.H, *.C,
//              include/granvisc/rheology/*.hpp), built by Allrun with wmake into plugin/lib
//   Allrun, Allclean
// Everything is checked before anything is written: the case (collapse::validate, which refuses
// a cell that does not divide the domain), the options (a wedge angle outside (0, 10] deg, the
// slope scene: domain.hpp), the
// sand model (dp, mc or mn with mu = sin(phi) or mu(I): what the plug-in offers), and
// the target (an existing non-empty DIR without force). The case is assembled in a temporary
// folder beside DIR and renamed at the end (io::StagedFolder), so an interrupted write leaves no
// half case.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "granvisc/collapse/case.hpp"
#include "granvisc/foam/options.hpp"

namespace granvisc::foam {

struct WrittenCase {
    std::filesystem::path dir;       ///< the case folder
    std::vector<std::string> files;  ///< relative paths of the files written, in order
    std::string model;               ///< the plug-in's model name, e.g. granularDruckerPrager
    std::string solver;              ///< interFoam or multiphaseInterFoam
    std::string domain;              ///< wedge, quarter or slope
    int cells_r = 0, cells_z = 0;    ///< the wedge's cells (cells_z: the box's too)
    int cells_x = 0, cells_y = 0;    ///< the box's cells (quarter, slope)
    long cells = 0;                  ///< all cells of the mesh
    double wedge_angle = 0;          ///< [rad]
    double write_interval = 0;       ///< [s]
    double sand_volume_wedge = 0;    ///< initial sand volume inside the wedge sector [m^3] (wedge only)
    double sand_volume = 0;          ///< initial sand volume inside the mesh [m^3] (box.hpp)
};

/// The options with the slope scene's defaults filled in (resolve_slope; other domains as given).
OpenfoamOptions with_defaults(const OpenfoamOptions& o, const collapse::CollapseCase& c);

/// All checks of write_case, without writing (std::invalid_argument naming the value).
void validate_for_openfoam(const collapse::CollapseCase& c, const OpenfoamOptions& o);

/// Write the case into `dir` (see the file header). Throws std::invalid_argument for bad input
/// (before anything is written) and std::runtime_error for file-system failures.
/// `extra_files` (relative path, text) are written into the case too, e.g. the resolved scene.
WrittenCase write_case(const collapse::CollapseCase& c, const OpenfoamOptions& o, const std::filesystem::path& dir,
                       bool force, const std::vector<std::pair<std::string, std::string>>& extra_files = {});

}  // namespace granvisc::foam
