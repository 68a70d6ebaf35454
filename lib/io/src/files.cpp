#include "granvisc/io/files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "granvisc/io/quote.hpp"

namespace fs = std::filesystem;

namespace granvisc::io {

namespace {
std::string unique_suffix() {
    static std::atomic<unsigned> counter{0};
    return ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

/// "" when a file can be created in `dir`, else why not.
std::string not_writable(const fs::path& dir) {
    const fs::path probe = dir / (".granvisc-probe" + unique_suffix());
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) return std::strerror(errno);
    ::close(fd);
    ::unlink(probe.c_str());
    return "";
}
}  // namespace

void write_file_atomic(const fs::path& path, const std::string& content) {
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::exists(dir))
        throw std::runtime_error("cannot write " + quote(path.string()) + ": folder " + quote(dir.string()) +
                                 " does not exist");
    const fs::path tmp = dir / (path.filename().string() + unique_suffix());
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw std::runtime_error("cannot write " + quote(path.string()) + " (" + std::strerror(errno) + ")");
        out << content;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw std::runtime_error("cannot write " + quote(path.string()) + " (disk full?)");
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot rename into " + quote(path.string()) + ": " + ec.message());
    }
}

fs::path check_output_target(const std::string& what, const std::string& text, TargetKind kind, bool force) {
    const bool folder = kind == TargetKind::folder;
    const std::string named = what + " " + quote(text) + ": ";
    const char* expected = folder ? "expected a new folder's name" : "expected a file name";
    if (text.empty()) throw std::invalid_argument(named + expected);
    std::string s = text;
    if (s.back() == '/') {
        if (!folder) throw std::invalid_argument(named + "ends in '/', which names a folder: " + expected);
        while (s.size() > 1 && s.back() == '/') s.pop_back();
    }
    const fs::path p(s);
    const std::string leaf = p.filename().string();
    if (leaf.empty() || leaf == "." || leaf == "..")
        throw std::invalid_argument(named + "names an existing folder itself ('.', '..' or '/'): " + expected);
    // room for the temporary name beside it (".NAME.tmp-PID-N" or "NAME.tmp-PID-N")
    if (leaf.size() > max_name_length)
        throw std::invalid_argument(named + "a name of " + std::to_string(leaf.size()) +
                                    " characters: expected at most " + std::to_string(max_name_length));
    if (s.size() > max_path_length)
        throw std::invalid_argument(named + "a path of " + std::to_string(s.size()) + " characters: expected at most " +
                                    std::to_string(max_path_length));
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st)) {
        if (folder) {
            if (!fs::is_directory(st)) throw std::invalid_argument(named + "exists and is not a folder: " + expected);
            if (!force && !fs::is_empty(p, ec))
                throw std::invalid_argument(
                    named + "exists and is not empty: expected a new folder (or --force to replace it)");
        } else {
            if (fs::is_directory(st)) throw std::invalid_argument(named + "is a folder: " + expected);
            if (!fs::is_regular_file(st))
                throw std::invalid_argument(named + "exists and is not a regular file: " + expected);
            if (!force)
                throw std::invalid_argument(named + "exists: expected a new file name (or --force to replace it)");
        }
    }
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    const fs::file_status ps = fs::status(parent, ec);
    if (!fs::exists(ps))
        throw std::invalid_argument(named + "folder " + quote(parent.string()) + " does not exist: expected " +
                                    (folder ? "a folder" : "a file") + " in an existing, writable folder");
    if (!fs::is_directory(ps)) throw std::invalid_argument(named + quote(parent.string()) + " is not a folder");
    if (const std::string why = not_writable(parent); !why.empty())
        throw std::invalid_argument(named + "folder " + quote(parent.string()) + " is not writable (" + why + ")");
    return p;
}

void check_output_target(const fs::path& path, bool force) {
    check_output_target("output folder", path.string(), TargetKind::folder, force);
}

std::vector<fs::path> stale_staging_folders(const fs::path& target) {
    std::vector<fs::path> out;
    const fs::path abs = fs::absolute(target).lexically_normal();
    fs::path t = abs;
    if (t.filename().empty()) t = t.parent_path();
    std::string prefix = ".";  // by append: g++ 12 warns falsely (-Wrestrict) on "." + string
    prefix += t.filename().string();
    prefix += ".tmp-";
    std::error_code ec;
    for (fs::directory_iterator it(t.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        std::size_t k = prefix.size();
        long pid = 0;
        while (k < name.size() && name[k] >= '0' && name[k] <= '9' && pid < 1'000'000'000)
            pid = 10 * pid + (name[k++] - '0');
        if (k == prefix.size() || k >= name.size() || name[k] != '-' || pid <= 0) continue;
        if (pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // its process is alive
        out.push_back(it->path());
    }
    return out;
}

StagedFolder::StagedFolder(fs::path target, bool force)
    : target_(check_output_target("output folder", target.string(), TargetKind::folder, force)), force_(force) {
    staging_ = staging_name(target_);
    fs::create_directory(staging_);
}

StagedFolder::StagedFolder(fs::path target, const fs::path& existing) : kept_(true) {
    std::string t = target.string();
    while (t.size() > 1 && t.back() == '/') t.pop_back();
    target_ = t;
    staging_ = staging_name(target_);
    std::error_code ec;
    fs::rename(existing, staging_, ec);
    if (ec)
        throw std::runtime_error("cannot move " + quote(existing.string(), 4096) + " to " +
                                 quote(staging_.string(), 4096) + ": " + ec.message());
}

fs::path StagedFolder::staging_name(const fs::path& target) {
    const fs::path abs = fs::absolute(target);
    std::string name = ".";  // built by append: g++ 12 warns falsely (-Wrestrict) on "." + string
    name += abs.filename().string();
    name += unique_suffix();
    return abs.parent_path() / name;
}

StagedFolder::~StagedFolder() {
    if (!committed_ && !kept_) {
        std::error_code ec;
        fs::remove_all(staging_, ec);
    }
}

fs::path StagedFolder::file(const std::string& relative) const {
    const fs::path p = staging_ / relative;
    fs::create_directories(p.parent_path());
    return p;
}

void StagedFolder::commit() {
    std::error_code ec;
    const std::string left = "; the result is left in " + quote(staging_.string(), 4096);
    if (fs::exists(target_, ec)) {
        if (!force_ && !fs::is_empty(target_, ec)) {
            kept_ = true;
            throw std::runtime_error("output folder " + quote(target_.string()) + " appeared during the run" + left);
        }
        // Move the old folder aside first, so a failure never leaves neither.
        const fs::path old = staging_.string() + ".old";
        fs::rename(target_, old, ec);
        if (ec) {
            kept_ = true;
            throw std::runtime_error("cannot replace " + quote(target_.string()) + ": " + ec.message() + left);
        }
        fs::rename(staging_, target_, ec);
        if (ec) {
            kept_ = true;
            std::error_code ec2;
            fs::rename(old, target_, ec2);
            throw std::runtime_error(
                "cannot move the new output to " + quote(target_.string()) + ": " + ec.message() + left +
                (ec2 ? "; the previous output is in " + quote(old.string(), 4096) : std::string()));
        }
        fs::remove_all(old, ec);
    } else {
        fs::rename(staging_, target_, ec);
        if (ec) {
            kept_ = true;
            throw std::runtime_error("cannot move the output to " + quote(target_.string()) + ": " + ec.message() +
                                     left);
        }
    }
    committed_ = true;
}

void handle_stale_staging_folders(const std::filesystem::path& target, bool remove,
                                  const std::function<void(const std::string&)>& warn, const std::string& keep_hint) {
    for (const auto& stale : stale_staging_folders(target)) {
        if (!remove) {
            warn("a staging folder of a run that was killed is left: " + quote(stale.string(), 4096) +
                 " (its partial output; remove it, or add --clean-staging" + keep_hint + ")");
            continue;
        }
        std::error_code ec;
        std::filesystem::remove_all(stale, ec);
        if (ec)
            throw std::runtime_error("--clean-staging: cannot remove " + quote(stale.string(), 4096) + ": " +
                                     ec.message());
        warn("removed the staging folder of a run that was killed: " + quote(stale.string(), 4096));
    }
}

}  // namespace granvisc::io
