// granvisc scenes: reading a scene file - a regular file of bounded size, parsed with a guard
// that names the key being read (see read_scene_file in scene.hpp).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "granvisc/io/quote.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::scene {

using nlohmann::json;

namespace {

/// The path of the value being read (for messages), duplicate keys and the nesting depth,
/// followed through the parser's events.
class ReadGuard {
public:
    explicit ReadGuard(std::string file) : file_(std::move(file)) {}

    bool event(int depth, json::parse_event_t ev, json& parsed) {
        using E = json::parse_event_t;
        switch (ev) {
            case E::object_start:
            case E::array_start:
                element_starts();
                if (depth >= max_scene_depth)
                    throw SceneError(file_ + ": " + where() + " is nested deeper than " +
                                     std::to_string(max_scene_depth) +
                                     " levels: expected a scene of sections, keys and lists");
                frames_.push_back(Frame{ev == E::object_start, {}, {}, 0});
                break;
            case E::object_end:
            case E::array_end:
                if (!frames_.empty()) frames_.pop_back();
                break;
            case E::key: {
                Frame& f = frames_.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second)
                    throw SceneError(file_ + ": " + where() + " is given twice: expected each key once");
                break;
            }
            case E::value: element_starts(); break;
        }
        return true;
    }

    /// "material.rho", "geometry.tensor[2]"; `pending`: the array element not yet started.
    std::string where(bool pending = false) const {
        std::string w;
        for (std::size_t i = 0; i < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            if (f.object) {
                if (f.key.empty()) continue;
                w += (w.empty() ? "" : ".") + f.key;
            } else {
                const std::size_t idx = pending && i + 1 == frames_.size() ? f.count : (f.count ? f.count - 1 : 0);
                w += '[';  // by append: g++ 12 warns falsely (-Wrestrict) on "[" + string
                w += std::to_string(idx);
                w += ']';
            }
        }
        return w.empty() ? "the scene" : io::shown(w, 120);
    }

private:
    struct Frame {
        bool object;
        std::set<std::string> keys;
        std::string key;
        std::size_t count;  ///< arrays: elements started
    };
    void element_starts() {
        if (!frames_.empty() && !frames_.back().object) ++frames_.back().count;
    }
    std::string file_;
    std::vector<Frame> frames_;
};

}  // namespace

json read_scene_file(const std::string& path) {
    const std::string named = "--scene " + io::quote(path, 200);
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw SceneError(named + ": " + std::strerror(errno) + " (expected a JSON scene file)");
    if (S_ISDIR(st.st_mode)) throw SceneError(named + ": is a folder: expected a JSON scene file");
    if (!S_ISREG(st.st_mode))
        throw SceneError(named + ": is not a regular file (a FIFO, device or socket): expected a JSON scene file");
    if (st.st_size > max_scene_bytes)
        throw SceneError(named + ": " + std::to_string(st.st_size) + " bytes: expected a scene file of at most " +
                         std::to_string(max_scene_bytes) + " bytes");
    std::string text;
    {
        const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) throw SceneError(named + ": cannot be read (" + std::strerror(errno) + ")");
        char buf[65536];
        for (;;) {
            const ssize_t n = ::read(fd, buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                const int e = errno;
                ::close(fd);
                throw SceneError(named + ": cannot be read (" + std::strerror(e) + ")");
            }
            if (n == 0) break;
            text.append(buf, static_cast<std::size_t>(n));
            if (text.size() > static_cast<std::size_t>(max_scene_bytes)) {
                ::close(fd);
                throw SceneError(named + ": more than " + std::to_string(max_scene_bytes) +
                                 " bytes: expected a scene file of at most that size");
            }
        }
        ::close(fd);
    }
    ReadGuard guard(named);
    try {
        return json::parse(
            text, [&guard](int depth, json::parse_event_t ev, json& parsed) { return guard.event(depth, ev, parsed); },
            true,
            /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        if (const auto k = what.find("] "); k != std::string::npos) what = what.substr(k + 2);
        throw SceneError(named + ": not valid JSON (" + io::shown(what, 160) + ")");
    } catch (const json::out_of_range& e) {  // 406: a number beyond the double range, such as 1e400
        std::string what = e.what(), number;
        if (const auto a = what.find('\''), b = what.rfind('\''); a != std::string::npos && b > a)
            number = what.substr(a + 1, b - a - 1);
        throw SceneError(named + ": " + guard.where(true) + ": " + io::shown(number) +
                         " is out of range: expected a finite number (magnitude below 1.8e308)");
    }
}

}  // namespace granvisc::scene
