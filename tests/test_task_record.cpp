// a trained agent's task record (apps/learning/task_record.hpp) is input like a flag: crafted values with a valid
// checksum are refused with the bounds of the flag, URDF or PhysicsParams field they stand for, naming the file
#include "check.hpp"

#include "default_sets.hpp"
#include "learning_errors.hpp"
#include "task_record.hpp"

#include <brio/data_files.hpp>
#include <qcon/agent_file.hpp>

#include <filesystem>
#include <string>
#include <unistd.h>

using namespace brio::learning;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("brio_test_task_record_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

// a freshly initialised two-holes agent saved with its record, the value of key replaced (the checksum is the
// writer's, so valid); value empty: the record as written
std::filesystem::path crafted_agent(const std::string& key, const std::string& value) {
  const RunSpec spec = default_run_spec(TaskKind::two_holes, Learner::lasting);
  const brio::Maze maze = brio::load_maze_by_name(spec.maze);
  const brio::BoardMechanism mechanism = brio::load_board_mechanism(brio::default_board_urdf_path());
  const qcon::QconAgent agent(run_agent_config(spec, mechanism), 1);
  qcon::AgentMetadata metadata = to_metadata(make_task_record(spec, maze, mechanism));
  bool found = value.empty();
  for (auto& [k, v] : metadata) {
    if (k == key) {
      v = value;
      found = true;
    }
  }
  CHECK(found);
  const auto path = scratch("crafted.qcon");
  qcon::save_agent(agent, path, metadata);
  return path;
}

// the error of loading the agent with key set to value, empty when it loads
std::string load_error(const std::string& key, const std::string& value) {
  const auto path = crafted_agent(key, value);
  try {
    (void)load_replay_agent(path, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

void expect_refused(const std::string& key, const std::string& value, const std::string& phrase) {
  const std::string error = load_error(key, value);
  const bool names_file = error.find("crafted.qcon: the task record holds a value") != std::string::npos;
  const bool says_why = error.find(phrase) != std::string::npos;
  if (!names_file || !says_why) {
    std::fprintf(stderr, "%s=%s: expected the file and '%s', got '%s'\n", key.c_str(), value.c_str(), phrase.c_str(),
                 error.c_str());
  }
  CHECK(names_file && says_why);
}

}  // namespace

TEST_CASE(a_written_record_loads) { CHECK(load_error("", "").empty()); }

// the crafted records of the hostile run (issue 41): hours of play or nonsense physics behind a valid checksum
TEST_CASE(counts_keep_the_flags_bounds) {
  expect_refused("brio.run.max_steps", "2000000000", "steps: expected 1 to 1000000, got 2000000000");
  expect_refused("brio.run.max_steps", "0", "steps: expected 1 to 1000000");
  expect_refused("brio.run.max_trials", "-5", "trials: expected 1 to 1000000");
  expect_refused("brio.run.evaluation_starts", "100000", "evaluation starts: expected 1 to 1000");
  expect_refused("brio.run.evaluate_every", "0", "evaluate every: expected 1 to 1000000");
  expect_refused("brio.run.evaluation_span", "0", "evaluation span: expected a share in (0, 1]");
  expect_refused("brio.run.stable_window", "-1", "stable window: expected 0 to 1000000");
}

TEST_CASE(physics_keeps_its_bounds) {
  // 1e9 solver steps per simulated second
  expect_refused("brio.physics.time_step", "1e-9", "time_step = 1e-09 s is finer than 1e-05 s");
  expect_refused("brio.physics.time_step", "0.5", "time_step = 0.5 is out of range (0, 0.02]");
  expect_refused("brio.physics.gravity", "-9.81", "gravity = -9.81 is out of range");
  expect_refused("brio.task.realism.observation_noise", "1e300", "observation_noise must be in [0, 10]");
  expect_refused("brio.task.action_period", "0", "action_period must be in (0, 10] s");
}

TEST_CASE(the_mechanism_keeps_the_urdfs_bounds) {
  expect_refused("brio.mechanism.roll.upper", "100", "joint 'roll': limits beyond +-0.5 rad");
  expect_refused("brio.mechanism.pitch.lower", "0.01", "lower <= 0 <= upper");
  expect_refused("brio.mechanism.pitch.max_velocity", "1e9", "(the servo rate, rad/s) must be in (0, 100]");
  expect_refused("brio.mechanism.roll.axis.z", "1", "joint 'roll': <axis> must be a unit vector");
  expect_refused("brio.mechanism.pivot.z", "5", "joint origins must be finite and within 1 m");
}

TEST_CASE(a_servos_acceleration_is_recorded) {
  const RunSpec spec = default_run_spec(TaskKind::two_holes, Learner::lasting);
  const brio::Maze maze = brio::load_maze_by_name(spec.maze);
  // the thesis's instant servo writes no acceleration (records stay as they were); the real board's does
  const brio::BoardMechanism thesis = brio::load_board_mechanism(brio::default_board_urdf_path());
  bool written = false;
  for (const auto& [k, v] : to_metadata(make_task_record(spec, maze, thesis))) {
    written = written || k.find("max_acceleration") != std::string::npos;
  }
  CHECK(!written);
  const brio::BoardMechanism real = brio::load_board_mechanism(brio::resolve_mechanism_path("real"));
  const qcon::AgentMetadata metadata = to_metadata(make_task_record(spec, maze, real));
  const auto back = from_metadata(metadata, "real.qcon");
  CHECK(back.has_value());
  CHECK_NEAR(back->mechanism.roll.max_acceleration, 100.0, 0.0);
  CHECK_NEAR(back->mechanism.pitch.max_acceleration, 100.0, 0.0);
  CHECK_NEAR(back->mechanism.pitch.upper, real.pitch.upper, 0.0);
  // a crafted zero acceleration is refused as the URDF would refuse it
  qcon::AgentMetadata crafted = metadata;
  for (auto& [k, v] : crafted) {
    if (k == "brio.mechanism.roll.max_acceleration") v = "0";
  }
  std::string error;
  try {
    (void)from_metadata(crafted, "crafted.qcon");
  } catch (const InputError& e) {
    error = e.what();
  }
  std::printf("%s\n", error.c_str());
  CHECK(error.find("crafted.qcon: the task record holds a value") != std::string::npos);
  CHECK(error.find("<brio_servo acceleration> (rad/s^2) must be in (0, 100000], got 0") != std::string::npos);
}

TEST_MAIN("test_task_record")
