#include "window_app.hpp"

#include "font_atlas.hpp"
#include "frame_sources.hpp"
#include "gl_renderer.hpp"
#include "maze_editor.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include "file_io.hpp"
#include "output_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <optional>

namespace brio::view {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

enum class Mode { look, play, agent, trace, edit };

enum class Tool { wall, hole, select, start, goal, waypoint, area, subgoal };

const char* tool_name(Tool t) {
  switch (t) {
    case Tool::wall: return "1 wall cells";
    case Tool::hole: return "2 hole cells";
    case Tool::select: return "3 select / drag";
    case Tool::start: return "4 start";
    case Tool::goal: return "5 goal";
    case Tool::waypoint: return "6 path waypoint";
    case Tool::area: return "7 area (drag a rectangle)";
    case Tool::subgoal: return "8 subgoal of the selected area";
  }
  return "";
}

const char* pick_name(Pick::Kind k) {
  switch (k) {
    case Pick::Kind::wall: return "wall";
    case Pick::Kind::hole: return "hole";
    case Pick::Kind::start: return "start";
    case Pick::Kind::goal: return "goal";
    case Pick::Kind::waypoint: return "waypoint";
    case Pick::Kind::area: return "area";
    case Pick::Kind::none: return "nothing";
  }
  return "";
}

// everything the window's callbacks change
struct App {
  const ViewSession& session;
  const ViewOptions& options;
  Mode mode = Mode::look;
  OrbitCamera camera, home;
  GlRenderer* renderer = nullptr;
  int width = 0, height = 0;          // framebuffer (px)
  double cursor_x = 0, cursor_y = 0;  // window coordinates
  double scale_x = 1, scale_y = 1;    // framebuffer px per window unit
  bool orbiting = false, tilting = false, painting = false;
  double press_x = 0, press_y = 0;
  double press_roll = 0, press_pitch = 0;
  bool paused = false;
  double speed = 1.0;
  double clock = 0.0;  // playback time of an agent or trace (s)
  long long frames = 0;
  std::vector<std::string> events;

  std::optional<HumanGame> game;
  std::shared_ptr<AgentEpisode> agent;
  std::shared_ptr<TraceReplay> trace;
  std::optional<FrameSource> source;
  std::optional<MazeEditor> editor;
  Tool tool = Tool::wall;
  Pick selected;
  std::optional<Vec2> drag_from;  // editor: where a drag began (m, board frame)
  std::string message;            // editor: the last edit's outcome
  int last_episode = -1;

  App(const ViewSession& s, const ViewOptions& o) : session(s), options(o) {}

  // the floor point (m, board frame, board level) under the cursor, if the ray meets the floor plane
  std::optional<Vec2> floor_under_cursor() const {
    const auto [origin, direction] = camera.ray(cursor_x * scale_x, cursor_y * scale_y, width, height);
    if (std::abs(direction.z()) < 1e-9) return std::nullopt;
    const double t = -origin.z() / direction.z();
    if (t <= 0.0) return std::nullopt;
    const Eigen::Vector3d p = origin + t * direction;
    return Vec2(p.x(), p.y());
  }

  void note(const EditResult& r, const std::string& done) {
    message = r ? *r : done;
    if (r) events.push_back(*r);
    renderer->set_maze(editor->maze());
  }

  void apply_tool(const Vec2& p, bool free) {
    MazeEditor& e = *editor;
    if (free && tool == Tool::wall) {
      drag_from = p;  // a free wall from here to where the button is released
      return;
    }
    if (free && tool == Tool::hole) {
      note(e.add_hole(p, 0.0075), "hole placed");
      return;
    }
    switch (tool) {
      case Tool::wall: {
        const auto [c, r] = e.cell_at(p);
        note(e.toggle_wall_cell(c, r), "wall cell toggled");
        break;
      }
      case Tool::hole: {
        const auto [c, r] = e.cell_at(p);
        note(e.toggle_hole_cell(c, r), "hole toggled");
        break;
      }
      case Tool::select:
        selected = e.pick(p);
        message = std::string("selected ") + pick_name(selected.kind) +
                  (selected.kind == Pick::Kind::none || selected.kind == Pick::Kind::start ||
                           selected.kind == Pick::Kind::goal
                       ? ""
                       : " " + std::to_string(selected.index + 1));
        drag_from = p;
        break;
      case Tool::start: note(e.set_start(p), "start set"); break;
      case Tool::goal: note(e.set_goal(p), "goal set"); break;
      case Tool::waypoint: note(e.add_waypoint(p), "waypoint added"); break;
      case Tool::area: drag_from = p; break;
      case Tool::subgoal:
        if (selected.kind != Pick::Kind::area) {
          message = "select an area first (tool 3)";
        } else {
          note(e.set_subgoal(selected.index, p), "subgoal set");
        }
        break;
    }
  }

  void finish_drag(const Vec2& p) {
    if (!drag_from) return;
    MazeEditor& e = *editor;
    if (tool == Tool::wall && (p - *drag_from).norm() > 0.002) {
      note(e.add_wall(*drag_from, p), "wall added");
    } else if (tool == Tool::select && selected.kind != Pick::Kind::none && (p - *drag_from).norm() > 1e-4) {
      note(e.move(selected, p - *drag_from), std::string("moved ") + pick_name(selected.kind));
    } else if (tool == Tool::area && (p - *drag_from).cwiseAbs().minCoeff() > 0.005) {
      const std::string name = "area" + std::to_string(e.maze().areas.size() + 1);
      note(e.add_area(name, *drag_from, p), "added " + name);
    }
    drag_from.reset();
  }

  HudInfo edit_hud() const {
    HudInfo h;
    const MazeDef& m = editor->maze();
    h.lines.push_back("edit " + m.name + (editor->modified() ? "  (modified)" : ""));
    h.lines.push_back(std::string("tool ") + tool_name(tool));
    if (const auto p = floor_under_cursor()) {
      const auto [c, r] = editor->cell_at(*p);
      char b[96];
      std::snprintf(b, sizeof b, "cursor %.4f, %.4f m  cell %d, %d", p->x(), p->y(), c, r);
      h.lines.push_back(b);
    }
    h.lines.push_back(std::to_string(m.walls.size()) + " walls, " + std::to_string(m.holes.size()) + " holes, " +
                      std::to_string(m.path.size()) + " waypoints, " + std::to_string(m.areas.size()) + " areas");
    if (!message.empty()) h.lines.push_back(message);
    h.footer = "1-8: tool  click: apply  shift: free wall/hole  Del: delete  ^Z/^Y: undo/redo  ^S: save";
    return h;
  }
};

App* app_of(GLFWwindow* w) { return static_cast<App*>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  App& a = *app_of(w);
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
  if (key == GLFW_KEY_ESCAPE || (key == GLFW_KEY_Q && !ctrl && a.mode != Mode::edit)) {
    glfwSetWindowShouldClose(w, GLFW_TRUE);
    return;
  }
  if (key == GLFW_KEY_C && !ctrl) a.camera = a.home;
  if (key == GLFW_KEY_SPACE) a.paused = !a.paused;
  if (a.mode == Mode::play && key == GLFW_KEY_R) {
    a.game->restart();
    a.events.push_back("restart");
  }
  if ((a.mode == Mode::agent || a.mode == Mode::trace) && action == GLFW_PRESS) {
    if (key == GLFW_KEY_EQUAL || key == GLFW_KEY_KP_ADD) a.speed = std::min(a.speed * 2.0, 16.0);
    if (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT) a.speed = std::max(a.speed / 2.0, 1.0 / 16.0);
    if (key == GLFW_KEY_R) {
      a.clock = 0.0;
      if (a.trace) a.source = trace_frames(a.trace, a.session.physics.ball_radius);
    }
  }
  if (a.mode == Mode::edit && action == GLFW_PRESS) {
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_8) a.tool = static_cast<Tool>(key - GLFW_KEY_1);
    if (ctrl && key == GLFW_KEY_Z && (mods & GLFW_MOD_SHIFT) == 0) {
      a.message = a.editor->undo() ? "undone" : "nothing to undo";
      a.renderer->set_maze(a.editor->maze());
    }
    if (ctrl && (key == GLFW_KEY_Y || (key == GLFW_KEY_Z && (mods & GLFW_MOD_SHIFT) != 0))) {
      a.message = a.editor->redo() ? "redone" : "nothing to redo";
      a.renderer->set_maze(a.editor->maze());
    }
    if (ctrl && key == GLFW_KEY_S) {
      const std::filesystem::path target =
          a.options.save_as.empty() ? a.session.maze_file : std::filesystem::path(a.options.save_as);
      try {
        a.editor->save(target);
        a.message = "saved " + target.string();
      } catch (const std::exception& e) {
        a.message = e.what();
      }
      a.events.push_back(a.message);
    }
    if (key == GLFW_KEY_DELETE || key == GLFW_KEY_BACKSPACE) {
      a.note(a.editor->remove(a.selected), std::string("deleted ") + pick_name(a.selected.kind));
      a.selected = {};
    }
  }
}

void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  App& a = *app_of(w);
  glfwGetCursorPos(w, &a.cursor_x, &a.cursor_y);
  const bool press = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_RIGHT ||
      (button == GLFW_MOUSE_BUTTON_LEFT && a.mode != Mode::play && a.mode != Mode::edit)) {
    a.orbiting = press;
  } else if (button == GLFW_MOUSE_BUTTON_LEFT && a.mode == Mode::play) {
    a.tilting = press;
    a.press_roll = a.game->simulation().state().roll_command;
    a.press_pitch = a.game->simulation().state().pitch_command;
  } else if (button == GLFW_MOUSE_BUTTON_LEFT && a.mode == Mode::edit) {
    const auto p = a.floor_under_cursor();
    if (press && p) {
      const bool free = (mods & GLFW_MOD_SHIFT) != 0;
      a.apply_tool(*p, free);
      a.painting = a.tool == Tool::wall && !free;
    } else if (!press) {
      a.painting = false;
      if (p) a.finish_drag(*p);
    }
  }
  a.press_x = a.cursor_x;
  a.press_y = a.cursor_y;
}

void on_cursor(GLFWwindow* w, double x, double y) {
  App& a = *app_of(w);
  const double dx = x - a.cursor_x, dy = y - a.cursor_y;
  a.cursor_x = x;
  a.cursor_y = y;
  if (a.orbiting) {
    a.camera.yaw -= dx * 0.008;
    a.camera.elevation = std::clamp(a.camera.elevation + dy * 0.008, 0.05, std::numbers::pi / 2.0);
  }
  if (a.tilting) {
    // a drag across half the window turns a knob to its limit
    int ww = 1, wh = 1;
    glfwGetWindowSize(w, &ww, &wh);
    const double limit = a.session.mechanism.pitch.upper;
    a.game->set_command(a.press_roll + (y - a.press_y) / (wh / 2.0) * limit,
                        a.press_pitch + (x - a.press_x) / (ww / 2.0) * limit);
  }
  if (a.painting && a.mode == Mode::edit) {
    if (const auto p = a.floor_under_cursor()) {
      const auto [c, r] = a.editor->cell_at(*p);
      if (!a.editor->wall_cell_at(c, r)) a.note(a.editor->toggle_wall_cell(c, r), "wall cell added");
    }
  }
}

void on_scroll(GLFWwindow* w, double, double dy) {
  App& a = *app_of(w);
  a.camera.distance = std::clamp(a.camera.distance * std::pow(0.9, dy), 0.05, 5.0);
}

void write_report(const App& a, const std::string& path) {
  const SimState* s = a.game ? &a.game->simulation().state() : nullptr;
  std::string json = "{\n";
  char b[512];
  std::snprintf(b, sizeof b, "  \"frames\": %lld,\n  \"mode\": \"%s\",\n", a.frames,
                a.mode == Mode::play    ? "play"
                : a.mode == Mode::agent ? "agent"
                : a.mode == Mode::trace ? "trace"
                : a.mode == Mode::edit  ? "edit"
                                        : "look");
  json += b;
  if (s != nullptr) {
    std::snprintf(b, sizeof b,
                  "  \"time_s\": %.9g,\n  \"roll_deg\": %.9g,\n  \"pitch_deg\": %.9g,\n  \"roll_command_deg\": %.9g,\n"
                  "  \"pitch_command_deg\": %.9g,\n  \"progress\": %.9g,\n  \"event\": \"%s\",\n",
                  s->time, s->roll * deg, s->pitch * deg, s->roll_command * deg, s->pitch_command * deg,
                  a.game->progress(), to_string(s->event));
    json += b;
  }
  if (a.editor) {
    json += "  \"walls\": " + std::to_string(a.editor->maze().walls.size()) +
            ",\n  \"holes\": " + std::to_string(a.editor->maze().holes.size()) + ",\n";
  }
  json += "  \"events\": [";
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    std::string e;
    for (char c : a.events[k]) e += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    json += (k ? ", \"" : "\"") + e + "\"";
  }
  json += "]\n}\n";
  brio::app::write_file_atomically(path, json);
}

}  // namespace

namespace {

// the mode the options ask for, with everything that can fail on bad input loaded before a window opens
void load_mode(App& a, const ViewSession& session, const ViewOptions& options) {
  a.mode = options.play             ? Mode::play
           : options.edit           ? Mode::edit
           : !options.agent.empty() ? Mode::agent
           : !options.trace.empty() ? Mode::trace
                                    : Mode::look;
  if (a.mode == Mode::agent) {
    a.agent = std::shared_ptr<AgentEpisode>(make_agent_episode(session));
    a.source = agent_frames(a.agent, 0);
  }
  if (a.mode == Mode::trace) {
    a.trace = std::make_shared<TraceReplay>(options.trace, trace_bounds(session));
    a.source = trace_frames(a.trace, session.physics.ball_radius);
  }
  if (a.mode == Mode::play) a.game.emplace(session.model);
  if (a.mode == Mode::edit) a.editor.emplace(session.maze->def());
}

// an OpenGL 3.3 core window with a stencil buffer and 4x multisampling; null (and a message) when none opens,
// with exit_code the status to end with
GLFWwindow* open_window(const ViewSession& session, const ViewOptions& options, int& exit_code) {
  glfwSetErrorCallback([](int, const char* text) { std::cerr << "brio-view: GLFW: " << text << "\n"; });
  if (glfwInit() == GLFW_FALSE) {
    std::cerr << "brio-view: error: no display (set DISPLAY, or use --offscreen)\n";
    exit_code = 2;
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  const std::string title = "brio-view: " + session.maze->name();
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    std::cerr << "brio-view: error: could not open an OpenGL 3.3 window\n";
    exit_code = 1;
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  return window;
}

// play mode's frame: the arrow keys turn the knobs in real time, the physics advances by dt
void play_frame(App& a, GLFWwindow* window, double real_dt, double dt, ViewState& view, HudInfo& hud) {
  const double pitch_in = (glfwGetKey(window, GLFW_KEY_RIGHT) == GLFW_PRESS ? 1.0 : 0.0) -
                          (glfwGetKey(window, GLFW_KEY_LEFT) == GLFW_PRESS ? 1.0 : 0.0);
  // up moves the ball away from the viewer (+y): negative roll tilts it that way
  const double roll_in = (glfwGetKey(window, GLFW_KEY_DOWN) == GLFW_PRESS ? 1.0 : 0.0) -
                         (glfwGetKey(window, GLFW_KEY_UP) == GLFW_PRESS ? 1.0 : 0.0);
  if (!a.paused) {
    if (pitch_in != 0.0 || roll_in != 0.0) a.game->turn_knobs(roll_in, pitch_in, real_dt);
    const Event before = a.game->simulation().state().event;
    a.game->advance(dt);
    const Event after = a.game->simulation().state().event;
    if (after != before) a.events.push_back(to_string(after));
  }
  view = a.game->view();
  hud = a.game->hud();
}

// an agent's or a trace's frame: the clock runs at the chosen speed, and the source starts again at its end
void source_frame(App& a, const ViewSession& session, double dt, ViewState& view, HudInfo& hud) {
  if (!a.paused) a.clock += dt * a.speed;
  if (!(*a.source)(a.clock, view, hud)) {
    a.clock = 0.0;
    if (a.trace) a.source = trace_frames(a.trace, session.physics.ball_radius);
  }
  char b[64];
  std::snprintf(b, sizeof b, "speed x%g%s", a.speed, a.paused ? "  (paused)" : "");
  hud.lines.push_back(b);
  hud.footer = "space: pause  +/-: speed  R: restart  C: camera  drag: orbit  wheel: zoom  Esc: quit";
  if (a.agent && a.agent->episode() != a.last_episode) {
    a.last_episode = a.agent->episode();
    a.events.push_back("episode " + std::to_string(a.agent->episode()));
  }
}

// the editor's frame: the board from above without the ball, the cursor, the selection and what is being drawn
void edit_frame(App& a, ViewState& view, HudInfo& hud) {
  view.show_ball = false;
  view.cursor = a.floor_under_cursor();
  if (a.selected.kind == Pick::Kind::area && a.selected.index < a.editor->maze().areas.size()) {
    view.active_area = static_cast<int>(a.selected.index);
  }
  if (a.tool == Tool::area && a.drag_from && view.cursor) {
    view.highlight_boxes.push_back({a.drag_from->cwiseMin(*view.cursor), a.drag_from->cwiseMax(*view.cursor)});
  }
  if (a.tool == Tool::wall && a.drag_from && view.cursor) view.segment = {*a.drag_from, *view.cursor};
  view.grid = a.editor->cell();
  hud = a.edit_hud();
}

// the window's loop until it is closed (or --quit-after), one frame of the mode each time round
void run_loop(App& a, GLFWwindow* window, const ViewSession& session, const ViewOptions& options,
              GlRenderer& renderer) {
  const double started = glfwGetTime();
  double last = started;
  ViewState still = still_view(session, options);
  while (glfwWindowShouldClose(window) == GLFW_FALSE) {
    glfwPollEvents();
    const double now = glfwGetTime();
    const double real_dt = std::min(now - last, 0.5);  // knobs turn in real time
    const double dt = std::min(real_dt, 0.1);          // the physics catches up at most 0.1 s per frame
    last = now;
    if (options.quit_after > 0.0 && now - started >= options.quit_after) break;
    int ww = 1, wh = 1;
    glfwGetWindowSize(window, &ww, &wh);
    glfwGetFramebufferSize(window, &a.width, &a.height);
    a.scale_x = static_cast<double>(a.width) / std::max(ww, 1);
    a.scale_y = static_cast<double>(a.height) / std::max(wh, 1);
    ViewState view = still;
    HudInfo hud;
    if (a.mode == Mode::play) {
      play_frame(a, window, real_dt, dt, view, hud);
    } else if (a.source) {
      source_frame(a, session, dt, view, hud);
    } else if (a.mode == Mode::edit) {
      edit_frame(a, view, hud);
    } else {
      hud.lines.push_back("maze " + session.maze->name());
      hud.footer = "drag: orbit  wheel: zoom  C: camera  Esc: quit";
    }
    renderer.draw(view, a.camera, a.width, a.height, options.hud ? &hud : nullptr);
    glfwSwapBuffers(window);
    ++a.frames;
  }
}

}  // namespace

int run_window(const ViewSession& session, const ViewOptions& options) {
  // the editor saves onto the maze file by design; the report must not replace an input
  brio::app::require_writable_outputs({{"--report", options.report}, {"--save-as", options.save_as}});
  brio::app::require_distinct_files({{"--maze", session.maze_file.string()},
                                     {"--agent", options.agent},
                                     {"--trace", options.trace},
                                     {"--urdf", app::mechanism_input(options.urdf)}},
                                    {{"--report", options.report}});
  App a(session, options);
  load_mode(a, session, options);
  const FontAtlas font = load_font_atlas(default_font_path(), 18);
  int exit_code = 0;
  GLFWwindow* window = open_window(session, options, exit_code);
  if (window == nullptr) return exit_code;
  {
    GlRenderer renderer(session.mechanism, font);
    renderer.set_maze(a.editor ? a.editor->maze() : session.maze->def());
    a.renderer = &renderer;
    a.home = a.camera = initial_camera(session, options);
    // the editor looks straight down with the board centred
    if (a.mode == Mode::edit && !options.camera) {
      a.home.elevation = std::numbers::pi / 2.0;
      a.home.lens_shift = 0.0;
      a.home.distance *= 1.12;  // room for the HUD around the board
      a.camera = a.home;
    }
    glfwSetWindowUserPointer(window, &a);
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_mouse_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    run_loop(a, window, session, options, renderer);
    if (!options.report.empty()) {
      try {
        write_report(a, options.report);
      } catch (const std::exception& e) {
        std::cerr << "brio-view: error: " << e.what() << "\n";
        exit_code = 1;
      }
    }
    if (a.editor && a.editor->modified()) std::cerr << "brio-view: the maze had unsaved edits (Ctrl+S saves)\n";
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}

}  // namespace brio::view
