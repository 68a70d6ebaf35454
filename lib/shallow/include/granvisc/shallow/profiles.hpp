// granvisc shallow: the depth profiles of `granvisc shallow --out DIR` - per run (a surface, and in
// quasi-2D an epsilon) and station, at the faces z = sigma h, sigma = f / N_z: z, the velocity u
// (solver1d::face_velocities: the solver keeps it at the cell centres), the Lode angle theta of
// D [deg], ||D|| = sqrt(tr(D^2)/2) (paper eq. 8), the deviatoric stress tau = 2 rho nu D
// (tau_xx, tau_yy, tau_zz, tau_xz; tau_xy = tau_yz = 0 in plane shear and on the channel axis;
// the stress is -p I + tau, positive in tension) and the lithostatic pressure p; in 1D also
// Bagnold's exact u (u_exact, NaN when there is none).
//
// Files: one CSV per run (profiles_<model>.csv in 1D, profiles_<model>_eps<eps>.csv in
// quasi-2D): a '#' line saying what the columns are, a header naming each column with its unit
// (x_m, u_m_per_s, theta_deg, ...), one row per station and face; and profiles.json, every run
// with the same numbers (each with its unit, the version and the scene: io::described).
#pragma once

#include <string>
#include <vector>

#include "granvisc/io/record.hpp"
#include "granvisc/rheology/rheology.hpp"
#include "granvisc/solver1d/layer.hpp"

namespace granvisc::shallow {

/// One run's stations, as the files show them.
struct ProfileRun {
    rheology::Surface model = rheology::Surface::drucker_prager;
    double eps = 0;  ///< quasi-2D: the run's eps; 1D: NaN
    std::vector<solver1d::Station> stations;
};

/// The CSV's file name: profiles_dp.csv (1D), profiles_dp_eps0.01.csv (quasi-2D).
std::string profile_csv_name(const ProfileRun& run);

/// The CSV text of one run (`layer`: Bagnold's u in 1D).
std::string profile_csv(const ProfileRun& run, const solver1d::LayerParams& layer);

/// The column names of profile_csv, in order (1D: with u_exact_m_per_s).
std::vector<std::string> profile_columns(bool one_d);

/// The record of profiles.json: "mode", the norm and stress conventions, and per run "model",
/// "eps" (quasi-2D), "csv" (its file) and "stations" (x, depth, and per face sigma, z, u,
/// [u_exact,] theta_deg, normD, tau_xx, tau_yy, tau_zz, tau_xz, p).
io::Record profiles_record(const std::vector<ProfileRun>& runs, const solver1d::LayerParams& layer);

}  // namespace granvisc::shallow
