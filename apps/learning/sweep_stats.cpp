#include "sweep_stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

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
    std::vector<long long> a, b, c;
    int diverged = 0;
    for (int r = 0; r < plan.runs; ++r) {
      const RunResult& res = cells[i * static_cast<std::size_t>(plan.runs) + static_cast<std::size_t>(r)].result;
      a.push_back(res.first_full_trial);
      b.push_back(res.greedy_learned);
      c.push_back(res.stable_learned);
      if (res.diverged_trial > 0) ++diverged;
    }
    out.push_back({plan.values[i], plan.runs, stats_of(a, cap), stats_of(b, cap), stats_of(c, cap), diverged});
  }
  return out;
}

}  // namespace brio::learning

namespace brio::learning {
namespace {

// mean and sample sd
std::pair<double, double> mean_sd(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double m = 0.0;
  for (double x : v) m += x / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0};
}

}  // namespace

std::vector<CurveSummary> summarise_curves(const SweepPlan& plan, const std::vector<SweepCell>& cells) {
  std::vector<CurveSummary> out;
  for (std::size_t i = 0; i < plan.values.size(); ++i) {
    std::map<long long, std::vector<const CurvePoint*>> at;
    for (int r = 0; r < plan.runs; ++r) {
      const RunResult& res = cells[i * static_cast<std::size_t>(plan.runs) + static_cast<std::size_t>(r)].result;
      for (const CurvePoint& p : res.curve) at[p.trial].push_back(&p);
    }
    for (const auto& [trial, points] : at) {
      std::vector<double> rate, hole, success;
      for (const CurvePoint* p : points) {
        rate.push_back(p->starts > 0 ? static_cast<double>(p->success_plays) / p->starts : 0.0);
        if (p->hole_plays > 0) hole.push_back(p->hole_mean_steps);
        if (p->success_plays > 0) success.push_back(p->success_mean_steps);
      }
      CurveSummary c;
      c.value = plan.values[i];
      c.trial = trial;
      c.runs = static_cast<int>(points.size());
      std::tie(c.success_rate, c.success_rate_sd) = mean_sd(rate);
      c.hole_runs = static_cast<int>(hole.size());
      std::tie(c.hole_steps, c.hole_steps_sd) = mean_sd(hole);
      c.success_runs = static_cast<int>(success.size());
      std::tie(c.success_steps, c.success_steps_sd) = mean_sd(success);
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace brio::learning
