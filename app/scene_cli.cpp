#include "scene_cli.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "granvisc/io/quote.hpp"

namespace granvisc::app {

using scene::ParamKind;

std::string value_type_name(const scene::Parameter& p) {
    std::string choices;
    for (const auto& c : p.choices) choices += (choices.empty() ? "{" : ",") + c;
    if (!choices.empty()) choices += "}";
    switch (p.kind) {
        case ParamKind::number: return "FLOAT";
        case ParamKind::integer: return "INT";
        case ParamKind::numbers: return "FLOAT,...";
        case ParamKind::names: return choices.empty() ? "TEXT,..." : choices + ",...";
        case ParamKind::boolean: return "";
        case ParamKind::text: break;
    }
    if (!choices.empty()) return choices;
    const std::string p_ = scene::key_path(p);
    if (p_ == "output.folder" || p_ == "output.openfoam") return "DIR";
    if (p_ == "geometry.batch" || p_ == "output.out" || p_.find("svg") != std::string::npos) return "FILE";
    return "TEXT";
}

namespace {

/// A switch's text ("true" when given bare) through the scene's boolean parser.
bool switch_value(const std::string& flag, const std::string& text) {
    bool v = false;
    scene::Parameter p = rheology::boolean("switch", v, "");
    p.flag = flag;
    return scene::parse_flag_value(p, text).get<bool>();
}

/// The terminal's width for --help.
std::size_t terminal_width() {
    if (const char* c = std::getenv("COLUMNS")) {
        const long n = std::strtol(c, nullptr, 10);
        if (n >= 40 && n <= 1000) return static_cast<std::size_t>(n);
    }
    winsize w{};
    if (::ioctl(1, TIOCGWINSZ, &w) == 0 && w.ws_col >= 40) return w.ws_col;
    return 100;
}

/// `text` wrapped at spaces into lines of at most `width` characters, joined by '\n'.
std::string wrap(const std::string& text, std::size_t width) {
    std::string out, line, word;
    auto flush_word = [&] {
        if (word.empty()) return;
        if (!line.empty() && line.size() + 1 + word.size() > width) {
            out += line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        word.clear();
    };
    for (char c : text) {
        if (c == ' ') flush_word();
        else if (c == '\n') {
            flush_word();
            out += line + "\n";
            line.clear();
        } else word += c;
    }
    flush_word();
    return out + line;
}

class WrappingFormatter : public CLI::Formatter {
public:
    WrappingFormatter() { column_width(34); }
    std::string make_option_desc(const CLI::Option* o) const override {
        const std::size_t width = terminal_width(), column = get_column_width();
        return wrap(CLI::Formatter::make_option_desc(o), width > column + 30 ? width - column : 30);
    }
    std::string make_description(const CLI::App* app) const override {
        return wrap(CLI::Formatter::make_description(app), terminal_width()) + "\n";
    }
    std::string make_subcommand(const CLI::App* sub) const override {
        std::stringstream out;
        const std::size_t width = terminal_width(), column = get_column_width();
        CLI::detail::format_help(out, sub->get_display_name(true),
                                 wrap(sub->get_description(), width > column + 30 ? width - column : 30), column);
        return out.str();
    }
    std::string make_footer(const CLI::App* app) const override {
        std::string out;  // each line of the footer wrapped, its continuation indented
        std::string text = CLI::Formatter::make_footer(app);
        const std::size_t width = terminal_width();
        std::size_t start = 0;
        while (start <= text.size()) {
            const std::size_t end = std::min(text.find('\n', start), text.size());
            const std::string line = text.substr(start, end - start);
            const std::string w = line.size() <= width ? line : wrap(line, width - 4);
            for (std::size_t i = 0; i < w.size(); ++i)
                out += w[i] == '\n' ? std::string("\n    ") : std::string(1, w[i]);
            if (end < text.size()) out += '\n';
            start = end + 1;
        }
        return out;
    }
};

}  // namespace

std::shared_ptr<CLI::Formatter> wrapping_formatter() { return std::make_shared<WrappingFormatter>(); }

void add_scene_options(CLI::App* sub, const scene::Schema& schema, SceneCli& cli) {
    sub->formatter(wrapping_formatter());
    cli.scene_option = sub->add_option("--scene", cli.file,
                                       "read the study from this JSON scene file (flags given here override its keys)")
                           ->type_name("FILE");
    const std::pair<const char*, const char*> actions[] = {
        {"--print-scene", "print the fully resolved scene (every default filled in) as JSON and exit"},
        {"--scene-keys", "print every scene key (type, unit, default, range, flag) as a Markdown table and exit"},
        {"--dry-run", "check every input and output target, then exit (0, nothing written) before any computation"}};
    for (const auto& [flag, help] : actions) {
        auto& slot = cli.actions[flag];
        slot.second = sub->add_flag(flag, slot.first, help);
    }
    // the options by group, in the groups' order, each group in the schema's order
    for (int g = 0; g <= static_cast<int>(rheology::ParamGroup::sweep); ++g)
        for (const auto& k : schema.keys) {
            if (static_cast<int>(k.group) != g) continue;
            const std::string path = scene::key_path(k), f = scene::flag(k);
            std::string help = k.help;
            if (!k.unit.empty()) help += " [" + k.unit + "]";
            const nlohmann::json def = scene::default_json(k);
            if (!def.is_null()) help += " (default " + def.dump() + ")";
            help += "; scene key " + path;
            std::string& text = cli.given[path];
            CLI::Option* o = k.kind == ParamKind::boolean
                                 ? sub->add_flag(f, text, help)
                                 : sub->add_option(f, text, help)->type_name(value_type_name(k));
            o->group(rheology::group_title(k.group));
            cli.options[path].push_back(o);
        }
    for (const scene::RenamedFlag& r : scene::renamed_flags()) {
        const scene::Parameter* k = schema.find(r.path);
        if (!k) continue;
        std::string& text = cli.given[r.path];
        CLI::Option* o =
            k->kind == ParamKind::boolean ? sub->add_flag(r.old_flag, text) : sub->add_option(r.old_flag, text);
        o->group("");  // hidden: the old spelling of the flag
        cli.options[r.path].push_back(o);
        cli.old_flags[o] = r.old_flag;
        if (r.warns) cli.warned.emplace_back(scene::flag(*k), o);
    }
}

namespace {

void read_actions(SceneCli& cli) {
    auto value = [&](const char* flag) {
        const auto& [text, opt] = cli.actions.at(flag);
        return opt->count() > 0 && switch_value(flag, text);
    };
    cli.print = value("--print-scene");
    cli.keys = value("--scene-keys");
    cli.dry_run = value("--dry-run");
}

}  // namespace

bool resolve_into(const scene::Schema& schema, SceneCli& cli, scene::Resolution& out, const nlohmann::json* base) {
    read_actions(cli);
    if (cli.keys) {  // the schema alone: no scene needed
        std::cout << scene::markdown_table(schema);
        return false;
    }
    nlohmann::json file = base ? *base : nullptr;
    if (!base && cli.scene_option && cli.scene_option->count() > 0) {
        if (cli.file.empty()) throw scene::SceneError("--scene '': expected a JSON scene file");
        file = scene::read_scene_file(cli.file);
    }
    for (const auto& [flag, o] : cli.warned)
        if (o->count() > 0) warn(cli.old_flags.at(o) + " is deprecated: use " + flag);
    std::map<std::string, scene::FlagText> flags;
    for (const auto& [path, opts] : cli.options)
        for (const CLI::Option* o : opts)
            if (o->count() > 0) {
                const auto old = cli.old_flags.find(o);
                flags[path] = {cli.given.at(path), old == cli.old_flags.end() ? std::string() : old->second};
            }
    out = scene::resolve(schema, file, flags);
    if (cli.print) {
        std::cout << out.scene.dump(2) << '\n';
        return false;
    }
    return true;
}

bool dry_run_stop(bool dry_run) {
    if (!dry_run) return false;
    std::cerr << "granvisc: dry run: every input and output target is valid; nothing computed\n";
    return true;
}

std::string flag_and_value(const scene::Resolution& r, const std::string& path) {
    return scene::flag(*r.schema->find(path)) + " " + r.shown(path);
}

}  // namespace granvisc::app
