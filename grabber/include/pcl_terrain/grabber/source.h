// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/grabber/transport.h>

#include <pcl_terrain/simulation/robot.h>
#include <pcl_terrain/simulation/world.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace pcl_terrain::fx6 {

/** \brief Settings that a source string does not carry. */
struct SourceOptions {
  /** \brief Baud rate of a serial: source. */
  unsigned baud{3000000};
  /** \brief USB interface number of a usb: source. */
  int usb_interface{0};
  /** \brief USB bulk IN endpoint of a usb: source. */
  std::uint8_t usb_endpoint_in{0x81};
  /** \brief USB bulk OUT endpoint of a usb: source. */
  std::uint8_t usb_endpoint_out{0x02};
  /** \brief Mirror model of the simulator (a real sensor's comes from its Tx/Ty). */
  ScanGeometry::Parameters geometry;
  /** \brief Initial frame rate of the simulator. */
  unsigned rate_hz{16};
  /** \brief Whether the simulator paces frames by the wall clock. */
  bool realtime{true};
};

/** \brief The transport a source string names.
 * \details `serial:DEVICE` → SerialTransport; `usb:VID:PID` (hex) → UsbTransport (`usb` alone
 * fails: the FX6's ids are not public); `sim` or `sim:WORLD` (WORLD = flat | boxes | campus,
 * default boxes) → SimulatedTransport; `sim:FILE.yaml` → SimulatedTransport on a world file
 * (io::readWorld, docs/simulation.md), the sensor riding the world's trajectory at its speed.
 * \throws InvalidInput or IoError for a bad or missing world file
 * \throws InvalidParameter naming the source and what was expected
 * \ingroup grabber
 */
Transport::Ptr
makeTransport(const std::string& source, const SourceOptions& options = SourceOptions{});

/** \brief The world of a `sim:WORLD.yaml` source and where its simulated sensor is per frame. */
struct SimulatedWorld {
  std::string file;                                ///< the world file
  /** \brief As io::readWorld() read it, its random objects placed with seed 1 (simulation::placeRandomObjects()),
   * as `pcl_terrain simulate` places them by default. */
  std::shared_ptr<const simulation::World> world;
  /** \brief world_T_lidar of ranging frame n (0-based from the start of ranging): the robot
   * riding the world's trajectory at its speed, the LiDAR mounted as in data set II
   * (simulation::SensorRig); empty for a world without a trajectory (the sensor then stands at
   * SimulatedTransport::defaultPose()). */
  std::function<Eigen::Isometry3f(std::uint64_t frame)> world_T_lidar;
  /** \brief The robot's state at ranging frame n (true pose, odometry with its drift; the
   * odometry frame is the world frame at frame 0), the same drive as world_T_lidar; empty
   * without a trajectory. Called on one thread, as world_T_lidar. */
  std::function<simulation::RobotState(std::uint64_t frame)> robot;
  /** \brief The LiDAR's mounting on the robot (simulation::SensorRig, data set II). */
  Eigen::Isometry3d robot_T_lidar{simulation::SensorRig{}.robot_T_lidar};
};

/** \brief The world behind a `sim:WORLD.yaml` source; std::nullopt for any other source.
 * \throws InvalidInput or IoError for a bad or missing world file
 * \ingroup grabber
 */
std::optional<SimulatedWorld>
readSimulatedWorld(const std::string& source, const SourceOptions& options = SourceOptions{});

/** \brief The SimulatedTransport of a world read by readSimulatedWorld() (what makeTransport()
 * builds for its source), so that a caller knowing the poses does not read the world twice.
 * \ingroup grabber
 */
Transport::Ptr
makeTransport(const SimulatedWorld& world, const SourceOptions& options = SourceOptions{});

} // namespace pcl_terrain::fx6
