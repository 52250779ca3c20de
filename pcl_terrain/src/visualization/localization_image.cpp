// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/visualization/localization_image.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace pcl_terrain::localization_image {

namespace {

constexpr int title_height = 24;
const cv::Scalar text_colour{235, 235, 235};
const cv::Scalar particle_colour{255, 0, 255};
const cv::Scalar estimate_colour{255, 255, 0};
const cv::Scalar truth_colour{255, 255, 255};
const cv::Scalar obstacle_colour{0, 0, 220};

std::string
number(double value)
{
  std::ostringstream text;
  text << std::setprecision(3) << value;
  return text.str();
}

/** A "nice" tick step (1, 2 or 5 × 10^k) giving about `ticks` ticks over `range`. */
double
tickStep(double range, int ticks)
{
  const double raw = range / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0})
    if (factor * power >= raw)
      return factor * power;
  return 10.0 * power;
}

} // namespace

cv::Mat
particles(const TerrainMap& map,
          const Particles& particles,
          const Pose2d& estimate,
          const std::optional<Pose2d>& true_pose,
          const std::string& title,
          float obstacle_height,
          int pixels_per_cell)
{
  constexpr const char* where = "pcl_terrain::localization_image::particles";
  check::atLeast(where, "pixels_per_cell", pixels_per_cell, 1);
  if (map.cellCount() == 0)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] the map has no cells; expected a map to draw on");
  const int s = pixels_per_cell;
  const TerrainMap::Size size = map.size();
  cv::Mat image(title_height + size.y() * s, std::max(size.x() * s, 240), CV_8UC3, cv::Scalar(0, 0, 0));
  cv::putText(image, title, {4, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, text_colour, 1, cv::LINE_AA);
  const auto& names = map.parameters().class_names;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int cell = it.linearIndex();
    const float height = map.heights()[cell];
    cv::Scalar colour;
    if (std::isfinite(height) && height > obstacle_height)
      colour = obstacle_colour;
    else {
      const int label = map.mostProbableClass(cell);
      if (label == no_class)
        continue;
      const Rgb rgb = classColour(names[static_cast<std::size_t>(label)], label);
      colour = cv::Scalar(rgb[2], rgb[1], rgb[0]);
    }
    cv::rectangle(image, cv::Rect((*it).x() * s, title_height + (size.y() - 1 - (*it).y()) * s, s, s), colour, cv::FILLED);
  }
  const double pixels_per_m = s / map.resolution();
  const auto pixel = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((x - map.origin().x()) * pixels_per_m)),
                     title_height + static_cast<int>(std::lround(size.y() * s - (y - map.origin().y()) * pixels_per_m)));
  };
  for (const Particle& particle : particles)
    cv::circle(image, pixel(particle.x, particle.y), 1, particle_colour, cv::FILLED);
  if (true_pose) {
    const cv::Point p = pixel(true_pose->x(), true_pose->y());
    cv::line(image, p - cv::Point(6, 6), p + cv::Point(6, 6), truth_colour, 2);
    cv::line(image, p - cv::Point(6, -6), p + cv::Point(6, -6), truth_colour, 2);
  }
  const cv::Point e = pixel(estimate.x(), estimate.y());
  cv::circle(image, e, 7, estimate_colour, 2, cv::LINE_AA);
  cv::line(image, e, pixel(estimate.x() + 1.5 * std::cos(estimate.z()), estimate.y() + 1.5 * std::sin(estimate.z())),
           estimate_colour, 2, cv::LINE_AA);
  return image;
}

cv::Mat
plot(const std::vector<Series>& series, const std::string& title, const std::string& x_label, const std::string& y_label,
     int width, int height)
{
  constexpr const char* where = "pcl_terrain::localization_image::plot";
  check::atLeast(where, "width", width, 200);
  check::atLeast(where, "height", height, 150);
  double x_max = 0.0, y_max = 0.0;
  for (const Series& one : series) {
    if (one.x.size() != one.y.size())
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] series '" << one.name << "' has " << one.x.size() << " x and "
                                              << one.y.size() << " y values; expected as many");
    for (std::size_t i = 0; i < one.x.size(); ++i) {
      x_max = std::max(x_max, one.x[i]);
      y_max = std::max(y_max, one.y[i]);
    }
  }
  x_max = x_max > 0.0 ? x_max : 1.0;
  y_max = y_max > 0.0 ? 1.05 * y_max : 1.0;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar ink(40, 40, 40), grid_ink(220, 220, 220);
  const cv::Rect area(60, title_height + 8, width - 80, height - title_height - 56);
  cv::putText(image, title, {4, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1, cv::LINE_AA);
  const auto pixel = [&](double x, double y) {
    return cv::Point(area.x + static_cast<int>(std::lround(x / x_max * area.width)),
                     area.y + area.height - static_cast<int>(std::lround(y / y_max * area.height)));
  };
  const double x_step = tickStep(x_max, 8), y_step = tickStep(y_max, 5);
  for (double x = 0.0; x <= x_max + 1e-9; x += x_step) {
    cv::line(image, pixel(x, 0.0), pixel(x, y_max), grid_ink, 1);
    cv::putText(image, number(x), pixel(x, 0.0) + cv::Point(-8, 16), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  }
  for (double y = 0.0; y <= y_max + 1e-9; y += y_step) {
    cv::line(image, pixel(0.0, y), pixel(x_max, y), grid_ink, 1);
    cv::putText(image, number(y), pixel(0.0, y) + cv::Point(-40, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  }
  cv::rectangle(image, area, ink, 1);
  cv::putText(image, x_label, {area.x + area.width / 2 - 60, height - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  cv::putText(image, y_label, {4, area.y - 2}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& one = series[k];
    for (std::size_t i = 1; i < one.x.size(); ++i)
      cv::line(image, pixel(one.x[i - 1], one.y[i - 1]), pixel(one.x[i], one.y[i]), one.colour, 2, cv::LINE_AA);
    const cv::Point legend(area.x + 10, area.y + 16 + 18 * static_cast<int>(k));
    cv::line(image, legend, legend + cv::Point(20, 0), one.colour, 3);
    cv::putText(image, one.name, legend + cv::Point(26, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  }
  return image;
}

cv::Mat
errorOverDistance(const std::vector<LocalizationFrameRecord>& records, const std::string& title)
{
  Series with_map{"with the map (MCL)", {}, {}, cv::Scalar(200, 80, 0)};
  Series odometry{"odometry alone", {}, {}, cv::Scalar(0, 0, 200)};
  for (const LocalizationFrameRecord& record : records)
    if (record.true_pose) {
      with_map.x.push_back(record.distance_m);
      with_map.y.push_back(record.error_m);
      odometry.x.push_back(record.distance_m);
      odometry.y.push_back(record.odometry_error_m);
    }
  return plot({with_map, odometry}, title, "distance driven [m]", "error [m]");
}

} // namespace pcl_terrain::localization_image
