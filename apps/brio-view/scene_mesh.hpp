#pragma once
// triangle meshes of a labyrinth, built on the CPU from a maze description (board frame, metres); the renderer
// uploads them, the tests read them

#include <brio/board_mechanism.hpp>
#include <brio/maze.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace brio::view {

// one vertex: position (m), unit normal, linear RGBA colour
struct Vertex {
  std::array<float, 3> position{};
  std::array<float, 3> normal{};
  std::array<float, 4> colour{};
};

// an indexed triangle list
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;

  // a box between two corners, faces pointing out
  void add_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::array<float, 4>& colour);
  // a prism over a convex footprint (counter-clockwise, board frame) from z0 to z1, with top and sides
  void add_prism(const std::vector<Vec2>& footprint, double z0, double z1, const std::array<float, 4>& colour);
  // a flat convex polygon at height z facing up
  void add_polygon(const std::vector<Vec2>& outline, double z, const std::array<float, 4>& colour);
  // the inside of a vertical tube (normals inwards), from z0 down to z1
  void add_tube_inside(const Vec2& centre, double radius, double z0, double z1, int segments,
                       const std::array<float, 4>& colour);
  // a flat ring at height z between two radii
  void add_ring(const Vec2& centre, double inner, double outer, double z, int segments,
                const std::array<float, 4>& colour);
  // a strip of the given width along a polyline at height z
  void add_polyline(const std::vector<Vec2>& points, double width, double z, const std::array<float, 4>& colour);
  // a UV sphere
  void add_sphere(const Eigen::Vector3d& centre, double radius, int slices, int stacks,
                  const std::array<float, 4>& colour);
};

// the palette (linear RGB), shared by the renderer and the pixel tests
namespace palette {
inline constexpr std::array<float, 4> floor{0.80f, 0.62f, 0.38f, 1.0f};
inline constexpr std::array<float, 4> wall{0.62f, 0.42f, 0.22f, 1.0f};
inline constexpr std::array<float, 4> frame{0.45f, 0.28f, 0.13f, 1.0f};
inline constexpr std::array<float, 4> hole_inside{0.05f, 0.035f, 0.02f, 1.0f};
inline constexpr std::array<float, 4> base{0.045f, 0.04f, 0.035f, 1.0f};
inline constexpr std::array<float, 4> path{0.08f, 0.08f, 0.08f, 1.0f};
inline constexpr std::array<float, 4> start{0.10f, 0.55f, 0.20f, 1.0f};
inline constexpr std::array<float, 4> goal{0.80f, 0.15f, 0.10f, 1.0f};
inline constexpr std::array<float, 4> ball{0.72f, 0.74f, 0.78f, 1.0f};
inline constexpr std::array<float, 4> area{0.20f, 0.45f, 0.95f, 0.10f};
inline constexpr std::array<float, 4> active_area{1.00f, 0.85f, 0.10f, 0.28f};
}  // namespace palette

// how thick the board under the floor is (m), and where the box's bottom lies below the floor (m)
inline constexpr double board_thickness = 0.006;
inline constexpr double base_depth = 0.035;

// the parts of a board, each drawn its own way
struct BoardMeshes {
  Mesh floor;                       // the floor's top face; holes are cut out per pixel
  Mesh solid;                       // frame and walls: lit, cast shadows
  Mesh slab;                        // the board's sides and its underside (holes cut out per pixel)
  Mesh holes;                       // the insides of the holes
  Mesh markings;                    // path, start and goal, just above the floor
  std::vector<Mesh> area_fills;     // one translucent rectangle per area (white: the renderer tints it)
  std::vector<Mesh> area_outlines;  // one outline and subgoal ring per area (white)
};

// where the board is: world = board_to_world * board point, for the joint angles roll and pitch (rad)
Eigen::Matrix4d board_to_world(const MazeDef& maze, const BoardMechanism& mechanism, double roll, double pitch);

// builds every part of a maze's board in the board frame
BoardMeshes build_board_meshes(const MazeDef& maze);

// the fixed box around the board (world frame): its bottom, seen through the holes
Mesh build_base_mesh(const MazeDef& maze);

}  // namespace brio::view
