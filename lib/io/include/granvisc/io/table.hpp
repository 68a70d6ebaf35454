// granvisc I/O: tables of numbers in the formats users' scripts write - CSV, JSON lines, .npy.
//
// A table is a sequence of rows of numbers. Readers take bytes (a file or stdin), recognise the
// format from its first bytes (the .npy magic; '[' or '{' for JSON lines; anything else CSV), and
// report each bad row (a wrong number of values, text that is not a number) with its row number
// instead of failing on it, so that a caller can carry on with the other rows or stop.
//   CSV         comma-separated numbers, one row per line; an optional header line of names
//               first; '#' starts a comment line; blank lines are skipped; nan, inf accepted.
//   JSON lines  one JSON value per line: an array of numbers (null for a missing value), or an
//               object {"D": [...], "p": x} whose arrays and numbers are concatenated in the
//               order of `object_keys`.
//   .npy        float64 (npy.hpp): a plain array of shape (n, w) or (w,), or a structured one.
// Writers produce the same format, every number as its shortest round-trip text (number.hpp);
// JSON lines write non-finite values as null.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace granvisc::io {

enum class TableFormat { csv, jsonl, npy };

const char* to_string(TableFormat f);

/// The format of `bytes` by their start (see above).
TableFormat sniff_table_format(const std::string& bytes);

struct Table {
    TableFormat format = TableFormat::csv;
    std::vector<std::string> header;     ///< CSV header names, .npy field names; empty when none
    std::size_t width = 0;               ///< values per row (the first good row's count, or the header's)
    std::vector<double> values;          ///< rows() * width values; a bad row's are NaN
    std::vector<std::string> row_error;  ///< per row: empty, or what is wrong with it
    std::vector<std::size_t> line;       ///< per row: its line in the text (1-based); 0 for .npy

    std::size_t rows() const { return row_error.size(); }
};

/// Read a table whose rows must have one of `widths` values (a row with another count is a bad
/// row; the table's width is that of the header or of the first row). JSON-lines objects are
/// read through `object_keys` (each key's value: a number, or an array of numbers; a missing
/// key contributes nothing). Throws std::invalid_argument naming `what` when the input as a whole
/// cannot be read (a malformed .npy, an unknown header name is left to the caller).
Table read_table(const std::string& bytes, const std::string& what, const std::vector<std::size_t>& widths,
                 const std::vector<std::string>& object_keys);

/// The bytes of a table in `format` with named columns: rows * names.size() values, row after row.
std::string table_bytes(TableFormat format, const std::vector<std::string>& names, std::size_t rows, const double* values);

}  // namespace granvisc::io
