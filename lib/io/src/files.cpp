#include "granvisc/io/files.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace granvisc::io {

namespace {
std::string unique_suffix() {
    static std::atomic<unsigned> counter{0};
    return ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}
}  // namespace

void write_file_atomic(const fs::path& path, const std::string& content) {
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::exists(dir)) throw std::runtime_error("cannot write " + path.string() + ": folder " + dir.string() + " does not exist");
    const fs::path tmp = dir / (path.filename().string() + unique_suffix());
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
        out << content;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw std::runtime_error("cannot write " + path.string() + " (disk full?)");
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot rename into " + path.string() + ": " + ec.message());
    }
}

void check_output_target(const fs::path& path, bool force) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return;
    if (fs::is_directory(path, ec)) {
        if (fs::is_empty(path, ec) || force) return;
        throw std::invalid_argument("output folder " + path.string() +
                                    " exists and is not empty: expected a new folder (or --force to replace it)");
    }
    if (!force)
        throw std::invalid_argument("output " + path.string() +
                                    " exists: expected a new path (or --force to replace it)");
}

StagedFolder::StagedFolder(fs::path target, bool force) : target_(std::move(target)), force_(force) {
    check_output_target(target_, force_);
    const fs::path abs = fs::absolute(target_);
    const fs::path parent = abs.parent_path();
    if (!fs::exists(parent))
        throw std::invalid_argument("output folder " + target_.string() + ": parent folder " +
                                    parent.string() + " does not exist");
    std::string name = ".";  // built by append: g++ 12 warns falsely (-Wrestrict) on "." + string
    name += abs.filename().string();
    name += unique_suffix();
    staging_ = parent / name;
    fs::create_directories(staging_);
}

StagedFolder::~StagedFolder() {
    if (!committed_) {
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
    if (fs::exists(target_, ec)) {
        if (!force_ && !fs::is_empty(target_, ec))
            throw std::runtime_error("output folder " + target_.string() + " appeared during the run; result left in " + staging_.string());
        // Move the old folder aside first, so a failure never leaves neither.
        const fs::path old = staging_.string() + ".old";
        fs::rename(target_, old, ec);
        if (ec) throw std::runtime_error("cannot replace " + target_.string() + ": " + ec.message());
        fs::rename(staging_, target_, ec);
        if (ec) {
            fs::rename(old, target_, ec);
            throw std::runtime_error("cannot move the new output to " + target_.string());
        }
        fs::remove_all(old, ec);
    } else {
        fs::rename(staging_, target_, ec);
        if (ec) throw std::runtime_error("cannot move the output to " + target_.string() + ": " + ec.message());
    }
    committed_ = true;
}

}  // namespace granvisc::io
