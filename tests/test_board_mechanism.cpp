// The tilt mechanism from URDF: the shipped files, another file's limits, bad files, servo and rotation maths, the
// accelerating servo against its trapezoidal profile.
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

TEST_CASE(the_real_board_mechanism_is_shipped) {
  const brio::BoardMechanism m = brio::load_board_mechanism(brio::resolve_mechanism_path("real"));
  for (const brio::TiltJoint* j : {&m.roll, &m.pitch}) {
    CHECK_NEAR(j->upper, 8.0 * deg, 1e-15);
    CHECK_NEAR(j->lower, -8.0 * deg, 1e-15);
    // the XL330-M077-T's 383 rev/min, 16 deg of tilt per half turn of the knob
    CHECK_NEAR(j->max_velocity, 383.0 * 2.0 * std::numbers::pi / 60.0 * (16.0 / 180.0), 1e-12);
    CHECK_NEAR(j->max_acceleration, 100.0, 0.0);
  }
  // the thesis's mechanism is the default and has an instant servo
  const brio::BoardMechanism t = brio::load_board_mechanism(brio::resolve_mechanism_path(""));
  CHECK(std::isinf(t.roll.max_acceleration) && std::isinf(t.pitch.max_acceleration));
  CHECK(brio::resolve_mechanism_path("thesis") == brio::default_board_urdf_path());
  CHECK_THROWS(brio::Error, brio::resolve_mechanism_path("fast"));
}

TEST_CASE(bad_servo_accelerations_are_rejected_with_their_line) {
  const std::string limit = R"(<limit lower="-0.1" upper="0.1" velocity="1" effort="1"/>)";
  auto with = [&](const std::string& servo) { return urdf(limit + "\n" + servo); };
  // the <brio_servo> element is on line 4 of the file
  expect_urdf_error(with(R"(<brio_servo acceleration="0"/>)"), "bad.urdf:4: error: joint 'roll': <brio_servo");
  expect_urdf_error(with(R"(<brio_servo acceleration="-5"/>)"), "must be a number in (0, 100000], got '-5'");
  expect_urdf_error(with(R"(<brio_servo acceleration="1e9"/>)"), "got '1e9'");
  expect_urdf_error(with(R"(<brio_servo acceleration="fast"/>)"), "got 'fast'");
  expect_urdf_error(with(R"(<brio_servo acceleration="nan"/>)"), "got 'nan'");
  expect_urdf_error(with(R"(<brio_servo/>)"), "needs an acceleration attribute");
  expect_urdf_error(with(R"(<brio_servo acceleration="5"/><brio_servo acceleration="6"/>)"), "given twice");
  const brio::BoardMechanism ok = brio::parse_board_urdf(with(R"(<brio_servo acceleration="250"/>)"), "ok.urdf");
  CHECK_NEAR(ok.roll.max_acceleration, 250.0, 0.0);
  CHECK(std::isinf(ok.pitch.max_acceleration));
  brio::BoardMechanism crafted = ok;
  crafted.pitch.max_acceleration = 0.0;
  CHECK_THROWS(brio::Error, brio::validate_mechanism(crafted));
}

TEST_CASE(an_accelerating_servo_follows_its_trapezoid) {
  brio::TiltJoint j;
  j.lower = -8.0 * deg;
  j.upper = 8.0 * deg;
  j.max_velocity = 3.5;
  j.max_acceleration = 100.0;
  const double dt = 0.0005, target = 8.0 * deg;
  // from rest: up to the rate limit at the acceleration, cruise, brake at it; the whole move takes D/v + v/a (the
  // distance, 0.1396 rad, is above v^2/a = 0.1225 rad, so the rate limit is reached)
  const double v = j.max_velocity, a = j.max_acceleration;
  const double expected_time = target / v + v / a;
  brio::ServoMotion s{0.0, 0.0};
  double t = 0.0, fastest = 0.0, largest_change = 0.0, at_ramp_end = 0.0;
  while (s.angle != target && t < 1.0) {
    const brio::ServoMotion next = brio::servo_move(j, s.angle, s.rate, target, dt);
    if (next.angle != target) largest_change = std::max(largest_change, std::abs(next.rate - s.rate));
    fastest = std::max(fastest, next.rate);
    s = next;
    t += dt;
    if (std::abs(t - v / a) < dt / 2) at_ramp_end = s.angle;
  }
  std::printf(
      "arrived after %.4f s (trapezoid: %.4f s), fastest %.4f rad/s, angle after the ramp %.5f rad "
      "(a t^2 / 2 = %.5f)\n",
      t, expected_time, fastest, at_ramp_end, 0.5 * v * v / a);
  CHECK(std::abs(t - expected_time) <= 2.0 * dt);
  CHECK(fastest <= v * (1.0 + 1e-12));
  CHECK(largest_change <= a * dt * (1.0 + 1e-9));
  CHECK_NEAR(at_ramp_end, 0.5 * v * v / a, v * dt);
  // it arrives slowed to about one step's change of rate, and there it holds
  CHECK(std::abs(s.rate) <= 1.1 * a * dt);
  s = brio::servo_move(j, s.angle, s.rate, target, dt);
  CHECK(s.angle == target && s.rate == 0.0);
  // a short move never reaches the rate limit: a triangle of 2 sqrt(D / a)
  s = {0.0, 0.0};
  t = 0.0;
  while (s.angle != 1.0 * deg && t < 1.0) {
    s = brio::servo_move(j, s.angle, s.rate, 1.0 * deg, dt);
    t += dt;
  }
  CHECK(std::abs(t - 2.0 * std::sqrt(1.0 * deg / a)) <= 2.0 * dt);
  // reversing while moving: it brakes first, so it passes its start before turning back no faster than a allows
  s = {0.0, 3.0};
  const brio::ServoMotion braking = brio::servo_move(j, s.angle, s.rate, -2.0 * deg, dt);
  CHECK_NEAR(braking.rate, 3.0 - a * dt, 1e-12);
  CHECK(braking.angle > 0.0);
  // the infinite acceleration of the default joint is servo_advance's move, bit for bit
  const brio::TiltJoint instant;
  const brio::ServoMotion m = brio::servo_move(instant, 0.01, 0.0, 0.03, 0.001);
  CHECK(m.angle == brio::servo_advance(instant, 0.01, 0.03, 0.001));
}

}  // namespace

TEST_MAIN("test_board_mechanism")
