#include "gl_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace brio::view {
namespace {

const char* lit_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat4 u_flatten;
uniform vec4 u_tint;
uniform int u_use_tint;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_colour;
out vec2 v_board;
void main() {
  vec4 flat_position = u_flatten * vec4(a_position, 1.0);
  vec4 world = u_model * flat_position;
  v_world = world.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_colour = u_use_tint == 1 ? u_tint : a_colour;
  v_board = flat_position.xy;
  gl_Position = u_view_projection * world;
}
)";

const char* lit_fragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec4 v_colour;
in vec2 v_board;
uniform vec3 u_light;
uniform vec3 u_eye;
uniform float u_ambient;
uniform float u_specular;
uniform float u_shininess;
uniform int u_metal;
uniform int u_unlit;
uniform int u_cut_holes;
uniform sampler2D u_hole_distance;
uniform float u_texel;
uniform vec2 u_grid;
out vec4 frag;
void main() {
  // the distance to the nearest hole's rim, sampled from a grid over the field: negative inside a hole
  if (u_cut_holes == 1 && texture(u_hole_distance, (v_board / u_texel + 0.5) / u_grid).r < 0.0) discard;
  vec3 colour = v_colour.rgb;
  if (u_unlit == 0) {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(u_eye - v_world);
    float diffuse = max(dot(n, u_light), 0.0);
    vec3 h = normalize(u_light + v);
    float spec = u_specular * pow(max(dot(n, h), 0.0), u_shininess);
    colour = colour * (u_ambient + (1.0 - u_ambient) * diffuse) + vec3(spec);
    if (u_metal == 1) {
      vec3 r = reflect(-v, n);
      vec3 sky = mix(vec3(0.18, 0.14, 0.10), vec3(0.92, 0.95, 1.0), smoothstep(-0.3, 0.9, r.z));
      colour = mix(colour, sky, 0.55) + vec3(spec);
    }
  }
  frag = vec4(pow(clamp(colour, 0.0, 1.0), vec3(1.0 / 2.2)), v_colour.a);
}
)";

const char* overlay_vertex = R"(#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec2 a_uv;
uniform vec2 u_screen;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = vec4(a_pixel.x / u_screen.x * 2.0 - 1.0, 1.0 - a_pixel.y / u_screen.y * 2.0, 0.0, 1.0);
}
)";

const char* overlay_fragment = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_font;
uniform vec4 u_colour;
uniform int u_textured;
out vec4 frag;
void main() {
  float a = u_textured == 1 ? texture(u_font, v_uv).r : 1.0;
  frag = vec4(u_colour.rgb, u_colour.a * a);
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("OpenGL shader did not compile: ") + log);
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vertex);
  const GLuint f = compile(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("OpenGL program did not link: ") + log);
  }
  return p;
}

// a mesh on the GPU
struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;

  void upload(const Mesh& m) {
    release();
    if (m.indices.empty()) return;
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ebo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(Vertex)), m.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, colour)));
    glBindVertexArray(0);
    count = static_cast<GLsizei>(m.indices.size());
  }
  void draw() const {
    if (count == 0) return;
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  }
  void release() {
    if (vao != 0) glDeleteVertexArrays(1, &vao);
    if (vbo != 0) glDeleteBuffers(1, &vbo);
    if (ebo != 0) glDeleteBuffers(1, &ebo);
    vao = vbo = ebo = 0;
    count = 0;
  }
};

Eigen::Matrix4f to_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace

struct GlRenderer::Impl {
  BoardMechanism mechanism;
  const FontAtlas& font;
  MazeDef maze;
  GLuint lit = 0, overlay = 0;
  GLuint holes_texture = 0, font_texture = 0;
  GLuint overlay_vao = 0, overlay_vbo = 0;
  double texel = 1.0;          // hole distance grid pitch (m)
  int grid_x = 1, grid_y = 1;  // its size (texels)
  GpuMesh floor, solid, slab, holes, markings, base, ball;
  std::vector<GpuMesh> area_fills, area_outlines;
  GpuMesh grid;
  double grid_pitch = 0.0;  // the pitch grid was built for

  Impl(const BoardMechanism& m, const FontAtlas& f) : mechanism(m), font(f) {}

  GLint at(GLuint program, const char* name) const { return glGetUniformLocation(program, name); }

  void uniforms(const Eigen::Matrix4f& model, const Eigen::Matrix4f& flatten) const {
    glUniformMatrix4fv(at(lit, "u_model"), 1, GL_FALSE, model.data());
    glUniformMatrix4fv(at(lit, "u_flatten"), 1, GL_FALSE, flatten.data());
  }
  void material(float ambient, float specular, float shininess, int metal) const {
    glUniform1f(at(lit, "u_ambient"), ambient);
    glUniform1f(at(lit, "u_specular"), specular);
    glUniform1f(at(lit, "u_shininess"), shininess);
    glUniform1i(at(lit, "u_metal"), metal);
  }
  void tint(const std::array<float, 4>* c) const {
    glUniform1i(at(lit, "u_use_tint"), c != nullptr ? 1 : 0);
    if (c != nullptr) glUniform4fv(at(lit, "u_tint"), 1, c->data());
  }

  // quads in pixels: x0, y0, x1, y1 with texture coordinates
  void overlay_quads(const std::vector<float>& xyuv, const std::array<float, 4>& colour, bool textured) const {
    if (xyuv.empty()) return;
    glUniform4fv(at(overlay, "u_colour"), 1, colour.data());
    glUniform1i(at(overlay, "u_textured"), textured ? 1 : 0);
    glBindVertexArray(overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xyuv.size() * sizeof(float)), xyuv.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xyuv.size() / 4));
  }
  static void push_quad(std::vector<float>& q, float x0, float y0, float x1, float y1, float u0 = 0, float v0 = 0,
                        float u1 = 0, float v1 = 0) {
    q.insert(q.end(), {x0, y0, u0, v0, x1, y0, u1, v0, x1, y1, u1, v1, x0, y0, u0, v0, x1, y1, u1, v1, x0, y1, u0, v1});
  }
  void text(const std::string& s, float x, float baseline, float scale, const std::array<float, 4>& colour) const {
    std::vector<float> q;
    float pen = x;
    for (char c : s) {
      const Glyph& g = font.glyph(c);
      if (g.width > 0) {
        const float x0 = pen + static_cast<float>(g.bearing_x) * scale;
        const float y0 = baseline - static_cast<float>(g.bearing_y) * scale;
        push_quad(q, x0, y0, x0 + static_cast<float>(g.width) * scale, y0 + static_cast<float>(g.height) * scale,
                  static_cast<float>(g.x) / static_cast<float>(font.width),
                  static_cast<float>(g.y) / static_cast<float>(font.height),
                  static_cast<float>(g.x + g.width) / static_cast<float>(font.width),
                  static_cast<float>(g.y + g.height) / static_cast<float>(font.height));
      }
      pen += static_cast<float>(g.advance) * scale;
    }
    overlay_quads(q, colour, true);
  }

  void draw_hud(const HudInfo& hud, int width, int height) const {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(overlay);
    glUniform2f(at(overlay, "u_screen"), static_cast<float>(width), static_cast<float>(height));
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, font_texture);
    glUniform1i(at(overlay, "u_font"), 1);
    const float scale = std::clamp(static_cast<float>(height) / 720.0f, 0.55f, 2.0f);
    const float line = static_cast<float>(font.line_height) * scale;
    const float pad = 10.0f * scale;

    int widest = 0;
    for (const auto& l : hud.lines) widest = std::max(widest, font.text_width(l));
    const int bar_rows = hud.q_values ? 4 : 0;
    if (!hud.lines.empty() || bar_rows > 0) {
      const float panel_w = std::max(static_cast<float>(widest) * scale, 260.0f * scale) + 2 * pad;
      const float panel_h =
          (static_cast<float>(hud.lines.size()) + (bar_rows > 0 ? 1.3f + static_cast<float>(bar_rows) : 0.0f)) * line +
          2 * pad;
      std::vector<float> q;
      push_quad(q, pad, pad, pad + panel_w, pad + panel_h);
      overlay_quads(q, {0.02f, 0.03f, 0.05f, 0.62f}, false);
      float y = 2 * pad + static_cast<float>(font.ascent) * scale;
      for (const auto& l : hud.lines) {
        text(l, 2 * pad, y, scale, {0.95f, 0.95f, 0.92f, 1.0f});
        y += line;
      }
      if (hud.q_values) {
        y += 0.3f * line;
        text("Q values", 2 * pad, y, scale, {0.75f, 0.8f, 0.9f, 1.0f});
        const auto& qv = *hud.q_values;
        double lo = qv[0], hi = qv[0];
        for (double v : qv) lo = std::min(lo, v), hi = std::max(hi, v);
        const double span = std::max(hi - lo, 1e-9);
        static const char* names[4] = {"a0 (-,+)", "a1 (-,-)", "a2 (+,+)", "a3 (+,-)"};
        for (int k = 0; k < 4; ++k) {
          y += line;
          const bool chosen = k == hud.chosen_action;
          char label[64];
          std::snprintf(label, sizeof label, "%s %+8.4f", names[k], qv[static_cast<std::size_t>(k)]);
          text(label, 2 * pad, y, scale,
               chosen ? std::array<float, 4>{1.0f, 0.85f, 0.2f, 1.0f} : std::array<float, 4>{0.9f, 0.9f, 0.9f, 1.0f});
          const float bx = 2 * pad + static_cast<float>(font.text_width(label) + 12) * scale;
          const float bw = panel_w - (bx - pad) - pad;
          const float frac = static_cast<float>(0.08 + 0.92 * (qv[static_cast<std::size_t>(k)] - lo) / span);
          std::vector<float> bar;
          push_quad(bar, bx, y - line * 0.62f, bx + bw * frac, y + line * 0.08f);
          overlay_quads(bar,
                        chosen ? std::array<float, 4>{1.0f, 0.78f, 0.15f, 0.95f}
                               : std::array<float, 4>{0.45f, 0.6f, 0.85f, 0.85f},
                        false);
        }
      }
    }
    if (!hud.banner.empty()) {
      const float big = scale * 2.2f;
      const float w = static_cast<float>(font.text_width(hud.banner)) * big;
      const float x = (static_cast<float>(width) - w) / 2.0f;
      const float y = static_cast<float>(height) * 0.5f;
      std::vector<float> q;
      push_quad(q, x - 2 * pad, y - static_cast<float>(font.ascent) * big - pad, x + w + 2 * pad, y + 2 * pad);
      overlay_quads(q, {0.02f, 0.02f, 0.03f, 0.7f}, false);
      text(hud.banner, x, y, big, {1.0f, 0.9f, 0.4f, 1.0f});
    }
    if (!hud.footer.empty()) {
      const float y = static_cast<float>(height) - pad;
      std::vector<float> q;
      push_quad(q, 0.0f, y - line - pad * 0.5f, static_cast<float>(width), static_cast<float>(height));
      overlay_quads(q, {0.02f, 0.03f, 0.05f, 0.55f}, false);
      text(hud.footer, 2 * pad, y - pad * 0.5f, scale, {0.85f, 0.87f, 0.9f, 1.0f});
    }
    glBindVertexArray(0);
  }

  void draw_once(const Mesh& mesh, const std::array<float, 4>& c) const;
  void begin_frame(const OrbitCamera& camera, int width, int height) const;
  void draw_board(const Eigen::Matrix4f& board) const;
  void draw_shadows(const ViewState& state, const Eigen::Matrix4d& board, const Eigen::Vector3d& light_world,
                    const Eigen::Matrix4d& ball_model) const;
  void draw_areas(const ViewState& state, const Eigen::Matrix4f& board) const;
  void draw_editor_marks(const ViewState& state);
};

GlRenderer::GlRenderer(const BoardMechanism& mechanism, const FontAtlas& font)
    : impl_(std::make_unique<Impl>(mechanism, font)) {
  Impl& m = *impl_;
  m.lit = link(lit_vertex, lit_fragment);
  m.overlay = link(overlay_vertex, overlay_fragment);
  glGenTextures(1, &m.holes_texture);
  glGenTextures(1, &m.font_texture);
  glBindTexture(GL_TEXTURE_2D, m.font_texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.width, font.height, 0, GL_RED, GL_UNSIGNED_BYTE, font.pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glGenVertexArrays(1, &m.overlay_vao);
  glGenBuffers(1, &m.overlay_vbo);
  glBindVertexArray(m.overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.overlay_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), reinterpret_cast<const void*>(2 * sizeof(float)));
  glBindVertexArray(0);
  Mesh sphere;
  sphere.add_sphere({0.0, 0.0, 0.0}, 1.0, 48, 24, palette::ball);
  m.ball.upload(sphere);
}

GlRenderer::~GlRenderer() {
  Impl& m = *impl_;
  for (GpuMesh* g : {&m.floor, &m.solid, &m.slab, &m.holes, &m.markings, &m.base, &m.ball, &m.grid}) g->release();
  for (auto& g : m.area_fills) g.release();
  for (auto& g : m.area_outlines) g.release();
  glDeleteTextures(1, &m.holes_texture);
  glDeleteTextures(1, &m.font_texture);
  glDeleteBuffers(1, &m.overlay_vbo);
  glDeleteVertexArrays(1, &m.overlay_vao);
  glDeleteProgram(m.lit);
  glDeleteProgram(m.overlay);
}

void GlRenderer::set_maze(const MazeDef& maze) {
  Impl& m = *impl_;
  m.maze = maze;
  const BoardMeshes meshes = build_board_meshes(maze);
  m.floor.upload(meshes.floor);
  m.solid.upload(meshes.solid);
  m.slab.upload(meshes.slab);
  m.holes.upload(meshes.holes);
  m.markings.upload(meshes.markings);
  m.base.upload(build_base_mesh(maze));
  m.grid_pitch = 0.0;
  for (auto& g : m.area_fills) g.release();
  for (auto& g : m.area_outlines) g.release();
  m.area_fills.assign(meshes.area_fills.size(), {});
  m.area_outlines.assign(meshes.area_outlines.size(), {});
  for (std::size_t k = 0; k < meshes.area_fills.size(); ++k) {
    m.area_fills[k].upload(meshes.area_fills[k]);
    m.area_outlines[k].upload(meshes.area_outlines[k]);
  }
  // the signed distance to the nearest hole rim on a grid of texel centres i * texel: interpolated linearly it
  // gives circles accurate to microns, with one texture read per pixel
  m.texel = std::max(maze.field.x(), maze.field.y()) / 768.0;
  m.grid_x = static_cast<int>(std::ceil(maze.field.x() / m.texel)) + 2;
  m.grid_y = static_cast<int>(std::ceil(maze.field.y() / m.texel)) + 2;
  std::vector<float> distance(static_cast<std::size_t>(m.grid_x) * static_cast<std::size_t>(m.grid_y), 1.0f);
  for (int j = 0; j < m.grid_y; ++j) {
    for (int i = 0; i < m.grid_x; ++i) {
      const Vec2 p(i * m.texel, j * m.texel);
      double d = 1.0;
      for (const Hole& h : maze.holes) d = std::min(d, (p - h.centre).norm() - h.radius);
      distance[static_cast<std::size_t>(j) * static_cast<std::size_t>(m.grid_x) + static_cast<std::size_t>(i)] =
          static_cast<float>(d);
    }
  }
  glBindTexture(GL_TEXTURE_2D, m.holes_texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, m.grid_x, m.grid_y, 0, GL_RED, GL_FLOAT, distance.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

namespace {
// the light falls from this direction (world frame, towards the light)
const Eigen::Vector3d light_direction = Eigen::Vector3d(-0.35, 0.35, 1.0).normalized();
}  // namespace

// draws one overlay mesh in colour c, uploaded for this frame only
void GlRenderer::Impl::draw_once(const Mesh& mesh, const std::array<float, 4>& c) const {
  GpuMesh g;
  g.upload(mesh);
  tint(&c);
  g.draw();
  g.release();
}

// a cleared frame, the camera, the light and the hole texture set on the lit program
void GlRenderer::Impl::begin_frame(const OrbitCamera& camera, int width, int height) const {
  glViewport(0, 0, width, height);
  glClearColor(0.17f, 0.19f, 0.23f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const Eigen::Matrix4f view_projection =
      to_float(camera.projection(static_cast<double>(width) / height) * camera.view());
  const Eigen::Vector3d eye = camera.eye();
  glUseProgram(lit);
  glUniformMatrix4fv(at(lit, "u_view_projection"), 1, GL_FALSE, view_projection.data());
  glUniform3f(at(lit, "u_light"), static_cast<float>(light_direction.x()), static_cast<float>(light_direction.y()),
              static_cast<float>(light_direction.z()));
  glUniform3f(at(lit, "u_eye"), static_cast<float>(eye.x()), static_cast<float>(eye.y()), static_cast<float>(eye.z()));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, holes_texture);
  glUniform1i(at(lit, "u_hole_distance"), 0);
  glUniform1f(at(lit, "u_texel"), static_cast<float>(texel));
  glUniform2f(at(lit, "u_grid"), static_cast<float>(grid_x), static_cast<float>(grid_y));
  glUniform1i(at(lit, "u_unlit"), 0);
  tint(nullptr);
}

// the fixed box's bottom, then the board
void GlRenderer::Impl::draw_board(const Eigen::Matrix4f& board) const {
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  glUniform1i(at(lit, "u_cut_holes"), 0);
  uniforms(identity, identity);
  material(0.35f, 0.0f, 1.0f, 0);
  base.draw();
  uniforms(board, identity);
  material(0.30f, 0.08f, 24.0f, 0);
  solid.draw();
  material(0.45f, 0.0f, 1.0f, 0);
  holes.draw();
  glUniform1i(at(lit, "u_cut_holes"), 1);
  slab.draw();
  material(0.32f, 0.05f, 16.0f, 0);
  floor.draw();
}

// shadows: everything flattened onto the floor along the light, each pixel darkened once (stencil)
void GlRenderer::Impl::draw_shadows(const ViewState& state, const Eigen::Matrix4d& board,
                                    const Eigen::Vector3d& light_world, const Eigen::Matrix4d& ball_model) const {
  const Eigen::Vector3d l = board.block<3, 3>(0, 0).transpose() * light_world;
  Eigen::Matrix4f flatten = Eigen::Matrix4f::Identity();
  const double lift = 0.0001;
  flatten(0, 2) = static_cast<float>(-l.x() / l.z());
  flatten(1, 2) = static_cast<float>(-l.y() / l.z());
  flatten(0, 3) = static_cast<float>(lift * l.x() / l.z());
  flatten(1, 3) = static_cast<float>(lift * l.y() / l.z());
  flatten(2, 2) = 0.0f;
  flatten(2, 3) = static_cast<float>(lift);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const std::array<float, 4> shadow{0.0f, 0.0f, 0.0f, 0.38f};
  tint(&shadow);
  glUniform1i(at(lit, "u_unlit"), 1);
  const Eigen::Matrix4f board_f = to_float(board);
  uniforms(board_f, flatten);
  solid.draw();
  if (state.show_ball && state.ball.z() > 0.0) {
    uniforms(board_f, flatten * to_float(ball_model));
    ball.draw();
  }
  glDisable(GL_STENCIL_TEST);
}

// areas: translucent over the floor (not over the holes), the active one brighter
void GlRenderer::Impl::draw_areas(const ViewState& state, const Eigen::Matrix4f& board) const {
  glUniform1i(at(lit, "u_cut_holes"), 1);
  uniforms(board, Eigen::Matrix4f::Identity());
  for (std::size_t k = 0; k < area_fills.size(); ++k) {
    const bool active = static_cast<int>(k) == state.active_area;
    const std::array<float, 4> fill = active ? palette::active_area : palette::area;
    tint(&fill);
    area_fills[k].draw();
    const std::array<float, 4> edge =
        active ? std::array<float, 4>{1.0f, 0.8f, 0.1f, 0.95f} : std::array<float, 4>{0.25f, 0.45f, 0.95f, 0.55f};
    tint(&edge);
    area_outlines[k].draw();
  }
}

// editor overlays: selection boxes, the grid, the segment being drawn and the cursor
void GlRenderer::Impl::draw_editor_marks(const ViewState& state) {
  glUniform1i(at(lit, "u_cut_holes"), 0);
  for (const auto& box : state.highlight_boxes) {
    Mesh outline;
    const Vec2 lo = box[0], hi = box[1];
    outline.add_polyline({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}, lo}, 0.0009, 0.013, {1, 1, 1, 1});
    draw_once(outline, {1.0f, 0.3f, 0.9f, 0.95f});
  }
  if (state.grid > 0.0) {
    if (state.grid != grid_pitch) {
      Mesh lines;
      const double fx = maze.field.x(), fy = maze.field.y();
      for (double x = 0.0; x <= fx + 1e-9; x += state.grid)
        lines.add_polyline({{x, 0.0}, {x, fy}}, 0.0003, 0.0003, {1, 1, 1, 1});
      for (double y = 0.0; y <= fy + 1e-9; y += state.grid)
        lines.add_polyline({{0.0, y}, {fx, y}}, 0.0003, 0.0003, {1, 1, 1, 1});
      grid.upload(lines);
      grid_pitch = state.grid;
    }
    const std::array<float, 4> c{0.25f, 0.2f, 0.15f, 0.22f};
    tint(&c);
    grid.draw();
  }
  if (state.segment) {
    Mesh line;
    line.add_polyline({(*state.segment)[0], (*state.segment)[1]}, 0.005, 0.0007, {1, 1, 1, 1});
    draw_once(line, {1.0f, 0.3f, 0.9f, 0.6f});
  }
  if (state.cursor) {
    Mesh ring;
    ring.add_ring(*state.cursor, 0.0025, 0.0035, 0.0006, 24, {1, 1, 1, 1});
    draw_once(ring, {1.0f, 1.0f, 1.0f, 0.9f});
  }
}

void GlRenderer::draw(const ViewState& state, const OrbitCamera& camera, int width, int height, const HudInfo* hud) {
  Impl& m = *impl_;
  m.begin_frame(camera, width, height);
  const Eigen::Matrix4d board = board_to_world(m.maze, m.mechanism, state.roll, state.pitch);
  const Eigen::Matrix4f board_f = to_float(board);
  // the unit sphere scaled, turned and placed as the ball (board frame)
  Eigen::Matrix4d ball_model = Eigen::Matrix4d::Identity();
  ball_model.block<3, 3>(0, 0) = state.ball_orientation.toRotationMatrix() * state.ball_radius;
  ball_model.block<3, 1>(0, 3) = state.ball;
  m.draw_board(board_f);
  // markings and shadows lie on the floor: drawn over it without writing depth
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -1.0f);
  glDepthMask(GL_FALSE);
  m.material(0.6f, 0.0f, 1.0f, 0);
  m.markings.draw();
  m.draw_shadows(state, board, light_direction, ball_model);
  m.draw_areas(state, board_f);
  m.draw_editor_marks(state);
  glDepthMask(GL_TRUE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  m.tint(nullptr);
  glUniform1i(m.at(m.lit, "u_unlit"), 0);
  if (state.show_ball) {
    m.uniforms(to_float(board * ball_model), Eigen::Matrix4f::Identity());
    m.material(0.25f, 0.9f, 90.0f, 1);
    m.ball.draw();
  }
  if (hud != nullptr) m.draw_hud(*hud, width, height);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace brio::view
