// repro_figures: the paper's figure types as PNGs from a sweep directory's CSV tables.
// Usage: repro_figures DIR [--out OUTDIR]   (OUTDIR defaults to DIR/figures)
// Writes every figure the tables have data for and prints one line per figure: the PNG written,
// or why it was skipped. Exit status 0 unless the tables cannot be read or a PNG not written.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "engine/errors.hpp"
#include "viz/figures.hpp"
#include "viz/renderer.hpp"

int main(int argc, char** argv) {
    using namespace jam::viz;
    std::string dir, out;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--out" && k + 1 < argc) {
            out = argv[++k];
        } else if (a == "-h" || a == "--help") {
            std::printf("usage: repro_figures DIR [--out OUTDIR]\n");
            return 0;
        } else if (dir.empty() && a.rfind("--", 0) != 0) {
            dir = a;
        } else {
            std::fprintf(stderr, "repro_figures: unexpected argument '%s'\n", a.c_str());
            return 2;
        }
    }
    if (dir.empty()) {
        std::fprintf(stderr, "usage: repro_figures DIR [--out OUTDIR]\n");
        return 2;
    }
    if (out.empty()) out = (std::filesystem::path(dir) / "figures").string();
    try {
        const SweepTables tables = load_sweep_tables(dir);
        const std::vector<Figure> figures = build_figures(tables);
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
        std::printf("%d figure(s) in %s\n", written, out.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "repro_figures: %s\n", e.what());
        return 1;
    }
    return 0;
}
