// granvisc collapse: the report of a collapse - the case, each model's run and the deposits
// compared, as one JSON document (summary.json and `collapse --json`) and as text.
//
// The JSON holds every number as computed, with its unit (io::Record; the caller denoises and
// adds provenance); a value with nothing to say (a ring's Lube et al. runout, a ratio without a
// reference, the dissipation share of a run that did not compute it) is null. The text is the
// table `collapse --run` prints.
#pragma once

#include "granvisc/io/record.hpp"
#include <optional>
#include <string>
#include <vector>

#include "granvisc/collapse/field_files.hpp"
#include "granvisc/collapse/run.hpp"
#include "granvisc/collapse/case.hpp"

namespace granvisc::collapse {

/// The friction law and the coefficients it uses (the regularised law's I_1^N as given or computed).
io::Record friction_json(const rheology::FrictionParams& f);

/// The case: geometry, materials, numerics, grid and the Lube et al. (2004) runout (null for a ring).
io::Record case_json(const CollapseCase& c);

/// Lube et al.'s runout [m] for a cylinder (lube_runout), NaN for a ring: their law is
/// for cylinders.
double lube_runout_or_nan(const CollapseCase& c);

/// The deposit's contour levels [m] from fractions of h0.
std::vector<double> deposit_levels(const CollapseCase& c, const std::vector<double>& fractions);

/// One run: its numbers, where its final deposit falls below each level, its snapshots and its
/// dissipation histogram.
io::Record run_json(const RunResult& r, const CollapseCase& c, const axisym::Grid& g,
                    const std::vector<double>& levels);

/// Each run's final deposit against the first run's: none for element 0, and none where either
/// run did not complete (nothing to compare).
std::vector<std::optional<axisym::DepositDifference>> deposit_differences(const std::vector<RunResult>& runs,
                                                                          const axisym::Grid& g, const CollapseCase& c,
                                                                          const std::vector<double>& levels);

/// A deposit difference against the run named `reference`; none for none.
std::optional<io::Record> deposit_json(const std::optional<axisym::DepositDifference>& d, const std::string& reference);

/// The summary of the runs: case, runs with their deposit differences, effects, diagnostics,
/// linear solver and axisym::threads (add_outputs_json adds the output folder, the VTK files and auto's choice).
io::Record summary_json(const CollapseCase& c, const std::vector<RunResult>& runs, const RunSettings& s,
                        const axisym::Grid& g, const std::vector<double>& levels,
                        const std::vector<std::optional<axisym::DepositDifference>>& diffs);

/// The summary's record of the outputs: "output" (the folder; null when `folder` is empty), "vtk"
/// ({"format", "nonfinite": the fields with non-finite values; with `fields` and the xml format,
/// "collections": model -> .pvd file}) and, when `auto_record` is given, "auto" (auto's choice).
/// `fields`: the field files written (nullptr: none).
void add_outputs_json(io::Record& summary, const std::string& folder, const std::string& vtk_format,
                      const CollapseFieldFiles* fields, const std::optional<io::Record>& auto_record);

/// The progress line of run `k` (from 0) of `n`, of the model `model`: the step, t, dt, the wall
/// time, this run's ETA and that of all runs (each run still to come taken as long as this one
/// in all).
std::string progress_text(const std::string& model, std::size_t k, std::size_t n, const Progress& p);

/// The text report: the case, the effects, one table row per run, each deposit against the
/// first run's, and the output folder (when not empty).
std::string summary_text(const CollapseCase& c, const std::vector<RunResult>& runs, const RunSettings& s,
                         const std::string& out, const std::vector<std::optional<axisym::DepositDifference>>& diffs);

}  // namespace granvisc::collapse
