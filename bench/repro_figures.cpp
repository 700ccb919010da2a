// repro_figures: the paper's figure types as PNGs from a sweep directory's CSV tables.
// Usage: repro_figures DIR [--out OUTDIR]   (OUTDIR defaults to DIR/figures)
//        repro_figures --finite-size N:DIR [N:DIR ...] --out OUTDIR
//          (G N against dphi N^2 from sweeps at several N: fig6b_finite_size.png)
//        repro_figures --depths DIR[:LABEL] [DIR[:LABEL] ...] --out OUTDIR
//          (across several sweeps' tables: phi_J0 against phi_MAX, fig1b_phi_j0_depths.png,
//          phi_J(gamma) and phi(gamma) at constant pressure, fig5a/fig5b_..._depths.png, and
//          the yield stress of the sheared ones, fig7a/fig7b_yield_..._depths.png)
// Writes every figure the tables have data for and prints one line per figure: the PNG written,
// or why it was skipped. Exit status 0 unless the tables cannot be read or a PNG not written.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/errors.hpp"
#include "storage/table_files.hpp"
#include "figures/figures.hpp"
#include "viz/renderer.hpp"

namespace {

// Writes each figure that has a plot as OUT/NAME.png and prints one line per figure; returns
// how many were written.
int write_figures(const std::vector<jam::figures::Figure>& figures, const std::string& out) {
    using namespace jam::viz;
    using jam::figures::Figure;
    using namespace jam::figures;
    using namespace jam::sweep;
    std::filesystem::create_directories(out);
    Renderer renderer;
    int written = 0;
    for (const Figure& f : figures) {
        if (!f.plot) {
            std::printf("skip  %-34s %s\n", f.name.c_str(), f.skipped.c_str());
            continue;
        }
        const std::string path = (std::filesystem::path(out) / (f.name + ".png")).string();
        write_png(render_plot(*f.plot, renderer), path);
        std::printf("wrote %s\n", path.c_str());
        ++written;
    }
    return written;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace jam::viz;
    using namespace jam::figures;
    using namespace jam::sweep;
    std::string dir, out;
    struct Sized {
        int n;
        std::string dir, label;
    };
    std::vector<Sized> sized;
    std::vector<std::pair<std::string, std::string>> depth_dirs;  // directory, label
    bool finite_size = false, depths = false;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--finite-size") {
            finite_size = true;
        } else if (a == "--depths") {
            depths = true;
        } else if (depths && a.rfind("--", 0) != 0) {
            const auto colon = a.find(':');
            depth_dirs.emplace_back(a.substr(0, colon),
                                    colon == std::string::npos ? "" : a.substr(colon + 1));
        } else if (finite_size && a.rfind("--", 0) != 0) {
            const auto colon = a.find(':');
            char* end = nullptr;
            const long n = colon == std::string::npos ? 0 : std::strtol(a.c_str(), &end, 10);
            if (n <= 0 || end != a.c_str() + colon) {
                std::fprintf(stderr,
                             "repro_figures: --finite-size takes N:DIR or N:DIR:LABEL, got '%s'\n",
                             a.c_str());
                return 2;
            }
            const std::string rest = a.substr(colon + 1);
            const auto second = rest.find(':');  // an optional legend label after the directory
            sized.push_back({static_cast<int>(n), rest.substr(0, second),
                             second == std::string::npos ? "" : rest.substr(second + 1)});
        } else if (a == "--out" && k + 1 < argc) {
            out = argv[++k];
        } else if (a == "-h" || a == "--help") {
            std::printf(
                "usage: repro_figures DIR [--out OUTDIR]\n"
                "       repro_figures --finite-size N:DIR[:LABEL] [N:DIR[:LABEL] ...] --out "
                "OUTDIR\n"
                "       repro_figures --depths DIR[:LABEL] [DIR[:LABEL] ...] --out OUTDIR\n");
            return 0;
        } else if (dir.empty() && a.rfind("--", 0) != 0) {
            dir = a;
        } else {
            std::fprintf(stderr, "repro_figures: unexpected argument '%s'\n", a.c_str());
            return 2;
        }
    }
    if (depths && finite_size) {
        std::fprintf(stderr, "repro_figures: --depths and --finite-size are separate runs\n");
        return 2;
    }
    if (depths) {
        if (depth_dirs.empty() || out.empty()) {
            std::fprintf(stderr, "usage: repro_figures --depths DIR[:LABEL] ... --out OUTDIR\n");
            return 2;
        }
        try {
            std::vector<LabelledStats> tables;
            for (const auto& [d, label] : depth_dirs) {
                tables.push_back(labelled_stats(jam::io::load_sweep_tables(d), label));
                const LabelledStats& t = tables.back();
                std::printf(
                    "%zu state points, %zu phi_J(gamma) and %zu constant-pressure curves "
                    "from %s\n",
                    t.stats.size(), t.phi_j.size(), t.np.size(), d.c_str());
            }
            write_figures(build_depth_figures(tables), out);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "repro_figures: %s\n", e.what());
            return 1;
        }
        return 0;
    }
    if (finite_size) {
        if (sized.empty() || out.empty()) {
            std::fprintf(stderr,
                         "usage: repro_figures --finite-size N:DIR[:LABEL] ... --out OUTDIR\n");
            return 2;
        }
        try {
            std::vector<SizedStats> sizes;
            for (const Sized& z : sized) {
                const SweepTables t = jam::io::load_sweep_tables(z.dir);
                sizes.push_back({z.n, state_stats(t), z.label});
                std::printf("N = %d: %zu state points from %s\n", z.n, sizes.back().stats.size(),
                            z.dir.c_str());
            }
            std::filesystem::create_directories(out);
            Renderer renderer;
            const std::string path =
                (std::filesystem::path(out) / "fig6b_finite_size.png").string();
            write_png(render_plot(finite_size_g_plot(sizes), renderer), path);
            std::printf("wrote %s\n", path.c_str());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "repro_figures: %s\n", e.what());
            return 1;
        }
        return 0;
    }
    if (dir.empty()) {
        std::fprintf(stderr, "usage: repro_figures DIR [--out OUTDIR]\n");
        return 2;
    }
    if (out.empty()) out = (std::filesystem::path(dir) / "figures").string();
    try {
        const SweepTables tables = jam::io::load_sweep_tables(dir);
        const int written = write_figures(build_figures(tables), out);
        std::printf("%d figure(s) in %s\n", written, out.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "repro_figures: %s\n", e.what());
        return 1;
    }
    return 0;
}
