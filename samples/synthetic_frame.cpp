// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Example: scan a small synthetic scene on the FX6's 29 × 59 grid, run the LiDAR grid pipeline
// on it, and compare the ground plane it found with the true one.
//
//   synthetic_frame [--seed N] [--save FRAME.pcd]
//
// --save writes the scan with its true labels (the class index of fx6sim, 255 = none); the
// default input of the quick start, samples/data/fx6_campus_frame.pcd, was made with
// `synthetic_frame --seed 1 --save samples/data/fx6_campus_frame.pcd`.

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/grid_output.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

int
main(int argc, char** argv)
{
  std::uint32_t seed = 1;
  std::string save_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seed" && i + 1 < argc)
      seed = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    else if (arg == "--save" && i + 1 < argc)
      save_path = argv[++i];
    else {
      std::cerr << "usage: synthetic_frame [--seed N] [--save FRAME.pcd]\n";
      return 2;
    }
  }

  try {
    pcl_terrain::simulation::AngularScanOptions scan;
    scan.seed = seed;
    const auto scene = pcl_terrain::simulation::SyntheticScene::campusPatch();
    const auto frame = pcl_terrain::simulation::scanScene(scene, scan);

    pcl_terrain::PipelineConfig config;
    config.ground.mounting = scan.mounting; // the reference plane starts where the sensor is mounted
    pcl_terrain::LidarGridPipeline pipeline(config);
    const auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(frame.cloud);
    const pcl_terrain::LidarGridFrame result = pipeline.process(cloud);

    int classifiable = 0, obstacle = 0;
    for (int c = 0; c < result.grid.size(); ++c) {
      classifiable += result.grid.isClassifiable(c);
      obstacle += result.grid.isObstacle(c);
    }
    const float height_error = std::abs(result.ground.plane.distance - scan.mounting.height_m);
    std::cout << "scan " << frame.cloud.width << " x " << frame.cloud.height << ": "
              << result.valid_points << " valid, " << result.kept.size() << " kept after filtering\n"
              << "ground " << result.ground.plane.distance << " m below the sensor (true "
              << scan.mounting.height_m << " m), " << result.ground.inliers.size() << " inliers\n"
              << classifiable << " classifiable cells, " << obstacle << " obstacle cells, "
              << result.times.total() << " ms\n";

    if (!save_path.empty()) {
      std::vector<std::uint32_t> raw(frame.labels.size());
      for (std::size_t i = 0; i < raw.size(); ++i)
        raw[i] = frame.labels[i] == pcl_terrain::no_class ? 255u : static_cast<std::uint32_t>(frame.labels[i]);
      pcl_terrain::io::writeLabeledPcd(save_path, frame.cloud, raw);
      std::cout << "saved " << save_path << "\n";
    }
    // The plane must be found within 5 cm: a self-check, so that running this sample tests it.
    return height_error < 0.05f ? 0 : 1;
  }
  catch (const pcl_terrain::Error& e) {
    std::cerr << "error: " << e.message() << "\n";
    return 1;
  }
}
