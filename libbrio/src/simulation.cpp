#include "brio/simulation.hpp"

#include "brio/error.hpp"
#include "holed_floor.hpp"
#include "number_text.hpp"
#include "nearby_index.hpp"
#include "ode_handles.hpp"
#include "ode_runtime.hpp"
#include "wall_offset.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace brio {

const char* to_string(Event event) noexcept {
  switch (event) {
    case Event::none: return "none";
    case Event::hole: return "hole";
    case Event::goal: return "goal";
    case Event::left_board: return "left_board";
    case Event::unstable: return "unstable";
  }
  return "unknown";
}

namespace {

constexpr double grid_cell = 0.01;     // m
constexpr double grid_margin = 0.002;  // m beyond the ball radius
constexpr int max_contacts_per_pair = 4;

// the adaptive scheme (docs/physics.md): how far a step may carry the ball, and where only the finest step will do
constexpr double adaptive_horizon = 0.01;       // m: walls, hole rims and the goal farther than this are not watched
constexpr double adaptive_fraction = 0.25;      // of the distance to a watched one, the most one step may close it
constexpr double adaptive_travel = 0.001;       // m: the most one step may carry the ball anywhere
constexpr double touching = 1e-4;               // m: a wall this close is in contact
constexpr double resting_contact_speed = 0.01;  // m/s: in contact with a wall, long steps only below this speed
constexpr double resting_depth = 1e-4;          // m: on the floor means sunk into it by at most this (not above it),
constexpr double resting_speed = 5e-3;          // m/s: and |vz| below this (a wall contact this slow does not bounce)
constexpr double rising_depth = 1e-3;           // m: a ball sunk by at most this and rising is being pushed out

void set_rotation(dBodyID body, const Eigen::Matrix3d& R) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[4 * i + j] = R(i, j);
    m[4 * i + 3] = 0.0;
  }
  dBodySetRotation(body, m);
}

Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

// whether two arrays of doubles hold the same bits (a cache key: +0 and -0 differ, a NaN equals itself)
template <std::size_t N>
bool same_bits(const std::array<double, N>& a, const std::array<double, N>& b) {
  return std::memcmp(a.data(), b.data(), N * sizeof(double)) == 0;
}

// the last of N doubles seen, to tell when they change by a bit
template <std::size_t N>
class BitsKey {
public:
  // true (and key kept) when key differs from the last one kept, or none was kept yet
  bool update(const std::array<double, N>& key) {
    if (valid_ && same_bits(key, key_)) return false;
    key_ = key;
    valid_ = true;
    return true;
  }

private:
  std::array<double, N> key_{};
  bool valid_ = false;
};

// a value computed from N doubles, kept until they change by a bit
template <std::size_t N, class T>
class BitsMemo {
public:
  template <class Compute>
  const T& get(const std::array<double, N>& key, Compute&& compute) {
    if (key_.update(key)) value_ = compute();
    return value_;
  }

private:
  BitsKey<N> key_;
  T value_{};
};

}  // namespace

struct Simulation::Impl {
  ModelPtr model;
  const Maze& maze;
  const BoardMechanism& mechanism;
  PhysicsParams params;  // the model's, with the variation applied
  PhysicsVariation variation;

  detail::ThreadingHandle threading;  // declared before the world, so it outlives it
  detail::WorldHandle world;
  detail::JointGroupHandle contacts;
  dBodyID board = nullptr;
  dBodyID ball = nullptr;
  // collision runs in the board frame: the board's geoms never move, a probe sphere stands in for the ball, and
  // the contacts found are turned into the world frame; the board body carries no geoms, so tilting it is cheap
  detail::GeomHandle ball_probe;
  detail::HoledFloorShape floor_shape;
  detail::GeomHandle floor_geom;
  std::vector<detail::GeomHandle> wall_geoms;  // inner walls, then the four frame sides
  std::vector<Wall> wall_shapes;               // the same boxes as walls of the maze, for distances
  detail::NearbyIndex wall_index;
  // walls and holes within the adaptive horizon of a ball centred in each cell
  detail::NearbyIndex reach_walls, reach_holes;
  double plane_acceleration = 0.0;  // m/s^2: twice the most gravity gives a ball rolling on the steepest board
  int softness_steps = 0;           // the step (in time steps) the contact softness was set for; 0: not set
  std::uint64_t solver_steps = 0;
  Eigen::Vector3d pivot;  // rotation centre in board (= world) coordinates
  dSurfaceParameters floor_surface{};
  dSurfaceParameters wall_surface{};
  SimState state;
  std::uint64_t solver_warnings = 0;

  explicit Impl(ModelPtr m)
      : model(std::move(m)), maze(model->maze()), mechanism(model->mechanism()), params(model->physics()) {
    detail::ensure_ode_ready();
    const Vec2 field = maze.field();
    pivot = Eigen::Vector3d(field.x() / 2.0, field.y() / 2.0, 0.0) + mechanism.pivot;

    world.reset(dWorldCreate());
    threading.reset(dThreadingAllocateSelfThreadedImplementation());
    dWorldSetStepThreadingImplementation(world.get(), dThreadingImplementationGetFunctions(threading.get()),
                                         threading.get());
    dWorldSetStepIslandsProcessingMaxThreadCount(world.get(), 1);  // one ball: one island, stepped on this thread
    contacts.reset(dJointGroupCreate(0));
    dWorldSetGravity(world.get(), 0.0, 0.0, -params.gravity);
    dWorldSetERP(world.get(), params.contact_erp);
    dWorldSetCFM(world.get(), params.contact_cfm);
    dWorldSetContactSurfaceLayer(world.get(), params.surface_layer);
    dWorldSetAutoDisableFlag(world.get(), 0);

    board = dBodyCreate(world.get());
    dBodySetKinematic(board);
    dBodySetPosition(board, pivot.x(), pivot.y(), pivot.z());

    ball = dBodyCreate(world.get());
    set_ball_mass();
    ball_probe.reset(dCreateSphere(nullptr, params.ball_radius));

    // the floor: one exact geom with the maze's holes
    const double frame = maze.frame().thickness;
    const Vec2 lo(-frame - params.ball_radius, -frame - params.ball_radius);
    const Vec2 hi(field.x() + frame + params.ball_radius, field.y() + frame + params.ball_radius);
    floor_shape.holes = maze.holes();
    floor_shape.thickness = params.floor_thickness;
    floor_shape.index = detail::NearbyIndex(lo, hi, grid_cell);
    for (std::size_t i = 0; i < floor_shape.holes.size(); ++i) {
      const Hole& h = floor_shape.holes[i];
      const Vec2 extent(h.radius, h.radius);
      floor_shape.index.insert(static_cast<int>(i), h.centre - extent, h.centre + extent);
    }
    floor_geom.reset(detail::create_holed_floor(&floor_shape));
    reach_holes = detail::NearbyIndex(lo, hi, grid_cell);
    for (std::size_t i = 0; i < floor_shape.holes.size(); ++i) {
      const Hole& h = floor_shape.holes[i];
      const Vec2 extent(h.radius + adaptive_horizon, h.radius + adaptive_horizon);
      reach_holes.insert(static_cast<int>(i), h.centre - extent, h.centre + extent);
    }

    // walls and frame sides as boxes; the grid lists those within reach of a ball centred in each cell
    wall_index = detail::NearbyIndex(lo, hi, grid_cell);
    reach_walls = detail::NearbyIndex(lo, hi, grid_cell);
    auto add_box = [&](const Vec2& a, const Vec2& b, double thickness, double height) {
      const Vec2 along = b - a;
      const double length = along.norm();
      dGeomID g = dCreateBox(nullptr, length, thickness, height);
      const Vec2 mid = (a + b) / 2.0;
      dGeomSetPosition(g, mid.x(), mid.y(), height / 2.0);
      dMatrix3 rot;
      dRFromAxisAndAngle(rot, 0.0, 0.0, 1.0, std::atan2(along.y(), along.x()));
      dGeomSetRotation(g, rot);
      Vec2 box_lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
      Vec2 box_hi = -box_lo;
      for (const Vec2& c : wall_corners(Wall{a, b, thickness, height})) {
        box_lo = box_lo.cwiseMin(c);
        box_hi = box_hi.cwiseMax(c);
      }
      const Vec2 reach(params.ball_radius + grid_margin, params.ball_radius + grid_margin);
      wall_index.insert(static_cast<int>(wall_geoms.size()), box_lo - reach, box_hi + reach);
      const Vec2 horizon(params.ball_radius + adaptive_horizon, params.ball_radius + adaptive_horizon);
      reach_walls.insert(static_cast<int>(wall_geoms.size()), box_lo - horizon, box_hi + horizon);
      wall_geoms.emplace_back(g);
      wall_shapes.push_back(Wall{a, b, thickness, height});
    };
    for (const Wall& w : maze.walls()) add_box(w.a, w.b, w.thickness, w.height);
    const double t = frame, fh = maze.frame().height, W = field.x(), D = field.y();
    add_box({-t, -t / 2}, {W + t, -t / 2}, t, fh);
    add_box({-t, D + t / 2}, {W + t, D + t / 2}, t, fh);
    add_box({-t / 2, 0.0}, {-t / 2, D}, t, fh);
    add_box({W + t / 2, 0.0}, {W + t / 2, D}, t, fh);

    const int approx = dContactApprox1;
    set_floor_surface();
    wall_surface.mode = approx | dContactBounce | dContactSoftERP | dContactSoftCFM;
    wall_surface.mu = params.wall_friction;
    wall_surface.bounce = params.wall_restitution;
    wall_surface.bounce_vel = params.bounce_threshold;
    wall_surface.soft_erp = params.contact_erp;
    wall_surface.soft_cfm = params.contact_cfm;

    const double steepest = std::acos(std::cos(std::max(-mechanism.roll.lower, mechanism.roll.upper)) *
                                      std::cos(std::max(-mechanism.pitch.lower, mechanism.pitch.upper)));
    plane_acceleration = 2.0 * params.gravity * std::sin(steepest);

    reset({maze.start(), {0.0, 0.0}}, 0.0, 0.0);
  }

  // the memos below are filled by the stepping code only (never by a const member: a const Simulation may be read
  // from several threads at once)

  // the board's rotation at the state's angles, computed once per pair of angles (a step asks for it three times)
  const Eigen::Matrix3d& rotation() {
    return rotation_memo.get({state.roll, state.pitch},
                             [this] { return board_rotation(mechanism, state.roll, state.pitch); });
  }
  BitsMemo<2, Eigen::Matrix3d> rotation_memo;

  // the board's angular velocity (rad/s, world frame) at the state's angle and joint rates, computed once per triple
  const Eigen::Vector3d& board_rate() {
    return board_rate_memo.get({state.roll, state.roll_rate, state.pitch_rate}, [this] {
      return board_angular_velocity(mechanism, state.roll, state.roll_rate, state.pitch_rate);
    });
  }
  BitsMemo<3, Eigen::Vector3d> board_rate_memo;

  BitsKey<4> placed_at;  // roll, pitch and their rates the board body was last placed at

  // whether the step under way turns the board; if not, its contacts join the ball to the static world and the
  // board body is disabled, so that ODE steps one body instead of two (the same physics: a board at rest is the world)
  bool board_turns() const { return state.roll_rate != 0.0 || state.pitch_rate != 0.0; }

  Eigen::Vector3d to_world(const Eigen::Matrix3d& R, const Eigen::Vector3d& board_point) const {
    return pivot + R * (board_point - pivot);
  }

  // sets the board body to the state's angles and joint rates
  // (nothing to do when the board is where and as fast as it was last placed: the contacts use its position and
  // velocities, which ODE's step leaves as they were, not its rotation matrix)
  void place_board() {
    if (!placed_at.update({state.roll, state.pitch, state.roll_rate, state.pitch_rate})) return;
    set_rotation(board, rotation());
    dBodySetPosition(board, pivot.x(), pivot.y(), pivot.z());
    const Eigen::Vector3d& w = board_rate();
    dBodySetAngularVel(board, w.x(), w.y(), w.z());
    dBodySetLinearVel(board, 0.0, 0.0, 0.0);
  }

  // the ball's orientation lives in the state; ODE's body always starts a step unrotated, so its rotation
  // matrix (and the world inertia made from it) never carries history that a restored state would lack
  void write_ball(const SimState& s) {
    dBodySetPosition(ball, s.ball_position.x(), s.ball_position.y(), s.ball_position.z());
    const dQuaternion identity{1.0, 0.0, 0.0, 0.0};
    dBodySetQuaternion(ball, identity);
    dBodySetLinearVel(ball, s.ball_velocity.x(), s.ball_velocity.y(), s.ball_velocity.z());
    dBodySetAngularVel(ball, s.ball_angular_velocity.x(), s.ball_angular_velocity.y(), s.ball_angular_velocity.z());
  }

  void read_ball() {
    state.ball_position = vec(dBodyGetPosition(ball));
    const dReal* q = dBodyGetQuaternion(ball);
    state.ball_orientation = (Eigen::Quaterniond(q[0], q[1], q[2], q[3]) * state.ball_orientation).normalized();
    const dQuaternion identity{1.0, 0.0, 0.0, 0.0};
    dBodySetQuaternion(ball, identity);
    state.ball_velocity = vec(dBodyGetLinearVel(ball));
    state.ball_angular_velocity = vec(dBodyGetAngularVel(ball));
  }

  void set_ball_mass() {
    dMass mass;
    dMassSetSphere(&mass, params.ball_density, params.ball_radius);
    dBodySetMass(ball, &mass);
  }

  void set_floor_surface() {
    const int approx = dContactApprox1;
    floor_surface = dSurfaceParameters{};
    floor_surface.mode = approx | dContactSoftERP | dContactSoftCFM;
    floor_surface.mu = params.floor_friction;
    if (params.rolling_resistance > 0.0) {
      floor_surface.mode |= dContactRolling;
      floor_surface.rho = params.rolling_resistance * params.ball_radius;
      floor_surface.rho2 = floor_surface.rho;
      floor_surface.rhoN = floor_surface.rho;
    }
    floor_surface.soft_erp = params.contact_erp;
    floor_surface.soft_cfm = params.contact_cfm;
    softness_steps = 0;
  }

  // contact ERP and CFM for a step of n time steps: the spring and damper that ERP and CFM make at one time step,
  // kept whatever the step (ODE's ERP = h kp / (h kp + kd), CFM = 1 / (h kp + kd)), so a resting ball does not
  // jitter when the step changes
  void set_contact_softness(int n) {
    double erp = params.contact_erp, cfm = params.contact_cfm;
    if (n > 1 && cfm > 0.0) {
      const double kp = erp / (params.time_step * cfm), kd = (1.0 - erp) / cfm;
      const double h = n * params.time_step;
      erp = h * kp / (h * kp + kd);
      cfm = 1.0 / (h * kp + kd);
    }
    floor_surface.soft_erp = wall_surface.soft_erp = erp;
    floor_surface.soft_cfm = wall_surface.soft_cfm = cfm;
    dWorldSetERP(world.get(), erp);
    dWorldSetCFM(world.get(), cfm);
    softness_steps = n;
  }

  // the next step's length in time steps, at most limit: 1 under the fixed scheme, while a servo moves, while the
  // ball lands or sinks into the floor (not while it rises out of it), is over a hole or the goal, or touches a wall
  // faster than resting_contact_speed or pressing into it faster than a contact that does not bounce; else the
  // longest step that closes no watched gap (wall, hole rim, goal, the floor below a hop) by more than
  // adaptive_fraction of it and carries the ball no farther than adaptive_travel, at its velocity plus twice the
  // steepest board's acceleration
  int choose_steps(std::uint64_t limit) {
    const int most = params.max_steps_per_step();
    if (most <= 1 || limit <= 1) return 1;
    if (state.roll != state.roll_command || state.pitch != state.pitch_command) return 1;
    const BallOnBoard& b = ball_on_board();
    const double r = params.ball_radius;
    // on the floor (sunk into it by at most resting_depth: a resting ball sits up to the surface layer deep, and
    // barely moving up or down), rising out of it (pushed out by the contact after a tilt lifted the floor into the
    // ball; the rise counts as travel), or in a hop's free flight above it, whose landing is watched as a gap below
    const double dz = b.position.z() - r, vz = b.velocity.z();
    const bool resting = dz <= 0.0 && dz >= -resting_depth && std::abs(vz) <= resting_speed;
    const bool rising = dz <= 0.0 && dz >= -rising_depth && vz > 0.0;
    const bool flying = dz > 0.0 && dz < adaptive_horizon;
    if (!resting && !rising && !flying) return 1;
    const Vec2 p(b.position.x(), b.position.y()), v(b.velocity.x(), b.velocity.y());
    // each watched gap (m) with the ball's speed towards it (m/s)
    std::array<std::pair<double, double>, 16> gaps;
    std::size_t n_gaps = 0;
    auto watch = [&](double gap, const Vec2& away) {  // false when there are more than it can watch
      if (n_gaps == gaps.size()) return false;
      const double norm = away.norm();
      gaps[n_gaps++] = {gap, norm > 0.0 ? std::max(0.0, -v.dot(away) / norm) : v.norm()};
      return true;
    };
    for (int id : reach_walls.near(p)) {
      const detail::WallOffset o = detail::wall_offset(wall_shapes[static_cast<std::size_t>(id)], p);
      const Vec2 off = o.vector();
      const double distance = off.norm(), gap = distance - r;
      if (gap > adaptive_horizon) continue;
      if (gap <= touching) {
        // in contact: a resting or sliding contact may take long steps, an impact may not
        const double into = distance > 0.0 ? -v.dot(off) / distance : v.norm();
        if (into > params.bounce_threshold || v.norm() > resting_contact_speed) return 1;
        continue;
      }
      if (!watch(gap, off)) return 1;
    }
    for (int id : reach_holes.near(p)) {
      const Hole& h = floor_shape.holes[static_cast<std::size_t>(id)];
      const double gap = (p - h.centre).norm() - h.radius;
      if (gap <= touching) return 1;
      if (gap <= adaptive_horizon && !watch(gap, p - h.centre)) return 1;
    }
    if (maze.goal()) {
      const double gap = (p - maze.goal()->centre).norm() - maze.goal()->radius;
      if (gap <= touching) return 1;
      if (gap <= adaptive_horizon && !watch(gap, p - maze.goal()->centre)) return 1;
    }
    const double speed = rising ? std::hypot(v.norm(), vz) : v.norm();
    int n = static_cast<int>(std::min<std::uint64_t>(static_cast<std::uint64_t>(most), limit));
    for (; n > 1; --n) {
      const double h = n * params.time_step;
      const double drift = 0.5 * plane_acceleration * h * h;
      bool ok = speed * h + drift <= adaptive_travel;
      // falling at most adaptive_fraction of the height (free flight: the fall under g from the height now)
      if (flying) ok = ok && 0.5 * params.gravity * h * h - vz * h <= adaptive_fraction * dz;
      for (std::size_t i = 0; ok && i < n_gaps; ++i) {
        ok = gaps[i].second * h + drift <= adaptive_fraction * gaps[i].first;
      }
      if (ok) break;
    }
    return n;
  }

  void set_variation(const PhysicsVariation& v) {
    if (!std::isfinite(v.friction) || !std::isfinite(v.density) || v.friction <= 0.0 || v.density <= 0.0) {
      throw Error("physics variation: the friction and density factors must be finite and > 0");
    }
    PhysicsParams p = model->physics();
    p.floor_friction *= v.friction;
    p.rolling_resistance *= v.friction;
    p.ball_density *= v.density;
    p.validate();
    params = p;
    variation = v;
    set_ball_mass();
    set_floor_surface();
  }

  void reset(const BallStart& start, double roll, double pitch) {
    if (!start.position.allFinite() || !start.velocity.allFinite()) {
      throw Error("ball start position and velocity must be finite");
    }
    for (std::size_t i = 0; i < maze.walls().size(); ++i) {
      if (distance_to_wall(maze.walls()[i], start.position) < params.ball_radius) {
        throw Error("a ball of radius " + detail::number_text(params.ball_radius) + " m at " +
                    detail::point_text(start.position) + " overlaps wall " + std::to_string(i + 1));
      }
    }
    for (std::size_t i = 0; i < maze.holes().size(); ++i) {
      if ((start.position - maze.holes()[i].centre).norm() <= maze.holes()[i].radius) {
        throw Error("a ball at " + detail::point_text(start.position) + " lies inside hole " + std::to_string(i + 1));
      }
    }
    const Vec2 f = maze.field();
    const double r = params.ball_radius;
    if (start.position.x() < r || start.position.y() < r || start.position.x() > f.x() - r ||
        start.position.y() > f.y() - r) {
      throw Error("a ball of radius " + detail::number_text(r) + " m at " + detail::point_text(start.position) +
                  " overlaps the frame of the playing field");
    }
    state = SimState{};
    state.roll = state.roll_command = clamp_to_limits(mechanism.roll, roll);
    state.pitch = state.pitch_command = clamp_to_limits(mechanism.pitch, pitch);
    const Eigen::Matrix3d& R = rotation();
    state.ball_position = to_world(R, {start.position.x(), start.position.y(), r});
    state.ball_velocity = R * Eigen::Vector3d(start.velocity.x(), start.velocity.y(), 0.0);
    const Eigen::Vector3d up = R.col(2);
    state.ball_angular_velocity = up.cross(state.ball_velocity) / r;
    write_ball(state);
    place_board();
  }

  // contacts of the probe (at the ball's place in the board frame) with one board geom, joined in the world frame;
  // returns how many
  int collide_ball_with(dGeomID geom, const dSurfaceParameters& surface, const Eigen::Matrix3d& R) {
    std::array<dContactGeom, max_contacts_per_pair> found;
    const int n = dCollide(geom, ball_probe.get(), max_contacts_per_pair, found.data(), sizeof(dContactGeom));
    for (int i = 0; i < n; ++i) {
      dContact contact{};
      contact.surface = surface;
      contact.geom = found[static_cast<std::size_t>(i)];
      const Eigen::Vector3d p = to_world(R, vec(contact.geom.pos));
      const Eigen::Vector3d normal = R * vec(contact.geom.normal);
      for (int k = 0; k < 3; ++k) {
        contact.geom.pos[k] = p[k];
        contact.geom.normal[k] = normal[k];
      }
      dJointID j = dJointCreateContact(world.get(), contacts.get(), &contact);
      dJointAttach(j, board_turns() ? board : nullptr, ball);
    }
    return n;
  }

  // the ball in the board frame, given the board's rotation R and angular velocity w
  BallOnBoard ball_on_board(const Eigen::Matrix3d& R, const Eigen::Vector3d& w) const {
    const Eigen::Vector3d rel = state.ball_position - pivot;
    BallOnBoard out;
    out.position = pivot + R.transpose() * rel;
    out.velocity = R.transpose() * (state.ball_velocity - w.cross(rel));
    return out;
  }

  // the same, computed once per state (a step asks for it twice: its event, the next step's size)
  const BallOnBoard& ball_on_board() {
    const Eigen::Vector3d &x = state.ball_position, &v = state.ball_velocity;
    return ball_memo.get(
        {x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), state.roll, state.pitch, state.roll_rate, state.pitch_rate},
        [&] { return ball_on_board(rotation(), board_rate()); });
  }
  BitsMemo<10, BallOnBoard> ball_memo;

  void detect_event() {
    const bool finite = state.ball_position.allFinite() && state.ball_velocity.allFinite() &&
                        state.ball_angular_velocity.allFinite() && state.ball_orientation.coeffs().allFinite();
    if (!finite || state.ball_velocity.norm() > params.max_speed) {
      state.event = Event::unstable;
      return;
    }
    const BallOnBoard& b = ball_on_board();
    const Vec2 xy(b.position.x(), b.position.y());
    const Vec2 f = maze.field();
    const double t = maze.frame().thickness;
    if (xy.x() < -t || xy.y() < -t || xy.x() > f.x() + t || xy.y() > f.y() + t || b.position.z() < -0.05 ||
        b.position.z() > 0.1) {
      state.event = Event::left_board;
      return;
    }
    if (b.position.z() < 0.0) {
      // the centre is below the floor surface: only a hole lets it get there, and no contact can lift it out
      state.hole = detail::hole_under(floor_shape, xy);
      state.event = state.hole >= 0 ? Event::hole : Event::unstable;
      return;
    }
    if (maze.goal() && (xy - maze.goal()->centre).norm() <= maze.goal()->radius) state.event = Event::goal;
  }

  // one solver step of n time steps
  Event step(int n) {
    if (state.event != Event::none) return state.event;
    const SimState before = state;
    const double dt = n * params.time_step;
    if (n != softness_steps) set_contact_softness(n);
    const ServoMotion roll_next = servo_move(mechanism.roll, state.roll, state.roll_rate, state.roll_command, dt);
    const ServoMotion pitch_next = servo_move(mechanism.pitch, state.pitch, state.pitch_rate, state.pitch_command, dt);
    state.roll_rate = roll_next.rate;
    state.pitch_rate = pitch_next.rate;
    place_board();
    if (board_turns()) {
      dBodyEnable(board);
    } else {
      dBodyDisable(board);
    }

    // contacts against the floor and the walls near the ball, found in the board frame
    const Eigen::Matrix3d& R = rotation();
    const Eigen::Vector3d local = pivot + R.transpose() * (state.ball_position - pivot);
    dGeomSetPosition(ball_probe.get(), local.x(), local.y(), local.z());
    collide_ball_with(floor_geom.get(), floor_surface, R);
    int wall_contacts = 0;
    for (int id : wall_index.near({local.x(), local.y()})) {
      wall_contacts += collide_ball_with(wall_geoms[static_cast<std::size_t>(id)].get(), wall_surface, R);
    }
    const std::uint64_t messages_before = detail::ode_message_count();
    dWorldStep(world.get(), dt);
    ++solver_steps;
    solver_warnings += detail::ode_message_count() - messages_before;
    dJointGroupEmpty(contacts.get());

    if (n > 1 && wall_contacts == 0) {
      // ODE moves the body by h times its new velocity; under the steady acceleration of a long step, n steps of
      // one time step would have moved it (h - time step) / 2 times the change of velocity less: take that back,
      // so that a long step lands where the fixed steps would (a wall's push is no steady acceleration)
      const dReal* v = dBodyGetLinearVel(ball);
      const dReal* x = dBodyGetPosition(ball);
      const Eigen::Vector3d back = 0.5 * (dt - params.time_step) * (vec(v) - before.ball_velocity);
      dBodySetPosition(ball, x[0] - back.x(), x[1] - back.y(), x[2] - back.z());
    }
    state.roll = roll_next.angle;
    state.pitch = pitch_next.angle;
    state.steps = before.steps + static_cast<std::uint64_t>(n);
    state.time = static_cast<double>(state.steps) * params.time_step;
    read_ball();
    detect_event();
    if (state.event == Event::unstable) {
      // keep the last good state so nothing non-finite reaches the caller
      const Event e = state.event;
      state = before;
      state.event = e;
      write_ball(state);
      place_board();
    }
    return state.event;
  }
};

namespace {

ModelPtr require(ModelPtr model) {
  if (!model) throw Error("simulation: no model");
  return model;
}

}  // namespace

Simulation::Simulation(ModelPtr model) : impl_(std::make_unique<Impl>(require(std::move(model)))) {}
Simulation::Simulation(const Maze& maze, const BoardMechanism& mechanism, const PhysicsParams& params)
    : Simulation(make_model(maze, mechanism, params)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::reset(const BallStart& ball, double roll, double pitch) { impl_->reset(ball, roll, pitch); }

void Simulation::command(double roll, double pitch) {
  if (!std::isfinite(roll) || !std::isfinite(pitch)) throw Error("commanded board angles must be finite");
  impl_->state.roll_command = clamp_to_limits(impl_->mechanism.roll, roll);
  impl_->state.pitch_command = clamp_to_limits(impl_->mechanism.pitch, pitch);
}

Event Simulation::step() { return impl_->step(1); }

Event Simulation::step_at_most(std::uint64_t steps) {
  if (steps < 1) throw Error("step_at_most: at least one time step, got 0");
  return impl_->step(impl_->choose_steps(steps));
}

Event Simulation::run_for(double seconds) {
  const auto steps = static_cast<std::uint64_t>(std::llround(seconds / impl_->params.time_step));
  const std::uint64_t end = impl_->state.steps + steps;
  while (impl_->state.steps < end) {
    if (step_at_most(end - impl_->state.steps) != Event::none) break;
  }
  return impl_->state.event;
}

const SimState& Simulation::state() const noexcept { return impl_->state; }

void Simulation::set_state(const SimState& s) {
  impl_->state = s;
  impl_->write_ball(s);
  impl_->place_board();
}

BallOnBoard Simulation::ball() const {
  const SimState& s = impl_->state;
  return impl_->ball_on_board(board_rotation(impl_->mechanism, s.roll, s.pitch),
                              board_angular_velocity(impl_->mechanism, s.roll, s.roll_rate, s.pitch_rate));
}

double Simulation::ball_energy() const {
  const auto& s = impl_->state;
  const double m = impl_->params.ball_mass();
  const double r = impl_->params.ball_radius;
  const double inertia = 0.4 * m * r * r;
  return 0.5 * m * s.ball_velocity.squaredNorm() + 0.5 * inertia * s.ball_angular_velocity.squaredNorm() +
         m * impl_->params.gravity * s.ball_position.z();
}

std::uint64_t Simulation::solver_warnings() const noexcept { return impl_->solver_warnings; }
std::uint64_t Simulation::solver_steps() const noexcept { return impl_->solver_steps; }

void Simulation::set_variation(const PhysicsVariation& variation) { impl_->set_variation(variation); }
const PhysicsVariation& Simulation::variation() const noexcept { return impl_->variation; }
const ModelPtr& Simulation::model() const noexcept { return impl_->model; }
const Maze& Simulation::maze() const noexcept { return impl_->maze; }
const BoardMechanism& Simulation::mechanism() const noexcept { return impl_->mechanism; }
const PhysicsParams& Simulation::params() const noexcept { return impl_->params; }

}  // namespace brio
