// granvisc I/O: large inputs and outputs without extra copies.
//
// InputBytes holds a whole input: a regular file is mapped into memory (read only, no copy), and
// stdin or a pipe is read into a buffer; read_small_file reads a small regular file, bounded. OutputStream writes a
// file under a temporary name beside its target and renames it into place in commit(); if never committed (an error on
// the way), the temporary file is removed, so no half-written result is left. Writing to stdout checks every write.
// Errors throw std::runtime_error naming the path (std::invalid_argument for input files that cannot be opened: bad
// input).
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace granvisc::io {

class InputBytes {
public:
    /// `path` "-" reads stdin.
    explicit InputBytes(const std::string& path);
    ~InputBytes();
    InputBytes(const InputBytes&) = delete;
    InputBytes& operator=(const InputBytes&) = delete;

    const char* data() const { return data_; }
    std::size_t size() const { return size_; }
    std::string_view view() const { return {data_, size_}; }

private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    void* map_ = nullptr;  ///< mmap'ed region (regular files)
    std::string buffer_;   ///< stdin and pipes
};

/// The whole of a small regular file (a scene, a configuration), read through at most max_bytes.
/// Refused with std::invalid_argument, the message starting with `what` ("--scene 'f.json'"):
/// before reading, a missing file, a folder, a FIFO, device or socket (expected: `expected`,
/// "a JSON scene file") and a file above max_bytes (expected: `limited` of at most that size,
/// "a scene file"); while reading, a read error or a file that grew beyond max_bytes.
std::string read_small_file(const std::string& path, long max_bytes, const std::string& what,
                            const std::string& expected, const std::string& limited);

class OutputStream {
public:
    /// `path` empty: stdout. Otherwise a temporary file beside `path`.
    explicit OutputStream(const std::filesystem::path& path);
    ~OutputStream();
    OutputStream(const OutputStream&) = delete;
    OutputStream& operator=(const OutputStream&) = delete;

    void write(const char* data, std::size_t n);
    void write(std::string_view s) { write(s.data(), s.size()); }
    /// Flush; rename the temporary file to the target (files) or check stdout.
    void commit();

private:
    std::filesystem::path target_, tmp_;
    std::FILE* f_ = nullptr;
    bool committed_ = false;
};

}  // namespace granvisc::io
