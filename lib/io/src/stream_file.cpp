#include "granvisc/io/stream_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace granvisc::io {

InputBytes::InputBytes(const std::string& path) {
    int fd = 0;
    if (path != "-") {
        fd = ::open(path.c_str(), O_RDONLY);
        if (fd < 0)
            throw std::invalid_argument("cannot read '" + path + "': " + std::generic_category().message(errno));
    }
    struct stat st {};
    if (path != "-" && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        size_ = static_cast<std::size_t>(st.st_size);
        if (size_ > 0) {
            void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
            if (m != MAP_FAILED) {
                map_ = m;
                data_ = static_cast<const char*>(m);
                ::close(fd);
                return;
            }
        }
    }
    char chunk[1 << 16];  // stdin, pipes, or a file that cannot be mapped
    while (true) {
        const ssize_t r = ::read(fd, chunk, sizeof chunk);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) {
            if (fd != 0) ::close(fd);
            throw std::invalid_argument("cannot read '" + path + "': " + std::generic_category().message(errno));
        }
        if (r == 0) break;
        buffer_.append(chunk, static_cast<std::size_t>(r));
    }
    if (fd != 0) ::close(fd);
    data_ = buffer_.data();
    size_ = buffer_.size();
}

std::string read_small_file(const std::string& path, long max_bytes, const std::string& what,
                            const std::string& expected, const std::string& limited) {
    const auto refused = [&](const std::string& why) { return std::invalid_argument(what + ": " + why); };
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw refused(std::strerror(errno) + (" (expected " + expected + ")"));
    if (S_ISDIR(st.st_mode)) throw refused("is a folder: expected " + expected);
    if (!S_ISREG(st.st_mode)) throw refused("is not a regular file (a FIFO, device or socket): expected " + expected);
    if (st.st_size > max_bytes)
        throw refused(std::to_string(st.st_size) + " bytes: expected " + limited + " of at most " +
                      std::to_string(max_bytes) + " bytes");
    std::string text;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw refused(std::string("cannot be read (") + std::strerror(errno) + ")");
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            throw refused(std::string("cannot be read (") + std::strerror(e) + ")");
        }
        if (n == 0) break;
        text.append(buf, static_cast<std::size_t>(n));
        if (text.size() > static_cast<std::size_t>(max_bytes)) {
            ::close(fd);
            throw refused("more than " + std::to_string(max_bytes) + " bytes: expected " + limited +
                          " of at most that size");
        }
    }
    ::close(fd);
    return text;
}

InputBytes::~InputBytes() {
    if (map_) ::munmap(map_, size_);
}

OutputStream::OutputStream(const fs::path& path) : target_(path) {
    if (path.empty()) {
        std::cout.flush();
        f_ = stdout;
        return;
    }
    static std::atomic<unsigned> counter{0};
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::exists(dir))
        throw std::runtime_error("cannot write " + path.string() + ": folder " + dir.string() + " does not exist");
    std::string name = ".";  // built by append: g++ 12 warns falsely (-Wrestrict) on "." + string
    name += path.filename().string();
    name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    tmp_ = dir / name;
    f_ = std::fopen(tmp_.c_str(), "wb");
    if (!f_) throw std::runtime_error("cannot write " + tmp_.string());
}

OutputStream::~OutputStream() {
    if (f_ && f_ != stdout) std::fclose(f_);
    if (!tmp_.empty() && !committed_) {
        std::error_code ec;
        fs::remove(tmp_, ec);
    }
}

void OutputStream::write(const char* data, std::size_t n) {
    if (n && std::fwrite(data, 1, n, f_) != n)
        throw std::runtime_error("cannot write " + (tmp_.empty() ? std::string("stdout") : target_.string()) +
                                 " (disk full?)");
}

void OutputStream::commit() {
    if (f_ == stdout) {
        if (std::fflush(stdout) != 0) throw std::runtime_error("cannot write stdout");
        committed_ = true;
        return;
    }
    const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
    std::fclose(f_);
    f_ = nullptr;
    if (!ok) throw std::runtime_error("cannot write " + target_.string() + " (disk full?)");
    std::error_code ec;
    fs::rename(tmp_, target_, ec);
    if (ec) throw std::runtime_error("cannot rename into " + target_.string() + ": " + ec.message());
    committed_ = true;
}

}  // namespace granvisc::io
