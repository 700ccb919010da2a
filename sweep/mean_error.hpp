// The mean of repeated measurements (seeds, replicas) and the standard error of that mean, the
// one reduction behind every "mean +- error" jamscope reports: the sweep's aggregate.csv and
// console report (sweep/records.hpp), the figures' error bars
// (sweep/curves.hpp) and the reproduction report (bench/repro_report.cpp). Non-finite
// samples (a failed replica's NaN) are skipped.
//
//   err = sqrt(s^2 / n), s^2 = n / (n - 1) (<x^2> - <x>^2): the unbiased sample variance;
//   NaN for fewer than two samples (the mean of one sample has no error estimate).
//
// MeanError accumulates; Estimate is its result (or one read back from a table).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace jam::sweep {

// A mean, its standard error and the number of samples behind them. err is NaN when it has no
// estimate (fewer than two samples); mean is NaN without samples.
struct Estimate {
    double mean = NAN, err = NAN;
    int count = 0;
    // The error, or `none` where there is no estimate (one sample: a point without error bar).
    double err_or(double none) const { return count > 1 && std::isfinite(err) ? err : none; }
};

class MeanError {
  public:
    void add(double x) {
        if (!std::isfinite(x)) return;
        sum_ += x;
        sum2_ += x * x;
        ++n_;
    }
    int count() const { return n_; }
    double mean() const { return n_ ? sum_ / n_ : NAN; }
    double err() const {
        if (n_ < 2) return NAN;
        const double m = mean();
        return std::sqrt(std::max(0.0, (sum2_ / n_ - m * m)) * n_ / (n_ - 1) / n_);
    }
    Estimate estimate() const { return {mean(), err(), n_}; }

  private:
    double sum_ = 0, sum2_ = 0;
    int n_ = 0;
};

inline MeanError mean_error(const std::vector<double>& samples) {
    MeanError m;
    for (double x : samples) m.add(x);
    return m;
}

inline Estimate estimate(const std::vector<double>& samples) {
    return mean_error(samples).estimate();
}

}  // namespace jam::sweep
