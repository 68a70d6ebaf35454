// granvisc I/O: files and output folders that are never left half written.
//
// Every file a subcommand writes goes to a temporary name beside its target and is renamed
// into place when complete; an output folder is assembled under a temporary name beside it
// and renamed at the end. An existing folder is never overwritten unless the caller passes
// force = true (the CLI's --force). Errors throw std::runtime_error with the path.
#pragma once

#include <filesystem>
#include <string>

namespace granvisc::io {

/// Write `content` to `path` atomically (temporary file in the same folder, then rename).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// Refuse (std::invalid_argument: bad input, exit code 2) when `path` exists and is a non-empty
/// folder or a file, unless force. Call before any computation.
void check_output_target(const std::filesystem::path& path, bool force);

/// An output folder under construction: files go into staging(); commit() renames it to the
/// target (replacing an existing one only when force was given). If never committed, the
/// destructor removes the staging folder, so an interrupted run leaves no half output.
class StagedFolder {
public:
    StagedFolder(std::filesystem::path target, bool force);
    ~StagedFolder();
    StagedFolder(const StagedFolder&) = delete;
    StagedFolder& operator=(const StagedFolder&) = delete;

    const std::filesystem::path& staging() const { return staging_; }
    const std::filesystem::path& target() const { return target_; }
    /// Path of a file inside the staging folder (sub-folders are created).
    std::filesystem::path file(const std::string& relative) const;
    void commit();
    bool committed() const { return committed_; }

private:
    std::filesystem::path target_, staging_;
    bool force_ = false, committed_ = false;
};

}  // namespace granvisc::io
