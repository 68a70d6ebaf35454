// granvisc I/O: files and output folders that are never left half written.
//
// Every file a subcommand writes goes to a temporary name beside its target and is renamed
// into place when complete; an output folder is assembled under a temporary name beside it
// (the staging folder, ".NAME.tmp-PID-N") and renamed at the end. An existing folder is never
// overwritten unless the caller passes force = true (the CLI's --force).
//
// Output targets are checked before any work (check_output_target): the name is not empty, not
// '.', '..' or '/'; its folder exists and is writable (probed by creating a file there, so a
// read-only or virtual file system is caught too); the name fits the file system's limits; an existing target is
// refused without force, and never replaced by the other kind (a file by a folder or the reverse). A folder's trailing
// slashes are dropped ("out/" is "out"); a file's are refused. Messages name the path as the
// user typed it. Bad targets throw std::invalid_argument (exit code 2); failed writes
// std::runtime_error with the path (exit code 1).
//
// A staging folder that a message names still exists afterwards. Staging folders of runs that
// were killed (SIGKILL, a power cut) are found by stale_staging_folders(): their process is gone.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace granvisc::io {

/// Write `content` to `path` atomically (temporary file in the same folder, then rename).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

enum class TargetKind { file, folder };

/// Longest file or folder name accepted (Linux's 255, less room for the temporary suffix), and
/// longest path.
constexpr std::size_t max_name_length = 220, max_path_length = 4000;

/// Check an output target before any work; returns the path to write (a folder's trailing
/// slashes removed). `what` names it in messages ("--svg", "--out"). Throws std::invalid_argument.
std::filesystem::path check_output_target(const std::string& what, const std::string& path, TargetKind kind,
                                          bool force);

/// check_output_target("output folder", path, TargetKind::folder, force).
void check_output_target(const std::filesystem::path& path, bool force);

/// Staging folders (and folders moved aside by a replacement) of `target` left by processes that
/// no longer exist: "PARENT/.NAME.tmp-PID-N[.old]".
std::vector<std::filesystem::path> stale_staging_folders(const std::filesystem::path& target);

/// The stale staging folders of `target`: with `remove`, removed (std::runtime_error when one
/// cannot be), each named through `warn` either way; `keep_hint` ends the warning for a kept one
/// (", or ..." : what else the caller's command can do with it).
void handle_stale_staging_folders(const std::filesystem::path& target, bool remove,
                                  const std::function<void(const std::string&)>& warn,
                                  const std::string& keep_hint = "");

/// An output folder under construction: files go into staging(); commit() renames it to the
/// target (replacing an existing one only when force was given). If never committed, the
/// destructor removes the staging folder, so an interrupted run leaves no half output - unless
/// a commit failed with a message naming the staging folder: then it is kept.
class StagedFolder {
public:
    StagedFolder(std::filesystem::path target, bool force);
    /// Go on with `existing` (the target itself, or a killed run's staging folder of it: a resumed
    /// run): it is renamed to a new staging folder, committed to `target` as any, and kept (never
    /// removed) when not committed.
    StagedFolder(std::filesystem::path target, const std::filesystem::path& existing);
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
    bool force_ = false, committed_ = false, kept_ = false;
    /// a new staging folder's name beside the target
    static std::filesystem::path staging_name(const std::filesystem::path& target);
};

}  // namespace granvisc::io
