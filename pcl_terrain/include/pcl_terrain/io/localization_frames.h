// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/pipeline/localization_run.h>

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace pcl_terrain::io {

/** \brief What localizeFrames() reports after each frame. \ingroup io */
struct LocalizationProgress {
  std::size_t index{0};                          ///< frame position in the source
  std::size_t frames{0};                         ///< frames in the source
  const LocalizationFrameRecord* record{nullptr}; ///< null for a frame that failed
  double stamp_s{0.0};                           ///< the frame's stamp (its position without one)
  std::string error;                             ///< why it failed (empty otherwise)
};

/** \brief The input of LocalizationRun::process() for a frame of a source: its cloud, image and
 * camera, its odometry (NaN without one, which process() refuses), its mounting (identity
 * without one) and, where the frame has its true LiDAR pose, the true robot pose
 * planarPose(world_T_lidar · robot_T_lidar⁻¹).
 * \ingroup io
 */
LocalizationFrameInput
localizationInputOf(const SourceFrame& frame);

/** \brief Localizes every frame of a source in order with a run: the frame loop of
 * `pcl_terrain localize`, the same walk as mapFrames() (forEachFrame()).
 * \details A frame whose files are missing or corrupt, or that the run rejects (IoError,
 * InvalidInput: a non-finite or jumping odometry, a bad cloud), is reported and skipped; the
 * filter is unchanged by it.
 * \code
 * pcl_terrain::LocalizationRun run(config, classifier, map, true_terrain, parameters);
 * const auto failures = pcl_terrain::io::localizeFrames(pcl_terrain::io::openFrameSource({"out/drive2"}), run);
 * const pcl_terrain::LocalizationSummary summary = run.summary();
 * \endcode
 * \param[in] source the frames of one drive
 * \param[in,out] run the localization run
 * \param[in] progress called after every frame (may be empty)
 * \returns "NAME: message" per frame that was skipped
 * \throws what `progress` throws, and InvalidParameter as LocalizationRun::process() (a
 * kidnapping before the run has driven far enough)
 * \ingroup io
 */
std::vector<std::string>
localizeFrames(const FrameSource& source,
               LocalizationRun& run,
               const std::function<void(const LocalizationProgress&)>& progress = {});

/** \brief The header line of `localize`'s frames.csv, one column per field of a
 * LocalizationFrameRecord (docs/localization.md, "Output"). \ingroup io */
std::string
localizationCsvHeader();

/** \brief One row of frames.csv under localizationCsvHeader(); true pose and errors are empty
 * for a frame without truth. \param[in] stamp_s the frame's stamp \ingroup io */
void
writeLocalizationCsvRow(std::ostream& out, const LocalizationFrameRecord& record, double stamp_s);

/** \brief How far a drive's odometry is from its true positions, |odometry − truth| in x, y. \ingroup io */
struct OdometryDrift {
  double mean_m{0.0};  ///< over the frames
  double max_m{0.0};   ///< the worst frame
  double final_m{0.0}; ///< the last frame
};

/** \brief The odometry drift of a drive over its frames (a map built from it at its odometry
 * carries that drift; all zero for a drive without frames). \ingroup io */
OdometryDrift
odometryDrift(const DriveInfo& info);

} // namespace pcl_terrain::io
