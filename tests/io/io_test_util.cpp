#include "io/io_test_util.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/energy_model.hpp"
#include "support/fixtures.hpp"

namespace jam::test {

TempDir::TempDir() {
    char tmpl[] = "/tmp/jam_io_test_XXXXXX";
    const char* p = ::mkdtemp(tmpl);
    if (!p) throw std::runtime_error("mkdtemp failed");
    path_ = p;
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

Frame make_frame(long index, double gamma, int n, std::uint64_t seed) {
    Frame f;
    f.index = index;
    f.step = 10 * index + 3;
    f.protocol = index % 2 ? "shear" : "train";
    f.obs.dgamma = 1e-7 * (index + 1);
    f.config = random_config(n, 0.92, seed + static_cast<std::uint64_t>(index), gamma);
    // Non-trivial image counters so they are really round-tripped.
    for (int j = 0; j < n; ++j) f.config.images(0, j) += (j % 5) - 2;
    EnergyModel model;
    f.contacts = model.contacts(f.config);
    f.obs.n = n;
    f.obs.phi = f.config.packing_fraction();
    f.obs.gamma = gamma;
    f.obs.energy = 1.0 / 3.0 + index;
    f.obs.stress << -0.1 / (index + 1), 0.2 / 7.0, 0.2 / 7.0 + 1e-17, -0.3;
    f.obs.pressure = 0.2 + index * 1e-3;
    f.obs.sigma_xy = f.obs.stress(0, 1);
    f.obs.z = 4.0 + 1.0 / (index + 3);
    f.obs.n_rattlers = static_cast<int>(index % 4);
    f.obs.n_contacts = static_cast<int>(f.contacts.size());
    f.obs.n_contacts_nr = static_cast<int>(f.contacts.size()) - 1;
    f.obs.mean_force = 1e-15 * (index + 1);
    f.obs.iterations = 123456789012L + index;
    f.obs.stop_reason = index % 3 ? "converged" : "max iterations";
    f.obs.contacts_made = static_cast<int>(index);
    f.obs.contacts_broken = static_cast<int>(2 * index);
    f.obs.plastic = index % 2 == 1;
    return f;
}

namespace {

void same_double(double a, double b, const char* what) {
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": " << a << " vs " << b;
}

}  // namespace

void expect_same_observables(const Frame& a, const Frame& b) {
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.protocol, b.protocol);
    same_double(a.obs.dgamma, b.obs.dgamma, "dgamma");
    EXPECT_EQ(a.obs.n, b.obs.n);
    same_double(a.obs.phi, b.obs.phi, "phi");
    same_double(a.obs.gamma, b.obs.gamma, "gamma");
    same_double(a.obs.energy, b.obs.energy, "energy");
    for (int k = 0; k < 4; ++k) same_double(a.obs.stress(k), b.obs.stress(k), "stress");
    same_double(a.obs.pressure, b.obs.pressure, "pressure");
    same_double(a.obs.sigma_xy, b.obs.sigma_xy, "sigma_xy");
    same_double(a.obs.z, b.obs.z, "z");
    EXPECT_EQ(a.obs.n_rattlers, b.obs.n_rattlers);
    EXPECT_EQ(a.obs.n_contacts, b.obs.n_contacts);
    EXPECT_EQ(a.obs.n_contacts_nr, b.obs.n_contacts_nr);
    same_double(a.obs.mean_force, b.obs.mean_force, "mean_force");
    EXPECT_EQ(a.obs.iterations, b.obs.iterations);
    EXPECT_EQ(a.obs.stop_reason, b.obs.stop_reason);
    EXPECT_EQ(a.obs.contacts_made, b.obs.contacts_made);
    EXPECT_EQ(a.obs.contacts_broken, b.obs.contacts_broken);
    EXPECT_EQ(a.obs.plastic, b.obs.plastic);
}

void expect_same_frame(const Frame& a, const Frame& b) {
    expect_same_observables(a, b);
    EXPECT_TRUE(a.config == b.config) << "configurations differ at frame " << a.index;
    same_double(a.config.box.strain(), b.config.box.strain(), "strain");
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (size_t k = 0; k < a.contacts.size(); ++k) {
        EXPECT_EQ(a.contacts[k].i, b.contacts[k].i);
        EXPECT_EQ(a.contacts[k].j, b.contacts[k].j);
        same_double(a.contacts[k].force, b.contacts[k].force, "force");
        same_double(a.contacts[k].overlap, b.contacts[k].overlap, "overlap");
        same_double(a.contacts[k].rij.x(), b.contacts[k].rij.x(), "rij.x");
        same_double(a.contacts[k].rij.y(), b.contacts[k].rij.y(), "rij.y");
    }
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

std::string run_command(const std::string& cmd) {
    std::FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) {
        ADD_FAILURE() << "cannot run " << cmd;
        return {};
    }
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
    return out;
}

}  // namespace jam::test
