#include "storage/schedule.hpp"

#include <climits>
#include <cmath>

namespace jam::io {

std::vector<std::string> Schedule::problems() const {
    std::vector<std::string> out;
    if (kind == Kind::EveryK && every < 1)
        out.push_back("frame period must be at least 1 (got " + std::to_string(every) + ")");
    if (kind == Kind::LogStrain && per_decade < 1)
        out.push_back("frames per decade must be at least 1 (got " + std::to_string(per_decade) +
                      ")");
    if (kind == Kind::LogStrain && !(gamma_min > 0 && std::isfinite(gamma_min)))
        out.push_back("gamma_min must be finite and positive");
    return out;
}

namespace {

long bucket(double gamma, int per_decade, double gamma_min) {
    const double a = std::fabs(gamma);
    if (!(a >= gamma_min) || !std::isfinite(a)) return LONG_MIN;
    return static_cast<long>(std::floor(per_decade * std::log10(a / gamma_min)));
}

}  // namespace

bool Schedule::due(const Frame& frame, std::optional<double> last_gamma) const {
    if (predicate) return predicate(frame);
    switch (kind) {
        case Kind::Every: return true;
        case Kind::EveryK: return every >= 1 && frame.index % every == 0;
        case Kind::Never: return false;
        case Kind::LogStrain:
            if (!last_gamma) return true;
            return bucket(frame.config.box.strain(), per_decade, gamma_min) !=
                   bucket(*last_gamma, per_decade, gamma_min);
    }
    return false;
}

}  // namespace jam::io
