// granvisc I/O: large inputs and outputs without extra copies.
//
// InputBytes holds a whole input: a regular file is mapped into memory (read only, no copy), and
// stdin or a pipe is read into a buffer. OutputStream writes a file under a temporary name beside
// its target and renames it into place in commit(); if never committed (an error on the way), the
// temporary file is removed, so no half-written result is left. Writing to stdout checks every
// write. Errors throw std::runtime_error naming the path (std::invalid_argument for input files
// that cannot be opened: bad input).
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
