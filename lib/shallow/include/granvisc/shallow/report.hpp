// granvisc shallow: the report of `granvisc shallow` - the 1D runs against Bagnold and the
// quasi-2D epsilon sweep, each as one JSON document (the caller adds provenance and the scene)
// and as the text tables it prints.
//
// SI units, angles in degrees (keys and columns ending in _deg / [deg]); a value with nothing to
// say (no Bagnold solution, an exponent fitted to fewer than two points, no threshold within the
// sweep) is null in JSON. The norm is ||A|| = sqrt(tr(A^2)/2) (eq. 8).
#pragma once

#include "granvisc/io/record.hpp"
#include <string>
#include <vector>

#include "granvisc/solver1d/layer1d.hpp"
#include "granvisc/shallow/auto_choice.hpp"
#include "granvisc/shallow/sweep.hpp"

namespace granvisc::shallow {

/// IDA's counters.
io::Record stats_json(const solver1d::IdaStats& st);

/// The layer, its material and the spreading channel (slope in degrees, the norm in words).
io::Record params_json(const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread);

/// 1D: one run of surface `m` against Bagnold's surface velocity.
io::Record layer1d_run_json(rheology::Surface m, const solver1d::Layer1dResult& r, const solver1d::LayerParams& layer,
                            const solver1d::Layer1dOptions& opt);

/// 1D: the document, of the runs (layer1d_run_json each), Bagnold's I, the options and params_json.
io::Record layer1d_json(const std::vector<io::Record>& runs, const solver1d::LayerParams& layer,
                        const solver1d::SpreadingParams& spread, const solver1d::Layer1dOptions& opt);

/// 1D text: the case, Bagnold's I and u_s, the table's column heads (four lines).
std::string layer1d_text_header(const solver1d::LayerParams& layer, const solver1d::Layer1dOptions& opt);

/// 1D text: the table row of one run.
std::string layer1d_text_row(rheology::Surface m, const solver1d::Layer1dResult& r);

/// 1D: the warning for a run without steady state, "" for a steady one.
std::string layer1d_warning(rheology::Surface m, const solver1d::Layer1dResult& r);

/// Quasi-2D: where max|theta| is, as x / L [-] (L = H / eps).
double lode_max_x_over_length(const SweepRun& r, const solver1d::LayerParams& layer);

/// Quasi-2D: the warnings of the runs to show: all of DP's, and of the others those that DP
/// does not share (no steady state, a flow turned subcritical), prefixed by the surface.
std::vector<std::string> sweep_warnings(const SweepResult& res);

/// Quasi-2D: one run: max|theta| and where, eq. 45, the differences against DP, the dissipation
/// histogram, the stations, Froude numbers, steady state and IDA's counters.
io::Record sweep_run_json(const SweepRun& r, const solver1d::LayerParams& layer,
                          const solver1d::SpreadingParams& spread);

/// auto's choices: per epsilon (key eps) the choice's record (scene::choice_record:
/// the surface, the reason, the Lode-angle bound [deg], the stress errors, the tolerance).
std::vector<io::Record> auto_json(const std::vector<EpsChoice>& choices);

/// Quasi-2D: the document: the runs, the exponent fits, the threshold, the options, params_json,
/// auto's choices and the effects (`model_names`: the surfaces as named, auto included).
io::Record sweep_json(const AutoSweep& s, const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                      const solver1d::MarchOptions& march, const SweepParams& sweep,
                      const std::vector<std::string>& model_names);

/// Quasi-2D text: the case, one table row per run, the exponent, the threshold, auto's choices
/// and the total wall time.
std::string sweep_text(const AutoSweep& s, const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                       const solver1d::MarchOptions& march, const SweepParams& sweep);

}  // namespace granvisc::shallow
