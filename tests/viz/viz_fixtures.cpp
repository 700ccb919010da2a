#include "viz_fixtures.hpp"

#include <cstdlib>

#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"
#include "engine/fire.hpp"

namespace jam::viz::test {

Frame relaxed_frame(int n, double phi, double gamma, std::uint64_t seed) {
    RandomPackingParams rp;
    rp.n = n;
    rp.phi = phi;
    rp.seed = seed;
    Configuration c = random_packing(rp);
    EnergyModel model;
    FireParams fp;
    fp.ftol = 1e-12;
    if (gamma != 0) c.box.shear_affine(c.positions, gamma);
    c.wrap();
    minimize_fire(c, model, {.fire = fp});
    c.wrap();
    Frame f;
    f.config = c;
    f.contacts = model.contacts(c);
    f.obs.n = n;
    f.obs.phi = c.packing_fraction();
    f.obs.gamma = c.box.strain();
    fill_contact_observables(n, f.contacts, f.obs);
    return f;
}

Frame manual_frame(double l, const std::vector<Vec2>& pos, const std::vector<double>& diam,
                   double strain) {
    Frame f;
    Configuration& c = f.config;
    const int n = static_cast<int>(pos.size());
    c.box = Box::square(l, strain);
    c.positions.resize(2, n);
    c.images = Images::Zero(2, n);
    c.diameters.resize(n);
    c.species = Eigen::VectorXi::Zero(n);
    for (int i = 0; i < n; ++i) {
        c.positions.col(i) = pos[i];
        c.diameters[i] = diam[i];
    }
    f.obs.n = n;
    f.obs.phi = c.packing_fraction();
    f.obs.gamma = strain;
    return f;
}

Renderer& shared_renderer() {
    static Renderer r;
    return r;
}

double mean_channel(const Image& img, int c, int x0, int y0, int x1, int y1) {
    double s = 0;
    long n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x, ++n) s += img.rgba[4 * (std::size_t(y) * img.width + x) + c];
    return n ? s / (255.0 * n) : 0;
}

long count_different(const Image& img, Rgba bg, int x0, int y0, int x1, int y1, int tol) {
    long n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const Rgba p = img.at(x, y);
            if (std::abs(p.r - bg.r) > tol || std::abs(p.g - bg.g) > tol ||
                std::abs(p.b - bg.b) > tol)
                ++n;
        }
    return n;
}

}  // namespace jam::viz::test
