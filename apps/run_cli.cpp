#include "run_cli.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <new>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "command_list.h"
#include "diagnostics.h"
#include "glassbench/core/error.h"

namespace glassbench::app {

namespace {

// A command line word that is not a command, an option or a value; reported as a usage error
// naming the help page of the command it was given to.
class UnknownWord : public std::runtime_error {
public:
    UnknownWord(const std::string& what, const CLI::App* command) : std::runtime_error(what), m_command(command) {}
    const CLI::App* command() const { return m_command; }

private:
    const CLI::App* m_command;
};

// Where a usage error sends the reader: the command's own help page once a command is named.
std::string help_page(const CLI::App* command) {
    return command ? "glassbench " + command->get_name() + " --help" : "glassbench --help";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// " (did you mean 'x'?)" for the closest candidate within a third of the word's length (at least
// one edit: "rastr", "--scne"), or the only candidate the word begins ("--thresh"); else "".
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string bare = word.substr(word.find_first_not_of('-') == std::string::npos ? 0 : word.find_first_not_of('-'));
    std::string best, prefixed;
    std::size_t best_distance = std::max<std::size_t>(1, bare.size() / 3) + 1;
    int prefix_count = 0;
    for (const auto& c : candidates) {
        const std::string bare_c = c.substr(c.find_first_not_of('-'));
        const std::size_t d = edit_distance(bare, bare_c);
        if (d < best_distance) best_distance = d, best = c;
        if (bare.size() >= 3 && bare_c.rfind(bare, 0) == 0) ++prefix_count, prefixed = c;
    }
    if (best.empty() && prefix_count == 1) best = prefixed;
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::vector<std::string> option_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options()) {
        for (const auto& l : o->get_lnames()) names.push_back("--" + l);
        for (const auto& s : o->get_snames()) names.push_back("-" + s);
    }
    return names;
}

// An option word ("--scne", "-x", "--json=F"), not a value such as "-", "-2" or "-0.5,1".
bool is_option_word(const std::string& arg) {
    return arg.size() >= 2 && arg[0] == '-' && (std::isalpha(static_cast<unsigned char>(arg[1])) || arg[1] == '-');
}

std::string option_name(const std::string& arg) {
    if (arg.rfind("--", 0) == 0) return arg.substr(0, arg.find('='));
    return arg.substr(0, 2);
}

struct Scan {
    CLI::App* command = nullptr;  // the subcommand named, or nullptr
    bool version = false;         // --version given
};

// Finds the command and the first unknown command or option before CLI11 parses: CLI11 reports a
// missing required option before an unknown one (a misspelt --scene reads "--scene is required")
// and a misspelt command as "A subcommand is required".
Scan scan_words(CLI::App& app, int argc, char** argv) {
    Scan s;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg == "--version") s.version = true;
        if (!s.command && !is_option_word(arg)) {
            std::vector<std::string> names;
            for (const auto& c : command_list()) names.push_back(c.name);
            if (std::find(names.begin(), names.end(), arg) == names.end())
                throw UnknownWord("unknown command '" + arg + "'" + suggestion(arg, names), nullptr);
            s.command = app.get_subcommand(arg);
            if (s.command->get_prefix_command()) return s;
            continue;
        }
        if (!is_option_word(arg)) continue;
        const std::string name = option_name(arg);
        if (app.get_option_no_throw(name) || (s.command && s.command->get_option_no_throw(name))) continue;
        std::vector<std::string> names = option_names(app);
        if (s.command) {
            const auto own = option_names(*s.command);
            names.insert(names.end(), own.begin(), own.end());
        }
        throw UnknownWord("unknown option '" + name + "'" + suggestion(name, names), s.command);
    }
    return s;
}

}  // namespace

std::unique_ptr<CLI::App> make_root_app(const std::vector<std::pair<std::string, AddCommand>>& commands,
                                        const std::function<void(CLI::App&, const char*, const char*)>& add_other) {
    auto app = std::make_unique<CLI::App>(
        "glassbench: how wrong is environment-mapped glass, where, and what does being right cost?");
    app->require_subcommand(1);
    app->fallthrough();  // the global flags may follow the command: glassbench raster --quiet ...
    app->failure_message([](const CLI::App*, const CLI::Error& e) { return std::string(e.what()) + "\n"; });
    CLI::Option* quiet = app->add_flag_callback("-q,--quiet", [] { set_verbosity(Verbosity::quiet); },
                                                "Print errors and warnings only: no notes, no progress bars");
    app->add_flag_callback("--verbose", [] { set_verbosity(Verbosity::verbose); },
                           "Also note what each step read: the scene, its size and the overrides applied")
        ->excludes(quiet);
    app->add_flag("--version", "Print the versions of glassbench and of the libraries it renders with (as `version`)");
    for (const CommandInfo& c : command_list()) {
        bool added = false;
        for (const auto& [name, add] : commands)
            if (name == c.name) {
                add(*app);
                added = true;
            }
        if (!added) add_other(*app, c.name, c.description);
    }
    return app;
}

int run_cli(CLI::App& app, int argc, char** argv) {
    std::string help = help_page(nullptr);
    try {
        const Scan s = scan_words(app, argc, argv);
        help = help_page(s.command);
        if (s.version && !s.command) {
            app.parse("version", false);
        } else {
            app.parse(argc, argv);
        }
    } catch (const UnknownWord& e) {
        fmt::print(stderr, "glassbench: usage error: {}; see {}\n", printable_message(e.what()), help_page(e.command()));
        return static_cast<int>(ExitCode::usage);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        fmt::print(stderr, "glassbench: usage error: {}; see {}\n", printable_message(e.what()), help);
        return static_cast<int>(ExitCode::usage);
    } catch (const InputErrors& e) {
        for (const auto& line : e.lines()) fmt::print(stderr, "glassbench: error: {}\n", line);
        return static_cast<int>(e.code());
    } catch (const Error& e) {
        fmt::print(stderr, "glassbench: error: {}\n", e.what());
        return static_cast<int>(e.code());
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "glassbench: error: out of memory\n");
        return static_cast<int>(ExitCode::internal);
    } catch (const std::exception& e) {
        fmt::print(stderr, "glassbench: internal error: {}\n", printable_message(e.what()));
        return static_cast<int>(ExitCode::internal);
    }
    return static_cast<int>(ExitCode::ok);
}

}  // namespace glassbench::app
