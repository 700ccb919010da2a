// The defaults of the command table's keys are the parameter structs' own: a key's default
// text, read as the parser reads it, equals the in-class default of the member it sets, so
// help, docs/console.md and a command run without the key agree with the engine's Params.
#include <gtest/gtest.h>

#include <string>

#include "engine/analysis/d2min.hpp"
#include "engine/analysis/force_stats.hpp"
#include "engine/analysis/rigidity.hpp"
#include "engine/configuration.hpp"
#include "engine/fire.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/phi_j_gamma.hpp"
#include "engine/protocols/training.hpp"
#include "tui/language/parser.hpp"
#include "tui/language/command_table.hpp"

namespace jam::tui {
namespace {

// The default of `key` of `command` as the parser converts it.
Value default_of(const std::string& command, const std::string& key) {
    const CommandSpec* c = find_command(command);
    EXPECT_NE(c, nullptr) << command;
    const ValueSpec* k = c ? c->find_key(key) : nullptr;
    EXPECT_NE(k, nullptr) << command << " " << key;
    if (!k) return {};
    EXPECT_FALSE(k->default_text.empty()) << command << " " << key;
    return convert_value(*k, k->default_text, command + " " + key);
}

double number(const std::string& command, const std::string& key) {
    return default_of(command, key).number;
}

long long integer(const std::string& command, const std::string& key) {
    return default_of(command, key).integer;
}

TEST(CommandDefaults, TrainingAndJamAreTrainingParams) {
    const TrainingParams p;
    EXPECT_EQ(number("train", "phimax"), p.phi_max);
    EXPECT_EQ(number("train", "dphi_up"), p.dphi_up);  // jam has no compression leg
    for (const char* cmd : {"train", "jam"}) {
        EXPECT_EQ(number(cmd, "dphi_down"), p.dphi_down) << cmd;
        EXPECT_EQ(number(cmd, "dphi_fine"), p.dphi_fine) << cmd;
        EXPECT_EQ(number(cmd, "u_fine"), p.u_fine) << cmd;
        EXPECT_EQ(number(cmd, "u_jam"), p.u_jam) << cmd;
        EXPECT_EQ(default_of(cmd, "stabilize").text == "shear", p.stabilize) << cmd;
        EXPECT_EQ(integer(cmd, "frame_every"), p.frame_every) << cmd;
    }
}

TEST(CommandDefaults, ShearIsTheShearSchedule) {
    const ShearParams p;
    const ShearSchedule& s = p.schedule;
    EXPECT_EQ(number("shear", "dgamma_first"), s.dgamma_first);
    EXPECT_EQ(number("shear", "gamma_switch"), s.gamma_switch);
    EXPECT_EQ(number("shear", "dgamma_max"), s.dgamma_max);
    EXPECT_EQ(integer("shear", "per_decade"), s.per_decade);
    EXPECT_EQ(integer("shear", "cycles"), s.cycles);
    EXPECT_EQ(integer("shear", "frame_every"), p.frame_every);
}

TEST(CommandDefaults, PhiJIsPhiJParams) {
    const PhiJParams p;
    EXPECT_EQ(number("phij", "dphi"), p.dphi);
    EXPECT_EQ(number("phij", "dphi_fine"), p.dphi_fine);
    EXPECT_EQ(number("phij", "u_fine"), p.u_fine);
    EXPECT_EQ(number("phij", "u_jam"), p.u_jam);
}

TEST(CommandDefaults, PackingAndMinimizeAreTheirParams) {
    const RandomPackingParams p;
    EXPECT_EQ(integer("packing random", "n"), p.n);
    EXPECT_EQ(number("packing random", "phi"), p.phi);
    EXPECT_EQ(static_cast<std::uint64_t>(integer("packing random", "seed")), p.seed);
    EXPECT_EQ(number("packing random", "ratio"), p.size_ratio);
    EXPECT_EQ(number("packing random", "large_fraction"), p.large_fraction);
    EXPECT_EQ(number("packing random", "aspect"), p.aspect);
    const FireParams f;
    EXPECT_EQ(number("minimize", "tolerance"), f.ftol);
    EXPECT_EQ(integer("minimize", "max_iterations"), f.max_iterations);
}

TEST(CommandDefaults, AnalysesAreTheirParams) {
    EXPECT_EQ(number("analyze rigidity", "min_force"), RigidityParams{}.min_force);
    EXPECT_EQ(number("analyze d2min", "radius"), D2minParams{}.radius);
    EXPECT_EQ(integer("analyze forces", "bins"), ForceStatsParams{}.bins);
    EXPECT_EQ(number("analyze forces", "max_ratio"), ForceStatsParams{}.max_ratio);
}

}  // namespace
}  // namespace jam::tui
