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
#include <string_view>
#include <vector>

namespace granvisc::io {

enum class TableFormat { csv, jsonl, npy };

const char* to_string(TableFormat f);

/// The format of `bytes` by their start (see above).
TableFormat sniff_table_format(std::string_view bytes);

/// A row that could not be read, by its number.
struct BadRow {
    std::size_t row = 0;   ///< 0-based
    std::size_t line = 0;  ///< its line in the text (1-based); 0 for .npy
    std::string error;     ///< what is wrong with it
};

struct Table {
    TableFormat format = TableFormat::csv;
    std::vector<std::string> header;  ///< CSV header names, .npy field names; empty when none
    std::size_t width = 0;            ///< values per row (the header's count, or the first good row's)
    std::size_t rows = 0;
    const double* values = nullptr;  ///< rows * width values, row after row; a bad row's are NaN
    std::vector<BadRow> bad;         ///< the rows that could not be read, in order
    std::vector<std::size_t> line;   ///< text formats: each row's line (1-based); empty for .npy
    std::vector<double> storage;     ///< what `values` points into, unless into the input (.npy)
};

/// Read a table whose rows must have one of `widths` values (a row with another count is a bad
/// row; the table's width is that of the header or of the first row). JSON-lines objects are
/// read through `object_keys` (each key's value: a number, or an array of numbers; a missing
/// key contributes nothing; another key makes a bad row). A C-order .npy is not copied: `values`
/// points into `bytes`, which must outlive the table. Throws std::invalid_argument naming `what`
/// when the input as a whole cannot be read (a malformed .npy).
Table read_table(std::string_view bytes, const std::string& what, const std::vector<std::size_t>& widths,
                 const std::vector<std::string>& object_keys);
/// A temporary would not outlive the table that may point into it.
Table read_table(std::string&& bytes, const std::string& what, const std::vector<std::size_t>& widths,
                 const std::vector<std::string>& object_keys) = delete;

/// What comes before the rows: the CSV header line, the .npy header (for `rows` records);
/// nothing for JSON lines.
std::string table_header_bytes(TableFormat format, const std::vector<std::string>& names, std::size_t rows);

/// Append `rows` rows (rows * names.size() values, row after row) in `format` to `out`.
void append_table_rows(TableFormat format, const std::vector<std::string>& names, std::size_t rows,
                       const double* values, std::string& out);

/// Header and rows together.
std::string table_bytes(TableFormat format, const std::vector<std::string>& names, std::size_t rows,
                        const double* values);

}  // namespace granvisc::io
