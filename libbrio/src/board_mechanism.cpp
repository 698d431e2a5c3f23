#include "brio/board_mechanism.hpp"

#include "brio/error.hpp"
#include "file_io.hpp"
#include "number_text.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <console_bridge/console.h>
#include <mutex>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

namespace brio {
namespace {

constexpr std::size_t max_urdf_bytes = 1 << 20;
constexpr double max_tilt = 0.5;  // rad, sanity bound on joint limits

// collects urdfdom's console messages so they become part of our error instead of stray stderr lines
class CapturingHandler : public console_bridge::OutputHandler {
public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

std::mutex console_mutex;

// what is wrong with a joint, in the URDF's terms (empty: nothing); the URDF reader and validate_mechanism share it
std::string joint_problem(const TiltJoint& j) {
  if (!j.axis.allFinite() || std::abs(j.axis.norm() - 1.0) > 1e-9) return "<axis> must be a unit vector";
  if (std::abs(j.axis.z()) > 1e-6) return "<axis> must be horizontal (z = 0) to tilt the board";
  if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || !(j.lower <= 0.0 && 0.0 <= j.upper) ||
      !(j.lower < j.upper)) {
    return "<limit lower upper> must be finite with lower <= 0 <= upper and lower < upper";
  }
  if (j.upper > max_tilt || j.lower < -max_tilt) return "limits beyond +-0.5 rad (28.6 deg) are not a labyrinth";
  if (!std::isfinite(j.max_velocity) || j.max_velocity <= 0.0 || j.max_velocity > max_servo_rate) {
    return "<limit velocity> (the servo rate, rad/s) must be in (0, " + detail::number_text(max_servo_rate) +
           "], got " + detail::number_text(j.max_velocity);
  }
  if (!std::isinf(j.max_acceleration) && !(j.max_acceleration > 0.0 && j.max_acceleration <= max_servo_acceleration)) {
    return "<brio_servo acceleration> (rad/s^2) must be in (0, " +
           std::to_string(static_cast<long long>(max_servo_acceleration)) + "], got " +
           detail::number_text(j.max_acceleration);
  }
  return {};
}

// what is wrong with the two joints together and the pivot (empty: nothing)
std::string mechanism_problem(const BoardMechanism& m) {
  if (std::abs(m.roll.axis.dot(m.pitch.axis)) > 0.999)
    return "the axes of joints 'roll' and 'pitch' must not be parallel";
  if (!m.pivot.allFinite() || m.pivot.norm() > 1.0) return "joint origins must be finite and within 1 m";
  return {};
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw ParseError(source + ": error: " + what, source, 0, 0);
}

[[noreturn]] void fail_at(const std::string& source, int line, const std::string& what) {
  throw ParseError(source + ":" + std::to_string(line) + ": error: " + what, source, line, 0);
}

// brio's extension of URDF, which has no acceleration limits: <brio_servo acceleration="A"/> inside a joint gives
// its servo's acceleration (rad/s^2); none: the rate is reached at once. Read into the joints of m that it names.
void read_servo_accelerations(const std::string& xml, const std::string& source, BoardMechanism& m) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot) return;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* joint_name = j->Attribute("name");
    TiltJoint* joint = !joint_name                  ? nullptr
                       : m.roll.name == joint_name  ? &m.roll
                       : m.pitch.name == joint_name ? &m.pitch
                                                    : nullptr;
    const TiXmlElement* servo = joint ? j->FirstChildElement("brio_servo") : nullptr;
    if (!servo) continue;
    const std::string where = "joint '" + joint->name + "': <brio_servo";
    if (servo->NextSiblingElement("brio_servo")) fail_at(source, servo->Row(), where + "> is given twice");
    const char* text = servo->Attribute("acceleration");
    if (!text) fail_at(source, servo->Row(), where + "> needs an acceleration attribute (rad/s^2)");
    const std::string t(text);
    double a = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), a);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(a) || a <= 0.0 ||
        a > max_servo_acceleration) {
      fail_at(source, servo->Row(),
              where + " acceleration> (rad/s^2) must be a number in (0, " +
                  std::to_string(static_cast<long long>(max_servo_acceleration)) + "], got '" + t + "'");
    }
    joint->max_acceleration = a;
  }
}

TiltJoint read_joint(const urdf::ModelInterface& model, const std::string& name, const std::string& source) {
  const auto joint = model.getJoint(name);
  if (!joint) fail(source, "no joint named '" + name + "' (expected revolute joints 'roll' and 'pitch')");
  const std::string where = "joint '" + name + "'";
  if (joint->type != urdf::Joint::REVOLUTE) fail(source, where + " must be of type revolute");
  if (!joint->limits) fail(source, where + " has no <limit> element");
  const auto& o = joint->parent_to_joint_origin_transform.rotation;
  double roll = 0, pitch = 0, yaw = 0;
  o.getRPY(roll, pitch, yaw);
  if (std::abs(roll) > 1e-12 || std::abs(pitch) > 1e-12 || std::abs(yaw) > 1e-12) {
    fail(source, where + ": a rotated <origin> (rpy) is not supported; express the axis in <axis> instead");
  }
  TiltJoint out;
  out.name = name;
  const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-9) fail(source, where + ": <axis> must be a non-zero vector");
  out.axis = axis.normalized();
  out.lower = joint->limits->lower;
  out.upper = joint->limits->upper;
  out.max_velocity = joint->limits->velocity;
  if (const std::string problem = joint_problem(out); !problem.empty()) fail(source, where + ": " + problem);
  return out;
}

Eigen::Vector3d origin_of(const urdf::ModelInterface& model, const std::string& name) {
  const auto& p = model.getJoint(name)->parent_to_joint_origin_transform.position;
  return {p.x, p.y, p.z};
}

}  // namespace

BoardMechanism parse_board_urdf(const std::string& xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    std::lock_guard lock(console_mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.messages += e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    messages = handler.messages;
  }
  if (!model) fail(source, "not a valid URDF" + (messages.empty() ? std::string() : ": " + messages));
  BoardMechanism out;
  out.roll = read_joint(*model, "roll", source);
  out.pitch = read_joint(*model, "pitch", source);
  read_servo_accelerations(xml, source, out);
  const auto roll = model->getJoint("roll");
  const auto pitch = model->getJoint("pitch");
  if (roll->child_link_name != pitch->parent_link_name) {
    fail(source, "joint 'pitch' must hang from the child link of joint 'roll' (" + roll->child_link_name + ")");
  }
  out.pivot = origin_of(*model, "roll") + origin_of(*model, "pitch");
  if (const std::string problem = mechanism_problem(out); !problem.empty()) fail(source, problem);
  return out;
}

BoardMechanism load_board_mechanism(const std::filesystem::path& path) {
  return parse_board_urdf(detail::read_file(path, max_urdf_bytes), path.string());
}

void validate_mechanism(const BoardMechanism& mechanism) {
  for (const TiltJoint* j : {&mechanism.roll, &mechanism.pitch}) {
    if (const std::string problem = joint_problem(*j); !problem.empty()) {
      throw Error("mechanism: joint '" + j->name + "': " + problem);
    }
  }
  if (const std::string problem = mechanism_problem(mechanism); !problem.empty()) {
    throw Error("mechanism: " + problem);
  }
}

double clamp_to_limits(const TiltJoint& joint, double angle) { return std::clamp(angle, joint.lower, joint.upper); }

double servo_advance(const TiltJoint& joint, double angle, double command, double dt) {
  const double target = clamp_to_limits(joint, command);
  const double reach = joint.max_velocity * dt;
  // within rounding of one step's reach the servo arrives exactly, so repeated steps do not fall short by ulps
  if (std::abs(target - angle) <= reach * (1.0 + 1e-9)) return target;
  return angle + std::clamp(target - angle, -reach, reach);
}

ServoMotion servo_move(const TiltJoint& joint, double angle, double rate, double command, double dt) {
  if (std::isinf(joint.max_acceleration)) {
    const double next = servo_advance(joint, angle, command, dt);
    return {next, (next - angle) / dt};
  }
  const double target = clamp_to_limits(joint, command);
  const double gap = target - angle;
  // at its command it holds (arriving, it slowed to within one or two steps' change of rate)
  if (gap == 0.0) return {target, 0.0};
  // the fastest rate from which braking by a dt a step (each step moving by its new rate times dt) still stops at
  // the target, r^2 / 2a + r dt / 2 = |gap|, reached within this step's change of rate
  const double a = joint.max_acceleration;
  const double brake = a * dt / 2.0;
  const double stopping =
      std::copysign(std::min(joint.max_velocity, std::sqrt(brake * brake + 2.0 * a * std::abs(gap)) - brake), gap);
  const double next_rate = rate + std::clamp(stopping - rate, -a * dt, a * dt);
  // a step that would carry it past the target while slowing towards it lands on the target
  if (std::signbit(next_rate) == std::signbit(gap) && std::abs(next_rate * dt) >= std::abs(gap) &&
      std::abs(stopping) <= std::abs(next_rate)) {
    return {target, gap / dt};
  }
  double next = angle + next_rate * dt;
  // the joint's end stops hold it
  if (next < joint.lower || next > joint.upper) {
    next = clamp_to_limits(joint, next);
    return {next, (next - angle) / dt};
  }
  return {next, next_rate};
}

Eigen::Matrix3d board_rotation(const BoardMechanism& m, double roll, double pitch) {
  return (Eigen::AngleAxisd(roll, m.roll.axis) * Eigen::AngleAxisd(pitch, m.pitch.axis)).toRotationMatrix();
}

Eigen::Vector3d board_angular_velocity(const BoardMechanism& m, double roll, double roll_rate, double pitch_rate) {
  return roll_rate * m.roll.axis + pitch_rate * (Eigen::AngleAxisd(roll, m.roll.axis) * m.pitch.axis);
}

}  // namespace brio
