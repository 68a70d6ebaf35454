// granvisc collapse: the fields of collapse runs written into an output folder, one file per state
// a run hands over (RunCallbacks::on_state).
//
// xml: vtk/<model>_NNN_<label>.vti (VTK image data, numbered so that the files sort in time
// order) and vtk/<model>.pvd, rewritten with each file so that a stopped run has one, giving
// ParaView each file's time in seconds. legacy: vtk/<model>_<label>.vtk (ASCII). '=' in a label
// ("t=0.1") becomes '_'. The states at the write times are written only when the vtk diagnostic
// is on; "last_good" and "interrupted" always. A field holding non-finite values is written as
// it is, reported through `warn` and recorded (nonfinite()).
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/axisym/solver.hpp"
#include "granvisc/axisym/vti.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/record.hpp"

namespace granvisc::collapse {

class CollapseFieldFiles {
public:
    /// `format`: "xml" or "legacy"; `title`: the legacy files' title line before the model;
    /// `sand_fraction`: alpha below which a cell has no sand (axisym::DiagnosticParams), where
    /// theta_deg and the ratios are undefined.
    CollapseFieldFiles(io::StagedFolder& folder, std::string format, std::string title, bool vtk_at_write_times,
                       double sand_fraction, std::function<void(const std::string&)> warn);

    /// Write one state of `model`'s run (the signature of RunCallbacks::on_state after the model).
    void write(const std::string& model, const axisym::Simulation& sim, const std::string& label,
               const std::vector<double>* mc_dp, const std::vector<double>* mn_dp);

    /// Fields with non-finite values: model, t, field, cells, file (the summary's vtk.nonfinite).
    const std::vector<io::Record>& nonfinite() const { return nonfinite_; }
    /// Per model, the .pvd file written (xml only).
    std::map<std::string, std::string> collections() const;

    /// The bookkeeping a restart state keeps: each model's .pvd entries, the non-finite records.
    const std::map<std::string, std::vector<axisym::PvdEntry>>& series() const { return pvd_; }
    nlohmann::json nonfinite_json() const;
    /// Back to a restart state's bookkeeping (a resumed run), each .pvd file rewritten from it.
    void restore(const std::map<std::string, std::vector<axisym::PvdEntry>>& series, const nlohmann::json& nonfinite);

private:
    io::StagedFolder& folder_;
    std::string format_, title_;
    bool vtk_at_write_times_;
    double sand_fraction_;
    std::function<void(const std::string&)> warn_;
    std::map<std::string, std::vector<axisym::PvdEntry>> pvd_;
    std::vector<io::Record> nonfinite_;
};

}  // namespace granvisc::collapse
