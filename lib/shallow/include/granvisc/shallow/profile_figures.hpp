// granvisc shallow: the figures of `granvisc shallow --out DIR` (SVG, granvisc::plot):
//   1D        u(z) of each surface (markers at a subset of the faces, staggered so that
//             coinciding surfaces stay visible) on Bagnold's exact profile (a line);
//   quasi-2D  theta(x, z) of one run, a map in x / L and z / H: the stations' faces
//             interpolated linearly in x and in sigma = z / h onto a uniform grid, nothing above
//             the free surface (drawn as a line), grey where the layer is not flowing
//             (||D|| < flow_floor max ||D|| at the station, as the statistics count it), a
//             diverging colour bar symmetric about theta = 0 in 100 bands, each cell in its
//             band's colour (plot::FieldMap::bands: the bar's colours, runs of one colour long).
#pragma once

#include <string>
#include <vector>

#include "granvisc/shallow/profiles.hpp"

namespace granvisc::shallow {

/// The 1D runs' u(z) against Bagnold (`error_max`: each run's max |u - u_exact| / u_s, for the notes).
std::string velocity_svg(const std::vector<ProfileRun>& runs, const std::vector<double>& error_max,
                         const solver1d::LayerParams& layer);

/// One quasi-2D run's theta(x, z) (`flow_floor`: MarchOptions::flow_floor).
std::string lode_map_svg(const ProfileRun& run, const solver1d::LayerParams& layer, double flow_floor);

/// The map's file name: theta_dp_eps0.01.svg.
std::string lode_map_name(const ProfileRun& run);

}  // namespace granvisc::shallow
