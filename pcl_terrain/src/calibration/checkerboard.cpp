// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/calibration/checkerboard.h>
#include <pcl_terrain/common/parameter_check.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

void
CheckerboardPattern::validate() const
{
  constexpr const char* where = "pcl_terrain::CheckerboardPattern";
  check::atLeast(where, "columns", columns, 2);
  check::atLeast(where, "rows", rows, 2);
  check::greater(where, "square_m", square_m, 0.0);
}

std::vector<cv::Point3f>
CheckerboardPattern::objectPoints() const
{
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<std::size_t>(columns * rows));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      points.emplace_back(static_cast<float>(c * square_m), static_cast<float>(r * square_m), 0.0f);
  return points;
}

namespace {

/** The smallest distance between neighbouring corners of the grid, pixels. */
double
cornerSpacing(const CheckerboardCorners& corners, int columns, int rows)
{
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const cv::Point2f& p = corners[static_cast<std::size_t>(r * columns + c)];
      if (c + 1 < columns)
        spacing = std::min(spacing, cv::norm(p - corners[static_cast<std::size_t>(r * columns + c + 1)]));
      if (r + 1 < rows)
        spacing = std::min(spacing, cv::norm(p - corners[static_cast<std::size_t>((r + 1) * columns + c)]));
    }
  return spacing;
}

/** The board's outline: the outer corner grid extended by one square on every side, then by a
 * further 10 % around its centre. */
std::vector<cv::Point>
boardOutline(const CheckerboardCorners& corners, int columns, int rows)
{
  const auto at = [&](int r, int c) { return corners[static_cast<std::size_t>(r * columns + c)]; };
  const int last_r = rows - 1, last_c = columns - 1;
  const std::vector<cv::Point2f> outer{2.0f * at(0, 0) - at(1, 1), 2.0f * at(0, last_c) - at(1, last_c - 1),
                                       2.0f * at(last_r, last_c) - at(last_r - 1, last_c - 1),
                                       2.0f * at(last_r, 0) - at(last_r - 1, 1)};
  const cv::Point2f centre = 0.25f * (outer[0] + outer[1] + outer[2] + outer[3]);
  std::vector<cv::Point> outline;
  for (const cv::Point2f& p : outer)
    outline.emplace_back(centre + 1.1f * (p - centre));
  return outline;
}

/** Regions that may hold a board: where the local grey-level deviation is high, closed over the
 * squares' flat interiors and opened to drop thin edges such as the horizon, one rectangle (with
 * a margin) per connected region. */
std::vector<cv::Rect>
candidateRegions(const cv::Mat& grey)
{
  cv::Mat value, mean, mean_of_squares;
  grey.convertTo(value, CV_32F);
  cv::blur(value, mean, cv::Size(7, 7));
  cv::blur(value.mul(value), mean_of_squares, cv::Size(7, 7));
  cv::Mat mask = (mean_of_squares - mean.mul(mean)) > 30.0 * 30.0;
  const int side = std::max(5, grey.cols / 30) | 1; // 21 px at 640 px
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(side, side)));
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(side - 2, side - 2)));
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids);
  std::vector<cv::Rect> regions;
  const cv::Rect image(0, 0, grey.cols, grey.rows);
  const int margin = side / 2 + 2;
  for (int i = 1; i < count; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= 2 * side * side)
      regions.push_back(cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT) - margin, stats.at<int>(i, cv::CC_STAT_TOP) - margin,
                                 stats.at<int>(i, cv::CC_STAT_WIDTH) + 2 * margin,
                                 stats.at<int>(i, cv::CC_STAT_HEIGHT) + 2 * margin) &
                        image);
  return regions;
}

/** One board in a region: the classic detector (fast check, then cornerSubPix), else the
 * sector-based one, which copes better with clutter and boards without a white margin. */
bool
findOneBoard(const cv::Mat& region, const cv::Size& size, CheckerboardCorners& corners)
{
  if (cv::findChessboardCorners(region, size, corners,
                                cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK)) {
    // A window reaching the neighbouring corners would pull toward them, hence a third of the spacing.
    const int half = std::clamp(static_cast<int>(std::lround(cornerSpacing(corners, size.width, size.height) / 3.0)), 2, 11);
    cv::cornerSubPix(region, corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
    return true;
  }
  return cv::findChessboardCornersSB(region, size, corners, cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE);
}

} // namespace

std::vector<CheckerboardCorners>
findCheckerboards(const cv::Mat& image, const CheckerboardPattern& pattern, int max_boards)
{
  constexpr const char* where = "pcl_terrain::findCheckerboards";
  pattern.validate();
  check::atLeast(where, "max_boards", max_boards, 1);
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] image is empty or not CV_8UC1 / CV_8UC3");
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image.clone();
  const cv::Size size(pattern.columns, pattern.rows);
  std::vector<CheckerboardCorners> boards;
  for (const cv::Rect& rect : candidateRegions(grey)) {
    // A region may hold several boards that touch in the image: after each one found, it is
    // painted grey (extended by one square) and the region searched again.
    cv::Mat region = grey(rect).clone();
    CheckerboardCorners corners;
    while (static_cast<int>(boards.size()) < max_boards && findOneBoard(region, size, corners)) {
      cv::fillConvexPoly(region, boardOutline(corners, size.width, size.height), cv::Scalar(128));
      for (cv::Point2f& corner : corners)
        corner += cv::Point2f(static_cast<float>(rect.x), static_cast<float>(rect.y));
      boards.push_back(corners);
    }
  }
  return boards;
}

BoardPose
estimateBoardPose(const CheckerboardCorners& corners, const CheckerboardPattern& pattern, const CameraModel& camera)
{
  pattern.validate();
  camera.validate("camera.");
  if (corners.size() != static_cast<std::size_t>(pattern.columns * pattern.rows))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::estimateBoardPose] " << corners.size() << " corners; expected "
                                                                            << pattern.columns << " x " << pattern.rows);
  const cv::Matx33d k(camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0);
  const std::vector<double> distortion(camera.distortion.begin(), camera.distortion.end());
  const std::vector<cv::Point3f> object = pattern.objectPoints();
  cv::Mat rvec, tvec;
  cv::solvePnP(object, corners, k, distortion, rvec, tvec, false, cv::SOLVEPNP_IPPE);
  cv::solvePnPRefineLM(object, corners, k, distortion, rvec, tvec);

  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, k, distortion, projected);
  double sum = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Point2f d = projected[i] - corners[i];
    sum += d.dot(d);
  }
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  cv::cv2eigen(rotation, r);
  cv::cv2eigen(tvec, t);

  BoardPose pose;
  pose.camera_T_board.linear() = r;
  pose.camera_T_board.translation() = t;
  pose.rms_reprojection_px = std::sqrt(sum / static_cast<double>(corners.size()));
  pose.centre = pose.camera_T_board * Eigen::Vector3d(0.5 * (pattern.columns - 1) * pattern.square_m,
                                                      0.5 * (pattern.rows - 1) * pattern.square_m, 0.0);
  pose.plane.normal = r.col(2);
  pose.plane.distance = pose.plane.normal.dot(t);
  if (pose.plane.distance < 0.0) {
    pose.plane.normal = -pose.plane.normal;
    pose.plane.distance = -pose.plane.distance;
  }
  return pose;
}

} // namespace pcl_terrain
