// bench_render: ms per 1920x1080 frame (contacts as force chains, pressure colours, overlay with
// a stress-strain history) for N = 1156 and N = 10^4; H.264 1080p encode frames/s; and the
// wall-time overhead of recording an AQS run through MovieSink.
// Usage: bench_render [frames=20] [aqs_steps=20]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>

#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"
#include "engine/fire.hpp"
#include "viz/movie.hpp"
#include "viz/renderer.hpp"
#include "viz/sinks.hpp"

using namespace jam;
using namespace jam::viz;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A packing above jamming with a contact network (FIRE capped: a bench, not physics).
Frame make_frame(int n, EnergyModel& model, double ftol) {
    RandomPackingParams rp;
    rp.n = n;
    rp.phi = 0.86;
    rp.seed = 11;
    Configuration c = random_packing(rp);
    FireParams fp;
    fp.ftol = ftol;
    fp.max_iterations = 40000;
    minimize_fire(c, model, {.fire = fp});
    Frame f;
    f.config = c;
    f.contacts = model.contacts(f.config);
    f.obs.n = n;
    f.obs.phi = c.packing_fraction();
    f.obs.energy = model.energy(f.config).energy / n;
    fill_contact_observables(n, f.contacts, f.obs);
    return f;
}

StressStrainHistory fake_history() {
    StressStrainHistory h;
    for (int k = 0; k < 2000; ++k) {
        const double g = 1e-3 * k;
        h.push_back(
            {g, 2e-3 * (1 - std::exp(-g / 0.05)) * (1 + 0.05 * std::sin(0.7 * k)), k % 41 == 0});
    }
    return h;
}

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::atoi(argv[1]) : 20;
    const int aqs_steps = argc > 2 ? std::atoi(argv[2]) : 20;
    Renderer renderer;
    double load = 0;
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &load) != 1) load = 0;
        std::fclose(f);
    }
    std::printf("load average at start: %.2f (other jobs slow every number below)\n", load);
    std::printf("GL: %s (%s)\n", renderer.context().description().c_str(),
                to_string(renderer.context().backend()));
    RenderStyle style;  // 1920x1080
    style.contacts = ContactMode::ForceChains;
    style.color_by = ColorBy::Pressure;
    const StressStrainHistory history = fake_history();
    const auto dir = std::filesystem::temp_directory_path();

    std::vector<Image> images;
    for (int n : {1156, 10000}) {
        EnergyModel model;
        const auto t_setup = Clock::now();
        const Frame f = make_frame(n, model, n > 2000 ? 1e-6 : 1e-10);
        std::printf("N = %d: %zu contacts (setup %.1f s)\n", n, f.contacts.size(),
                    ms_since(t_setup) / 1000);
        Image img = renderer.render(f, style, &history);  // warm-up
        const auto t0 = Clock::now();
        const std::clock_t c0 = std::clock();
        for (int k = 0; k < frames; ++k) renderer.render_into(img, f, style, &history);
        // CPU time (all threads: llvmpipe rasterises on every core) is less sensitive than wall
        // time to other jobs on a shared machine.
        const double cpu_ms = 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC / frames;
        std::printf(
            "  render 1920x1080 (force chains + overlay + read-back): %.1f ms/frame wall, "
            "%.1f ms CPU\n",
            ms_since(t0) / frames, cpu_ms);
        write_png(img, (dir / ("bench_render_" + std::to_string(n) + ".png")).string());
        if (n == 1156) {
            // Distinct pictures for the encoder: the packing sheared affinely a little more
            // each frame.
            Frame g = f;
            for (int k = 0; k < 24; ++k) {
                g.config.box.shear_affine(g.config.positions, 2e-3);
                g.config.wrap();
                g.obs.gamma = g.config.box.strain();
                images.push_back(renderer.render(g, style, &history));
            }
        }
    }

    {
        MovieParams mp;
        mp.path = (dir / "bench_render.mp4").string();
        MovieEncoder enc(mp);
        const int n_enc = 96;
        const auto t0 = Clock::now();
        const std::clock_t c0 = std::clock();
        for (int k = 0; k < n_enc; ++k) enc.add(images[k % images.size()]);
        enc.finish();
        const double s = ms_since(t0) / 1000;
        const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        std::printf(
            "H.264 1080p encode (%s, preset %s, crf %d): %.1f frames/s wall, "
            "%.1f ms CPU/frame\n",
            enc.encoder_name().c_str(), mp.preset.c_str(), mp.crf, n_enc / s, 1000 * cpu / n_enc);
    }

    if (aqs_steps > 0) {
        // AQS-like loop at N = 1156: affine step + FIRE to 1e-12, one frame per step.
        auto run = [&](FrameSink* sink) {
            EnergyModel model;
            Frame f = make_frame(1156, model, 1e-12);
            FireParams fp;
            fp.ftol = 1e-12;
            const auto t0 = Clock::now();
            for (int k = 0; k < aqs_steps; ++k) {
                f.config.box.shear_affine(f.config.positions, 1e-3);
                minimize_fire(f.config, model, {.fire = fp});
                f.config.wrap();
                f.step = k;
                f.obs.gamma = f.config.box.strain();
                f.contacts = model.contacts(f.config);
                const ForceResult fr = model.energy(f.config);
                const Mat2 stress = stress_from_virial(fr.virial, f.config.box.area());
                f.obs.sigma_xy = stress(0, 1);
                f.obs.pressure = pressure_from_stress(stress);
                f.obs.energy = fr.energy / 1156;
                fill_contact_observables(1156, f.contacts, f.obs);
                if (sink) sink->consume(std::make_shared<const Frame>(f));
            }
            if (sink) sink->finish();
            return ms_since(t0) / 1000;
        };
        const double bare = run(nullptr);
        RenderSinkParams rp;
        rp.style = style;
        MovieSink sink(MovieParams{(dir / "bench_aqs.mp4").string()}, rp);
        const double recorded = run(&sink);
        std::printf(
            "AQS %d steps N = 1156: %.2f s bare, %.2f s recording (%.2f s/step): "
            "overhead %+.1f%%\n",
            aqs_steps, bare, recorded, bare / aqs_steps, 100 * (recorded / bare - 1));
    }
    return 0;
}
