// The command table is the one registry: every entry runs (an executor), every parameter is
// stored and shown through its entry, every colouring word maps to the renderer, and the
// result variables scripts may use are the entries' own.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "engine/errors.hpp"
#include "tui/language/parser.hpp"
#include "tui/session/history.hpp"
#include "tui/language/interpreter.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {
namespace {

TEST(CommandTable, EveryCommandHasOneExecutor) {
    for (const CommandSpec& c : command_table()) {
        EXPECT_TRUE(c.run != nullptr || c.builtin != nullptr || !c.forms.empty())
            << c.name << ": no executor";
        // A command with forms (show state|params|...) has one per word of its first argument,
        // each with one executor, and none of its own.
        if (!c.forms.empty()) {
            EXPECT_TRUE(c.run == nullptr && c.builtin == nullptr) << c.name;
            ASSERT_FALSE(c.args.empty()) << c.name;
            ASSERT_EQ(c.forms.size(), c.args[0].choices.size()) << c.name;
            for (size_t k = 0; k < c.forms.size(); ++k) {
                EXPECT_EQ(c.forms[k].word, c.args[0].choices[k]) << c.name;
                EXPECT_TRUE((c.forms[k].run != nullptr) != (c.forms[k].builtin != nullptr))
                    << c.name << " " << c.forms[k].word;
            }
        }
        // A session command is long-running or not; a builtin that runs on the worker would
        // bypass the job machinery.
        if (c.long_running) {
            EXPECT_TRUE(c.run != nullptr && c.builtin == nullptr) << c.name;
        }
    }
}

TEST(CommandTable, JobControlRunsWhileBusy) {
    for (const char* n : {"pause", "resume", "stop", "wait", "status", "show", "quit"})
        EXPECT_TRUE(find_command(n)->while_busy) << n;
    for (const CommandSpec& c : command_table()) {
        if (c.long_running) {
            EXPECT_FALSE(c.while_busy) << c.name;
        }
    }
}

TEST(CommandTable, ChecksRunWithoutExecuting) {
    // static_problems is the entry's check, so --check reports what running would refuse.
    auto problems = [](const std::string& line) {
        return static_problems(parse_statement(line).command);
    };
    EXPECT_EQ(problems("shear").size(), 1u);
    EXPECT_EQ(problems("shear cyclic").front(), "cyclic shear needs amplitude=A");
    EXPECT_TRUE(problems("shear to=1").empty());
    EXPECT_TRUE(problems("shear continue=x.ckpt").empty());
    EXPECT_EQ(problems("inspect contact 3 3").front(), "I and J must differ");
    EXPECT_EQ(problems("render x.gif").size(), 1u);
    EXPECT_EQ(problems("plot sigma_xy x.txt").size(), 1u);
    EXPECT_TRUE(problems("plot sigma_xy").empty());
    EXPECT_EQ(problems("record x.txt").size(), 1u);
    EXPECT_TRUE(problems("record stop").empty());
    EXPECT_EQ(problems("dump x.txt").size(), 1u);
    EXPECT_TRUE(problems("dump stop").empty());
    EXPECT_EQ(problems("save x.unknown").size(), 1u);
    EXPECT_TRUE(problems("save x.unknown format=xyz").empty());
    EXPECT_EQ(problems("set var 1x 2").front(), "bad variable name '1x'");
}

TEST(CommandTable, ExecuteIsRefusedForTheInterpretersCommands) {
    std::ostringstream out, err;
    Session s(out, err);
    try {
        s.execute(parse_statement("echo hi").command);
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_STREQ(e.what(), "echo: not available in this context");
    }
}

TEST(ParameterTable, EveryParameterIsStoredAndShownThroughItsEntry) {
    const SessionParams defaults;
    for (const ParameterSpec& p : parameter_table()) {
        ASSERT_TRUE(p.assign && p.show) << p.name;
        // The table's default is the struct's default, read back through the entry.
        EXPECT_EQ(convert_value(p, p.show(defaults), p.name).text,
                  convert_value(p, p.default_text, p.name).text)
            << p.name;
    }
    // `set` then `show params` returns what was set, for every parameter.
    std::ostringstream out, err;
    Session s(out, err);
    Interpreter in(s, out);
    in.run_line("set ftol 1e-9; set algorithm bitzek; set minimizer fire+newton", {});
    in.run_line("set max_iterations 77; set alpha 2.5; set eps 3; set skin 0.3", {});
    in.run_line("set progress off; set overwrite on; set color off; set plot_log xy", {});
    in.run_line("set follow forces; set threads 3", {});
    const SessionParams& q = s.params();
    EXPECT_EQ(q.fire.ftol, 1e-9);
    EXPECT_EQ(q.fire.variant, FireVariant::Bitzek);
    EXPECT_TRUE(q.newton.enabled);
    EXPECT_EQ(q.fire.max_iterations, 77);
    EXPECT_EQ(q.model.alpha, 2.5);
    EXPECT_EQ(q.model.eps, 3.0);
    EXPECT_EQ(q.model.skin, 0.3);
    EXPECT_FALSE(q.progress);
    EXPECT_TRUE(q.overwrite);
    EXPECT_EQ(q.color, "off");
    EXPECT_EQ(q.plot_log, "xy");
    EXPECT_EQ(q.follow, "forces");
    EXPECT_EQ(q.model.threads, 3);
    EXPECT_EQ(make_energy_model(q.model).threads(), 3);
    out.str("");
    in.run_line("show params", {});
    EXPECT_NE(out.str().find("  ftol = 1e-09\n"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("  minimizer = fire+newton\n"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("  threads = 3\n"), std::string::npos) << out.str();
}

TEST(ParameterTable, PhysicsSettingsRoundTripThroughTheirCheckpointNumber) {
    SessionParams a;
    a.fire.ftol = 1e-9 / 3, a.fire.box_tol = 2e-13, a.fire.max_iterations = 123456789;
    a.fire.set_algorithm("lammps"), a.newton.enabled = true;
    a.model.alpha = 2.5, a.model.eps = 1.0 / 7, a.model.skin = 0.3;
    std::vector<std::string> names;
    SessionParams b;
    for (const ParameterSpec& p : parameter_table()) {
        if (!p.physics()) continue;
        names.push_back(p.name);
        p.set_number(b, p.number(a));
        EXPECT_EQ(p.show(b), p.show(a)) << p.name;
        EXPECT_EQ(p.number(b), p.number(a)) << p.name;
    }
    // Checkpoints and run files carry these (and their old checkpoint codes stay fixed).
    EXPECT_EQ(names, (std::vector<std::string>{"ftol", "box_tol", "algorithm", "minimizer",
                                               "max_iterations", "alpha", "eps", "skin"}));
    auto spec = [](const char* n) {
        return *std::find_if(parameter_table().begin(), parameter_table().end(),
                             [&](const ParameterSpec& p) { return p.name == n; });
    };
    EXPECT_EQ(spec("algorithm").text(0), "fire2");
    EXPECT_EQ(spec("algorithm").text(1), "bitzek");
    EXPECT_EQ(spec("algorithm").text(2), "lammps");
    EXPECT_EQ(spec("minimizer").text(0), "fire");
    EXPECT_EQ(spec("minimizer").text(1), "fire+newton");
    EXPECT_EQ(spec("algorithm").text(7), "?");
    EXPECT_THROW(spec("algorithm").set_number(b, 7), InputError);
}

TEST(Colorings, EveryChoiceOfTheColorKeyMaps) {
    const ValueSpec* key = find_command("render")->find_key("color");
    ASSERT_NE(key, nullptr);
    ASSERT_EQ(key->choices.size(), coloring_table().size());
    for (size_t i = 0; i < key->choices.size(); ++i) {
        EXPECT_EQ(key->choices[i], coloring_table()[i].name);
        EXPECT_EQ(coloring(key->choices[i]).name, key->choices[i]);
    }
    EXPECT_EQ(find_command("record")->find_key("color")->choices, key->choices);
    for (const Coloring& c : coloring_table())  // every colouring is a distinct renderer mode
        EXPECT_EQ(std::count_if(coloring_table().begin(), coloring_table().end(),
                                [&](const Coloring& d) { return d.by == c.by; }),
                  1)
            << c.name;
    EXPECT_TRUE(coloring("d2min").against_previous);
    EXPECT_TRUE(coloring("nonaffine").against_previous);
    EXPECT_FALSE(coloring("pressure").against_previous);
}

TEST(PlotQuantities, EveryChoiceOfPlotYReadsARecordField) {
    const ValueSpec& y = find_command("plot")->args.at(0);
    ASSERT_EQ(y.choices.size(), plot_quantities().size());
    HistoryPoint h;
    h.sigma_xy = 1, h.pressure = 2, h.energy = 3, h.z = 4, h.phi = 5, h.n_contacts = 6;
    const std::map<std::string, double> want = {{"sigma_xy", 1}, {"pressure", 2}, {"energy", 3},
                                                {"z", 4},        {"phi", 5},      {"contacts", 6}};
    ASSERT_EQ(y.choices.size(), want.size());
    for (size_t i = 0; i < y.choices.size(); ++i) {
        EXPECT_EQ(y.choices[i], plot_quantities()[i].name);
        ASSERT_EQ(want.count(y.choices[i]), 1u) << y.choices[i];
        EXPECT_EQ(plot_value(h, y.choices[i]), want.at(y.choices[i])) << y.choices[i];
    }
}

TEST(Results, ResultVariablesAreTheEntriesOwn) {
    const auto& names = result_variable_names();
    for (const char* n : {"phi_j0", "train_steps", "g_slope", "yield_stress", "sigma_xy",
                          "pressure", "gamma", "strain", "phi_j_gamma", "g", "bulk"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_EQ(names.size(), 11u);
}

}  // namespace
}  // namespace jam::tui
