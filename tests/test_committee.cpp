// The committee: regions (boxes and convex polygons over chosen dimensions), priorities, fallback, and learning
// through the agent in charge.
#include "check.hpp"

#include <qcon/qcon.hpp>

namespace {

qcon::Region box(const std::string& name, std::vector<int> dims, std::vector<double> lo, std::vector<double> hi,
                 int priority = 0) {
  qcon::Region r;
  r.name = name;
  r.dims = std::move(dims);
  r.lo = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
  r.hi = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
  r.priority = priority;
  return r;
}

qcon::Region triangle(const std::string& name, int priority) {
  qcon::Region r;
  r.name = name;
  r.kind = qcon::RegionKind::polygon;
  r.dims = {0, 2};
  r.vertices = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
  r.priority = priority;
  return r;
}

qcon::QconConfig config() {
  qcon::QconConfig c;
  c.state_size = 3;
  c.action_count = 2;
  c.hidden = {4};
  return c;
}

TEST_CASE(regions_contain_what_they_should) {
  const qcon::Region b = box("b", {0, 1}, {0.0, -1.0}, {1.0, 1.0});
  b.validate(3);
  CHECK(b.contains(Eigen::Vector3d(0.5, 0.0, 99.0)));  // dimension 2 is not looked at
  CHECK(b.contains(Eigen::Vector3d(1.0, 1.0, 0.0)));   // edges belong to the box
  CHECK(!b.contains(Eigen::Vector3d(1.01, 0.0, 0.0)));
  CHECK(!b.contains(Eigen::Vector3d(std::nan(""), 0.0, 0.0)));
  const qcon::Region t = triangle("t", 0);
  t.validate(3);
  CHECK(t.contains(Eigen::Vector3d(0.2, 50.0, 0.2)));
  CHECK(t.contains(Eigen::Vector3d(0.5, 0.0, 0.5)));  // on the hypotenuse
  CHECK(!t.contains(Eigen::Vector3d(0.6, 0.0, 0.6)));
  CHECK(!t.contains(Eigen::Vector3d(-0.1, 0.0, 0.5)));
  qcon::Region reversed = t;  // clockwise works too
  std::reverse(reversed.vertices.begin(), reversed.vertices.end());
  CHECK(reversed.contains(Eigen::Vector3d(0.2, 0.0, 0.2)));

  CHECK_THROWS(qcon::Error, box("x", {0, 5}, {0, 0}, {1, 1}).validate(3));  // dimension outside the state
  CHECK_THROWS(qcon::Error, box("x", {0}, {1.0}, {0.0}).validate(3));       // lo > hi
  CHECK_THROWS(qcon::Error, box("two words", {0}, {0.0}, {1.0}).validate(3));
  qcon::Region dent = t;
  dent.vertices = {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}};  // not convex
  CHECK_THROWS(qcon::Error, dent.validate(3));
  qcon::Region flat = t;
  flat.vertices = {{0, 0}, {1, 1}, {2, 2}};
  CHECK_THROWS(qcon::Error, flat.validate(3));
}

TEST_CASE(selector_uses_priority_and_fallback) {
  std::vector<qcon::QconAgent> agents;
  for (int i = 0; i < 3; ++i) agents.emplace_back(config(), static_cast<std::uint64_t>(i + 1));
  // a wide box, a triangle inside it with higher priority, and a far box; agent 0 is the fallback
  std::vector<qcon::Region> regions{box("wide", {0}, {-1.0}, {1.0}, 0), triangle("corner", 5),
                                    box("far", {0}, {10.0}, {11.0}, 0)};
  qcon::Committee committee(std::move(agents), regions, 0);
  CHECK(committee.select(Eigen::Vector3d(0.9, 0.0, 0.9)) == 0);  // wide only
  CHECK(committee.select(Eigen::Vector3d(0.2, 0.0, 0.2)) == 1);  // wide and corner: corner's priority wins
  CHECK(committee.select(Eigen::Vector3d(10.5, 0.0, 0.0)) == 2);
  CHECK(committee.select(Eigen::Vector3d(5.0, 0.0, 0.0)) == 0);  // nowhere: the fallback
  // overlapping equal priorities: the lower index wins
  std::vector<qcon::QconAgent> two;
  two.emplace_back(config(), 1);
  two.emplace_back(config(), 2);
  qcon::Committee tie(std::move(two), {box("a", {0}, {0.0}, {2.0}), box("b", {0}, {1.0}, {3.0})}, -1);
  CHECK(tie.select(Eigen::Vector3d(1.5, 0, 0)) == 0);
  CHECK(!tie.select(Eigen::Vector3d(5.0, 0, 0)).has_value());
  qcon::Rng rng(1);
  CHECK_THROWS(qcon::Error, tie.explore(Eigen::Vector3d(5.0, 0, 0), rng));

  // learning goes to the agent in charge of the transition's state, and only it anneals at the trial's end
  qcon::Transition t;
  t.state = Eigen::Vector3d(10.5, 0.0, 0.0);
  t.next_state = Eigen::Vector3d(10.6, 0.0, 0.0);
  t.reward = 1.0;
  const auto before = committee.agents();
  committee.learn(t);
  committee.end_trial();
  CHECK(committee.agents()[2].state().updates == 1 && committee.agents()[2].state().trial == 1);
  CHECK(committee.agents()[0].state().updates == 0 && committee.agents()[0].state().trial == 0);
  CHECK(committee.agents()[0].state().nets[0] == before[0].state().nets[0]);
  CHECK(!(committee.agents()[2].state().nets[0] == before[2].state().nets[0]));

  // agents that disagree on sizes, or regions that do not match them, are refused
  std::vector<qcon::QconAgent> mixed;
  mixed.emplace_back(config(), 1);
  qcon::QconConfig other = config();
  other.action_count = 3;
  mixed.emplace_back(other, 2);
  CHECK_THROWS(qcon::Error, qcon::Committee(std::move(mixed), {box("a", {0}, {0}, {1}), box("b", {0}, {0}, {1})}));
  std::vector<qcon::QconAgent> one;
  one.emplace_back(config(), 1);
  CHECK_THROWS(qcon::Error, qcon::Committee(std::move(one), {}, -1));
}

TEST_CASE(own_frames_and_hand_over) {
  // three boxes along x overlapping by 0.5: [0, 2], [1.5, 4], [3.5, 6]; each agent sees x less its box's centre
  std::vector<qcon::QconAgent> agents;
  for (int i = 0; i < 3; ++i) agents.emplace_back(config(), static_cast<std::uint64_t>(i + 1));
  std::vector<qcon::Region> regions{box("a", {0}, {0.0}, {2.0}), box("b", {0}, {1.5}, {4.0}),
                                    box("c", {0}, {3.5}, {6.0})};
  const double centres[3] = {1.0, 2.75, 4.75};
  for (int i = 0; i < 3; ++i) {
    regions[static_cast<std::size_t>(i)].origin = Eigen::Vector3d(centres[i], 0.0, 0.0);
  }
  const std::vector<qcon::QconAgent> copies = agents;
  qcon::Committee committee(std::move(agents), regions);
  const Eigen::Vector3d s(1.8, 0.3, -0.2);
  CHECK((committee.local_state(1, s) - Eigen::Vector3d(1.8 - 2.75, 0.3, -0.2)).norm() < 1e-15);
  // an agent's greedy choice and Q values through the committee are its own of the state in its frame
  qcon::QconAgent alone = copies[1];
  CHECK(committee.q_values_by(1, s).isApprox(alone.q_values(Eigen::Vector3d(1.8 - 2.75, 0.3, -0.2))));
  CHECK(committee.greedy_by(1, s) == alone.greedy(Eigen::Vector3d(1.8 - 2.75, 0.3, -0.2)));
  // hand-over: the current agent keeps the state while its box holds it, even where a later box overlaps
  CHECK(committee.select_from(Eigen::Vector3d(1.8, 0, 0), 0) == 0);
  CHECK(committee.select_from(Eigen::Vector3d(1.8, 0, 0), 1) == 1);
  // out of the current box: the holder nearest in order
  CHECK(committee.select_from(Eigen::Vector3d(3.0, 0, 0), 0) == 1);
  CHECK(committee.select_from(Eigen::Vector3d(5.0, 0, 0), 0) == 2);
  CHECK(committee.select_from(Eigen::Vector3d(0.5, 0, 0), 2) == 0);
  CHECK(!committee.select_from(Eigen::Vector3d(9.0, 0, 0), 1).has_value());
  // learning through the committee trains the agent on both states in its own frame
  qcon::Transition t;
  t.state = Eigen::Vector3d(5.0, 0.0, 0.0);
  t.next_state = Eigen::Vector3d(5.1, 0.0, 0.0);
  t.reward = 1.0;
  qcon::Transition local = t;
  local.state = Eigen::Vector3d(5.0 - 4.75, 0.0, 0.0);
  local.next_state = Eigen::Vector3d(5.1 - 4.75, 0.0, 0.0);
  qcon::QconAgent direct = copies[2];
  direct.learn(local);
  committee.learn(t);
  CHECK(committee.agents()[2].state().nets[0] == direct.state().nets[0]);
  // an origin of the wrong size is refused
  qcon::Region bad = box("bad", {0}, {0.0}, {1.0});
  bad.origin = Eigen::Vector2d(1.0, 2.0);
  CHECK_THROWS(qcon::Error, bad.validate(3));
}

}  // namespace

TEST_MAIN("test_committee")
