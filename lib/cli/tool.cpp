#include "cli/tool.hpp"

#include <csignal>

#include "analysis/container_checks.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"
#include "cli/huge_pages.hpp"
#include "core/errors.hpp"
#include "core/memory.hpp"
#include "core/memory_budget.hpp"
#include "core/progress.hpp"
#include "core/version.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <sys/stat.h>
#include <unistd.h>

namespace ew::cli {
namespace {

// Options every tool has; `reads_input` adds -i.
std::vector<Option> common_options(const Spec& spec) {
    std::vector<Option> o;
    if (spec.reads_input) o.push_back({"input", 'i', "FILE", "read from FILE instead of stdin", ""});
    o.push_back({"output", 'o', "FILE", "write to FILE (atomically) instead of stdout", ""});
    o.push_back({"threads", 0, "N", "worker threads (results do not depend on it)", "all cores"});
    o.push_back({"max-memory", 0, "SIZE", "refuse, before starting, a run estimated to need more memory (500M, 8G, 1.5GB)",
                 "the memory available"});
    o.push_back({"verbose", 'v', "", "more diagnostics on stderr", ""});
    o.push_back({"quiet", 'q', "", "no diagnostics except errors", ""});
    o.push_back({"version", 0, "", "print the version and exit", ""});
    o.push_back({"help", 'h', "", "print this help and exit", ""});
    return o;
}

// Options that say where data goes or how chatty the tool is: they do not change the
// result, so they are left out of the recorded command (pipes and files give equal bytes).
bool affects_result(const std::string& name) {
    static const std::set<std::string> neutral{"input", "output", "threads", "verbose", "quiet", "max-memory"};
    return neutral.count(name) == 0;
}

// "cannot write stdout: No space left on device": the file and the system's reason.
std::string write_failure(const std::string& where) {
    return "cannot write " + where + (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string());
}

std::string quote_if_needed(const std::string& s) {
    if (!s.empty() && s.find_first_of(" \t'\"\\$`") == std::string::npos) return s;
    std::string q = "'";
    for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

}  // namespace

class Parser {
public:
    explicit Parser(const Spec& spec) : spec_(spec), all_(spec.options) {
        for (auto& o : common_options(spec)) all_.push_back(o);
    }

    // Returns parsed args; collects every problem and throws one UsageError listing them.
    Args parse(int argc, char** argv, std::string& command) {
        Args a;
        a.spec_ = &spec_;
        std::vector<std::string> errors;
        std::ostringstream cmd;
        cmd << spec_.name;
        bool options_done = false;
        for (int k = 1; k < argc; ++k) {
            std::string tok = argv[k];
            if (options_done || tok == "-" || tok.empty() || tok[0] != '-') {
                a.positional_.push_back(tok);
                cmd << ' ' << quote_if_needed(tok);
                continue;
            }
            if (tok == "--") {
                options_done = true;
                continue;
            }
            std::string name, value;
            bool has_inline = false;
            const Option* opt = nullptr;
            if (tok.rfind("--", 0) == 0) {
                name = tok.substr(2);
                auto eq = name.find('=');
                if (eq != std::string::npos) {
                    value = name.substr(eq + 1);
                    name = name.substr(0, eq);
                    has_inline = true;
                }
                opt = find_long(name);
            } else if (tok.size() == 2) {
                opt = find_short(tok[1]);
            }
            if (!opt) {
                errors.push_back("unknown option '" + tok + "'; see " + spec_.name + " --help");
                continue;
            }
            name = opt->name;
            if (opt->arg.empty()) {
                if (has_inline) errors.push_back("option --" + name + " takes no value");
            } else if (!has_inline) {
                // `--size -o x.mat`: the next word is an option, not --size's value (a
                // negative number is not an option; a value starting with '-' takes --size=V).
                if (k + 1 >= argc || is_option_word(argv[k + 1])) {
                    errors.push_back("option --" + name + " needs a value (" + opt->arg + ")");
                    continue;
                }
                value = argv[++k];
            }
            if (a.values_.count(name)) {
                errors.push_back("option --" + name + " given more than once");
                continue;
            }
            a.values_[name] = value;
            if (affects_result(name) && name != "help" && name != "version") {
                cmd << " --" << name;
                if (!opt->arg.empty()) cmd << ' ' << quote_if_needed(value);
            }
        }
        if (a.values_.count("help") || a.values_.count("version")) return a;
        int np = static_cast<int>(a.positional_.size());
        if (np < spec_.min_positional || np > spec_.max_positional) {
            if (spec_.max_positional == 0)
                errors.push_back("unexpected argument '" + a.positional_.front() + "' (input comes from stdin or -i FILE)");
            else
                errors.push_back(
                    "expected " + std::to_string(spec_.min_positional) +
                    (spec_.min_positional == spec_.max_positional ? "" : " to " + std::to_string(spec_.max_positional)) +
                    " file arguments, got " + std::to_string(np));
        }
        if (a.values_.count("verbose") && a.values_.count("quiet"))
            errors.push_back("options -v and -q contradict each other");
        if (!errors.empty()) {
            std::string all;
            for (size_t i = 0; i < errors.size(); ++i) all += (i ? "\n" + spec_.name + ": error: " : "") + errors[i];
            throw UsageError(all);
        }
        command = cmd.str();
        return a;
    }

    const std::vector<Option>& all() const { return all_; }

private:
    const Spec& spec_;
    std::vector<Option> all_;
    const Option* find_long(const std::string& n) const {
        for (auto& o : all_)
            if (o.name == n) return &o;
        return nullptr;
    }
    bool is_option_word(const std::string& t) const {
        if (t.rfind("--", 0) == 0) return true;
        return t.size() == 2 && t[0] == '-' && find_short(t[1]) != nullptr;
    }
    const Option* find_short(char c) const {
        for (auto& o : all_)
            if (o.short_name && o.short_name == c) return &o;
        return nullptr;
    }
};

const Option& Args::option(const std::string& name) const {
    for (auto& o : spec_->options)
        if (o.name == name) return o;
    static const Option none;
    return none;
}

std::string Args::str(const std::string& name) const {
    auto it = values_.find(name);
    return it != values_.end() ? it->second : option(name).default_value;
}

std::optional<double> parse_real(const std::string& s) {
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
    return v;
}

double Args::real(const std::string& name, double lo, double hi) const {
    std::string s = str(name);
    auto v = parse_real(s);
    if (!v) throw UsageError("--" + name + ": expected a number, got '" + s + "'");
    if (*v < lo || *v > hi) {
        std::ostringstream m;
        m << "--" << name << ": " << s << " is out of range [" << lo << ", " << hi << "]";
        throw UsageError(m.str());
    }
    return *v;
}

double Args::real(const std::string& name) const {
    const Option& o = option(name);
    if (!o.range) throw std::logic_error("--" + name + ": no declared range");
    if (!o.range->open_lo) return real(name, o.range->lo, o.range->hi);
    const std::string s = str(name);
    const auto v = parse_real(s);
    if (!v) throw UsageError("--" + name + ": expected a number, got '" + s + "'");
    if (*v > o.range->lo && *v <= o.range->hi) return *v;
    std::ostringstream m;
    m << "--" << name << ": " << s << " is out of range (" << o.range->lo << ", " << o.range->hi << "]";
    throw UsageError(m.str());
}

long Args::integer(const std::string& name) const {
    const Option& o = option(name);
    if (!o.range) throw std::logic_error("--" + name + ": no declared range");
    return integer(name, static_cast<long>(o.range->lo), static_cast<long>(o.range->hi));
}

void Args::check_model(models::Model model) const {
    for (const Option& o : spec_->options)
        if (o.models != 0 && !(o.models & models::bit(model)) && given(o.name))
            throw UsageError("--" + o.name + " does not apply to " + models::title(model));
}

long Args::integer(const std::string& name, long lo, long hi) const {
    std::string s = str(name);
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
        throw UsageError("--" + name + ": expected an integer, got '" + s + "'");
    if (v < lo || v > hi)
        throw UsageError("--" + name + ": " + s + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "]");
    return v;
}

std::string Args::choice(const std::string& name, const std::vector<std::string>& choices) const {
    std::string s = str(name);
    for (auto& c : choices)
        if (c == s) return s;
    std::string list;
    for (auto& c : choices) list += (list.empty() ? "" : "|") + c;
    throw UsageError("--" + name + ": expected one of " + list + ", got '" + s + "'");
}

std::unique_ptr<std::istream> open_input_file(const std::string& path, const std::string& what) {
    // A directory opens as a stream that reads nothing: it would pass for an empty input.
    struct stat st;
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw DataError("cannot open " + what + path + ": " + std::strerror(EISDIR));
    auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*in) throw DataError("cannot open " + what + path + ": " + std::strerror(errno));
    return in;
}

Context::Context(const Spec& spec, Args args, std::string command)
    : spec_(spec), args_(std::move(args)), command_(std::move(command)) {
    if (args_.given("quiet")) verbosity_ = 0;
    if (args_.given("verbose")) verbosity_ = 2;
    unsigned hw = std::thread::hardware_concurrency();
    threads_ = args_.given("threads") ? static_cast<int>(args_.integer("threads", 1, 1024)) : static_cast<int>(hw ? hw : 1);
    set_memory_limit();
}

// --max-memory, else what the machine has available now; the process's budget, so that
// the solvers inside lib/solve check against the same limit (core/memory_budget.hpp).
void Context::set_memory_limit() {
    MemoryBudget& b = process_memory_budget();
    if (args_.given("max-memory")) {
        const std::string t = args_.str("max-memory");
        const auto v = parse_byte_size(t);
        if (!v) throw UsageError("--max-memory: expected a size such as 500M, 8G or 1.5GB, got '" + t + "'");
        b.set_limit(*v, "--max-memory " + format_bytes(*v));
        return;
    }
    const double have = static_cast<double>(available_memory_bytes());
    b.set_limit(have, "the " + format_bytes(have) + " available (--max-memory)");
}

MemoryBudget& Context::memory_budget() const { return process_memory_budget(); }

std::string Context::input_name() const {
    std::string f = args_.str("input");
    return (f.empty() || f == "-") ? "stdin" : f;
}

std::istream& Context::input() {
    std::string f = args_.str("input");
    if (f.empty() || f == "-") {
        if (isatty(STDIN_FILENO)) throw UsageError("no input: stdin is a terminal; pipe a file in or give -i FILE");
        return std::cin;
    }
    if (!file_in_) file_in_ = open_input_file(f, "input ");
    return *file_in_;
}

// Every container a tool reads passes the semantic checks of its kind here, once.
io::MatFile Context::read_container() {
    std::istream& in = input();
    io::MatFile f = io::read_mat(in, input_name());
    if (spec_.checks_containers) analysis::check_container(f, input_name());
    return f;
}

io::MatFile Context::read_container_file(const std::string& path) const {
    if (path == "-") {
        if (isatty(STDIN_FILENO)) throw UsageError("stdin is a terminal; pipe a file in");
        io::MatFile f = io::read_mat(std::cin, "stdin");
        if (spec_.checks_containers) analysis::check_container(f, "stdin");
        return f;
    }
    io::MatFile f = io::read_mat(*open_input_file(path, ""), path);
    if (spec_.checks_containers) analysis::check_container(f, path);
    return f;
}

bool Context::output_is_terminal() const {
    std::string f = args_.str("output");
    return (f.empty() || f == "-") && isatty(STDOUT_FILENO);
}

void Context::write_bytes(const std::string& bytes, bool binary) {
    std::string f = args_.str("output");
    if (f.empty() || f == "-") {
        if (binary && isatty(STDOUT_FILENO))
            throw UsageError("refusing to write a binary container to a terminal; redirect stdout or give -o FILE");
        if (isatty(STDOUT_FILENO)) progress_interrupt();  // the data starts a line of its own
        std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::cout.flush();
        // A reader that stopped early (`| head`) is not an error: end quietly, as the
        // default SIGPIPE action would (also when the parent ignores SIGPIPE).
        if (!std::cout && errno == EPIPE) std::_Exit(141);
        if (!std::cout) throw std::runtime_error(write_failure("stdout"));
        return;
    }
    io::write_file_atomically(f, bytes);
}

void Context::check_container_output() const {
    const std::string f = args_.str("output");
    if (!f.empty() && f != "-") io::check_writable(f);
    if (output_is_terminal())
        throw UsageError("refusing to write a binary container to a terminal; redirect stdout or give -o FILE");
}

void Context::write_container(const io::MatFile& file) {
    io::FileSet none;
    write_container(file, none);
}

void Context::write_container(const io::MatFile& file, io::FileSet& others) {
    std::string f = args_.str("output");
    if (!f.empty() && f != "-") {
        others.add(f, [&](std::ostream& out) { io::write_mat(out, file); });
        others.commit();
        return;
    }
    others.install();  // a failure below (or a signal) restores what they replaced
    if (isatty(STDOUT_FILENO))
        throw UsageError("refusing to write a binary container to a terminal; redirect stdout or give -o FILE");
    errno = 0;
    try {
        io::write_mat(std::cout, file);
        std::cout.flush();
    } catch (const std::runtime_error&) {
        if (errno == EPIPE) {
            others.commit();
            std::_Exit(141);
        }
        if (errno != 0) throw std::runtime_error(write_failure("stdout"));
        throw;
    }
    if (!std::cout && errno == EPIPE) {
        others.commit();  // the reader stopped early: a success
        std::_Exit(141);  // see write_bytes
    }
    if (!std::cout) throw std::runtime_error(write_failure("stdout"));
    others.commit();
}

void Context::write_text(const std::string& text) { write_bytes(text, false); }

void Context::info(const std::string& msg) const {
    if (verbosity_ >= 1) {
        progress_interrupt();
        std::cerr << spec_.name << ": " << msg << '\n';
    }
}
void Context::detail(const std::string& msg) const {
    if (verbosity_ >= 2) {
        progress_interrupt();
        std::cerr << spec_.name << ": " << msg << '\n';
    }
}
void Context::warn(const std::string& msg) const {
    if (verbosity_ >= 1) {
        progress_interrupt();
        std::cerr << spec_.name << ": warning: " << msg << '\n';
    }
}

std::string help_text(const Spec& spec) {
    Parser p(spec);
    std::ostringstream h;
    h << spec.name << " - " << spec.purpose << "\n\nSYNOPSIS\n  " << spec.synopsis << "\n";
    if (!spec.description.empty()) h << "\nDESCRIPTION\n" << spec.description << "\n";
    h << "\nOPTIONS\n";
    for (auto& o : p.all()) {
        std::string left = "  ";
        left += o.short_name ? std::string("-") + o.short_name + ", " : "    ";
        left += "--" + o.name + (o.arg.empty() ? "" : " " + o.arg);
        h << left;
        if (left.size() < 28) h << std::string(28 - left.size(), ' ');
        else h << "\n" << std::string(28, ' ');
        h << o.help;
        if (!o.default_value.empty()) h << " [" << o.default_value << "]";
        if (o.range)
            h << " (in " << (o.range->open_lo ? "(" : "") << io::text::shortest(o.range->lo) << ".."
              << io::text::shortest(o.range->hi) << (o.range->open_lo ? "]" : "") << ")";
        if (o.models) {
            std::string names;
            for (models::Model m : models::kModels)
                if (o.models & models::bit(m)) names += (names.empty() ? "" : ", ") + std::string(models::to_string(m));
            h << " (" << names << (names.find(',') == std::string::npos ? " only" : "") << ")";
        }
        h << "\n";
    }
    if (!spec.examples.empty()) {
        h << "\nEXAMPLES\n";
        for (auto& e : spec.examples) h << "  # " << e.what << "\n  $ " << e.command << "\n";
    }
    h << "\nExit status: 0 ok, 1 runtime or numerical failure, 2 usage error, 3 bad input data.\n";
    return h.str();
}

namespace {
// With -v: the largest memory estimate the run checked (its parts, largest first) beside the
// peak it resided at, so that every run shows how good its --max-memory estimate was.
void report_memory(const Context& ctx) {
    std::vector<MemoryItem> parts = process_memory_budget().estimated_peak();
    std::stable_sort(parts.begin(), parts.end(), [](const MemoryItem& a, const MemoryItem& b) { return a.bytes > b.bytes; });
    double total = 0;
    std::string list;
    for (const MemoryItem& i : parts) {
        if (i.bytes <= 0) continue;
        total += i.bytes;
        if (list.size() < 160) list += (list.empty() ? "" : ", ") + i.what + " ~ " + format_bytes(i.bytes);
    }
    const std::uint64_t rss = peak_resident_bytes();
    ctx.detail("memory: estimated peak " + (total > 0 ? format_bytes(total) + " (" + list + ")" : std::string("none made")) +
               ", peak resident " + (rss > 0 ? format_bytes(static_cast<double>(rss)) : std::string("unknown")));
}
}  // namespace

int run(int argc, char** argv, const Spec& spec, const std::function<void(Context&)>& body) {
    return run(argc, argv, spec, std::function<int(Context&)>([&](Context& ctx) {
                   body(ctx);
                   return static_cast<int>(kExitOk);
               }));
}

namespace {
// The driver prefixes every message with the tool's name: a message that already starts
// with it (from a library written for one tool) is not prefixed twice.
std::string without_prefix(const std::string& tool, const char* what) {
    const std::string m = what;
    const std::string p = tool + ": ";
    return m.rfind(p, 0) == 0 ? m.substr(p.size()) : m;
}
}  // namespace

int run(int argc, char** argv, const Spec& spec, const std::function<int(Context&)>& body) {
    restart_with_huge_pages(argv);
    // A reader that stops early (`| head`) ends the tool quietly, as any Unix filter, also
    // when the parent ignores SIGPIPE (then a failed write would otherwise read as an error).
    std::signal(SIGPIPE, SIG_DFL);
    std::ios::sync_with_stdio(false);
    const std::string& tool = spec.name;
    try {
        Parser parser(spec);
        std::string command;
        Args args = parser.parse(argc, argv, command);
        if (args.given("help")) {
            std::cout << help_text(spec);
            return kExitOk;
        }
        if (args.given("version")) {
            std::cout << tool << " (eulerwheel) " << kVersion << "\n";
            return kExitOk;
        }
        Context ctx(spec, std::move(args), command);
        // Progress is for a person at a terminal: never in a log file or a pipe, nor with -q.
        set_progress_enabled(isatty(STDERR_FILENO) && !ctx.quiet());
        const int status = body(ctx);
        report_memory(ctx);
        return status;
    } catch (const UsageError& e) {
        progress_interrupt();
        std::cerr << tool << ": error: " << without_prefix(tool, e.what()) << "\n";
        return kExitUsage;
    } catch (const DataError& e) {
        progress_interrupt();
        std::cerr << tool << ": error: " << without_prefix(tool, e.what()) << "\n";
        return kExitData;
    } catch (const NumericalError& e) {
        progress_interrupt();
        std::cerr << tool << ": error: " << without_prefix(tool, e.what()) << "\n";
        return kExitRuntime;
    } catch (const std::bad_alloc&) {
        progress_interrupt();
        std::cerr << tool << ": error: out of memory\n";
        return kExitRuntime;
    } catch (const std::exception& e) {
        progress_interrupt();
        std::cerr << tool << ": error: " << without_prefix(tool, e.what()) << "\n";
        return kExitRuntime;
    }
}

}  // namespace ew::cli
