// Every report the console prints, text and JSON, on one fixed state, against a committed copy
// (tests/data/console/reports.txt). The JSON keys and values are an interface that scripts
// read; the text is what users read. Regenerate the copy, after a deliberate change only, with
//   JAM_UPDATE_GOLDEN=1 build/tests/tui/tui_tests --gtest_filter=ReportsGolden.*
// Numbers are compared as numbers within 1e-9 (relative), so a change in the last bits of a
// minimum does not fail it, but a missing key, a renamed one, another layout or another value
// does; times (elapsed_s, eta_s) are masked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "batch_util.hpp"
#include "console_util.hpp"

namespace jam::tui {
namespace {

using test::Console;

const char* kGolden = JAM_SOURCE_DIR "/tests/data/console/reports.txt";

// The reports, in the order they run: each line is one command whose output is kept.
const std::vector<std::string> kScript = {
    "packing random n=40 phi=0.86 seed=5",
    "show",
    "show --json",
    "status",
    "status --json",
    "inspect particle 3",
    "inspect particle 3 --json",
    "minimize",
    "minimize --json",
    "train phimax=0.9 dphi_up=1e-3 dphi_down=1e-3 dphi_fine=1e-5",
    "train phimax=0.9 dphi_up=1e-3 dphi_down=1e-3 dphi_fine=1e-5 --json",
    "prepare dphi=2e-2",
    "prepare dphi=2e-2 --json",
    "modulus",
    "modulus --json",
    "shear to=0.004 dgamma=1e-3",
    "shear to=0.004 dgamma=1e-3 --json",
    "show",
    "show --json",
    "show params",
    "show params --json",
    "show run",
    "show run --json",
    "show history",
    "show history --json",
    "show progress",
    "show progress --json",
    "frame first",
    "frame first --json",
    "frame 2",
    "frame 3 --json",
    "analyze rigidity",
    "analyze rigidity --json",
    "analyze rigidity min_force=0",
    "analyze d2min",
    "analyze d2min --json",
    "analyze d2min from=0 to=3 top=3",
    "analyze d2min from=0 to=3 top=3 --json",
    "analyze forces bins=6",
    "analyze forces bins=6 --json",
    "analyze forces bins=4 log=none max_ratio=3 width=30 height=6",
    "set follow rigidity",
    "frame next",
    "frame prev --json",
    "set follow none",
    "inspect particle 3",
    "inspect particle 3 --json",
    "inspect contact 3 4",
    "inspect contact 3 4 --json",
    "plot sigma_xy width=30 height=6",
    "plot pressure log=y width=30 height=6",
    "phij dphi=1e-3 dphi_fine=1e-5",
    "phij dphi=1e-3 dphi_fine=1e-5 --json",
    "set phi 0.9",
    "jam dphi_down=1e-3 dphi_fine=1e-5",
    "set phi 0.9 stabilize=none",
    "jam dphi_down=1e-3 dphi_fine=1e-5 --json",
    "shear cyclic amplitude=0.002 dgamma=1e-3",
    "shear cyclic amplitude=0.002 dgamma=1e-3 --json",
    "status",
    "status --json",
};

std::string masked(std::string s) {
    static const std::regex times("\"(elapsed_s|eta_s)\":[-0-9.eE+]+");
    return std::regex_replace(s, times, "\"$1\":TIME");
}

std::string transcript() {
    Console c;
    std::string all;
    for (const std::string& line : kScript) {
        all += "> " + line + "\n";
        std::string out;
        try {
            out = c.run(line);
        } catch (const std::exception& e) {
            out = std::string("error: ") + e.what() + "\n";
        }
        all += masked(out);
        if (!out.empty() && out.back() != '\n') all += "\n";
    }
    return all;
}

// Splits text into numbers and the text between them.
std::vector<std::string> tokens(const std::string& s) {
    static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
    std::vector<std::string> out;
    size_t at = 0;
    for (auto it = std::sregex_iterator(s.begin(), s.end(), number); it != std::sregex_iterator();
         ++it) {
        const size_t b = static_cast<size_t>(it->position());
        out.push_back("T" + s.substr(at, b - at));
        out.push_back("N" + it->str());
        at = b + it->str().size();
    }
    out.push_back("T" + s.substr(at));
    return out;
}

// Same text, and numbers that agree to 1e-9 (%.17g writes a whole double as an integer, so the
// form of a number is not compared).
bool same_line(const std::string& a, const std::string& b) {
    if (a == b) return true;
    const auto ta = tokens(a), tb = tokens(b);
    if (ta.size() != tb.size()) return false;
    for (size_t k = 0; k < ta.size(); ++k) {
        if (ta[k] == tb[k]) continue;
        if (ta[k][0] != 'N' || tb[k][0] != 'N') return false;
        const double x = std::stod(ta[k].substr(1)), y = std::stod(tb[k].substr(1));
        if (std::abs(x - y) > 1e-9 * std::max({1.0, std::abs(x), std::abs(y)})) return false;
    }
    return true;
}

std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

TEST(ReportsGolden, EveryReportAsCommitted) {
    const std::string now = transcript();
    if (std::getenv("JAM_UPDATE_GOLDEN")) {
        std::ofstream(kGolden, std::ios::binary) << now;
        GTEST_SKIP() << "wrote " << kGolden;
    }
    const std::string kept = test::slurp(kGolden);
    ASSERT_FALSE(kept.empty()) << kGolden << " missing";
    const auto a = lines(kept), b = lines(now);
    std::string last_command;
    for (size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
        const std::string x = k < a.size() ? a[k] : "<end>", y = k < b.size() ? b[k] : "<end>";
        if (x.rfind("> ", 0) == 0) last_command = x;
        ASSERT_TRUE(same_line(x, y)) << "line " << k + 1 << ", after `" << last_command
                                     << "`\n  committed: " << x << "\n  now:       " << y;
    }
}

// The comparison is not vacuous: a renamed key, another number, another form of it, a missing
// line all fail.
TEST(ReportsGolden, ComparisonCatchesChanges) {
    EXPECT_TRUE(same_line(R"({"a":1.0000000000000002,"b":3})", R"({"a":1,"b":3})"));
    EXPECT_FALSE(same_line(R"({"a":1.000001,"b":3})", R"({"a":1,"b":3})"));
    EXPECT_TRUE(same_line(R"({"a":1.0000000000000002})", R"({"a":1.0000000000000004})"));
    EXPECT_FALSE(same_line(R"({"a":1.5})", R"({"b":1.5})"));
    EXPECT_FALSE(same_line(R"({"a":1.5})", R"({"a":1.6})"));
    EXPECT_FALSE(same_line(R"({"a":2})", R"({"a":2,"c":2})"));
    EXPECT_FALSE(same_line("  phi 0.86", "  phi  0.86"));
    EXPECT_TRUE(same_line("  phi 0.86", "  phi 0.86"));
}

}  // namespace
}  // namespace jam::tui
