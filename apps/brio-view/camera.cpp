#include "camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace brio::view {

Eigen::Vector3d OrbitCamera::eye() const {
  const double c = std::cos(elevation);
  return target + distance * Eigen::Vector3d(c * std::cos(yaw), c * std::sin(yaw), std::sin(elevation));
}

Eigen::Matrix4d OrbitCamera::view() const {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d f = (target - e).normalized();
  Eigen::Vector3d up(0.0, 0.0, 1.0);
  // looking straight down: use the camera's own forward azimuth as up
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d(-std::cos(yaw), -std::sin(yaw), 0.0);
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect) const {
  const double near_plane = std::max(0.005, distance * 0.05);
  const double far_plane = distance * 10.0 + 1.0;
  const double t = 1.0 / std::tan(fov_y / 2.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(1, 2) = -lens_shift;
  p(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  p(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  p(3, 2) = -1.0;
  return p;
}

Eigen::Vector3d OrbitCamera::project(const Eigen::Vector3d& world, int width, int height) const {
  const Eigen::Vector4d clip =
      projection(static_cast<double>(width) / height) * view() * Eigen::Vector4d(world.x(), world.y(), world.z(), 1.0);
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1.0) / 2.0 * width, (1.0 - ndc.y()) / 2.0 * height, (ndc.z() + 1.0) / 2.0};
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> OrbitCamera::ray(double px, double py, int width, int height) const {
  const Eigen::Matrix4d inverse = (projection(static_cast<double>(width) / height) * view()).inverse();
  const double nx = 2.0 * px / width - 1.0;
  const double ny = 1.0 - 2.0 * py / height;
  const Eigen::Vector4d a = inverse * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  const Eigen::Vector4d b = inverse * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  const Eigen::Vector3d p0 = a.head<3>() / a.w();
  const Eigen::Vector3d p1 = b.head<3>() / b.w();
  return {p0, (p1 - p0).normalized()};
}

OrbitCamera framing_camera(double field_x, double field_y) {
  OrbitCamera c;
  c.target = Eigen::Vector3d(field_x / 2.0, field_y / 2.0, 0.0);
  // far enough that the longer side, with its frame, fills about 85 % of the view
  const double extent = std::max(field_x, field_y * 1.3) + 0.04;
  c.distance = extent / (2.0 * std::tan(c.fov_y / 2.0)) * 0.98;
  // a long narrow board sits low in the picture, clear of the heads-up display
  c.lens_shift = field_y / field_x < 0.5 ? -0.45 : -0.04;
  return c;
}

}  // namespace brio::view
