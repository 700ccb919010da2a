#include "viz/axes.hpp"

#include <cmath>
#include <cstdio>

namespace jam::viz {

double AxisMap::operator()(double v) const {
    double t;
    if (log)
        t = (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    else
        t = (v - lo) / (hi - lo);
    return p0 + t * (p1 - p0);
}

std::string format_number(double v, int digits) {
    if (v == 0) return "0";
    char buf[64];
    const double a = std::fabs(v);
    if (a >= 1e-3 && a < 1e5) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    } else {
        std::snprintf(buf, sizeof buf, "%.*e", std::max(digits - 2, 0), v);
        // Trim "1.0e-04" mantissa zeros: "1e-04".
        std::string s(buf);
        const auto e = s.find('e');
        std::string m = s.substr(0, e);
        if (m.find('.') != std::string::npos) {
            while (!m.empty() && m.back() == '0') m.pop_back();
            if (!m.empty() && m.back() == '.') m.pop_back();
        }
        return m + s.substr(e);
    }
    return buf;
}

std::vector<Tick> make_ticks(double lo, double hi, bool log, int target) {
    std::vector<Tick> out;
    if (!(hi > lo)) return out;
    if (log) {
        const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
        const int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
        const int every = std::max(1, (d1 - d0 + target - 1) / std::max(target, 1));
        for (int d = d0; d <= d1; ++d) {
            const double base = std::pow(10.0, d);
            if (base >= lo * (1 - 1e-9) && base <= hi * (1 + 1e-9)) {
                const bool labelled = (d % every) == 0;
                char buf[32];
                std::snprintf(buf, sizeof buf, "1e%d", d);
                out.push_back({base, labelled, labelled ? std::string(buf) : std::string()});
            }
            if (every == 1 && d1 - d0 <= 6)
                for (int k = 2; k <= 9; ++k) {
                    const double v = k * base;
                    if (v >= lo && v <= hi) out.push_back({v, false, ""});
                }
        }
        // Less than two labelled decades in range (a narrow log axis): label the 2 and 5 (all
        // 2..9 when even those are fewer than two) so the axis can still be read.
        auto labelled = [&] {
            int n = 0;
            for (const Tick& t : out) n += !t.label.empty();
            return n;
        };
        for (int pass = 0; pass < 2 && labelled() < 2; ++pass)
            for (Tick& t : out) {
                const double k = t.value / std::pow(10.0, std::floor(std::log10(t.value) + 1e-9));
                const bool pick = pass == 1 || std::fabs(k - 2) < 1e-6 || std::fabs(k - 5) < 1e-6;
                if (t.label.empty() && pick) {
                    t.major = true;
                    t.label = format_number(t.value, 2);
                }
            }
        return out;
    }
    const double raw = (hi - lo) / std::max(target, 1);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double r = raw / mag;
    const double step = (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + 1e-9 * step; v += step) {
        const double x = std::fabs(v) < 1e-12 * step ? 0.0 : v;
        out.push_back({x, true, format_number(x, 4)});
    }
    return out;
}

void pad_range(double& lo, double& hi, bool log, double frac) {
    if (log) {
        if (!(lo > 0)) lo = hi > 0 ? hi * 1e-3 : 1e-3;
        if (!(hi > lo)) hi = lo * 10;
        const double l0 = std::log10(lo), l1 = std::log10(hi), pad = frac * (l1 - l0);
        lo = std::pow(10.0, l0 - pad);
        hi = std::pow(10.0, l1 + pad);
        return;
    }
    if (!(hi > lo)) {
        const double c = lo, w = c != 0 ? 0.1 * std::fabs(c) : 1.0;
        lo = c - w;
        hi = c + w;
    }
    const double pad = frac * (hi - lo);
    lo -= pad;
    hi += pad;
}

}  // namespace jam::viz
