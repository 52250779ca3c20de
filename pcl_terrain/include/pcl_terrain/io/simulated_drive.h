// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <functional>
#include <string>

namespace pcl_terrain::io {

/** \brief The drive header of a simulated drive: the world's classes and object classes, the
 * simulator's lighting, seed, rate and sensor calibration.
 * \param[in] world the simulated world
 * \param[in] simulator the drive's simulator (its parameters and camera)
 * \param[in] generator what wrote the drive, for `drive.yaml`
 * \ingroup io
 */
DriveInfo
simulatedDriveInfo(const simulation::World& world, const simulation::DriveSimulator& simulator,
                   const std::string& generator);

/** \brief A simulated frame as a drive frame: poses, odometry, scan pattern, the cloud with its
 * true classes, objects and instances, and the camera image with its labels (empty mats between
 * images). Pass an rvalue to move the cloud and labels instead of copying them.
 * \ingroup io
 */
DriveFrame
toDriveFrame(simulation::SimulatedFrame frame);

/** \brief How a simulated drive is written. \ingroup io */
struct SimulatedDriveOptions {
  /** \brief Cell side of the true terrain and elevation rasters, metres (docs/simulation.md). */
  double map_resolution_m{0.05};
  /** \brief What wrote the drive, for `drive.yaml`. */
  std::string generator;
  /** \brief Names the raster's source in the raster-budget error (e.g. the world file). */
  std::string world_name{"the world"};
};

/** \brief Called with each simulated frame before it is written (progress output). */
using SimulatedFrameCallback = std::function<void(const simulation::SimulatedFrame&)>;

/** \brief Simulates every frame of a drive into a drive directory (docs/simulation.md, "Drive
 * format"): `drive.yaml`, the true terrain and elevation rasters, and one PCD (and image) per frame.
 * \details The rasters' size is checked against the raster budget before anything is written (a
 * 1 km world at 1 cm would ask for 10 GB). The next frame is simulated on a second thread while
 * the current one is written, with the same bytes as one thread: frames do not depend on the
 * order in which they are simulated.
 * \code
 * simulation::DriveSimulator simulator(world, trajectory, parameters);
 * io::writeSimulatedDrive("out/drive", world, world_yaml, simulator, {0.05, "my tool"});
 * \endcode
 * \param[in] directory the drive directory, created if missing
 * \param[in] world the simulated world (the one the simulator drives through)
 * \param[in] world_yaml the world file's text, copied into the drive
 * \param[in,out] simulator a simulator that has produced no frame yet
 * \param[in] options raster resolution and the generator string
 * \param[in] on_frame called with every frame before it is written, or empty
 * \return the number of frames written
 * \throws InvalidInput for rasters above the budget
 * \throws IoError if the drive cannot be written
 * \ingroup io
 */
std::size_t
writeSimulatedDrive(const std::string& directory, const simulation::World& world, const std::string& world_yaml,
                    simulation::DriveSimulator& simulator, const SimulatedDriveOptions& options,
                    const SimulatedFrameCallback& on_frame = {});

} // namespace pcl_terrain::io
