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
  Stats stable;      // the stable measure (meaningful when the runs used it)
  int diverged = 0;  // runs whose learner diverged (they count as never having met a measure they had not met)
};

std::vector<ValueSummary> summarise(const SweepPlan& plan, const std::vector<SweepCell>& cells, long long cap);

// one value's learning curves averaged over its runs at one evaluation trial (runs that had stopped are left out)
struct CurveSummary {
  std::string value;
  long long trial = 0;
  int runs = 0;  // runs that evaluated at this trial
  double success_rate = 0, success_rate_sd = 0;
  int hole_runs = 0;                         // runs with at least one hole-ended play here
  double hole_steps = 0, hole_steps_sd = 0;  // over those runs: their mean steps of hole-ended plays
  int success_runs = 0;
  double success_steps = 0, success_steps_sd = 0;
};

std::vector<CurveSummary> summarise_curves(const SweepPlan& plan, const std::vector<SweepCell>& cells);

}  // namespace brio::learning
