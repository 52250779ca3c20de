// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/calibration/lidar_camera_extrinsic.h>
#include <pcl_terrain/camera/camera_model.h>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <vector>

namespace pcl_terrain {

/** \brief A planar checkerboard calibration target, described by its inner corners.
 * \details The board frame: origin at the first inner corner, x along a row of corners, y along
 * a column, z = 0 on the board. The simulator's `board` (8 × 8 squares of 6.25 cm on 0.5 m) is
 * the default: 7 × 7 inner corners.
 * \ingroup calibration
 */
struct CheckerboardPattern {
  int columns{7};          ///< inner corners along a row (squares across − 1), ≥ 2
  int rows{7};             ///< inner corners along a column (squares down − 1), ≥ 2
  double square_m{0.0625}; ///< side of one square, metres, > 0

  /** \brief Throws InvalidParameter naming the first invalid field. */
  void
  validate() const;

  /** \brief The inner corners in the board frame, row by row (the order of
   * cv::findChessboardCorners), metres. */
  std::vector<cv::Point3f>
  objectPoints() const;

  /** \brief Side lengths of the smallest board that carries the pattern: (columns + 1) and
   * (rows + 1) squares, metres. */
  Eigen::Vector2d
  boardSize() const
  {
    return {(columns + 1) * square_m, (rows + 1) * square_m};
  }
};

/** \brief The inner corners of one checkerboard found in an image, sub-pixel refined, pixels. */
using CheckerboardCorners = std::vector<cv::Point2f>;

/** \brief Finds up to `max_boards` checkerboards of one pattern in an image.
 * \details The classic detector looks for one board among all the image's quadrangles and
 * fails on images showing several, so each board is first isolated: regions of high local
 * grey-level deviation (7 × 7 px windows, σ > 30 grey levels), closed over the squares' flat
 * interiors and opened to drop thin edges such as the horizon, are searched one by one with
 * cv::findChessboardCorners (adaptive threshold, normalized image, fast check; corners refined
 * by cv::cornerSubPix with a window of a third of the corner spacing, so that small boards are
 * not refined into their neighbouring corners), and where that fails with
 * cv::findChessboardCornersSB (exhaustive), which copes with boards printed to the edge. A found
 * board is painted grey and its region searched again, for boards that touch in the image.
 * Boards cut by the image border or partly hidden are not found.
 * \param[in] image CV_8UC1 or CV_8UC3 (BGR)
 * \param[in] pattern the board's inner corners
 * \param[in] max_boards at most this many boards are searched, ≥ 1
 * \return the boards, region by region from the top of the image; empty when there is none
 * \throws InvalidParameter for an empty image, another type, an invalid pattern or max_boards < 1
 * \note A pattern with as many rows as columns has no distinguished first corner: the corner
 * order of a square pattern may be rotated between images. Plane and intrinsics are unaffected.
 * \ingroup calibration
 */
std::vector<CheckerboardCorners>
findCheckerboards(const cv::Mat& image, const CheckerboardPattern& pattern, int max_boards = 8);

/** \brief The pose of a checkerboard in the camera frame, from its corners.
 * \ingroup calibration
 */
struct BoardPose {
  Eigen::Isometry3d camera_T_board{Eigen::Isometry3d::Identity()}; ///< board frame → camera frame (OpenCV axes)
  Plane3d plane;                                      ///< the board's plane in the camera frame
  Eigen::Vector3d centre{0.0, 0.0, 0.0};              ///< centre of the corner grid, camera frame, metres
  double rms_reprojection_px{0.0};                    ///< RMS distance of the re-projected corners to the detected ones
};

/** \brief The board's pose by cv::solvePnP (IPPE for planar targets, then Levenberg–Marquardt)
 * with the camera's intrinsics and distortion.
 * \throws InvalidParameter if the corner count is not columns × rows or the camera is invalid
 * \ingroup calibration
 */
BoardPose
estimateBoardPose(const CheckerboardCorners& corners, const CheckerboardPattern& pattern, const CameraModel& camera);

} // namespace pcl_terrain
