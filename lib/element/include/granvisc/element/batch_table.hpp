// granvisc element test of a table of tensors (`element --batch`): the rows checked, evaluated
// through the batch evaluator (batch_eval.hpp) chunk by chunk, the result columns and the
// summary of a run.
//
// Input rows: Dxx Dyy Dzz Dxy Dxz Dyz [1/s], optionally p [Pa] (else Setup::p for every row).
// Result columns: theta_deg, then per yield surface s: eta_s [Pa s], nu_s [m^2/s],
// tdev_norm_over_p_s and tdev_relative_to_dp_s [-], the names and numbers of
// `element --tensor --json`. A row that cannot be evaluated (unreadable, a non-finite component,
// a negative pressure, von Mises without a yield stress) is reported by its number and its
// results are NaN.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/element/element.hpp"
#include "granvisc/io/record.hpp"
#include "granvisc/io/table.hpp"

namespace granvisc::element {

/// The input columns, in order: Dxx Dyy Dzz Dxy Dxz Dyz (p, the seventh, is optional).
const std::vector<std::string>& batch_input_columns();

/// The yield surfaces of `models`; throws std::invalid_argument for Barodesy (not a viscosity).
std::vector<rheology::Surface> batch_surfaces(const std::vector<Model>& models);

/// A header (CSV, or the fields of a structured .npy) must name the columns in granvisc's order;
/// throws std::invalid_argument naming `what` otherwise. No header: nothing to check.
void check_batch_header(const io::Table& t, const std::string& what);

/// Where a row is, for messages: "row 3 (line 5)" (1-based; the line for text formats).
std::string row_place(const io::BadRow& b);

/// The rows that cannot be evaluated, in row order: those the reader could not read, then per
/// read row a non-finite component, a pressure that is not finite and >= 0, or (von Mises
/// without tau_y) no yield stress p > 0.
std::vector<io::BadRow> batch_bad_rows(const io::Table& t, const Setup& setup,
                                       const std::vector<rheology::Surface>& surfaces);

/// One result column.
struct BatchColumn {
    std::string name, unit, meaning;
};
/// theta_deg, then eta_s, nu_s, tdev_norm_over_p_s, tdev_relative_to_dp_s per model.
std::vector<BatchColumn> batch_columns(const std::vector<Model>& models);
std::vector<std::string> column_names(const std::vector<BatchColumn>& columns);

/// What a run of evaluate_batch_table found besides the results.
struct BatchTableRun {
    std::size_t rows_with_trace = 0;   ///< rows whose D had a trace (their deviator was used)
    std::size_t first_with_trace = 0;  ///< the first of them (0-based)
    bool vectorised = false;           ///< every surface went through the vectorised loop
};

/// Evaluate every row of `t` (the bad rows `bad`, from batch_bad_rows, give NaN) for `surfaces`
/// with `setup`'s parameters, in chunks of `chunk` rows: each chunk's results (rows x
/// batch_columns, row after row) go to `sink` before the next is evaluated.
BatchTableRun evaluate_batch_table(const io::Table& t, const std::vector<io::BadRow>& bad, const Setup& setup,
                                   const std::vector<rheology::Surface>& surfaces,
                                   const std::function<void(const double* values, std::size_t rows)>& sink,
                                   std::size_t chunk = 4096);

/// The warnings of a run on the input `what`: the bad rows by number (the first 20, then how
/// many more), the rows that had a trace.
std::vector<std::string> batch_warnings(const std::string& what, const std::vector<io::BadRow>& bad,
                                        const BatchTableRun& run, std::size_t rows);

/// The JSON summary of a run: input, output, format, rows, bad_rows, rows_with_trace, columns,
/// norm, vectorised.
io::Record batch_summary_json(const std::string& input, const std::string& output, io::TableFormat format,
                              std::size_t rows, const std::vector<io::BadRow>& bad, const BatchTableRun& run,
                              const std::vector<BatchColumn>& columns);

}  // namespace granvisc::element
