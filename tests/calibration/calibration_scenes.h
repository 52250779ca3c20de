// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Simulated calibration scenes: the boards of samples/worlds/calibration_intrinsics.yaml seen by
// the simulator's LiDAR and camera with the sensor head tilted as a whole, so that the upright
// boards' normals span 3-D in the sensor frames while camera_T_lidar stays the rig's.
#pragma once

#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/simulated_drive.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace pcl_terrain::test {

/** \brief A tilt of the sensor head about the LiDAR: roll about its x axis, then pitch about y, degrees. */
struct HeadTilt {
  double roll_deg{0.0};
  double pitch_deg{0.0};
};

/** \brief The head tilts of the calibration tests: level, rolled both ways, and pitched up (down
 * would lose the boards above the image) with and without roll. */
inline std::vector<HeadTilt>
calibrationTilts()
{
  return {{0.0, 0.0}, {24.0, 0.0}, {-24.0, 0.0}, {15.0, -10.0}, {-15.0, -10.0}, {0.0, -12.0}};
}

/** \brief The simulator's parameters for the world with the sensor head tilted; camera_T_lidar is unchanged. */
inline simulation::DriveSimulationParameters
tiltedParameters(const simulation::World& world, const HeadTilt& tilt, std::size_t frames, std::size_t image_every)
{
  simulation::DriveSimulationParameters parameters;
  parameters.robot.speed_mps = world.speed_mps;
  parameters.lighting = simulation::Lighting::morning;
  parameters.frames = frames;
  parameters.image_every = image_every;
  const Eigen::Isometry3d lidar_T_camera = parameters.rig.cameraTLidar().inverse();
  Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
  head.linear() = (Eigen::AngleAxisd(tilt.roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(tilt.pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  parameters.rig.robot_T_lidar = parameters.rig.robot_T_lidar * head;
  parameters.rig.robot_T_camera = parameters.rig.robot_T_lidar * lidar_T_camera;
  return parameters;
}

/** \brief The world file of the calibration tests. */
inline std::string
calibrationWorldFile()
{
  return std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/calibration_intrinsics.yaml";
}

/** \brief The world of the calibration tests. */
inline simulation::World
calibrationWorld()
{
  return io::readWorld(calibrationWorldFile());
}

/** \brief Simulates one drive of a world (default the calibration world) with the head tilted and
 * writes it as a drive directory, as `pcl_terrain simulate` would, with the regular LiDAR grid of
 * LidarModel::angularGrid(). */
inline void
writeTiltedDrive(const std::string& directory, const HeadTilt& tilt, std::size_t frames, std::size_t image_every,
                 const std::string& world_path = calibrationWorldFile())
{
  const simulation::World world = io::readWorld(world_path);
  simulation::DriveSimulator simulator(world, simulation::worldTrajectory(world),
                                       tiltedParameters(world, tilt, frames, image_every));
  io::SimulatedDriveOptions options;
  options.map_resolution_m = 0.5;
  options.generator = "pcl_terrain calibration test";
  io::writeSimulatedDrive(directory, world, io::readTextFile(world_path, "the world file"), simulator, options);
}

} // namespace pcl_terrain::test
