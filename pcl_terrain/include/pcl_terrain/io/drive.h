// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::io {

/** \brief The label value of "no class" in a drive's label images and terrain map (uint8) and
 * in the `label` and `object` fields of its PCDs (as in the `fx6sim` label map).
 * \ingroup io
 */
inline constexpr std::uint8_t drive_no_label = 255;

/** \brief The value of "no object" in the `instance` field of a drive's PCDs (uint32).
 * \ingroup io
 */
inline constexpr std::uint32_t drive_no_instance = 0xFFFFFFFFu;

/** \brief Sensor calibration of a drive: the LiDAR grid and mounting, the camera model.
 * \ingroup io
 */
struct DriveCalibration {
  int lidar_rows{59};                 ///< organized cloud height
  int lidar_columns{29};              ///< organized cloud width
  float min_range_m{0.1f};            ///< shortest range the LiDAR reports
  float max_range_m{16.0f};           ///< longest range the LiDAR reports
  /** \brief robot → LiDAR (laser3d: x forward, y left, z up); the robot frame is on the ground
   * under the robot's centre, x forward, z up. */
  Eigen::Isometry3d robot_T_lidar{Eigen::Isometry3d::Identity()};
  bool has_camera{false};             ///< whether frames carry images
  /** \brief Intrinsics, distortion and camera_T_lidar (meaningful when has_camera). */
  CameraModel camera;
};

/** \brief Where one frame's files are and its poses, as listed in `frames.csv`.
 * \ingroup io
 */
struct DriveFrameRecord {
  std::size_t index{0};                   ///< frame number, 0-based, consecutive
  double stamp_s{0.0};                    ///< time since the start of the drive, seconds
  /** \brief True pose of the robot frame in the world (with body shaking). */
  Eigen::Isometry3d world_T_robot{Eigen::Isometry3d::Identity()};
  /** \brief Odometry (wheel encoders + compass): x, y in metres and yaw in radians, in the
   * odometry frame, which coincides with the world frame at the first frame. */
  Eigen::Vector3d odometry{0.0, 0.0, 0.0};
  std::size_t scan_pattern{0};            ///< the LiDAR's scan pattern (FX6: XY pattern 0 or 1, alternating)
  std::string cloud_file;                 ///< relative to the drive directory
  std::string image_file;                 ///< relative; empty without camera or for a frame without image
  std::string label_image_file;           ///< relative; empty when image_file is
};

/** \brief The header of a drive: what `drive.yaml` and `frames.csv` say.
 * \ingroup io
 */
struct DriveInfo {
  std::string directory;                   ///< the drive directory as given
  int format_version{1};                   ///< drive format version (1)
  std::vector<std::string> class_names;    ///< point / pixel / map label i means class_names[i]
  std::vector<std::string> object_classes; ///< obstacle object classes of the world (§6.6)
  std::string world_file{"world.yaml"};    ///< the world, relative to the directory
  std::string setting;                     ///< lighting: morning, midday, dusk or night
  std::uint32_t seed{0};                   ///< simulation seed
  double rate_hz{8.0};                     ///< frame rate
  std::string generator;                   ///< what wrote the drive (e.g. `pcl_terrain simulate 0.1.0`)
  DriveCalibration calibration;            ///< sensors
  std::vector<DriveFrameRecord> frames;    ///< one per frame, in order
};

/** \brief One frame of a drive, loaded.
 * \ingroup io
 */
struct DriveFrame {
  DriveFrameRecord record;                            ///< index, stamp, poses, file names
  pcl::PointCloud<pcl::PointXYZI>::Ptr cloud;         ///< organized rows × columns, laser3d; NaN = no return
  std::vector<int> labels;                            ///< true class per point (index into class_names) or no_class
  /** \brief Object class per point (index into DriveInfo::object_classes) for obstacle points,
   * no_class otherwise; all no_class for a drive written without the `object` field. */
  std::vector<int> objects;
  /** \brief True object per point (the world's obstacle index, a tree's crown counted with its
   * trunk) for obstacle points, -1 otherwise; all -1 for a drive written without the `instance` field. */
  std::vector<int> instances;
  cv::Mat image;                                      ///< CV_8UC3 BGR; empty without camera, for a frame without image, or when not loaded
  cv::Mat label_image;                                ///< CV_8UC1 true class per pixel, drive_no_label for sky/none
  Eigen::Isometry3d world_T_lidar{Eigen::Isometry3d::Identity()}; ///< record.world_T_robot · robot_T_lidar
};

/** \brief A raster of the true terrain class: `terrain_map.png` (8-bit class index,
 * drive_no_label = none) + `terrain_map.yaml` (resolution, origin, classes).
 * \details Row 0 of the image is the northmost row (largest y), column 0 the westmost (smallest
 * x), like a map seen from above; cell (row, col) covers x ∈ [x0 + col·res, x0 + (col+1)·res),
 * y ∈ [y1 − (row+1)·res, y1 − row·res) with y1 = origin.y + rows·res.
 * \ingroup io
 */
struct TerrainRaster {
  cv::Mat classes;                      ///< CV_8UC1 class index per cell
  double resolution_m{0.05};            ///< cell side, metres
  Eigen::Vector2d origin_m{0.0, 0.0};   ///< world (x, y) of the lower-left corner of the raster
  std::vector<std::string> class_names; ///< classes of the indices

  /** \brief The class at world (x, y), or pcl_terrain::no_class outside the raster or for
   * drive_no_label. */
  int
  classAt(double x, double y) const;
};

/** \brief A raster of the true elevation (simulation::rasterizeElevation()): `elevation_map.png`
 * (16-bit, millimetres above the local ground, drive_no_height = unknown) + `elevation_map.yaml`
 * (resolution, origin), on the cells of the terrain raster (same row order).
 * \details Drives written before it existed have none (Drive::elevation_map is then empty).
 * \ingroup io
 */
struct ElevationRaster {
  cv::Mat heights;                    ///< CV_32FC1 metres per cell, NaN = unknown
  double resolution_m{0.05};          ///< cell side, metres
  Eigen::Vector2d origin_m{0.0, 0.0}; ///< world (x, y) of the lower-left corner of the raster

  /** \brief The true height at world (x, y), metres, or NaN outside the raster or unknown. */
  float
  heightAt(double x, double y) const;
};

/** \brief The 16-bit value of "unknown height" in `elevation_map.png`. \ingroup io */
inline constexpr std::uint16_t drive_no_height = 65535;

/** \brief Reads `drive.yaml` and `frames.csv` of a drive directory (no frame data).
 * \details frames.csv without the `scan_pattern` column (older drives) reads as pattern 0.
 * \throws IoError if the directory or a file is missing or unreadable
 * \throws InvalidInput naming FILE:LINE for a malformed header or frame table (missing key,
 * wrong type, unsupported format version, non-consecutive frame indices)
 * \ingroup io
 */
DriveInfo
readDriveInfo(const std::string& directory);

/** \brief Loads frame `index` of a drive: cloud and labels (through io::readCloud and the
 * drive's `label_map.yaml`), the object classes of the PCD's `object` field (if it has one), and
 * the images if `load_images` and the drive has a camera.
 * \throws InvalidParameter if index >= info.frames.size()
 * \throws IoError, InvalidInput for missing or corrupt frame files (naming the file); a cloud
 * of another size than the calibration's rows × columns is InvalidInput
 * \ingroup io
 */
DriveFrame
readDriveFrame(const DriveInfo& info, std::size_t index, bool load_images = true);

/** \brief Reads a terrain raster from its YAML meta file (the PNG is next to it).
 * \throws IoError, InvalidInput as readDriveInfo()
 * \ingroup io
 */
TerrainRaster
readTerrainRaster(const std::string& yaml_path);

/** \brief Reads an elevation raster from its YAML meta file (the 16-bit PNG is next to it).
 * \throws IoError, InvalidInput as readTerrainRaster()
 * \ingroup io
 */
ElevationRaster
readElevationRaster(const std::string& yaml_path);

/** \brief The true elevation raster of a drive directory, or std::nullopt for a drive that has none.
 * \throws IoError, InvalidInput as readElevationRaster() for one that is corrupt
 * \ingroup io
 */
std::optional<ElevationRaster>
readDriveElevation(const std::string& directory);

/** \brief A whole drive in memory.
 * \ingroup io
 */
struct Drive {
  DriveInfo info;                 ///< header, calibration, frame records
  TerrainRaster terrain_map;      ///< the true terrain map
  std::optional<ElevationRaster> elevation_map; ///< the true elevation; empty for older drives
  std::vector<DriveFrame> frames; ///< every frame, loaded
};

/** \brief Reads a whole drive (see docs/simulation.md, "Drive format").
 * \details For long drives prefer readDriveInfo() + readDriveFrame() one frame at a time: a
 * frame with a 640 × 480 image takes about 1.3 MB in memory.
 * \code
 * const pcl_terrain::io::Drive drive = pcl_terrain::io::readDrive("campus_midday");
 * for (const auto& frame : drive.frames)
 *   use(frame.cloud, frame.labels, frame.image, frame.record.world_T_robot);
 * \endcode
 * \throws as readDriveInfo(), readDriveFrame(), readTerrainRaster(), readDriveElevation()
 * \ingroup io
 */
Drive
readDrive(const std::string& directory, bool load_images = true);

/** \brief Writes a drive directory; every file is written atomically.
 * \details The directory's `drive.yaml` and `frames.csv` are written by finish(), last, so a
 * drive whose writing was interrupted has no `drive.yaml` and is rejected by readDriveInfo().
 * \code
 * io::DriveWriter writer("out", info, world_yaml_text);
 * writer.writeTerrainMap(raster);
 * for (...) writer.writeFrame(frame);
 * writer.finish();
 * \endcode
 * \ingroup io
 */
class DriveWriter {
public:
  /** \brief Creates the directory (and `frames/`), writes `world.yaml` and `label_map.yaml`.
   * \param[in] directory created if missing
   * \param[in] info header: class names, calibration, setting, seed, rate (frames are ignored)
   * \param[in] world_yaml the world file's text, copied into the drive
   * \throws InvalidParameter for no class names or more than 255
   * \throws IoError if the directory cannot be created or written
   */
  DriveWriter(const std::string& directory, DriveInfo info, const std::string& world_yaml);

  /** \brief Writes the terrain raster as `terrain_map.png` + `terrain_map.yaml`.
   * \throws IoError on write failure */
  void
  writeTerrainMap(const TerrainRaster& raster);

  /** \brief Writes the elevation raster as `elevation_map.png` (millimetres, heights above 65.534 m
   * clipped) + `elevation_map.yaml`.
   * \throws InvalidParameter for heights not CV_32FC1 or negative
   * \throws IoError on write failure */
  void
  writeElevationMap(const ElevationRaster& raster);

  /** \brief Writes one frame's files; frames must come in order 0, 1, 2, …
   * \details frame.record.index and stamp are used; file names are assigned
   * (`frames/NNNNNN.pcd`, `.png`, `_labels.png`). A frame with an empty image has no image
   * files (a drive may carry images only every n-th frame). The PCD carries `label` and
   * `object` (frame.objects, or none if it is empty).
   * \throws InvalidParameter for an index out of order, labels not one per point, objects neither
   * empty nor one per point, or images of the wrong type or size
   * \throws IoError on write failure */
  void
  writeFrame(const DriveFrame& frame);

  /** \brief Writes `frames.csv` and `drive.yaml`; the drive is complete afterwards.
   * \throws IoError on write failure */
  void
  finish();

  /** \brief The header as written so far. */
  const DriveInfo&
  info() const noexcept
  {
    return info_;
  }

private:
  DriveInfo info_;
};

/** \brief The `label_map.yaml` text of a drive (LabelMap format: id i → class_names[i]).
 * \ingroup io */
std::string
driveLabelMapYaml(const std::vector<std::string>& class_names);

} // namespace pcl_terrain::io
