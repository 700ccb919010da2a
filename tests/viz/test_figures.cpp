// Sweep tables are read by column name with errors that name file and column; the figure
// builders give the paper's series, axes that hold their data, fits that match the data, and
// pictures with ink inside the plot frame.
#include <fstream>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/errors.hpp"
#include "sweep/ensemble.hpp"
#include "figures/figures.hpp"
#include "sweep/curves.hpp"
#include "sweep/paper.hpp"
#include "storage/table_files.hpp"
#include "viz_fixtures.hpp"

namespace jam::viz {
namespace {

using namespace jam::figures;
using namespace jam::sweep;

const std::string kData = JAM_FIGURE_DATA_DIR;  // tests/data/figures
const std::string kSweep = kData + "/sweep";    // a small sweep with every table
const std::string kOld = kData + "/old";        // an older sweep: no gamma_s, no shear

// The message of the InputError `f` throws ("" when it throws none).
template <class F>
std::string input_error(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

long named_series(const Plot& p) {
    long n = 0;
    for (const Series& s : p.series) n += !s.name.empty();
    return n;
}

// Largest and smallest drawable values of the named series on one axis.
void series_range(const Plot& p, bool for_x, double& lo, double& hi) {
    const Axis& a = for_x ? p.x : p.y;
    lo = INFINITY;
    hi = -INFINITY;
    for (const Series& s : p.series) {
        if (s.name.empty()) continue;
        for (std::size_t k = 0; k < s.x.size(); ++k) {
            const double v = for_x ? s.x[k] : s.y[k];
            if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
            if ((p.x.log && !(s.x[k] > 0)) || (p.y.log && !(s.y[k] > 0))) continue;
            if (a.log && !(v > 0)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
}

// An explicit axis range holds the data's maximum (and, for x, all of it); an automatic one
// is the data range by construction.
void expect_axes_hold_data(const Plot& p, const std::string& what) {
    double lo, hi;
    series_range(p, true, lo, hi);
    ASSERT_TRUE(std::isfinite(lo)) << what << ": no drawable points";
    if (p.x.max > p.x.min) {
        EXPECT_LE(p.x.min, lo * (1 + 1e-12)) << what;
        EXPECT_GE(p.x.max, hi * (1 - 1e-12)) << what;
    }
    series_range(p, false, lo, hi);
    if (p.y.max > p.y.min) {
        EXPECT_GE(p.y.max, hi * (1 - 1e-12)) << what;
        EXPECT_LE(p.y.min, hi) << what;
    }
}

// Pixels inside the plot frame that differ from the white background: the frame spans
// about [5.6 f, w - 7.5 f] x [2.2 f, h - 3.4 f] with f = h / 38; sample well inside it.
long ink_inside_frame(const Image& img) {
    const int f = img.height / 38;
    return test::count_different(img, {255, 255, 255, 255}, 7 * f, 3 * f, img.width - 9 * f,
                                 img.height - 5 * f, 40);
}

TEST(SweepTables, MissingColumnAndFileNameWhatAndWhere) {
    const Table old = io::read_csv_table(kOld + "/replicas.csv");
    const std::string e = input_error([&] { old.col("gamma_s"); });
    EXPECT_NE(e.find(kOld + "/replicas.csv"), std::string::npos) << e;
    EXPECT_NE(e.find("'gamma_s'"), std::string::npos) << e;
    const Table bad = io::read_csv_table(kData + "/missing_phi_j0.csv");
    const std::string e2 = input_error([&] { state_stats_from_replicas(bad); });
    EXPECT_NE(e2.find("missing_phi_j0.csv"), std::string::npos) << e2;
    EXPECT_NE(e2.find("'phi_j0'"), std::string::npos) << e2;
    const std::string e3 = input_error([&] { io::read_csv_table(kData + "/no_such_table.csv"); });
    EXPECT_NE(e3.find("no_such_table.csv"), std::string::npos) << e3;
    EXPECT_NE(input_error([&] { io::load_sweep_tables(kData + "/no_such_dir"); }), "");
}

TEST(SweepTables, ParsesQuotesNanRepeatedHeadersAndReportsRaggedRows) {
    std::istringstream in(
        "a,b,note\n1,nan,\"x, y\"\na,b,note\n2,3.5,\"say \"\"hi\"\"\"\n\n-4,,plain\n");
    const Table t = Table::parse(in, "mem.csv");
    ASSERT_EQ(t.rows(), 3u);
    EXPECT_EQ(t.col("a")[2], -4);
    EXPECT_TRUE(std::isnan(t.col("b")[0]));
    EXPECT_TRUE(std::isnan(t.col("b")[2]));
    EXPECT_EQ(t.col("b")[1], 3.5);
    EXPECT_EQ(t.text("note")[0], "x, y");
    EXPECT_EQ(t.text("note")[1], "say \"hi\"");
    std::istringstream ragged("a,b\n1,2\n3\n");
    const std::string e = input_error([&] { Table::parse(ragged, "r.csv"); });
    EXPECT_NE(e.find("r.csv:3"), std::string::npos) << e;
    std::istringstream empty("");
    EXPECT_NE(input_error([&] { Table::parse(empty, "e.csv"); }), "");
}

TEST(SweepTables, SeedAveragesReproduceTheAggregateTable) {
    for (const std::string& dir : {kSweep, kOld}) {
        const SweepTables t = io::load_sweep_tables(dir);
        ASSERT_TRUE(t.replicas && t.aggregate) << dir;
        const auto mine = state_stats_from_replicas(*t.replicas);
        const auto theirs = state_stats_from_aggregate(*t.aggregate);
        ASSERT_EQ(mine.size(), theirs.size()) << dir;
        auto near = [](double a, double b) {
            return (std::isnan(a) && std::isnan(b)) || std::fabs(a - b) <= 1e-9 * std::fabs(b);
        };
        for (std::size_t k = 0; k < mine.size(); ++k) {
            EXPECT_EQ(mine[k].count, theirs[k].count);
            EXPECT_TRUE(near(mine[k].phi_j0.mean, theirs[k].phi_j0.mean)) << dir << " " << k;
            EXPECT_TRUE(near(mine[k].pressure.mean, theirs[k].pressure.mean)) << dir << " " << k;
            EXPECT_TRUE(near(mine[k].g_hessian.mean, theirs[k].g_hessian.mean));
            if (mine[k].count > 1) {
                EXPECT_NEAR(mine[k].pressure.err, theirs[k].pressure.err,
                            1e-6 * theirs[k].pressure.err + 1e-30);
            }
        }
    }
}

TEST(SweepTables, ShearCurvesStartAtZeroAppliedStrain) {
    const Table shear = io::read_csv_table(kSweep + "/shear.csv");
    const auto pms = distinct_values(shear, "phi_max");
    ASSERT_FALSE(pms.empty());
    const auto curves = shear_curves(shear, pms.back());
    EXPECT_EQ(curves.size(), distinct_values(shear, "dphi").size());
    for (const ShearCurve& c : curves) {
        ASSERT_FALSE(c.gamma.empty());
        EXPECT_EQ(c.gamma.front(), 0);
        for (std::size_t k = 1; k < c.gamma.size(); ++k) EXPECT_GT(c.gamma[k], c.gamma[k - 1]);
        EXPECT_EQ(c.at("sigma_xy").size(), c.gamma.size());
    }
    EXPECT_NE(input_error([&] { curves.front().at("z"); }), "");
}

TEST(SweepTables, JammedColumnIsTheFractionOfReplicasAbovePressureFloor) {
    // Two replicas of one run: replica 0 jammed at steps 1 and 2, replica 1 at step 2 only
    // (P = 1e-12 at step 1 is below kJammedFloor).
    std::istringstream in(
        "replica,phi_max,dphi,step,gamma,pressure,sigma_xy\n"
        "0,1.2,-1e-3,0,0.5,0,0\n0,1.2,-1e-3,1,0.501,1e-5,1e-6\n0,1.2,-1e-3,2,0.502,2e-5,2e-6\n"
        "1,1.2,-1e-3,0,0.1,0,0\n1,1.2,-1e-3,1,0.101,1e-12,0\n1,1.2,-1e-3,2,0.102,3e-5,3e-6\n");
    const Table t = Table::parse(in, "shear.csv");
    const auto curves = shear_curves(t, 1.2, {"jammed"});
    ASSERT_EQ(curves.size(), 1u);
    const std::vector<Estimate>& j = curves[0].at("jammed");
    ASSERT_EQ(j.size(), 3u);
    EXPECT_DOUBLE_EQ(j[0].mean, 0.0);
    EXPECT_DOUBLE_EQ(j[1].mean, 0.5);
    EXPECT_DOUBLE_EQ(j[2].mean, 1.0);
    // The map of it: linear 0..1, whatever the data's range.
    const Plot m = stress_map_plot(curves, true);
    ASSERT_EQ(m.heat_maps.size(), 1u);
    EXPECT_FALSE(m.heat_maps[0].log_z);
    EXPECT_DOUBLE_EQ(m.heat_maps[0].range.lo, 0.0);
    EXPECT_DOUBLE_EQ(m.heat_maps[0].range.hi, 1.0);
    for (double z : m.heat_maps[0].z)
        if (std::isfinite(z)) {
            EXPECT_TRUE(z >= 0 && z <= 1) << z;
        }
}

TEST(Figures, BuildersGiveOneSeriesPerGroupAndAxesHoldTheData) {
    const SweepTables t = io::load_sweep_tables(kSweep);
    ASSERT_TRUE(t.training && t.shear && t.phij && t.np_shear);
    const auto stats = state_stats(t);
    const std::size_t n_pm = distinct_values(*t.training, "phi_max").size();

    const Plot f1a = training_energy_plot(*t.training);
    EXPECT_EQ(f1a.series.size(), n_pm + 1);  // + the U = 1e-16 line
    EXPECT_TRUE(f1a.y.log);
    expect_axes_hold_data(f1a, "fig1a");

    const Plot f1b = phi_j0_plot(stats);
    EXPECT_EQ(named_series(f1b), 1);
    expect_axes_hold_data(f1b, "fig1b");

    const double pm = distinct_values(*t.shear, "phi_max").back();
    const auto curves = shear_curves(*t.shear, pm, {"sigma_xy", "pressure", "energy", "phi", "mu"});
    for (ShearQuantity q : {ShearQuantity::SigmaXY, ShearQuantity::Pressure, ShearQuantity::Energy,
                            ShearQuantity::Friction}) {
        const Plot p = shear_response_plot(curves, q);
        EXPECT_EQ(named_series(p), long(curves.size()));
        EXPECT_TRUE(p.x.log && p.y.log);
        expect_axes_hold_data(p, "fig2 " + std::to_string(int(q)));
    }
    const Plot f4 = stress_map_plot(curves);
    ASSERT_EQ(f4.heat_maps.size(), 1u);
    EXPECT_TRUE(f4.y.log);
    EXPECT_EQ(f4.x.label, "φ");

    const auto pj = phi_j_curves(*t.phij);
    const Plot f5a = phi_j_gamma_plot(pj);
    EXPECT_EQ(named_series(f5a), long(pj.size()) + 1);  // + the phi_JS line
    expect_axes_hold_data(f5a, "fig5a");
    const Plot f5b = np_phi_gamma_plot(np_shear_curves(*t.np_shear));
    EXPECT_EQ(named_series(f5b), long(distinct_values(*t.np_shear, "phi_max").size()) + 1);

    for (StateQuantity q :
         {StateQuantity::Pressure, StateQuantity::ShearModulus, StateQuantity::Energy}) {
        const Plot p = critical_scaling_plot(stats, q);
        EXPECT_EQ(named_series(p), long(n_pm) + 1);  // one per phi_MAX + the fit
        expect_axes_hold_data(p, "fig6");
    }
    const Plot f7b = yield_stress_plot(stats, true);
    EXPECT_GE(named_series(f7b), 1);
    const Plot f8 = jamming_distance_plot(*t.shear, *t.phij, pm, false);
    // One series per strain, the fit over all, and the fits of gamma <= 0.01 and >= 0.1 apart.
    EXPECT_EQ(named_series(f8), long(distinct_values(*t.phij, "gamma").size()) + 3);
    int split_fits = 0;
    for (const Series& s : f8.series)
        if (s.dashed && (s.name.find("γ ≤ 0.01") != std::string::npos ||
                         s.name.find("γ ≥ 0.1") != std::string::npos))
            ++split_fits;
    EXPECT_EQ(split_fits, 2);
    expect_axes_hold_data(f8, "fig8a");
    const Plot f9c = friction_collapse_plot(curves);
    expect_axes_hold_data(f9c, "fig9c");
}

TEST(Figures, PowerLawFitLineHasTheDataExponent) {
    // Synthetic P = 0.3 dphi^1.05 at two training depths: the fit recovers it exactly.
    std::vector<StateStats> stats;
    for (double pm : {0.86, 1.2})
        for (double dphi : {1e-5, 1e-4, 1e-3, 1e-2}) {
            StateStats s;
            s.phi_max = pm;
            s.dphi = dphi;
            s.count = 3;
            s.pressure = {0.3 * std::pow(dphi, 1.05), 0.1 * 0.3 * std::pow(dphi, 1.05), 3};
            stats.push_back(s);
        }
    const Plot p = critical_scaling_plot(stats, StateQuantity::Pressure);
    ASSERT_FALSE(p.series.empty());
    const Series& fit = p.series.back();
    ASSERT_TRUE(fit.dashed);
    EXPECT_NE(fit.name.find("^1.05"), std::string::npos) << fit.name;
    EXPECT_NE(fit.name.find("0.3 "), std::string::npos) << fit.name;
    const double slope =
        std::log(fit.y.back() / fit.y.front()) / std::log(fit.x.back() / fit.x.front());
    EXPECT_NEAR(slope, 1.05, 1e-9);
    EXPECT_DOUBLE_EQ(fit.x.front(), 1e-5);
    EXPECT_DOUBLE_EQ(fit.x.back(), 1e-2);

    // Real data: the line's slope is fit_power_law's exponent of the plotted means.
    const auto real = state_stats(io::load_sweep_tables(kSweep));
    ASSERT_FALSE(real.empty());
    for (StateQuantity q :
         {StateQuantity::Pressure, StateQuantity::ShearModulus, StateQuantity::Energy}) {
        const Plot r = critical_scaling_plot(real, q);
        std::vector<double> x, y;
        for (const Series& s : r.series)
            if (!s.name.empty() && !s.dashed) {
                x.insert(x.end(), s.x.begin(), s.x.end());
                y.insert(y.end(), s.y.begin(), s.y.end());
            }
        const PowerFit want = fit_power_law(x, y);
        ASSERT_FALSE(r.series.empty());
        const Series& line = r.series.back();
        ASSERT_TRUE(line.dashed);
        EXPECT_NEAR(
            std::log(line.y.back() / line.y.front()) / std::log(line.x.back() / line.x.front()),
            want.exponent, 1e-9);
        // Pressure and energy of harmonic disks: alpha ~ 1, ~ 2 (paper Fig. 6).
        if (q == StateQuantity::Pressure) {
            EXPECT_NEAR(want.exponent, 1.0, 0.15);
        } else if (q == StateQuantity::Energy) {
            EXPECT_NEAR(want.exponent, 2.0, 0.2);
        }
    }
    EXPECT_EQ(power_law_label("P", "φ − φ_J0", 0.2866, 1.0266), "fit P = 0.2866 (φ − φ_J0)^1.03");
}

TEST(Figures, EveryFigureRendersWithInkInsideItsFrame) {
    const std::vector<Figure> figs = build_figures(io::load_sweep_tables(kSweep));
    int rendered = 0;
    for (const Figure& f : figs) {
        ASSERT_TRUE(f.plot) << f.name << " skipped: " << f.skipped;
        Plot p = *f.plot;
        p.width = 600;
        p.height = 450;
        const Image img = render_plot(p, test::shared_renderer());
        ASSERT_EQ(img.width, 600);
        EXPECT_GT(ink_inside_frame(img), 300) << f.name;
        ++rendered;
    }
    EXPECT_GE(rendered, 20);
}

TEST(Figures, MissingTablesAreSkippedWithAReason) {
    const std::vector<Figure> figs = build_figures(io::load_sweep_tables(kOld));
    int skipped = 0;
    bool fig6 = false;
    for (const Figure& f : figs) {
        if (!f.plot) {
            ++skipped;
            EXPECT_FALSE(f.skipped.empty()) << f.name;
        }
        fig6 = fig6 || (f.name == "fig6a_pressure" && f.plot);
        if (f.name == "fig5a_phi_j_gamma") {
            EXPECT_NE(f.skipped.find("phij.csv"), std::string::npos);
        }
    }
    EXPECT_TRUE(fig6);
    EXPECT_GE(skipped, 5);  // shear, phi_J, constant-pressure figures and gamma_s
}

TEST(Figures, ATableWithoutAColumnSkipsItsFiguresOnly) {
    // broken/shear.csv lacks sigma_xy; the state-point figures still build.
    const std::vector<Figure> figs = build_figures(io::load_sweep_tables(kData + "/broken"));
    bool shear_skipped = false, fig6 = false;
    for (const Figure& f : figs) {
        if (f.name.rfind("fig2_3_4_9", 0) == 0) {
            EXPECT_FALSE(f.plot);
            EXPECT_NE(f.skipped.find("shear.csv"), std::string::npos) << f.skipped;
            EXPECT_NE(f.skipped.find("'sigma_xy'"), std::string::npos) << f.skipped;
            shear_skipped = true;
        }
        fig6 = fig6 || (f.name == "fig6a_pressure" && f.plot);
    }
    EXPECT_TRUE(shear_skipped);
    EXPECT_TRUE(fig6);
}

TEST(Figures, FiniteSizePlotScalesByNAndLabelsEachSeries) {
    auto point = [](double dphi, double g) {
        StateStats s;
        s.phi_max = 0.86;
        s.dphi = dphi;
        s.count = 3;
        s.g_hessian.mean = g;
        s.g_hessian.err = 0.1 * g;
        return s;
    };
    const std::vector<SizedStats> sizes = {
        {256, {point(1e-4, 0.007), point(1e-3, 0.015)}, ""},
        {1156, {point(1e-6, 0.0013)}, "new training"}};
    const Plot p = finite_size_g_plot(sizes);
    EXPECT_TRUE(p.x.log && p.y.log);
    std::vector<const Series*> named;
    for (const Series& s : p.series)
        if (!s.name.empty() && s.name.rfind("paper", 0) != 0) named.push_back(&s);
    ASSERT_EQ(named.size(), 2u);
    EXPECT_EQ(named[0]->name, "N = 256, φ_MAX = 0.86");
    EXPECT_EQ(named[1]->name, "N = 1156, φ_MAX = 0.86 (new training)");
    ASSERT_EQ(named[0]->x.size(), 2u);
    EXPECT_DOUBLE_EQ(named[0]->x[1], 1e-3 * 256 * 256);  // dphi N^2
    EXPECT_DOUBLE_EQ(named[0]->y[1], 0.015 * 256);       // G N
    EXPECT_DOUBLE_EQ(named[1]->x[0], 1e-6 * 1156 * 1156);
    EXPECT_DOUBLE_EQ(named[1]->y[0], 0.0013 * 1156);
}

// Fig. 1b from several tables: one labelled series each, x = phi_MAX - 0.8395 on a log axis,
// phi_J0 of each depth as its mean with error bars, and the paper's large-depth value drawn
// only when a depth beyond 1.2 is there.
TEST(Figures, DepthsPlotDrawsEachTableAgainstTheDepthAboveTheStart) {
    auto point = [](double phi_max, double phi_j0, double dphi) {
        StateStats s;
        s.phi_max = phi_max;
        s.dphi = dphi;
        s.count = 4;
        s.phi_j0.mean = phi_j0;
        s.phi_j0.err = 1e-4;
        return s;
    };
    const std::vector<LabelledStats> kept = {
        {{point(0.8415, 0.8406, 1e-5), point(0.8415, 0.8406, 1e-3), point(1.2, 0.8464, 1e-5)},
         "kept",
         {},
         {}}};
    const Plot a = phi_j0_depths_plot(kept);
    EXPECT_TRUE(a.x.log);
    EXPECT_FALSE(a.y.log);
    std::vector<const Series*> named;
    for (const Series& s : a.series)
        if (!s.name.empty()) named.push_back(&s);
    ASSERT_EQ(named.size(), 1u);  // no depth beyond 1.2: no paper line
    EXPECT_EQ(named[0]->name, "φ_J0, kept");
    ASSERT_EQ(named[0]->x.size(), 2u);  // one point per depth, not per dphi
    EXPECT_NEAR(named[0]->x[0], 0.8415 - 0.8395, 1e-15);
    EXPECT_NEAR(named[0]->x[1], 1.2 - 0.8395, 1e-15);
    EXPECT_DOUBLE_EQ(named[0]->y[1], 0.8464);

    std::vector<LabelledStats> two = kept;
    two.push_back({{point(2.0, 0.8456, 1e-5)}, "new", {}, {}});
    const Plot b = phi_j0_depths_plot(two);
    named.clear();
    for (const Series& s : b.series)
        if (!s.name.empty()) named.push_back(&s);
    ASSERT_EQ(named.size(), 3u);
    EXPECT_EQ(named[1]->name, "φ_J0, new");
    EXPECT_NEAR(named[1]->x[0], 2.0 - 0.8395, 1e-15);
    EXPECT_EQ(named[2]->name.rfind("paper", 0), 0u);
    EXPECT_DOUBLE_EQ(named[2]->y[0], 0.846);
}

TEST(Figures, YieldStressAcrossTablesKeepsEachTableAndFitsThemTogether) {
    // sigma^Y = 0.035 (phi - phi_JS)^1.01 at phi_MAX = 1.2 in one table and 0.8415 in another;
    // a third table repeats phi_MAX = 1.2 (another strain range) and must stay its own series.
    auto table = [](double pm, double phi_j0, double scale) {
        std::vector<StateStats> v;
        for (double dphi : {-1e-3, 1e-4, 1e-3, 1e-2}) {
            StateStats s;
            s.phi_max = pm;
            s.dphi = dphi;
            s.count = 3;
            s.phi = {phi_j0 + dphi, 1e-5, 3};
            const double x = s.phi.mean - sweep::paper::kPhiJS;
            const double y = x > 0 ? scale * 0.035 * std::pow(x, 1.01) : 1e-7;
            s.yield_stress = {y, 0.05 * y, 3};
            v.push_back(s);
        }
        return v;
    };
    const std::vector<LabelledStats> tables = {{table(1.2, 0.8466, 1.0), "to γ = 1", {}, {}},
                                               {table(0.8415, 0.8410, 1.0), "to γ = 1", {}, {}},
                                               {table(1.2, 0.8466, 1.0), "to γ = 0.4", {}, {}}};
    const Plot b = yield_stress_plot(tables, true);
    std::vector<const Series*> named;
    for (const Series& s : b.series)
        if (!s.name.empty()) named.push_back(&s);
    ASSERT_EQ(named.size(), 4u);  // three tables' series and the fit
    EXPECT_EQ(named[0]->name, "φ_MAX = 1.2, to γ = 1");
    EXPECT_EQ(named[1]->name, "φ_MAX = 0.8415, to γ = 1");
    EXPECT_EQ(named[2]->name, "φ_MAX = 1.2, to γ = 0.4");
    EXPECT_FALSE(named[0]->color == named[2]->color);  // colours run on across tables
    EXPECT_FALSE(named[1]->color == named[2]->color);
    // The fit pools the points above phi_JS of every table and recovers the law.
    EXPECT_NE(named[3]->name.find("^1.01"), std::string::npos) << named[3]->name;
    EXPECT_NE(named[3]->name.find("0.035 "), std::string::npos) << named[3]->name;
    const Plot a = yield_stress_plot(tables, false);
    EXPECT_EQ(a.x.label, "φ − φ_J0");
    long a_named = 0;
    for (const Series& s : a.series) a_named += !s.name.empty();
    EXPECT_EQ(a_named, 3);  // no fit against phi - phi_J0 (the paper's point: no scaling there)

    const std::vector<Figure> f = build_depth_figures(tables);
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[0].name, "fig1b_phi_j0_depths");
    EXPECT_EQ(f[3].name, "fig7a_yield_phi_j0_depths");
    EXPECT_EQ(f[4].name, "fig7b_yield_phi_js_depths");
    EXPECT_TRUE(f[3].plot && f[4].plot);
    // No table has phi_J(gamma) or constant-pressure curves: Figs. 5a and 5b say so.
    EXPECT_EQ(f[1].name, "fig5a_phi_j_gamma_depths");
    EXPECT_EQ(f[2].name, "fig5b_np_phi_gamma_depths");
    EXPECT_FALSE(f[1].plot);
    EXPECT_NE(f[1].skipped.find("phij.csv"), std::string::npos) << f[1].skipped;
    EXPECT_FALSE(f[2].plot);
    EXPECT_NE(f[2].skipped.find("np_shear.csv"), std::string::npos) << f[2].skipped;
    // Tables without shear (yield stress NaN) give no Fig. 7, with the reason.
    std::vector<LabelledStats> unsheared = tables;
    for (LabelledStats& t : unsheared)
        for (StateStats& s : t.stats) s.yield_stress = {NAN, NAN, 0};
    const std::vector<Figure> g = build_depth_figures(unsheared);
    EXPECT_FALSE(g[3].plot);
    EXPECT_NE(g[3].skipped.find("yield_stress"), std::string::npos) << g[3].skipped;
}

// Figs. 5a and 5b across tables: each table's curves are series of their own, named by
// phi_MAX and the table's label, coloured on across tables; the points are the table's.
TEST(Figures, PhiJAndConstantPressureAcrossTables) {
    auto phij = [](double pm, double phi_j) {
        PhiJCurve c;
        c.phi_max = pm;
        c.gamma = {0, 0.1, 1};
        c.phi_j = {{phi_j + 4e-3, 1e-4, 5}, {phi_j + 1e-3, 1e-4, 5}, {phi_j, 1e-4, 5}};
        return c;
    };
    auto np = [](double pm, double phi) {
        ShearCurve c;
        c.phi_max = pm;
        c.dphi = NAN;
        c.replicas = 3;
        c.gamma = {1e-7, 1e-2, 0.4};
        c.values["phi"] = {{phi, 1e-4, 3}, {phi, 1e-4, 3}, {0.8426, 1e-4, 3}};
        c.values["pressure"] = {{1e-5, 0, 3}, {1e-5, 0, 3}, {1e-5, 0, 3}};
        return c;
    };
    std::vector<LabelledStats> tables(2);
    tables[0] = {{}, "to γ = 1", {phij(1.2, 0.8425)}, {np(1.2, 0.8465)}};
    tables[1] = {{}, "to γ = 0.4", {phij(0.8415, 0.8421), phij(1.2, 0.8427)}, {np(0.8415, 0.8406)}};
    auto named = [](const Plot& p) {
        std::vector<const Series*> v;
        for (const Series& s : p.series)
            if (!s.name.empty() && s.name.rfind("φ_JS", 0) != 0) v.push_back(&s);
        return v;
    };
    const Plot a = phi_j_gamma_plot(tables);
    const auto sa = named(a);
    ASSERT_EQ(sa.size(), 3u);
    EXPECT_EQ(sa[0]->name, "φ_MAX = 1.2, to γ = 1");
    EXPECT_EQ(sa[1]->name, "φ_MAX = 0.8415, to γ = 0.4");
    EXPECT_EQ(sa[2]->name, "φ_MAX = 1.2, to γ = 0.4");
    EXPECT_FALSE(sa[0]->color == sa[2]->color);  // the same phi_MAX from two tables: two colours
    ASSERT_EQ(sa[2]->y.size(), 3u);
    EXPECT_DOUBLE_EQ(sa[2]->y[2], 0.8427);
    EXPECT_DOUBLE_EQ(sa[1]->y[0], 0.8461);
    const Plot b = np_phi_gamma_plot(tables);
    const auto sb = named(b);
    ASSERT_EQ(sb.size(), 2u);
    EXPECT_EQ(sb[0]->name, "φ_MAX = 1.2, to γ = 1");
    EXPECT_EQ(sb[1]->name, "φ_MAX = 0.8415, to γ = 0.4");
    EXPECT_DOUBLE_EQ(sb[1]->y[0], 0.8406);
    EXPECT_NE(b.title.find("10⁻⁵"), std::string::npos) << b.title;
    // One table alone draws as the single-table builders do, with plain names.
    const Plot c = phi_j_gamma_plot(tables[1].phi_j);
    EXPECT_EQ(named(c)[0]->name, "φ_MAX = 0.8415");
    const std::vector<Figure> f = build_depth_figures(tables);
    EXPECT_TRUE(f[1].plot && f[2].plot);
    EXPECT_FALSE(f[0].plot);  // no state points: no Fig. 1b
}

TEST(Figures, StressMapMarksWhereMostSeedsJamOrMelt) {
    auto boundary = [](double phi, int runs, std::vector<double> strains) {
        JammingBoundary b;
        b.runs = runs;
        for (int k = 0; k < runs; ++k) b.phi.add(phi);
        for (double g : strains) b.log10_strain.add(std::log10(g));
        return b;
    };
    const std::vector<JammingBoundary> bs = {
        boundary(0.842, 3, {1e-2, 1e-1}),  // 2 of 3 jam: marked at the log-mean, 10^-1.5
        boundary(0.846, 2, {3e-2}),        // 1 of 2: no majority, not marked
        boundary(0.848, 3, {})};           // none change
    Plot map;
    map.heat_maps.push_back(HeatMap{});
    const Plot m = with_jamming_boundary(map, bs);
    ASSERT_EQ(m.series.size(), 2u);  // the error bars and the markers
    const Series& pts = m.series.back();
    EXPECT_FALSE(pts.name.empty());
    ASSERT_EQ(pts.x.size(), 1u);
    EXPECT_DOUBLE_EQ(pts.x[0], 0.842);
    EXPECT_NEAR(pts.y[0], std::pow(10.0, -1.5), 1e-12);
    const Series& bars = m.series.front();
    ASSERT_EQ(bars.y.size(), 3u);  // one bar: x/ 10^(s.e. of log10), here s.e. 0.5
    EXPECT_NEAR(bars.y[0], std::pow(10.0, -2.0), 1e-12);
    EXPECT_NEAR(bars.y[1], std::pow(10.0, -1.0), 1e-12);
    // A plot without a heat map (no shear data) is left as it was.
    EXPECT_TRUE(with_jamming_boundary(Plot{}, bs).series.empty());
}

}  // namespace
}  // namespace jam::viz
