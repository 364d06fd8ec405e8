// main() of dualquat_bench: registers the rows of bench_common.hpp's registry with Google
// Benchmark, runs them with the usual flags (--benchmark_filter, --benchmark_repetitions,
// --benchmark_out, ...), and prints a summary at the end: per kernel and precision the median
// time per operation over the repetitions, the ratio to its baseline, operations per second, the
// target if it has one, the cost per frame of a crowd, and a note on the machine.
//
// What the terminal shows (console format): Google Benchmark's context with a note on its
// "Library was built as DEBUG" warning, one progress line (run k of n), then the summary. The raw
// rows go to --benchmark_out (run_benchmarks: <build>/bench/bench_results.json); --dq_raw prints
// them too, sorted by kernel, before the summary. The flags: usage() below, or --help.

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <unistd.h>
#include <utility>
#include <vector>

#include <dualquat/batch.hpp>

#include "bench_common.hpp"

#ifndef DUALQUAT_BENCH_CXX_FLAGS
#define DUALQUAT_BENCH_CXX_FLAGS "(not recorded)"
#endif
#ifndef DUALQUAT_BENCH_BUILD_TYPE
#define DUALQUAT_BENCH_BUILD_TYPE "(not recorded)"
#endif

namespace {

// ---- the machine -----------------------------------------------------------------------------

std::string cpu_model() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) {
                return line.substr(line.find_first_not_of(" \t", colon + 1));
            }
        }
    }
    return "unknown CPU";
}

// The vector extensions of the CPU (what lscpu's "Flags" line lists) that matter here.
std::string cpu_isa() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line)) {
        if (line.rfind("flags", 0) != 0) continue;
        std::istringstream words(line.substr(line.find(':') + 1));
        std::set<std::string> flags;
        for (std::string w; words >> w;) flags.insert(w);
        std::string isa;
        for (const char* name : {"sse2", "sse4_2", "avx", "avx2", "fma", "avx512f"}) {
            if (flags.count(name) != 0) {
                std::string n = name;
                std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) {
                    return c == '_' ? '.' : static_cast<char>(std::toupper(c));
                });
                isa += (isa.empty() ? "" : " ") + n;
            }
        }
        return isa + (flags.count("avx512f") != 0 ? "" : ", no AVX-512");
    }
    return "unknown ISA";
}

// What this binary was compiled to use (the flags decide, not the CPU).
std::string binary_isa() {
    std::string isa;
#if defined(__AVX512F__)
    isa = "AVX-512";
#elif defined(__AVX2__)
    isa = "AVX2";
#elif defined(__AVX__)
    isa = "AVX";
#elif defined(__SSE4_2__)
    isa = "SSE4.2";
#elif defined(__SSE2__) || defined(_M_X64)
    isa = "SSE2";
#else
    isa = "no x86 vector extensions";
#endif
#if defined(__FMA__)
    isa += " + FMA";
#endif
#if DUALQUAT_DISPATCH
    // batch::registers(): what the screw kernels dispatch to on this CPU.
    isa += std::string("; its batch screw kernels run ") + dualquat::batch::registers() +
           " registers (runtime dispatch)";
#endif
    return isa;
}

std::string load_average() {
    std::ifstream f("/proc/loadavg");
    std::string one, five, fifteen;
    if (f >> one >> five >> fifteen) {
        return one + " " + five + " " + fifteen;
    }
    return "unknown";
}

std::string compiler() {
#if defined(__clang__)
    return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
    return std::string("GCC ") + __VERSION__;
#elif defined(_MSC_VER)
    return "MSVC " + std::to_string(_MSC_FULL_VER);
#else
    return "unknown compiler";
#endif
}

std::string now_string() {
    const std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M %Z", std::localtime(&t));
    return buf;
}

constexpr bool asserts_on() {
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

struct Machine {
    std::string cpu = cpu_model();
    std::string isa = cpu_isa();
    std::string binary = binary_isa();
    unsigned threads = std::thread::hardware_concurrency();
    std::string compiler_name = compiler();
    std::string flags = DUALQUAT_BENCH_CXX_FLAGS;
    std::string build_type = DUALQUAT_BENCH_BUILD_TYPE;
    std::string date = now_string();
    std::string load_start = load_average();
    std::string load_end;
};

// ---- flags we read (Google Benchmark keeps its own copies) ---------------------------------

std::string last_flag(int argc, char** argv, const std::string& name, std::string fallback) {
    const std::string prefix = "--" + name + "=";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind(prefix, 0) == 0) {
            fallback = arg.substr(prefix.size());
        }
    }
    return fallback;
}

const char* const usage_text =
    R"(dualquat_bench: the dualquat kernels next to their baselines, in float and double.

Own flags (Google Benchmark's follow below):
  --dq_raw            also print Google Benchmark's raw rows on the terminal, sorted by kernel,
                      before the summary (by default they go only to --benchmark_out)
  --dq_strict         exit with status 3 if any row MISSes its target. Without it a MISS is
                      reported and the exit status is 0: timings on a shared or busy machine
                      vary by 10-30 %, and this project's CI never asserts them. Use it as your
                      own performance gate on a quiet machine.
  --dq_markdown=FILE  also write the summary as a Markdown table (the README's results table)
  --dq_iterations=N   run every benchmark for exactly N iterations (no calibration runs), so that
                      a profile counts exactly N calls: e.g. instructions per call with
                      valgrind --tool=callgrind dualquat_bench --benchmark_filter='^sclerp/'
                      --dq_iterations=100000, Ir(for_each_pair<...>) / 100000

Exit status: 0; 1 for an unknown flag; 2 if a kernel disagrees with its baseline (the untimed
checks); 3 with --dq_strict if a target is missed.

Debian's libbenchmark prints "***WARNING*** Library was built as DEBUG": that is Google
Benchmark's own build (its bookkeeping between timed loops), not the code being timed; the
summary names this binary's build type and flags.
)";

bool truthy(const std::string& v) {
    return v == "true" || v == "1" || v == "yes" || v == "on" || v == "TRUE" || v == "True";
}

// ---- progress: one line, "run k of n" --------------------------------------------------------

// Google Benchmark reports a benchmark only when all its repetitions are done (with random
// interleaving: all near the end), so progress is counted where the benchmark function runs.
// Each repetition calls it with a growing iteration count until the time is long enough, and
// later repetitions start at the count found; a call that does not raise the largest count seen
// for its row starts a new repetition, and the calibration calls count as the first.
class Progress {
public:
    void start(std::size_t rows, std::size_t repetitions) {
        total_ = rows * repetitions;
        repetitions_ = repetitions;
        tty_ = isatty(STDERR_FILENO) != 0;
        t0_ = std::chrono::steady_clock::now();
    }
    void call(std::size_t row, const std::string& name, benchmark::IterationCount iterations) {
        State& s = rows_[row];
        if (iterations > s.largest) {
            s.largest = iterations;
            if (s.started == 0) {
                s.started = 1;
                ++done_;
            }
        } else if (s.started < repetitions_) {
            ++s.started;
            ++done_;
        }
        show(name);
    }
    void finish() const {
        if (tty_ && done_ > 0) std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
    }

private:
    struct State {
        benchmark::IterationCount largest = 0;
        std::size_t started = 0;
    };
    void show(const std::string& name) {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
        const std::size_t n = std::max(total_, done_);
        if (tty_) {
            std::fprintf(stderr, "\r\033[Kdualquat_bench: run %zu of %zu (%s), %.0f s", done_, n,
                         name.c_str(), s);
        } else {
            // Logs: a line at each tenth.
            const std::size_t tenth = n > 0 ? 10 * done_ / n : 0;
            if (tenth == last_tenth_) return;
            last_tenth_ = tenth;
            std::fprintf(stderr, "dualquat_bench: run %zu of %zu (%zu %%), %.0f s\n", done_, n,
                         10 * tenth, s);
        }
        std::fflush(stderr);
    }
    std::map<std::size_t, State> rows_;
    std::size_t total_ = 0, done_ = 0, repetitions_ = 1, last_tenth_ = 0;
    bool tty_ = false;
    std::chrono::steady_clock::time_point t0_{};
};

Progress& progress() {
    static Progress p;
    return p;
}

// The rows --benchmark_filter selects, counted like Google Benchmark (an extended regex searched
// in the name; a leading '-' negates). Only for the progress line's n.
std::size_t selected_rows(const std::vector<dqbench::Entry>& reg, std::string filter) {
    bool negate = false;
    if (!filter.empty() && filter[0] == '-') {
        negate = true;
        filter.erase(0, 1);
    }
    if (filter.empty() || filter == "all" || filter == ".") return negate ? 0 : reg.size();
    try {
        const std::regex re(filter, std::regex::extended);
        return static_cast<std::size_t>(std::count_if(
            reg.begin(), reg.end(),
            [&](const dqbench::Entry& e) { return std::regex_search(e.name(), re) != negate; }));
    } catch (const std::regex_error&) {
        return 0;  // Google Benchmark will say what is wrong with it
    }
}

// ---- collecting the results ------------------------------------------------------------------

// Google Benchmark >= 1.8 replaced Run::error_occurred by Run::skipped.
template <class R>
auto run_failed(const R& r, int) -> decltype(static_cast<bool>(r.error_occurred)) {
    return r.error_occurred;
}
template <class R>
auto run_failed(const R& r, long) -> decltype(static_cast<bool>(r.skipped)) {
    return static_cast<bool>(r.skipped);
}

double to_ns(double value, benchmark::TimeUnit unit) {
    switch (unit) {
        case benchmark::kSecond:
            return value * 1e9;
        case benchmark::kMillisecond:
            return value * 1e6;
        case benchmark::kMicrosecond:
            return value * 1e3;
        default:
            return value;
    }
}

// ns per item: from items_per_second when the benchmark sets items, else CPU time per iteration.
double ns_per_item(const benchmark::BenchmarkReporter::Run& run) {
    const auto it = run.counters.find("items_per_second");
    if (it != run.counters.end() && it->second.value > 0) {
        return 1e9 / it->second.value;
    }
    return to_ns(run.GetAdjustedCPUTime(), run.time_unit);
}

struct Samples {
    std::vector<double> ns;        // one per repetition
    double median_aggregate = -1;  // the "median" aggregate, if only aggregates were reported
    std::size_t aggregate_reps = 0;
};

class Collector {
public:
    void add(const std::vector<benchmark::BenchmarkReporter::Run>& runs) {
        for (const auto& run : runs) {
            if (run_failed(run, 0)) {
                continue;
            }
            std::string key = run.run_name.function_name;
            if (!run.run_name.args.empty()) {
                key += "/" + run.run_name.args;
            }
            Samples& s = samples_[key];
            if (order_.empty() || std::find(order_.begin(), order_.end(), key) == order_.end()) {
                order_.push_back(key);
            }
            if (run.run_type == benchmark::BenchmarkReporter::Run::RT_Iteration) {
                s.ns.push_back(ns_per_item(run));
            } else if (run.aggregate_name == "median") {
                s.median_aggregate = ns_per_item(run);
                s.aggregate_reps = static_cast<std::size_t>(run.repetitions);
            }
        }
    }
    // Median over repetitions; -1 if the benchmark did not run.
    [[nodiscard]] double median(const std::string& key) const {
        const auto it = samples_.find(key);
        if (it == samples_.end()) {
            return -1;
        }
        std::vector<double> v = it->second.ns;
        if (v.empty()) {
            return it->second.median_aggregate;
        }
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }
    [[nodiscard]] std::size_t repetitions(const std::string& key) const {
        const auto it = samples_.find(key);
        if (it == samples_.end()) return 0;
        return it->second.ns.empty() ? it->second.aggregate_reps : it->second.ns.size();
    }
    [[nodiscard]] const std::vector<std::string>& order() const { return order_; }

private:
    std::map<std::string, Samples> samples_;
    std::vector<std::string> order_;
};

// The display reporter the flags ask for, plus collection.
template <class Base>
class Collecting : public Base {
public:
    template <class... Args>
    Collecting(Collector& c, Args&&... args) : Base(std::forward<Args>(args)...), collector_(c) {}
    void ReportRuns(const std::vector<benchmark::BenchmarkReporter::Run>& runs) override {
        collector_.add(runs);
        Base::ReportRuns(runs);
    }

private:
    Collector& collector_;
};

// The console: Google Benchmark's context first, with a note under its DEBUG warning; the rows
// are kept and printed sorted by kernel at the end (--dq_raw), or not at all.
class QuietConsole : public benchmark::ConsoleReporter {
public:
    QuietConsole(Collector& c, OutputOptions opts, bool raw, std::string plan)
        : ConsoleReporter(opts), collector_(c), raw_(raw), plan_(std::move(plan)) {}
    bool ReportContext(const Context& context) override {
        // The context goes to the error stream: capture it, to put the note right after it.
        std::ostringstream text;
        std::ostream* err = &GetErrorStream();
        SetErrorStream(&text);
        const bool ok = ConsoleReporter::ReportContext(context);
        SetErrorStream(err);
        *err << text.str();
        if (text.str().find("built as DEBUG") != std::string::npos) {
            *err << "(dualquat_bench: that warning is about Google Benchmark's own build, Debian's "
                    "libbenchmark; the timed code is this binary's, see the build type in the "
                    "summary.)\n";
        }
        *err << plan_ << std::flush;
        return ok;
    }
    void ReportRuns(const std::vector<Run>& runs) override {
        collector_.add(runs);
        if (raw_) kept_.push_back(runs);
    }
    // The kept rows, in registry order (the order of the summary), then the rest.
    void print_raw(const std::vector<dqbench::Entry>& reg) {
        const auto rank = [&](const std::vector<Run>& runs) {
            if (runs.empty()) return reg.size();
            const std::string name = runs.front().run_name.function_name;
            for (std::size_t i = 0; i < reg.size(); ++i) {
                if (reg[i].name() == name) return i;
            }
            return reg.size();
        };
        std::stable_sort(kept_.begin(), kept_.end(),
                         [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
        for (const auto& runs : kept_) ConsoleReporter::ReportRuns(runs);
    }

private:
    Collector& collector_;
    bool raw_;
    std::string plan_;
    std::vector<std::vector<Run>> kept_;
};

// ---- the summary -----------------------------------------------------------------------------

struct Cell {
    double ns = -1;
    double ratio = -1;  // ns / ns(baseline), -1 if no baseline or not run
    std::size_t reps = 0;
};

struct SummaryRow {
    dqbench::Row row;
    Cell f, d;  // float, double
};

std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

std::string ns_text(double ns) {
    if (ns < 0) return "-";
    return ns < 10 ? fmt("%.2f", ns) : ns < 1000 ? fmt("%.1f", ns) : fmt("%.0f", ns);
}
std::string ratio_text(double r) { return r < 0 ? "" : fmt("%.2f", r); }
std::string rate_text(double ns) { return ns <= 0 ? "-" : fmt("%.1f", 1e3 / ns); }

std::string status_text(const Cell& c, double target) {
    if (target <= 0 || c.ratio < 0) return "-";
    return c.ratio <= target ? "ok" : "MISS";
}

std::string target_text(const dqbench::Row& r, const Cell& f, const Cell& d) {
    if (r.target <= 0) return "";
    return fmt("<= %.2f", r.target) + "  " + status_text(f, r.target) + "/" +
           status_text(d, r.target);
}

std::string pad(std::string s, std::size_t w, bool right = false) {
    if (s.size() >= w) return s;
    return right ? std::string(w - s.size(), ' ') + s : s + std::string(w - s.size(), ' ');
}

std::vector<SummaryRow> build_summary(const Collector& c, std::vector<std::string>& others) {
    std::vector<SummaryRow> rows;
    std::vector<std::string> known;
    const auto& reg = dqbench::registry();
    for (const dqbench::Entry& e : reg) {
        known.push_back(e.name());
        if (e.precision != "float") continue;  // one summary row per (kernel, impl)
        SummaryRow s{e.row, {}, {}};
        for (const char* prec : {"float", "double"}) {
            Cell& cell = std::string(prec) == "float" ? s.f : s.d;
            const std::string key = e.row.kernel + "/" + e.row.impl + "/" + prec;
            cell.ns = c.median(key);
            cell.reps = c.repetitions(key);
            if (!e.row.baseline.empty() && cell.ns > 0) {
                const double base = c.median(e.row.baseline + "/" + prec);
                if (base > 0) cell.ratio = cell.ns / base;
            }
        }
        if (s.f.ns > 0 || s.d.ns > 0) rows.push_back(s);
    }
    for (const std::string& key : c.order()) {
        if (std::find(known.begin(), known.end(), key) == known.end()) others.push_back(key);
    }
    return rows;
}

std::size_t repetitions_of(const std::vector<SummaryRow>& rows) {
    std::size_t lo = 0;
    for (const auto& r : rows) {
        for (const Cell* c : {&r.f, &r.d}) {
            if (c->ns > 0 && (lo == 0 || c->reps < lo)) lo = c->reps;
        }
    }
    return lo;
}

constexpr double characters = 10000;
constexpr double bones = 60;

std::size_t count_misses(const std::vector<SummaryRow>& rows) {
    std::size_t n = 0;
    for (const auto& r : rows) {
        for (const Cell* c : {&r.f, &r.d}) n += status_text(*c, r.row.target) == "MISS" ? 1u : 0u;
    }
    return n;
}

void print_summary(std::ostream& os, const Collector& c, const std::vector<SummaryRow>& rows,
                   const std::vector<std::string>& others, const Machine& m,
                   const dqbench::CheckResult& checks, bool strict, const std::string& raw_where) {
    const std::size_t reps = repetitions_of(rows);
    os << "\n==== dualquat benchmark summary ====\n";
    os << "CPU: " << m.cpu << " (" << m.isa << "), " << m.threads
       << " logical CPUs; this binary uses " << m.binary << "\n";
    os << (reps > 1 ? "Median over " + std::to_string(reps) + " repetitions of ns"
                    : std::string("ns (one run; --benchmark_repetitions=9 gives medians)"))
       << " per operation on one core; ratio = ns / ns(baseline) at the same precision"
          " (< 1: faster); Mop/s = million operations per second.\n\n";
    const std::size_t wk = 16, wi = 9, wn = 8, wr = 6, wm = 7;
    os << pad("kernel", wk) << pad("impl", wi) << "| " << pad("float ns", wn, true)
       << pad("ratio", wr, true) << pad("Mop/s", wm, true) << " | "
       << pad("double ns", wn + 1, true) << pad("ratio", wr, true) << pad("Mop/s", wm, true)
       << " | " << pad("baseline", 17) << "target (float/double)\n";
    os << std::string(wk + wi + 2 + wn + wr + wm + 3 + wn + 1 + wr + wm + 3 + 17 + 21, '-') << "\n";
    int last_section = -1;
    for (const auto& r : rows) {
        if (last_section != -1 && r.row.order / 10 != last_section) os << "\n";
        last_section = r.row.order / 10;
        const std::string base = r.row.reference ? "(BASELINE)" : r.row.baseline;
        os << pad(r.row.kernel, wk) << pad(r.row.impl, wi) << "| " << pad(ns_text(r.f.ns), wn, true)
           << pad(ratio_text(r.f.ratio), wr, true) << pad(rate_text(r.f.ns), wm, true) << " | "
           << pad(ns_text(r.d.ns), wn + 1, true) << pad(ratio_text(r.d.ratio), wr, true)
           << pad(rate_text(r.d.ns), wm, true) << " | " << pad(base, 17)
           << target_text(r.row, r.f, r.d) << "\n";
    }
    for (const std::string& key : others) {
        os << pad(key, wk + wi) << "| " << ns_text(c.median(key)) << " ns (not in the registry)\n";
    }

    // Cost per frame.
    const double per_frame = characters * bones;
    bool any = false;
    for (const auto& r : rows) any = any || (r.row.per_frame && (r.f.ns > 0 || r.d.ns > 0));
    if (any) {
        os << "\nCost per frame: " << static_cast<long>(characters) << " characters x "
           << static_cast<long>(bones) << " bones = " << static_cast<long>(per_frame)
           << " interpolations on one core (a 60 Hz frame is 16.7 ms):\n";
        os << "  " << pad("", wk + wi) << pad("float", 10, true) << pad("double", 10, true) << "\n";
        for (const auto& r : rows) {
            if (!r.row.per_frame) continue;
            const auto ms = [&](const Cell& cell) {
                return cell.ns > 0 ? fmt("%.1f ms", cell.ns * per_frame * 1e-6) : std::string("-");
            };
            os << "  " << pad(r.row.kernel + "/" + r.row.impl, wk + wi) << pad(ms(r.f), 10, true)
               << pad(ms(r.d), 10, true) << "\n";
        }
    }

    os << "\nChecks (not timed; max |difference| to the baseline over the 1024 pairs):\n";
    for (const auto& l : checks.lines) os << "  " << l << "\n";

    os << "\nMachine: " << m.cpu << " (" << m.isa << "), " << m.threads
       << " logical CPUs; load average " << m.load_start << " (start), " << m.load_end
       << " (end)\n";
    os << "Compiler: " << m.compiler_name << "; build type " << m.build_type << "; flags \""
       << m.flags << "\" (" << m.binary << "); dualquat asserts "
       << (asserts_on() ? "ON (timings are not meaningful)" : "off (NDEBUG)") << "\n";
    os << "Date: " << m.date << "\n";
    const std::size_t misses = count_misses(rows);
    os << "Targets: "
       << (misses == 0 ? std::string("none missed")
                       : std::to_string(misses) + " cell(s) MISS their target")
       << (strict ? " (--dq_strict: a MISS exits with status 3)\n"
                  : " (exit status 0 regardless; --dq_strict makes a MISS exit 3)\n");
    os << "Raw rows: " << raw_where << "\n";
}

void write_markdown(const std::string& path, const std::vector<SummaryRow>& rows,
                    const Machine& m) {
    std::ofstream f(path);
    if (!f) {
        std::cerr << "dualquat_bench: cannot write " << path << "\n";
        return;
    }
    const std::size_t reps = repetitions_of(rows);
    f << "| kernel | impl | float ns | float ratio | double ns | double ratio | baseline | target "
         "|\n";
    f << "|---|---|---:|---:|---:|---:|---|---|\n";
    for (const auto& r : rows) {
        f << "| " << r.row.kernel << " | " << r.row.impl << " | " << ns_text(r.f.ns) << " | "
          << ratio_text(r.f.ratio) << " | " << ns_text(r.d.ns) << " | " << ratio_text(r.d.ratio)
          << " | " << (r.row.reference ? "*baseline*" : r.row.baseline) << " | "
          << target_text(r.row, r.f, r.d) << " |\n";
    }
    f << "\n"
      << (reps > 1 ? "Median of " + std::to_string(reps) + " repetitions" : std::string("One run"))
      << ", ns per operation on one core (ratio < 1: faster"
      << " than the baseline). " << m.cpu << " (" << m.isa << "; the binary uses " << m.binary
      << "), " << m.compiler_name << ", " << m.build_type << " `" << m.flags << "`, load average "
      << m.load_start << ", " << m.date << ".\n";
}

}  // namespace

int main(int argc, char** argv) {
    // Our own flags first: Google Benchmark rejects flags it does not know.
    std::string markdown_path;
    long long fixed_iterations = 0;
    bool raw = false, strict = false;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--dq_markdown=", 0) == 0) {
            markdown_path = arg.substr(std::string("--dq_markdown=").size());
        } else if (arg.rfind("--dq_iterations=", 0) == 0) {
            fixed_iterations = std::atoll(arg.c_str() + std::string("--dq_iterations=").size());
        } else if (arg == "--dq_raw") {
            raw = true;
        } else if (arg == "--dq_strict") {
            strict = true;
        } else {
            if (arg == "--help" || arg == "-h") {
                std::cout << usage_text
                          << "\nGoogle Benchmark's flags:\n";  // it exits after its own
            }
            args.push_back(argv[i]);
        }
    }
    int n = static_cast<int>(args.size());
    args.push_back(nullptr);
    char** av = args.data();

    Machine machine;
    const std::string format = last_flag(n, av, "benchmark_format", "console");
    const std::string color = last_flag(n, av, "benchmark_color", "auto");
    const bool tabular = truthy(last_flag(n, av, "benchmark_counters_tabular", "false"));

    // Register the rows, sorted by section (stable: within a section, in the order added).
    std::vector<dqbench::Entry>& reg = dqbench::registry();
    std::stable_sort(reg.begin(), reg.end(), [](const dqbench::Entry& x, const dqbench::Entry& y) {
        return x.row.order < y.row.order;
    });
    for (std::size_t index = 0; index < reg.size(); ++index) {
        const dqbench::Entry& e = reg[index];
        // The label column of Google Benchmark's table says what each row is compared with.
        std::string label = e.row.what;
        if (e.row.reference) {
            label = "BASELINE: " + e.row.what;
        } else if (!e.row.baseline.empty()) {
            // "vs <baseline>[, target <= x]" is also what summary_to_markdown.py reads back.
            label = "vs " + e.row.baseline +
                    (e.row.target > 0 ? fmt(", target <= %.2f", e.row.target) : std::string()) +
                    (e.row.what.empty() ? "" : "; " + e.row.what);
        }
        benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(
            e.name().c_str(), [fn = e.fn, label, index, name = e.name()](benchmark::State& state) {
                progress().call(index, name, state.max_iterations);
                fn(state);
                state.SetLabel(label);
            });
        if (fixed_iterations > 0) b->Iterations(fixed_iterations);
    }

    // Google Benchmark's flags, read before Initialize() removes them from argv.
    const std::string out_path = last_flag(n, av, "benchmark_out", "");
    const std::string raw_where =
        (raw ? std::string("printed above, sorted by kernel")
             : std::string("not printed (--dq_raw)")) +
        (out_path.empty() ? std::string("; --benchmark_out=FILE saves them")
                          : "; all repetitions in " + out_path);
    const std::size_t selected = selected_rows(reg, last_flag(n, av, "benchmark_filter", ""));
    const long reps_flag = std::atol(last_flag(n, av, "benchmark_repetitions", "1").c_str());
    const std::size_t repetitions = reps_flag > 0 ? static_cast<std::size_t>(reps_flag) : 1;
    const bool list_only = truthy(last_flag(n, av, "benchmark_list_tests", "false"));
    const std::string plan = "dualquat_bench: " + std::to_string(selected) + " benchmarks x " +
                             std::to_string(repetitions) +
                             " repetitions; one progress line below, the summary at the "
                             "end (raw rows: " +
                             (raw ? "printed sorted before the summary" : "--dq_raw") +
                             (out_path.empty() ? "" : ", and " + out_path) + ").\n";

    benchmark::AddCustomContext("dualquat_cpu", machine.cpu);
    benchmark::AddCustomContext("dualquat_isa", machine.isa + "; binary: " + machine.binary);
    benchmark::AddCustomContext("dualquat_compiler", machine.compiler_name);
    benchmark::AddCustomContext("dualquat_flags", machine.build_type + ": " + machine.flags);
    benchmark::AddCustomContext("dualquat_asserts", asserts_on() ? "on" : "off (NDEBUG)");

    benchmark::Initialize(&n, av);
    if (benchmark::ReportUnrecognizedArguments(n, av)) {
        return 1;
    }

    // Not timed: kernels against baselines, on the inputs the benchmarks use.
    dqbench::CheckResult checks;
    for (dqbench::CheckFn f : dqbench::checks()) f(checks);

    Collector collector;
    std::unique_ptr<benchmark::BenchmarkReporter> display;
    QuietConsole* console = nullptr;
    std::ostream* summary_stream = &std::cout;
    if (format == "console" && !list_only) {
        const char* term = std::getenv("TERM");
        const bool use_color = color == "auto" ? (isatty(STDOUT_FILENO) != 0 && term != nullptr &&
                                                  std::string(term) != "dumb")
                                               : truthy(color);
        int opts = benchmark::ConsoleReporter::OO_None;
        if (use_color) opts |= benchmark::ConsoleReporter::OO_Color;
        if (tabular) opts |= benchmark::ConsoleReporter::OO_Tabular;
        auto c = std::make_unique<QuietConsole>(
            collector, static_cast<benchmark::ConsoleReporter::OutputOptions>(opts), raw, plan);
        console = c.get();
        display = std::move(c);
    } else if (format == "json") {
        display = std::make_unique<Collecting<benchmark::JSONReporter>>(collector);
        summary_stream = &std::cerr;  // keep stdout valid JSON
    } else {
        std::cerr << "dualquat_bench: --benchmark_format=" << format
                  << ": no summary for this format (console and json have one)\n";
    }

    if (!list_only) progress().start(selected, repetitions);
    if (display) {
        benchmark::RunSpecifiedBenchmarks(display.get());
    } else {
        benchmark::RunSpecifiedBenchmarks();
    }
    progress().finish();
    benchmark::Shutdown();
    machine.load_end = load_average();
    if (console != nullptr) console->print_raw(reg);

    std::vector<std::string> others;
    const std::vector<SummaryRow> rows = build_summary(collector, others);
    // Nothing ran (--benchmark_list_tests, or a filter that matches nothing): no summary.
    if (display && (!rows.empty() || !others.empty())) {
        print_summary(*summary_stream, collector, rows, others, machine, checks, strict, raw_where);
        if (!markdown_path.empty()) write_markdown(markdown_path, rows, machine);
    }
    if (!checks.ok) {
        for (const auto& l : checks.lines) std::cerr << l << "\n";
        std::cerr << "dualquat_bench: a kernel disagrees with its baseline (see Checks above)\n";
        return 2;
    }
    if (strict && count_misses(rows) > 0) {
        std::cerr << "dualquat_bench: " << count_misses(rows)
                  << " cell(s) MISS their target (--dq_strict)\n";
        return 3;
    }
    return 0;
}
