// granvisc element test of a table of tensors (`element --batch`): the rows checked, evaluated
// through the batch evaluator (batch_eval.hpp) chunk by chunk, the result columns and the
// summary of a run.
//
// Input rows: Dxx Dyy Dzz Dxy Dxz Dyz [1/s], optionally p [Pa] (else Setup::p for every row).
// Result columns: theta_deg, then per yield surface s: eta_s [Pa s], nu_s [m^2/s],
// tdev_norm_over_p_s and tdev_relative_to_dp_s [-], the names and numbers of
// `element --tensor --json`. A row that cannot be evaluated (unreadable, a non-finite component,
// a pressure that is not finite and >= 0, von Mises without a yield stress) has NaN results and
// is reported with the others of its kind: one warning per kind of problem, naming how many
// rows, the first few by number and what is wrong with the first (batch_warnings). The same
// rule holds for the C interface and the Python module (lib/capi), which check their arrays of
// tensors row by row with batch_row_problem.
#pragma once

#include <cmath>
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

/// What is wrong with a row that cannot be evaluated; each kind is warned about once a run.
enum class BadRowKind {
    unreadable,    ///< the reader could not read it (a wrong count, text that is not a number)
    strain_rate,   ///< a component of D is not finite
    pressure,      ///< its own p is not finite and >= 0
    yield_stress,  ///< von Mises without tau_y, and p = 0: no yield stress
};

/// A row that cannot be evaluated: where it is, what is wrong (error) and its kind.
struct BatchBadRow : io::BadRow {
    BadRowKind kind = BadRowKind::unreadable;
};

/// Whether von Mises, if among `surfaces`, has no yield stress of its own (tau_y < 0: tau_y =
/// sin(phi) p per row, so each row needs p > 0).
bool batch_vm_needs_p(const std::vector<rheology::Surface>& surfaces, double tau_y);

/// Whether a row can be evaluated: D = d[0..5] [1/s] finite, at pressure p [Pa], the row's own
/// when p_per_row (then finite and >= 0), else the run's (checked once, by Setup::validate);
/// p > 0 when vm_needs_p.
inline bool batch_row_ok(const double* d, double p, bool p_per_row, bool vm_needs_p) {
    bool ok = true;
    for (std::size_t k = 0; k < 6; ++k) ok = ok && std::isfinite(d[k]);
    if (p_per_row) ok = ok && std::isfinite(p) && p >= 0;
    return ok && (!vm_needs_p || p > 0);
}

/// The C interface's fast path for a chunk of n rows d[6 i .. 6 i + 5], p[i * p_stride]: one pass
/// without a branch per row. True: every row can be evaluated (batch_row_ok), and the number of
/// rows whose D has a trace is added to `with_trace`. False: some row needs batch_row_ok - a bad
/// one, or a finite one whose sum of components overflows.
inline bool batch_rows_ok(const double* d, const double* p, std::size_t p_stride, std::size_t n, bool p_per_row,
                          bool vm_needs_p, std::size_t& with_trace) {
    bool ok = true;
    std::size_t traces = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double* r = d + 6 * i;
        const double pi = p[i * p_stride];
        const double tr = r[0] + r[1] + r[2];
        ok &= std::isfinite(tr + r[3] + r[4] + r[5]);  // finite only when each component is
        ok &= !p_per_row || (std::isfinite(pi) && pi >= 0);
        ok &= !vm_needs_p || pi > 0;
        traces += tr != 0.0;
    }
    with_trace += traces;
    return ok;
}

/// The problem of a row (arguments as batch_row_ok): kind and error set and true returned when
/// it cannot be evaluated.
bool batch_row_problem(const double* d, double p, bool p_per_row, bool vm_needs_p, BatchBadRow& out);

/// The rows that cannot be evaluated, in row order: those the reader could not read, and the
/// read rows with a problem (batch_row_problem).
std::vector<BatchBadRow> batch_bad_rows(const io::Table& t, const Setup& setup,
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
    /// Count the row `row` (0-based) when its D has a trace.
    void note_trace(const rheology::Sym3& d, std::size_t row) {
        if (rheology::trace(d) != 0.0 && rows_with_trace++ == 0) first_with_trace = row;
    }
    /// Count `count` more rows with a trace among d[0 .. n - 1], the first of them row `row0`.
    void note_traces(const rheology::Sym3* d, std::size_t n, std::size_t row0, std::size_t count) {
        if (count > 0 && rows_with_trace == 0)
            for (std::size_t i = 0; i < n; ++i)
                if (rheology::trace(d[i]) != 0.0) {
                    first_with_trace = row0 + i;
                    break;
                }
        rows_with_trace += count;
    }
};

/// Evaluate every row of `t` (the bad rows `bad`, from batch_bad_rows, give NaN) for `surfaces`
/// with `setup`'s parameters, in chunks of `chunk` rows: each chunk's results (rows x
/// batch_columns, row after row) go to `sink` before the next is evaluated.
BatchTableRun evaluate_batch_table(const io::Table& t, const std::vector<BatchBadRow>& bad, const Setup& setup,
                                   const std::vector<rheology::Surface>& surfaces,
                                   const std::function<void(const double* values, std::size_t rows)>& sink,
                                   std::size_t chunk = 4096);

/// The warnings of a run on the input `what`, one per kind of bad row (in the order of their
/// first rows) and one for the rows that had a trace. A kind with one row:
///   "in.csv: row 3 (line 4): Dyy = nan: expected a finite strain rate [1/s]: its results are NaN";
/// with several, how many, the first five places, and the first one's problem:
///   "in.csv: 7 rows with a non-finite strain rate (row 3 (line 4), row 5 (line 6), ... and 2 more):
///    their results are NaN; the first: Dyy = nan: expected a finite strain rate [1/s]".
/// `place` words where a row is (row_place for files).
std::vector<std::string> batch_warnings(const std::string& what, const std::vector<BatchBadRow>& bad,
                                        const BatchTableRun& run, std::size_t rows,
                                        const std::function<std::string(const io::BadRow&)>& place = row_place);

/// The refusal of the first bad row under --strict (`what`: "in.csv"): "in.csv: row 3 (line 4):
/// Dyy = nan: expected a finite strain rate [1/s] (--strict)".
std::string batch_strict_message(const std::string& what, const BatchBadRow& first,
                                 const std::function<std::string(const io::BadRow&)>& place = row_place,
                                 const std::string& strict = "--strict");

/// The JSON summary of a run: input, output, format, rows, bad_rows, rows_with_trace, columns,
/// norm, vectorised.
io::Record batch_summary_json(const std::string& input, const std::string& output, io::TableFormat format,
                              std::size_t rows, const std::vector<BatchBadRow>& bad, const BatchTableRun& run,
                              const std::vector<BatchColumn>& columns);

}  // namespace granvisc::element
