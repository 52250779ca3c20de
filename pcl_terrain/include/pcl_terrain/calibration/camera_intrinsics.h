// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/calibration/checkerboard.h>
#include <pcl_terrain/camera/camera_model.h>

#include <opencv2/core/types.hpp>

#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief The checkerboards found in one calibration image.
 * \ingroup calibration
 */
struct CalibrationImageCorners {
  std::string name;                         ///< where the image came from (a file name), for messages
  cv::Size size;                            ///< image size, pixels
  std::vector<CheckerboardCorners> boards;  ///< every board found (findCheckerboards())
};

/** \brief The checkerboards of one image (findCheckerboards()) with the image's name and size,
 * for calibrateIntrinsics().
 * \param[in] image CV_8UC1, CV_8UC3 (BGR) or CV_8UC4 (BGRA, the alpha is ignored), e.g. of io::readImage()
 * \param[in] name the image's name in messages and reports (its path)
 * \param[in] pattern the board's inner corners
 * \param[in] max_boards at most this many boards per image
 * \throws InvalidParameter as findCheckerboards()
 * \ingroup calibration
 */
CalibrationImageCorners
detectCheckerboards(const cv::Mat& image, const std::string& name, const CheckerboardPattern& pattern, int max_boards = 8);

/** \brief How calibrateIntrinsics() solves.
 * \ingroup calibration
 */
struct IntrinsicCalibrationOptions {
  int min_views{3};   ///< boards needed in all (each board is one view of Zhang's method), ≥ 3
  bool fix_k3{true};  ///< keep k3 = 0: a lens of ordinary field of view does not need it, and with few views it overfits
  bool fix_tangential{false}; ///< keep p1 = p2 = 0
};

/** \brief What one image contributed to the intrinsic calibration.
 * \ingroup calibration
 */
struct CalibrationImageUse {
  std::string name;                ///< CalibrationImageCorners::name
  int boards{0};                   ///< views it contributed (0 = no board found: unused)
  double rms_reprojection_px{0.0}; ///< RMS re-projection error of its corners (0 when unused)
};

/** \brief Result of the intrinsic calibration.
 * \ingroup calibration
 */
struct IntrinsicCalibration {
  CameraModel camera;               ///< width, height, fx, fy, cx, cy, distortion; camera_T_lidar = identity
  double rms_reprojection_px{0.0};  ///< RMS re-projection error over every corner of every view
  int views{0};                     ///< boards used
  std::vector<CalibrationImageUse> images; ///< per image, in input order
};

/** \brief Intrinsic camera calibration from checkerboard views (Zhang's method as in Bouguet's
 * toolbox, §4.5) by cv::calibrateCamera: fx, fy, cx, cy and OpenCV's (k1, k2, p1, p2, k3).
 * \details Every board of every image is one view with its own pose. Images without a board are
 * listed as unused and otherwise ignored.
 * \code
 * std::vector<pcl_terrain::CalibrationImageCorners> found;
 * for (const auto& file : files)
 *   found.push_back(pcl_terrain::detectCheckerboards(pcl_terrain::io::readImage(file), file, pattern));
 * const auto calibration = pcl_terrain::calibrateIntrinsics(found, pattern);
 * \endcode
 * \throws InvalidInput when the images differ in size (naming the first that differs from the
 * first image), or fewer than options.min_views boards were found (naming the images without a
 * board)
 * \throws InvalidParameter for an invalid pattern or min_views < 3
 * \ingroup calibration
 */
IntrinsicCalibration
calibrateIntrinsics(const std::vector<CalibrationImageCorners>& images,
                    const CheckerboardPattern& pattern,
                    const IntrinsicCalibrationOptions& options = IntrinsicCalibrationOptions{});

/** \brief Known intrinsics (e.g. from a calibration file) in place of calibrateIntrinsics(), for
 * the extrinsic step: every board of the images counts as a view, with no re-projection error.
 * \param[in] camera the known intrinsics
 * \param[in] images the checkerboard corners of the calibration images
 * \param[in] source names the intrinsics in messages (e.g. their file)
 * \throws InvalidInput naming the first image whose size is not the camera's
 * \ingroup calibration
 */
IntrinsicCalibration
knownIntrinsics(const CameraModel& camera, const std::vector<CalibrationImageCorners>& images,
                const std::string& source);

} // namespace pcl_terrain
