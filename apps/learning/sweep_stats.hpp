#pragma once
// statistics of a sweep: for each value, both "trials to learn" measures over its runs

#include "sweep.hpp"

#include <vector>

namespace brio::learning {

// one measure over the runs of a value; runs that never met it count as the trial cap
struct Stats {
  double mean = 0, sd = 0, median = 0;  // trials; sd is the sample standard deviation
  int learnt = 0;                       // runs that met the measure
};

Stats stats_of(const std::vector<long long>& trials, long long cap);

// per value, in the plan's order: the first full trial and the greedy (strict) measure
struct ValueSummary {
  std::string value;
  int runs = 0;
  Stats first_full;
  Stats greedy;
};

std::vector<ValueSummary> summarise(const SweepPlan& plan, const std::vector<SweepCell>& cells, long long cap);

}  // namespace brio::learning
