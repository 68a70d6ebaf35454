// granvisc I/O: NumPy .npy files of float64 (format versions 1.0, 2.0 and 3.0).
//
// A .npy file is the magic "\x93NUMPY", a version (major, minor), the header length (2 bytes
// little endian in 1.0, 4 bytes in 2.0 and 3.0), a Python dict literal
//     {'descr': '<f8', 'fortran_order': False, 'shape': (n, 6), }
// padded with spaces to a multiple of 64 bytes and ended by '\n', then the raw data
// (https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html). granvisc reads
// float64 arrays, plain ('<f8', C or Fortran order) or structured with float64 fields only
// ([('eta_mn', '<f8'), ...], read as a last dimension of one column per field); it writes
// plain arrays and structured ones, so that numpy.load gives named columns.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace granvisc::io {

/// A float64 array in C order (the last index fastest).
struct NpyArray {
    std::vector<std::size_t> shape;   ///< structured: the record shape plus one axis of fields
    std::vector<std::string> fields;  ///< field names of a structured array; empty for a plain one
    std::vector<double> data;         ///< prod(shape) values
};

/// What the header of a .npy file says, and where its data start.
struct NpyHeader {
    std::vector<std::size_t> shape;   ///< as written (without the axis of fields)
    std::vector<std::string> fields;  ///< structured: the field names; empty for a plain array
    bool fortran_order = false;
    std::size_t data_offset = 0;  ///< bytes before the data
    std::size_t values = 0;       ///< float64 values in the data block (records * fields)
};

/// Parse the header of .npy bytes and check that the data block holds every value. Throws as
/// parse_npy does.
NpyHeader parse_npy_header(std::string_view bytes, const std::string& what);

/// The header (version 1.0) of a one-dimensional structured array of `rows` float64 records;
/// the caller writes rows * fields.size() doubles after it.
std::string npy_structured_header(std::size_t rows, const std::vector<std::string>& fields);

/// Parse .npy bytes. Throws std::invalid_argument naming `what` and the problem (not a .npy file,
/// a dtype other than float64, big endian, a truncated data block).
NpyArray parse_npy(std::string_view bytes, const std::string& what);

/// .npy bytes (version 1.0) of a plain float64 array of `shape` (C order); data.size() must be
/// the product of shape.
std::string npy_bytes(const std::vector<std::size_t>& shape, const double* data);

/// .npy bytes of a one-dimensional structured array of `rows` records with float64 fields
/// `fields`; data holds rows * fields.size() values, record after record.
std::string npy_structured_bytes(std::size_t rows, const std::vector<std::string>& fields, const double* data);

}  // namespace granvisc::io
