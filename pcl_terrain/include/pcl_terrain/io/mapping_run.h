// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/mapping/map_evaluation.h>
#include <pcl_terrain/pipeline/mapping_session.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::io {

/** \brief Which pose a frame is mapped at. \ingroup io */
enum class MapPoses {
  odometry, ///< the robot's odometry and the LiDAR mounting (drives); a source without odometry uses its true poses
  true_pose ///< the true LiDAR pose (a drive's simulated truth, a sequence's poses.txt)
};

/** \brief The sensor pose a frame is mapped at: odom_T_robot · robot_T_lidar from the odometry
 * (x, y, yaw) and the mounting, or the true world_T_lidar (§6.3 maps in the odometry frame).
 * \throws InvalidInput naming the frame when it has no pose of the kind asked for
 * \ingroup io
 */
Eigen::Isometry3d
mapPoseOf(const SourceFrame& frame, MapPoses poses);

/** \brief A frame's point labels as indices into `classes` (by name; a class the model does not
 * know, such as `obstacle`, becomes no_class); empty for an unlabelled frame.
 * \ingroup io
 */
std::vector<int>
labelsInClasses(const SourceFrame& frame, const std::vector<std::string>& classes);

/** \brief The one walk over a source's frames of the tools (mapFrames(), localizeFrames()):
 * each frame is read and handed to `process`, in order, and `done` is called after it with the
 * reason it failed, empty when it did not.
 * \details A frame whose files are missing or corrupt, or that `process` rejects (IoError,
 * InvalidInput), is skipped: the state built so far survives it.
 * \param[in] source the frames
 * \param[in] process called with the position and the frame read
 * \param[in] done called after every frame with its position and the failure's message (may be empty)
 * \returns "NAME: message" per frame that was skipped
 * \throws what `process` or `done` throw besides IoError and InvalidInput
 * \ingroup io
 */
std::vector<std::string>
forEachFrame(const FrameSource& source,
             const std::function<void(std::size_t, const SourceFrame&)>& process,
             const std::function<void(std::size_t, const std::string&)>& done = {});

/** \brief What mapFrames() reports after each frame. \ingroup io */
struct MappingProgress {
  std::size_t index{0};                        ///< frame position in the source
  std::size_t frames{0};                       ///< frames in the source
  const std::string* name{nullptr};            ///< the frame's name
  const SpatioTemporalFrame* result{nullptr};  ///< null for a frame that failed
  std::string error;                           ///< why it failed (empty otherwise)
  bool labelled{false};                        ///< whether it was scored
};

/** \brief How mapFrames() runs. \ingroup io */
struct MappingRunOptions {
  MapPoses poses{MapPoses::odometry};
  /** \brief Write the map as a PNG (writeMapImage()) after every n-th frame and the last; 0: never. */
  std::size_t png_every{0};
  std::string png_directory;                   ///< where those PNGs go (`map_NNNNNN.png`, the frame count)
  int png_pixels_per_cell{2};                  ///< their scale
  std::function<void(const MappingProgress&)> progress; ///< called after every frame (may be empty)
};

/** \brief What mapFrames() did. \ingroup io */
struct MappingRunSummary {
  std::size_t frames{0};   ///< in the source
  std::size_t mapped{0};   ///< processed into the map
  std::size_t labelled{0}; ///< of them, with point labels (scored)
  std::vector<std::string> failures; ///< "NAME: message" per frame that was skipped
  double total_ms{0.0};    ///< sum of the mapped frames' stage times
  double map_ms{0.0};      ///< of it, projection + temporal update (SpatioTemporalTimes::map_ms)
  double elevation_ms{0.0}; ///< of it, the elevation filter
  std::size_t pngs{0};     ///< map PNGs written
};

/** \brief Feeds every frame of a source into a mapping session, in order: the one frame loop of
 * `pcl_terrain map` (and of every tool that builds a map from recorded frames).
 * \details Each frame is read, posed (mapPoseOf()), labelled in the model's classes
 * (labelsInClasses()) and processed; a frame that does not continue the previous one (a new drive
 * or sequence) starts a new run of the session (the ground plane is tracked anew, the map kept).
 * A frame whose files are missing or corrupt, or that the pipeline rejects (IoError,
 * InvalidInput), is reported and skipped: the map built so far survives it.
 * \code
 * pcl_terrain::MappingSession session(config, classifier, {});
 * const auto summary = pcl_terrain::io::mapFrames(io::openFrameSource(inputs), session, {});
 * io::saveTerrainMap(session.map(), "out/map");
 * \endcode
 * \throws IoError if a map PNG cannot be written (a frame without the pose asked for is not
 * thrown: it is one of the reported failures)
 * \ingroup io
 */
MappingRunSummary
mapFrames(const FrameSource& source, MappingSession& session, const MappingRunOptions& options = MappingRunOptions());

/** \brief A map scored against the ground truth its inputs carry. \ingroup io */
struct MapScore {
  /** \brief What the truth was: `terrain raster of DRIVE`, `labelled points`, or empty (none). */
  std::string truth;
  ConfusionMatrix terrain{1};               ///< the map's classes against the truth (scoreTerrainMap())
  std::optional<ElevationScore> elevation;  ///< with a true elevation raster (simulated drives)
};

/** \brief Scores a map against the truth of its inputs: when every input is a drive, the first
 * drive's true terrain raster (class under each map cell's centre) and its elevation raster when
 * it has one; otherwise the session's point truth (labelled points registered by their poses,
 * cell majority) when it collected one.
 * \details Drives are expected to be of one world. With odometry poses, the drift counts against
 * the map, as it would for a robot using it.
 * \param[in] map the map (its classes name the scored classes; raster classes it lacks are not scored)
 * \param[in] inputs the inputs of the run, as given to openFrameSource()
 * \param[in] point_truth the session's point truth, or null
 * \param[in] obstacle_height τ of the obstacle comparison, metres
 * \throws IoError, InvalidInput as readTerrainRaster(), readDriveElevation()
 * \ingroup io
 */
MapScore
scoreMap(const TerrainMap& map, const std::vector<std::string>& inputs, const PointLabelTruth* point_truth, float obstacle_height);

} // namespace pcl_terrain::io
