#include "sweep_stats.hpp"

#include <algorithm>
#include <cmath>

namespace brio::learning {

Stats stats_of(const std::vector<long long>& trials, long long cap) {
  Stats s;
  std::vector<double> v;
  for (long long t : trials) {
    if (t > 0) ++s.learnt;
    v.push_back(static_cast<double>(t > 0 ? t : cap));
  }
  const double n = static_cast<double>(v.size());
  for (double x : v) s.mean += x / n;
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / (n - 1.0)) : 0.0;
  std::sort(v.begin(), v.end());
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  return s;
}

std::vector<ValueSummary> summarise(const SweepPlan& plan, const std::vector<SweepCell>& cells, long long cap) {
  std::vector<ValueSummary> out;
  for (std::size_t i = 0; i < plan.values.size(); ++i) {
    std::vector<long long> a, b;
    for (int r = 0; r < plan.runs; ++r) {
      const RunResult& res = cells[i * static_cast<std::size_t>(plan.runs) + static_cast<std::size_t>(r)].result;
      a.push_back(res.first_full_trial);
      b.push_back(res.greedy_learned);
    }
    out.push_back({plan.values[i], plan.runs, stats_of(a, cap), stats_of(b, cap)});
  }
  return out;
}

}  // namespace brio::learning
