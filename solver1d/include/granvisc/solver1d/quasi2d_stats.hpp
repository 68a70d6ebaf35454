// granvisc solver1d: the per-station statistics of a quasi-2D solution (both formulations,
// march.hpp and transient.hpp), accumulated into a MarchResult.
//
// From the full strain-rate tensor D of the solution at the N_z + 1 faces of a station
// (eta_f = f / N_z), its pressure p and the viscosity nu the residual used:
//   * max |theta| over the flowing faces, ||D|| >= flow_floor * max ||D|| at the station, with
//     ||D|| = sqrt(tr(D^2)/2) (paper eq. 8), and at the edge of that region, interpolated
//     linearly in sigma between the faces that bracket it (so the value converges with N_z
//     instead of jumping with the face positions); where it occurs (x, sigma); the eq. 45 estimate
//     there (scaling.hpp);
//   * the dissipated power 4 rho nu ||D||^2 dV (b(0) = 1 m), binned over theta, and its share at
//     |theta| < 5 deg; a station carries the length dx it is given (right-endpoint rule);
//   * faces where the uncapped eta / rho lies outside [nu_min, nu_max] (every station);
//   * the station's depth profile at its faces (set_depth_profile, layer.hpp).
// A station given dx = 0 (the inlet: an imposed plane profile) sets only its own lode_max and
// is left out of the other statistics.
#pragma once

#include <vector>

#include "granvisc/solver1d/march.hpp"

namespace granvisc::solver1d {

class Quasi2dStatistics {
public:
    /// `length`: L = H / eps [m] (for eq. 45). Sets the bins of res. The parameters are copied
    /// (a temporary may be passed); `res` is written to and must outlive the statistics.
    Quasi2dStatistics(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt, double length,
                      MarchResult& res);
    Quasi2dStatistics(const LayerParams&, const SpreadingParams&, const MarchOptions&, double, MarchResult&&) = delete;
    /// Adds station st (x, depth, width_ratio and the velocity profile u set) with its N_z + 1 faces; dx [m] is the
    /// length it stands for (0: the inlet). Sets st.lode_max and appends st to the result's stations.
    void add(Station st, const std::vector<FaceSample>& faces, double dx);
    /// Sets the power fraction at |theta| < 5 deg.
    void finish();

private:
    LayerParams prm_;
    SpreadingParams spread_;
    MarchOptions opt_;
    double length_;
    MarchResult& res_;
    double bin_ = 0;
    int nbins_ = 0;
    double power_low_ = 0, power_total_ = 0;
};

}  // namespace granvisc::solver1d
