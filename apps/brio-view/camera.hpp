#pragma once
// an orbit camera around the board: yaw, elevation and distance about a target point, with perspective

#include <Eigen/Core>

namespace brio::view {

// camera pose and lens; angles in radians, lengths in metres, world frame (z up)
struct OrbitCamera {
  Eigen::Vector3d target{0.138, 0.1155, 0.0};  // the point looked at
  double yaw = -1.5707963267948966;            // azimuth of the eye about target (0: eye on +x)
  double elevation = 0.95;                     // angle of the eye above the horizontal
  double distance = 0.48;                      // eye to target
  double fov_y = 0.7;                          // vertical field of view
  double lens_shift = 0.0;                     // image moved up (+) or down (-), in half-heights

  // the eye position (m, world)
  Eigen::Vector3d eye() const;
  // world -> camera (OpenGL convention: camera looks down -z)
  Eigen::Matrix4d view() const;
  // camera -> clip for the given width/height ratio
  Eigen::Matrix4d projection(double aspect) const;
  // pixel coordinates (x right, y down, origin at the top-left corner) of a world point in a width x height
  // image, and its depth in [0, 1]
  Eigen::Vector3d project(const Eigen::Vector3d& world, int width, int height) const;
  // the world-space ray through a pixel: origin and unit direction
  std::pair<Eigen::Vector3d, Eigen::Vector3d> ray(double px, double py, int width, int height) const;
};

// a camera that frames a field of the given size (m) from the front, above
OrbitCamera framing_camera(double field_x, double field_y);

}  // namespace brio::view
