// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/simulation/robot.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::simulation {

namespace {

double
wrapAngle(double angle)
{
  return std::atan2(std::sin(angle), std::cos(angle));
}

} // namespace

Trajectory::Trajectory(std::vector<Eigen::Vector2d> waypoints, bool closed)
: points_(std::move(waypoints)), closed_(closed)
{
  if (points_.size() < 2)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::Trajectory] waypoints = "
                                            << points_.size() << "; expected at least 2");
  if (closed_ && (points_.front() - points_.back()).norm() > 1e-9)
    points_.push_back(points_.front());
  cumulative_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const double segment = (points_[i] - points_[i - 1]).norm();
    if (!(segment > 1e-9))
      PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::Trajectory] waypoints " << i - 1 << " and " << i
                                                                                            << " coincide; expected "
                                                                                               "distinct consecutive "
                                                                                               "waypoints");
    cumulative_.push_back(cumulative_.back() + segment);
  }
}

Eigen::Vector2d
Trajectory::position(double s) const
{
  const double total = length();
  s = closed_ ? s - std::floor(s / total) * total : std::clamp(s, 0.0, total);
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin(), 1)),
                                              points_.size() - 1);
  const double t = (s - cumulative_[i - 1]) / (cumulative_[i] - cumulative_[i - 1]);
  return points_[i - 1] + std::clamp(t, 0.0, 1.0) * (points_[i] - points_[i - 1]);
}

Eigen::Vector2d
Trajectory::smoothedPosition(double s) const
{
  // The mean of the polyline 0.5 m behind and ahead: corners become chamfers the robot can drive.
  constexpr double half_window = 0.5;
  if (closed_)
    return 0.5 * (position(s - half_window) + position(s + half_window));
  const double h = std::min(half_window, 0.5 * length());
  const double centre = std::clamp(s, h, length() - h);
  return 0.5 * (position(centre - h) + position(centre + h)) + (position(s) - position(centre));
}

Pose2
Trajectory::pose(double s) const
{
  constexpr double epsilon = 0.05;
  const Eigen::Vector2d p = smoothedPosition(s);
  Eigen::Vector2d tangent = smoothedPosition(s + epsilon) - smoothedPosition(s - epsilon);
  if (tangent.squaredNorm() < 1e-12)
    tangent = position(s + epsilon) - position(s - epsilon);
  return {p.x(), p.y(), std::atan2(tangent.y(), tangent.x())};
}

void
RobotParameters::validate() const
{
  constexpr const char* where = "pcl_terrain::simulation::RobotParameters";
  check::greater(where, "speed_mps", speed_mps, 0.0);
  check::greater(where, "rate_hz", rate_hz, 0.0);
  check::atLeast(where, "shake_pitch_rad", shake_pitch_rad, 0.0);
  check::atLeast(where, "shake_roll_rad", shake_roll_rad, 0.0);
  check::greater(where, "shake_time_s", shake_time_s, 0.0);
  check::atLeast(where, "wheel_scale_sigma", wheel_scale_sigma, 0.0);
  check::atLeast(where, "wheel_noise_m_per_sqrt_m", wheel_noise_m_per_sqrt_m, 0.0);
  check::atLeast(where, "compass_bias_rad", compass_bias_rad, 0.0);
  check::atLeast(where, "compass_noise_rad", compass_noise_rad, 0.0);
  check::greater(where, "wheel_base_m", wheel_base_m, 0.0);
  check::greater(where, "track_m", track_m, 0.0);
}

Eigen::Isometry3d
SensorRig::lidarMounting(double forward_m, double height_m, double pitch_deg)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(forward_m, 0.0, height_m);
  // Pitching down is a positive rotation about +y (x turns toward −z).
  t.linear() = Eigen::AngleAxisd(pitch_deg * EIGEN_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return t;
}

Eigen::Isometry3d
SensorRig::cameraMounting(double forward_m, double height_m, double pitch_deg)
{
  Eigen::Matrix3d body_R_optical;
  // optical x (right) = −y body, optical y (down) = −z body, optical z (axis) = +x body
  body_R_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = lidarMounting(forward_m, height_m, pitch_deg);
  t.linear() = t.linear() * body_R_optical;
  return t;
}

RobotSimulator::RobotSimulator(const World& world, Trajectory trajectory, RobotParameters parameters, std::uint32_t seed)
: world_(world), trajectory_(std::move(trajectory)), parameters_(parameters), rng_(seed)
{
  parameters_.validate();
  wheel_scale_ = 1.0 + parameters_.wheel_scale_sigma * normal_(rng_);
  compass_bias_ = parameters_.compass_bias_rad * normal_(rng_);
  state_.true_pose = trajectory_.pose(0.0);
  state_.odometry = state_.true_pose;
  updateBody();
}

void
RobotSimulator::updateBody()
{
  const Pose2& p = state_.true_pose;
  // The ground under the four wheels: front/rear along the heading, left/right across it.
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double f = 0.5 * parameters_.wheel_base_m, w = 0.5 * parameters_.track_m;
  auto ground = [&](double forward, double left) {
    return static_cast<double>(world_.groundHeight(static_cast<float>(p.x + c * forward - s * left),
                                                   static_cast<float>(p.y + s * forward + c * left)));
  };
  const double front_left = ground(f, w), front_right = ground(f, -w);
  const double rear_left = ground(-f, w), rear_right = ground(-f, -w);
  // Rotation about y by +pitch lowers the nose; about x by +roll raises the left side.
  const double ground_pitch = std::atan2(0.5 * (rear_left + rear_right - front_left - front_right), 2.0 * f);
  const double ground_roll = std::atan2(0.5 * (front_left + rear_left - front_right - rear_right), 2.0 * w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x, p.y, 0.25 * (front_left + front_right + rear_left + rear_right));
  t.linear() = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(ground_pitch + pitch_, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(ground_roll + roll_, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  state_.world_T_robot = t;
}

void
RobotSimulator::step()
{
  const double dt = 1.0 / parameters_.rate_hz;
  const double ds = parameters_.speed_mps * dt;
  const Pose2 before = state_.true_pose;
  state_.stamp_s += dt;
  state_.distance_m += ds;
  if (!trajectory_.closed())
    state_.distance_m = std::min(state_.distance_m, trajectory_.length());
  state_.true_pose = trajectory_.pose(state_.distance_m);
  const Pose2& after = state_.true_pose;
  const double true_ds = std::hypot(after.x - before.x, after.y - before.y);

  // Body shaking, harder on rough ground: AR(1) with the stationary deviation scaled by the terrain.
  const double shake = world_.materials[static_cast<std::size_t>(
                                            world_.classAt(static_cast<float>(after.x), static_cast<float>(after.y)))]
                           .shake;
  const double a = std::exp(-dt / parameters_.shake_time_s);
  const double innovation = std::sqrt(1.0 - a * a);
  const double n_pitch = normal_(rng_), n_roll = normal_(rng_);
  pitch_ = a * pitch_ + innovation * shake * parameters_.shake_pitch_rad * n_pitch;
  roll_ = a * roll_ + innovation * shake * parameters_.shake_roll_rad * n_roll;
  updateBody();

  // Dead reckoning: measured distance along the compass heading at the middle of the step.
  const double n_wheel = normal_(rng_), n_compass = normal_(rng_);
  const double measured_ds = true_ds * wheel_scale_ + parameters_.wheel_noise_m_per_sqrt_m * std::sqrt(true_ds) * n_wheel;
  const double heading_mid = before.yaw + 0.5 * wrapAngle(after.yaw - before.yaw);
  const double compass = wrapAngle(heading_mid + compass_bias_ + parameters_.compass_noise_rad * n_compass);
  state_.odometry.x += measured_ds * std::cos(compass);
  state_.odometry.y += measured_ds * std::sin(compass);
  state_.odometry.yaw = wrapAngle(after.yaw + compass_bias_ + parameters_.compass_noise_rad * n_compass);
}

} // namespace pcl_terrain::simulation
