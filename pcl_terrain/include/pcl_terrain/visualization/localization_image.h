// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/localization/particle.h>
#include <pcl_terrain/mapping/terrain_map.h>
#include <pcl_terrain/pipeline/localization_run.h>

#include <opencv2/core/mat.hpp>

#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Images of a localization run: the particles over the map (as Fig. 6.6c) and the error
 * over the distance driven.
 * \details Each function returns an 8-bit BGR image with a title bar; write it with
 * grid_image::writePng().
 * \ingroup visualization
 */
namespace localization_image {

/** \brief The map seen from above (north up, `pixels_per_cell` per cell): cells in the colour of
 * their most probable class (classColour(), black without data), cells higher than
 * `obstacle_height` red; the particles as magenta dots, the estimate as a cyan circle with its
 * heading, the true pose (when given) as a white cross. All poses in the map frame.
 * \throws InvalidParameter for pixels_per_cell < 1 or an empty map */
cv::Mat
particles(const TerrainMap& map,
          const Particles& particles,
          const Pose2d& estimate,
          const std::optional<Pose2d>& true_pose,
          const std::string& title,
          float obstacle_height = 0.15f,
          int pixels_per_cell = 2);

/** \brief One series of an error plot: y over x, drawn in `colour` (BGR). */
struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  cv::Scalar colour;
};

/** \brief A line plot of the series on common axes from 0 to their largest x and y, with ticks,
 * axis labels and a legend; width × height pixels.
 * \throws InvalidParameter for series whose x and y differ in length, or a size below 200 × 150 */
cv::Mat
plot(const std::vector<Series>& series,
     const std::string& title,
     const std::string& x_label,
     const std::string& y_label,
     int width = 800,
     int height = 400);

/** \brief The position error over the distance driven of a localization run (§6.7): the filter's
 * ("with the map (MCL)", blue) beside odometry alone (red), over the records with a true pose, as
 * plot() draws them; records without a true pose are left out.
 * \param[in] records LocalizationRun::records()
 * \ingroup visualization
 */
cv::Mat
errorOverDistance(const std::vector<LocalizationFrameRecord>& records, const std::string& title);

} // namespace localization_image
} // namespace pcl_terrain
