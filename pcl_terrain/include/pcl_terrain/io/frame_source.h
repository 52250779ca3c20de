// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/io/cloud_reader.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief One LiDAR frame with whatever its source carries besides the cloud.
 * \details A cloud file gives the cloud and maybe point labels; a KITTI-style sequence adds the
 * true pose and the stamp; a drive adds the image, its label image, the camera, the odometry.
 * What a source does not have stays empty (null, empty matrix, std::nullopt).
 * \ingroup io
 */
struct SourceFrame {
  std::string name;                           ///< for messages and reports: a file path, or SOURCE#index
  std::string stem;                           ///< output file stem, unique among the frames of one FrameSource
  std::size_t index{0};                       ///< position in the FrameSource
  /** \brief Whether the frame follows the previous one of the source in the same run (a drive's
   * or a sequence's frames after the first): a tracker (the ground plane) goes on across it. */
  bool continues_previous{false};
  pcl::PointCloud<pcl::PointXYZI>::Ptr cloud; ///< never null once read; laser3d frame
  std::vector<int> labels;                    ///< true class per point (into class_names) or no_class; empty = unlabelled
  std::vector<std::string> class_names;       ///< the classes of labels (and of label_image)
  /** \brief True object per point, an optional channel (empty = none): a drive's obstacle index
   * (-1 for no object), or the instance id of a SemanticKITTI `.label` (its upper 16 bits, 0 for
   * none; unique only within its class). */
  std::vector<int> instances;
  /** \brief A drive's object class per point (into object_class_names; no_class for points of no
   * object); empty for other sources, whose labels are the object classes if their label map says so. */
  std::vector<int> objects;
  std::vector<std::string> object_class_names; ///< the classes of objects (DriveInfo::object_classes)
  cv::Mat image;                              ///< CV_8UC3 BGR; empty without camera image (or when images are not loaded)
  cv::Mat label_image;                        ///< CV_8UC1 true class per pixel (io::drive_no_label: none); empty with image
  std::shared_ptr<const CameraModel> camera;  ///< intrinsics and camera_T_lidar; null without camera
  std::optional<Eigen::Isometry3d> world_T_lidar; ///< true pose of the LiDAR in the world
  std::optional<Eigen::Vector3d> odometry;    ///< (x, y, yaw) of the robot in the odometry frame (m, m, rad)
  std::optional<Eigen::Isometry3d> robot_T_lidar; ///< the LiDAR's mounting on the robot (with odometry)
  std::optional<double> stamp_s;              ///< time since the start of the run, seconds
};

/** \brief An ordered list of frames from clouds, folders, KITTI-style sequences and drives, read
 * one at a time.
 * \details The frames are listed when the source is opened (names and stems, nothing loaded) and
 * each is read on demand by read(), so a batch tool prints progress, reads frame i, and on an
 * error reports it and goes on with frame i + 1. Every kind of input gives the same SourceFrame,
 * so a command handles "cloud files or drive frames with image, calibration, pose and odometry"
 * once. A source of another layer (a recording of the grabber, a live device) is one more list of
 * entries whose reader returns its frame: FrameSource(entries) and append().
 * \code
 * const pcl_terrain::FrameSource source = pcl_terrain::io::openFrameSource({"campus_drive", "scan.pcd"});
 * pcl_terrain::LidarGridPipeline pipeline;
 * for (std::size_t i = 0; i < source.size(); ++i) {
 *   const pcl_terrain::SourceFrame frame = source.read(i);
 *   if (!frame.continues_previous)
 *     pipeline.reset();
 *   const auto grid_frame = pipeline.process(frame.cloud);
 * }
 * \endcode
 * \note Thread safety: read() of different frames may run concurrently only if the readers of
 * its entries allow it (the io readers do: each call opens its own files).
 * \ingroup io
 */
class FrameSource {
public:
  /** \brief One frame to come: its name, stem and position in its run, and how to read it. */
  struct Entry {
    std::string name;
    std::string stem; ///< as the input suggests; FrameSource appends `_2`, `_3`… where two clash
    bool continues_previous{false};
    std::function<SourceFrame()> read; ///< loads the frame (name, stem, index are filled in by FrameSource)
  };

  FrameSource() = default;

  /** \brief A source of the given frames, in order. */
  explicit FrameSource(std::vector<Entry> entries);

  /** \brief Appends the frames of `other` after these; stems are made unique again (`_2`, `_3`…). */
  void
  append(FrameSource other);

  /** \brief Number of frames. */
  std::size_t
  size() const noexcept
  {
    return entries_.size();
  }

  /** \brief Name of frame `index` (a file path or SOURCE#index), without reading it.
   * \throws InvalidParameter for index >= size() */
  const std::string&
  name(std::size_t index) const;

  /** \brief Output stem of frame `index` (unique within the source), without reading it.
   * \throws InvalidParameter for index >= size() */
  const std::string&
  stem(std::size_t index) const;

  /** \brief The names of all frames, in order. */
  std::vector<std::string>
  names() const;

  /** \brief Reads frame `index`.
   * \throws InvalidParameter for index >= size()
   * \throws IoError, InvalidInput from the readers, naming the file */
  SourceFrame
  read(std::size_t index) const;

private:
  void
  makeStemsUnique();
  void
  requireIndex(std::size_t index, const char* method) const;

  std::vector<Entry> entries_;
  std::vector<std::string> stems_; ///< entries' stems, made unique
};

namespace io {

/** \brief How openFrameSource() reads its inputs.
 * \ingroup io
 */
struct FrameSourceOptions {
  CloudReadOptions read;         ///< label map, label file, intensity scale of cloud files
  bool load_images{true};        ///< read the images of drive frames (false: LiDAR only, faster)
  /** \brief Cloud files are consecutive frames of one run (SourceFrame::continues_previous
   * after the first); drives and sequences always are. */
  bool clouds_in_sequence{false};
};

/** \brief Whether `path` is a drive directory (it holds a `drive.yaml`, io/drive.h). \ingroup io */
bool
isDriveDirectory(const std::string& path);

/** \brief Whether `path` is a KITTI-style sequence directory: `.bin` scans in `velodyne/` with `poses.txt`
 * (and optionally `calib.txt`, `times.txt`, `.label` files in `labels/`). \ingroup io */
bool
isKittiSequenceDirectory(const std::string& path);

/** \brief Lists the frames of the inputs, in order.
 * \details Each input is, by what it is:
 * - a drive directory (isDriveDirectory()): its frames (`DRIVE#i`, stem `DRIVE_NNNNNN`) with
 *   labels, true objects (instances and their classes), images, label images, camera, true pose,
 *   odometry and stamp (readDriveFrame());
 * - a KITTI-style sequence (isKittiSequenceDirectory()): its scans in name order with labels
 *   where `labels/` has them, the LiDAR pose `inv(Tr) · P_i · Tr` from `poses.txt` and `Tr` of
 *   `calib.txt` (identity without calib.txt), stamps from `times.txt` if present;
 * - a folder: its `.pcd` and `.bin` files sorted by name;
 * - a file: one cloud (readCloud(), with the instance ids of a `.label` file).
 * Headers (drive.yaml, frames.csv, poses.txt, calib.txt, times.txt) are read and checked here;
 * frame files only by read().
 * \throws IoError if an input does not exist
 * \throws InvalidInput for a folder without clouds, a malformed drive header (readDriveInfo()),
 * or a sequence whose poses.txt or times.txt has fewer lines than it has scans, or a malformed
 * line (naming FILE:LINE)
 * \ingroup io
 */
FrameSource
openFrameSource(const std::vector<std::string>& inputs, const FrameSourceOptions& options = FrameSourceOptions());

/** \brief Reads a KITTI odometry `poses.txt`: one row-major 3 × 4 [R|t] per line (12 numbers).
 * \throws IoError if it cannot be opened \throws InvalidInput naming FILE:LINE for a line of
 * another count of numbers or a value that is not a finite number \ingroup io */
std::vector<Eigen::Isometry3d>
readKittiPoses(const std::string& path);

/** \brief The `Tr:` entry of a KITTI odometry `calib.txt`: LiDAR (velo) → camera 0, i.e.
 * cam0_T_lidar. \throws IoError if it cannot be opened \throws InvalidInput naming the file if
 * `Tr:` is missing or has not 12 finite numbers \ingroup io */
Eigen::Isometry3d
readKittiLidarToCamera(const std::string& path);

} // namespace io
} // namespace pcl_terrain
