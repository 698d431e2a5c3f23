// The tilt mechanism from URDF: the shipped file, another file's limits, bad files, servo and rotation maths.
#include "check.hpp"

#include <brio/brio.hpp>

#include <numbers>
#include <string>

namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::string urdf(const std::string& roll_limit, const std::string& pitch_axis = "0 1 0",
                 const std::string& pitch_type = "revolute") {
  return R"(<?xml version="1.0"?>
<robot name="b"><link name="base"/><link name="gimbal"/><link name="board"/>
<joint name="roll" type="revolute"><parent link="base"/><child link="gimbal"/><axis xyz="1 0 0"/>)" +
         roll_limit + R"(</joint>
<joint name="pitch" type=")" +
         pitch_type + R"("><parent link="gimbal"/><child link="board"/><axis xyz=")" + pitch_axis +
         R"("/><limit lower="-0.1" upper="0.1" velocity="0.5" effort="1"/></joint></robot>)";
}

TEST_CASE(shipped_urdf_gives_the_thesis_limits) {
  const brio::BoardMechanism m = brio::load_board_mechanism(brio::default_board_urdf_path());
  CHECK_NEAR(m.roll.lower, -3.0 * deg, 1e-12);
  CHECK_NEAR(m.roll.upper, 3.0 * deg, 1e-12);
  CHECK_NEAR(m.pitch.lower, -3.0 * deg, 1e-12);
  CHECK_NEAR(m.pitch.upper, 3.0 * deg, 1e-12);
  CHECK_NEAR(m.roll.max_velocity, 60.0 * deg, 1e-12);
  CHECK((m.roll.axis - Eigen::Vector3d::UnitX()).norm() < 1e-12);
  CHECK((m.pitch.axis - Eigen::Vector3d::UnitY()).norm() < 1e-12);
}

TEST_CASE(another_urdf_changes_the_limits) {
  const brio::BoardMechanism m =
      brio::parse_board_urdf(urdf(R"(<limit lower="-0.2" upper="0.15" velocity="2" effort="1"/>)"), "other.urdf");
  CHECK_NEAR(m.roll.lower, -0.2, 1e-15);
  CHECK_NEAR(m.roll.upper, 0.15, 1e-15);
  CHECK_NEAR(m.roll.max_velocity, 2.0, 1e-15);
  CHECK_NEAR(m.pitch.upper, 0.1, 1e-15);
  CHECK_NEAR(brio::clamp_to_limits(m.roll, 1.0), 0.15, 0.0);
  CHECK_NEAR(brio::clamp_to_limits(m.roll, -1.0), -0.2, 0.0);
}

void expect_urdf_error(const std::string& xml, const std::string& phrase) {
  try {
    brio::parse_board_urdf(xml, "bad.urdf");
    test::fail(__FILE__, __LINE__, "accepted a bad URDF, expected '" + phrase + "'");
  } catch (const brio::Error& e) {
    const std::string what = e.what();
    if (what.find("bad.urdf") == std::string::npos || what.find(phrase) == std::string::npos) {
      test::fail(__FILE__, __LINE__, "expected 'bad.urdf' and '" + phrase + "' in: " + what);
    }
  }
}

TEST_CASE(bad_urdfs_are_rejected) {
  expect_urdf_error("<robot", "bad.urdf");
  expect_urdf_error("", "bad.urdf");
  expect_urdf_error(urdf(""), "roll");                                                              // no limit
  expect_urdf_error(urdf(R"(<limit lower="0.1" upper="-0.1" velocity="1" effort="1"/>)"), "roll");  // reversed
  expect_urdf_error(urdf(R"(<limit lower="-0.1" upper="0.1" velocity="0" effort="1"/>)"), "velocity");
  expect_urdf_error(urdf(R"(<limit lower="-0.1" upper="0.1" velocity="1" effort="1"/>)", "0 0 1"), "pitch");
  expect_urdf_error(urdf(R"(<limit lower="-0.1" upper="0.1" velocity="1" effort="1"/>)", "0 1 0", "continuous"),
                    "pitch");
  expect_urdf_error(urdf(R"(<limit lower="-2" upper="0.1" velocity="1" effort="1"/>)"), "roll");  // absurd tilt
  CHECK_THROWS(brio::Error, brio::load_board_mechanism("/nonexistent/board.urdf"));
}

TEST_CASE(servo_and_rotation) {
  const brio::TiltJoint j;
  const double dt = 0.001;
  // moves at the rate limit, never beyond the target, and arrives exactly
  CHECK_NEAR(brio::servo_advance(j, 0.0, 1.0, dt), j.max_velocity * dt, 1e-18);
  CHECK_NEAR(brio::servo_advance(j, 0.0, -1.0, dt), -j.max_velocity * dt, 1e-18);
  double a = 0.0;
  int steps = 0;
  while (a != 2.0 * deg && steps < 1000) {
    a = brio::servo_advance(j, a, 2.0 * deg, dt);
    ++steps;
  }
  CHECK(steps == static_cast<int>(std::ceil(2.0 * deg / (j.max_velocity * dt) - 1e-9)));
  // the board normal tilts as the two rotations compose: R(x, roll) R(y, pitch) applied to z
  const brio::BoardMechanism m;
  const Eigen::Matrix3d R = brio::board_rotation(m, 2.0 * deg, 1.0 * deg);
  const Eigen::Vector3d n = R.col(2);
  const Eigen::Vector3d expected(std::sin(1.0 * deg), -std::sin(2.0 * deg) * std::cos(1.0 * deg),
                                 std::cos(2.0 * deg) * std::cos(1.0 * deg));
  CHECK((n - expected).norm() < 1e-12);
  CHECK(std::abs(R.determinant() - 1.0) < 1e-12);
  // the angular velocity of the composed rotation: roll rate about x plus pitch rate about the rolled y axis
  const Eigen::Vector3d w = brio::board_angular_velocity(m, 2.0 * deg, 0.3, 0.5);
  const Eigen::Vector3d w_expected =
      Eigen::Vector3d(0.3, 0.0, 0.0) + 0.5 * Eigen::Vector3d(0.0, std::cos(2.0 * deg), std::sin(2.0 * deg));
  CHECK((w - w_expected).norm() < 1e-12);
}

}  // namespace

TEST_MAIN("test_board_mechanism")
