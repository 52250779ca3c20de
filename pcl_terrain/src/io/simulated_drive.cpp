// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause

#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/simulated_drive.h>

#include <cmath>
#include <future>
#include <sstream>

namespace pcl_terrain::io {

DriveInfo
simulatedDriveInfo(const simulation::World& world, const simulation::DriveSimulator& simulator,
                   const std::string& generator)
{
  const simulation::DriveSimulationParameters& parameters = simulator.parameters();
  DriveInfo info;
  info.class_names = world.classNames();
  info.object_classes = world.object_classes;
  info.setting = simulation::lightingName(parameters.lighting);
  info.seed = parameters.seed;
  info.rate_hz = parameters.robot.rate_hz;
  info.generator = generator;
  info.calibration.lidar_rows = parameters.lidar.rows;
  info.calibration.lidar_columns = parameters.lidar.columns;
  info.calibration.min_range_m = parameters.lidar.min_range_m;
  info.calibration.max_range_m = parameters.lidar.max_range_m;
  info.calibration.robot_T_lidar = parameters.rig.robot_T_lidar;
  info.calibration.has_camera = parameters.with_camera;
  info.calibration.camera = simulator.camera();
  return info;
}

DriveFrame
toDriveFrame(simulation::SimulatedFrame frame)
{
  DriveFrame out;
  out.record.index = frame.index;
  out.record.stamp_s = frame.robot.stamp_s;
  out.record.world_T_robot = frame.robot.world_T_robot;
  out.record.odometry = Eigen::Vector3d(frame.robot.odometry.x, frame.robot.odometry.y, frame.robot.odometry.yaw);
  out.record.scan_pattern = frame.scan_pattern;
  out.cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(std::move(frame.scan.cloud));
  out.labels = std::move(frame.scan.labels);
  out.objects = std::move(frame.scan.objects);
  out.instances = std::move(frame.scan.instances);
  out.image = frame.camera.image;
  out.label_image = frame.camera.labels;
  return out;
}

namespace {

/** Writes the true terrain and elevation rasters of the world. */
void
writeTrueRasters(DriveWriter& writer, const simulation::World& world, double resolution_m)
{
  TerrainRaster terrain;
  terrain.classes = simulation::rasterizeTerrain(world, resolution_m);
  terrain.resolution_m = resolution_m;
  terrain.origin_m = world.map_min.cast<double>();
  terrain.class_names = writer.info().class_names;
  writer.writeTerrainMap(terrain);
  ElevationRaster elevation;
  elevation.heights = simulation::rasterizeElevation(world, resolution_m);
  elevation.resolution_m = resolution_m;
  elevation.origin_m = terrain.origin_m;
  writer.writeElevationMap(elevation);
}

} // namespace

std::size_t
writeSimulatedDrive(const std::string& directory, const simulation::World& world, const std::string& world_yaml,
                    simulation::DriveSimulator& simulator, const SimulatedDriveOptions& options,
                    const SimulatedFrameCallback& on_frame)
{
  const Eigen::Vector2d cells = (world.map_max - world.map_min).cast<double>() / options.map_resolution_m;
  std::ostringstream what;
  what << "map resolution " << options.map_resolution_m << " m over the map of " << options.world_name;
  // Per cell: the class byte and the float height of the two true rasters.
  requireRasterBudget(std::ceil(cells.x()), std::ceil(cells.y()), 1 + sizeof(float), default_raster_budget_bytes,
                      what.str());
  DriveWriter writer(directory, simulatedDriveInfo(world, simulator, options.generator), world_yaml);
  writeTrueRasters(writer, world, options.map_resolution_m);

  const std::size_t count = simulator.frameCount();
  // The next frame is simulated while the current one is written (PNG encoding is about a third
  // of the time with images).
  std::future<simulation::SimulatedFrame> pending;
  if (!simulator.done())
    pending = std::async(std::launch::async, [&] { return simulator.next(); });
  for (std::size_t k = 0; k < count; ++k) {
    simulation::SimulatedFrame frame = pending.get();
    if (!simulator.done())
      pending = std::async(std::launch::async, [&] { return simulator.next(); });
    if (on_frame)
      on_frame(frame);
    writer.writeFrame(toDriveFrame(std::move(frame)));
  }
  writer.finish();
  return count;
}

} // namespace pcl_terrain::io
