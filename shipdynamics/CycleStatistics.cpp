#include "shipdynamics/CycleStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace slosh {

std::vector<double> per_cycle_values(const std::vector<double>& t, const std::vector<double>& v, ChannelKind kind,
                                     double t0, double T, int cycles) {
  if (kind == ChannelKind::Instant) throw std::invalid_argument("per_cycle_values: an Instant channel has no per-cycle aggregate");
  if (t.size() != v.size() || !(T > 0) || cycles < 0) throw std::invalid_argument("per_cycle_values: inconsistent input");
  const double eps = 1e-6 * T;  // sample times i T/n carry rounding; a sample interval is >> this
  auto has_sample_at = [&](double tb) {
    return std::any_of(t.begin(), t.end(), [&](double ti) { return std::abs(ti - tb) <= eps; });
  };
  std::vector<double> out;
  for (int k = 0; k < cycles; ++k) {
    const double a = t0 + k * T, b = a + T;
    if (!has_sample_at(a) || !has_sample_at(b))
      throw std::invalid_argument("per_cycle_values: cycle " + std::to_string(k) + " boundary " +
                                  std::to_string(has_sample_at(a) ? b : a) + " s is not a sample time");
    double acc = kind == ChannelKind::MaxSinceSample ? -std::numeric_limits<double>::infinity() : 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] <= a + eps || t[i] > b + eps) continue;  // (a, b]
      acc = kind == ChannelKind::MaxSinceSample ? std::max(acc, v[i]) : acc + v[i];
      ++n;
    }
    if (n == 0) throw std::invalid_argument("per_cycle_values: cycle " + std::to_string(k) + " has no sample");
    out.push_back(acc);
  }
  return out;
}

MeanStd mean_std(const std::vector<double>& x) {
  MeanStd r;
  const double n = static_cast<double>(x.size());
  if (x.empty()) {
    r.mean = r.std = std::nan("");
    return r;
  }
  double s = 0.0;
  for (double v : x) s += v;
  r.mean = s / n;
  if (x.size() < 2) {
    r.std = std::nan("");
    return r;
  }
  double q = 0.0;
  for (double v : x) q += (v - r.mean) * (v - r.mean);
  r.std = std::sqrt(q / (n - 1.0));
  return r;
}

CycleStatistics cycle_statistics(const Channel& c, const std::vector<double>& t, const std::vector<double>& v,
                                 double t0, double T, int cycles) {
  CycleStatistics s;
  s.channel = c;
  s.per_cycle = per_cycle_values(t, v, c.kind, t0, T, cycles);
  s.dimensional_stats = mean_std(s.per_cycle);
  if (c.reference > 0) {
    const double scale = c.kind == ChannelKind::IntegralSinceSample ? c.reference * T : c.reference;
    for (double x : s.per_cycle) s.dimensionless.push_back(x / scale);
    s.dimensionless_stats = mean_std(s.dimensionless);
  } else {
    s.dimensionless_stats.mean = s.dimensionless_stats.std = std::nan("");
  }
  if (c.kind == ChannelKind::IntegralSinceSample)
    s.wetted_cycles = static_cast<int>(std::count_if(s.per_cycle.begin(), s.per_cycle.end(), [](double x) { return x != 0.0; }));
  return s;
}

}  // namespace slosh
