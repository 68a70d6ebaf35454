// tests/element: a table of tensors through the element test (batch_table.hpp): the rows that
// cannot be evaluated, the columns, the numbers against element::evaluate row by row, the
// chunks, the warnings and the summary.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "granvisc/element/batch_table.hpp"

using namespace granvisc;
using namespace granvisc::element;
namespace rh = granvisc::rheology;

namespace {
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

/// A table of 7-wide rows (D and p) held in its own storage.
io::Table table_of(const std::vector<std::vector<double>>& rows) {
    io::Table t;
    t.width = 7;
    t.rows = rows.size();
    for (const auto& r : rows) t.storage.insert(t.storage.end(), r.begin(), r.end());
    t.values = t.storage.data();
    for (std::size_t i = 0; i < rows.size(); ++i) t.line.push_back(i + 2);  // a CSV with a header line
    return t;
}

bool same(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    if (std::isinf(a) || std::isinf(b)) return a == b;
    return std::fabs(a - b) <= 1e-13 * std::fmax(std::fabs(a), std::fabs(b));
}
}  // namespace

TEST_CASE("batch table: each good row gives element::evaluate's numbers, each bad row NaN and a warning",
          "[element][batch]") {
    const io::Table t = table_of({{-2, 1, 1, 0, 0, 0, 1000},
                                  {0, 0, 0, 0, 0.5, 0, 10},
                                  {1, not_a_number, 0, 0, 0, 0, 1},
                                  {1, 0, -1, 0, 0, 0, -5},
                                  {1, 0.2, 0.1, 0.3, 0, 0, 50},  // a trace: its deviator is used
                                  {0, 0, 0, 0, 0, 0, 1}});
    Setup setup;
    setup.models = {rh::Surface::drucker_prager, rh::Surface::mohr_coulomb, rh::Surface::matsuoka_nakai,
                    rh::Surface::von_mises};
    const std::vector<rh::Surface> surfaces = batch_surfaces(setup.models);
    const std::vector<BatchBadRow> bad = batch_bad_rows(t, setup, surfaces);
    REQUIRE(bad.size() == 2);
    CHECK(bad[0].row == 2);
    CHECK(bad[0].error == "Dyy = nan: expected a finite strain rate [1/s]");
    CHECK(bad[0].kind == BadRowKind::strain_rate);
    CHECK(bad[1].row == 3);
    CHECK(bad[1].error == "p = -5: expected a finite pressure >= 0 Pa");
    CHECK(bad[1].kind == BadRowKind::pressure);
    CHECK(row_place(bad[1]) == "row 4 (line 5)");

    const std::vector<BatchColumn> columns = batch_columns(setup.models);
    const std::vector<std::string> names = column_names(columns);
    REQUIRE(names.size() == 1 + 4 * 4);
    CHECK(names[0] == "theta_deg");
    CHECK(names[1] == "eta_dp");
    CHECK(names[8] == "tdev_relative_to_dp_mc");
    CHECK(names[16] == "tdev_relative_to_dp_vm");

    std::vector<double> all, chunked;
    std::size_t calls = 0;
    const BatchTableRun run = evaluate_batch_table(
        t, bad, setup, surfaces, [&](const double* v, std::size_t rows) { all.insert(all.end(), v, v + rows * 17); });
    evaluate_batch_table(
        t, bad, setup, surfaces,
        [&](const double* v, std::size_t rows) {
            ++calls;
            chunked.insert(chunked.end(), v, v + rows * 17);
        },
        4);
    REQUIRE(all.size() == t.rows * 17);
    CHECK(calls == 2);  // 6 rows in chunks of 4
    bool identical = chunked.size() == all.size();
    for (std::size_t i = 0; identical && i < all.size(); ++i)
        identical = all[i] == chunked[i] || (std::isnan(all[i]) && std::isnan(chunked[i]));
    CHECK(identical);
    CHECK(run.rows_with_trace == 1);
    CHECK(run.first_with_trace == 4);

    for (std::size_t i = 0; i < t.rows; ++i) {
        INFO("row " << i);
        const double* row = all.data() + i * 17;
        if (i == 2 || i == 3) {
            for (int c = 0; c < 17; ++c) CHECK(std::isnan(row[c]));
            continue;
        }
        Setup s = setup;
        s.p = t.values[i * 7 + 6];
        const Report r = evaluate(rh::Sym3{t.values[i * 7], t.values[i * 7 + 1], t.values[i * 7 + 2],
                                           t.values[i * 7 + 3], t.values[i * 7 + 4], t.values[i * 7 + 5]},
                                  s);
        CHECK(same(row[0], r.tensor.theta * 180.0 / rh::pi));
        for (std::size_t k = 0; k < 4; ++k) {
            CHECK(same(row[1 + 4 * k], r.results[k].eta));
            CHECK(same(row[2 + 4 * k], r.results[k].nu));
            CHECK(same(row[3 + 4 * k], r.results[k].tdev_norm_over_p));
            if (!r.at_rest) CHECK(same(row[4 + 4 * k], r.results[k].tdev_relative_to_dp));
        }
    }

    const std::vector<std::string> w = batch_warnings("in.csv", bad, run, t.rows);
    REQUIRE(w.size() == 3);
    CHECK(w[0] == "in.csv: row 3 (line 4): Dyy = nan: expected a finite strain rate [1/s]: its results are NaN");
    CHECK(w[2] ==
          "in.csv: 1 of 6 tensors have a trace (the first: row 5): their deviator is used (incompressible flow, tr D "
          "= 0)");
    const nlohmann::json doc = batch_summary_json("in.csv", "out.csv", io::TableFormat::csv, t.rows, bad, run, columns);
    CHECK(doc["rows"] == 6);
    CHECK(doc["bad_rows"].size() == 2);
    CHECK(doc["bad_rows"][1]["row"] == 4);
    CHECK(doc["columns"].size() == 17);
    CHECK(doc["columns"][1]["unit"] == "Pa s");
    CHECK(doc["format"] == "csv");
    CHECK(doc["vectorised"] == run.vectorised);
}

TEST_CASE("batch table: Barodesy is refused (not a viscosity), von Mises without a yield stress needs p > 0",
          "[element][batch]") {
    CHECK_THROWS_WITH(batch_surfaces({rh::Surface::drucker_prager, Model::barodesy()}),
                      "effects.yield_surface: barodesy is not a viscosity: --batch evaluates vm, dp, mc, mn");
    const io::Table t = table_of({{-2, 1, 1, 0, 0, 0, 0}});
    Setup s;
    s.models = {rh::Surface::von_mises};
    const auto bad = batch_bad_rows(t, s, batch_surfaces(s.models));
    REQUIRE(bad.size() == 1);
    CHECK(bad[0].error == "von Mises needs a yield stress > 0: p > 0 or --tau-y");
    s.tau_y = 2.0;
    CHECK(batch_bad_rows(t, s, batch_surfaces(s.models)).empty());
}

TEST_CASE("batch table: a header must name the columns in granvisc's order", "[element][batch]") {
    io::Table t = table_of({});
    t.header = {"Dxx", "Dyy", "Dzz", "Dxy", "Dxz", "Dyz", "p"};
    CHECK_NOTHROW(check_batch_header(t, "in.csv"));
    t.header = {"Dyy", "Dxx", "Dzz", "Dxy", "Dxz", "Dyz"};
    CHECK_THROWS_WITH(check_batch_header(t, "in.csv"),
                      "in.csv: columns 'Dyy,Dxx,Dzz,Dxy,Dxz,Dyz': expected 'Dxx,Dyy,Dzz,Dxy,Dxz,Dyz'");
}

TEST_CASE("batch table: one warning per kind of bad row, in the order of their first rows", "[element][batch]") {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> rows;
    for (int i = 0; i < 8; ++i) rows.push_back({1, 0, -1, 0, 0, 0, i == 1 || i == 6 ? -1.0 : 2.0});  // p < 0
    for (int i = 0; i < 7; ++i) rows.push_back({1, 0, -1, inf, 0, 0, 1});                            // 7 x inf
    rows.push_back({0, 0, 0, 0, 0, 0, not_a_number});                                                // p = NaN
    const io::Table t = table_of(rows);
    Setup setup;
    const auto surfaces = batch_surfaces(setup.models);
    const std::vector<BatchBadRow> bad = batch_bad_rows(t, setup, surfaces);
    REQUIRE(bad.size() == 10);
    BatchTableRun run;
    const std::vector<std::string> w = batch_warnings("in.csv", bad, run, t.rows);
    REQUIRE(w.size() == 2);
    CHECK(w[0] ==
          "in.csv: 3 rows with a pressure that is not finite and >= 0 (row 2 (line 3), row 7 (line 8), row 16 (line "
          "17)): their results are NaN; the first: p = -1: expected a finite pressure >= 0 Pa");
    CHECK(w[1] ==
          "in.csv: 7 rows with a non-finite strain rate (row 9 (line 10), row 10 (line 11), row 11 (line 12), row 12 "
          "(line 13), row 13 (line 14), ... and 2 more): their results are NaN; the first: Dxy = inf: expected a "
          "finite strain rate [1/s]");
    // another place, and --strict's refusal of the first
    auto index = [](const io::BadRow& b) { return "index " + std::to_string(b.row); };
    CHECK(batch_warnings("tensors", {bad[0]}, run, t.rows, index)[0] ==
          "tensors: index 1: p = -1: expected a finite pressure >= 0 Pa: its results are NaN");
    CHECK(batch_strict_message("in.csv", bad[0]) ==
          "in.csv: row 2 (line 3): p = -1: expected a finite pressure >= 0 Pa (--strict)");
    CHECK(batch_strict_message("tensors", bad[0], index, "strict") ==
          "tensors: index 1: p = -1: expected a finite pressure >= 0 Pa (strict)");
}

TEST_CASE("batch table: the one-pass check of a chunk passes only good rows, traces counted as row by row",
          "[element][batch]") {
    const double inf = std::numeric_limits<double>::infinity(), big = 1e308;
    const std::vector<std::vector<double>> rows = {
        {big, big, -big, big, big, big, 1},  // finite, though its sum overflows
        {inf, -inf, 0, 0, 0, 0, 1},          // inf - inf: NaN
        {0, 0, 0, 0, 0, not_a_number, 1},   {1, 2, 3, 0, 0, 0, -0.0}, {1, 2, 3, 0, 0, 0, 0},
        {1, 0, -1, 0, 0, 0, inf},           {-1, 0, 1, 0, 0, 0, 5},
    };
    for (const bool p_per_row : {false, true})
        for (const bool vm_needs_p : {false, true})
            for (std::size_t i = 0; i < rows.size(); ++i) {
                INFO("row " << i << " p_per_row " << p_per_row << " vm_needs_p " << vm_needs_p);
                const double* d = rows[i].data();
                BatchBadRow b;
                const bool bad = batch_row_problem(d, d[6], p_per_row, vm_needs_p, b);
                CHECK(batch_row_ok(d, d[6], p_per_row, vm_needs_p) == !bad);
                std::size_t traces = 0;  // the fast path: true only for good rows; row 0's sum overflows
                CHECK(batch_rows_ok(d, d + 6, 0, 1, p_per_row, vm_needs_p, traces) == (!bad && i != 0));
                if (!bad && i != 0) {
                    BatchTableRun one, chunk;
                    const rh::Sym3 s{d[0], d[1], d[2], d[3], d[4], d[5]};
                    one.note_trace(s, 3);
                    chunk.note_traces(&s, 1, 3, traces);
                    CHECK(one.rows_with_trace == chunk.rows_with_trace);
                    CHECK(one.first_with_trace == chunk.first_with_trace);
                }
            }
    CHECK_FALSE(batch_row_ok(rows[0].data(), -1.0, true, false));
    CHECK(batch_row_ok(rows[0].data(), 1.0, true, true));
}
