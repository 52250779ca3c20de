// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The input of the camera benchmarks: the campus frame's grid seen by a 640 × 480 pinhole camera
// (no distortion) at the LiDAR origin, aligned with the pitched-down FX6, and a seeded
// uniform-noise image (the worst case for the pattern branches).

#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/grid/terrain_grid.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace pcl_terrain_test {

/** \brief One camera frame over the campus frame's grid. */
struct CampusCameraFrame {
  pcl_terrain::TerrainGrid grid;
  pcl_terrain::CameraModel camera;
  cv::Mat image; ///< CV_8UC3, 640 × 480
};

/** \brief Fills `frame`, and keeps OpenCV on one thread: worker threads' time is not on the
 * benchmark's CPU timer. */
inline void
loadCampusCameraFrame(CampusCameraFrame& frame)
{
  cv::setNumThreads(1);
  pcl_terrain::LidarGridPipeline pipeline;
  frame.grid = pipeline.process(pcl_terrain::io::readCloud(PCL_TERRAIN_SAMPLES_DIR "/data/fx6_campus_frame.pcd").cloud).grid;
  Eigen::Matrix3d level;
  level << 0, -1, 0, 0, 0, -1, 1, 0, 0; // camera x = −y, y = −z, z = x of the LiDAR
  frame.camera.camera_T_lidar.linear() = level;
  frame.image.create(480, 640, CV_8UC3);
  cv::theRNG().state = 42;
  cv::randu(frame.image, cv::Scalar::all(0), cv::Scalar::all(256));
}

} // namespace pcl_terrain_test
