// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/visualization/grid_image.h>

#include <pcl/common/point_tests.h>


#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>

namespace pcl_terrain::grid_image {

namespace {

constexpr int title_height = 24;
constexpr int legend_row_height = 18;
const cv::Scalar background{0, 0, 0};
const cv::Scalar border{60, 60, 60};
const cv::Scalar text_colour{235, 235, 235};

cv::Scalar
bgr(const Rgb& rgb)
{
  return {static_cast<double>(rgb[2]), static_cast<double>(rgb[1]), static_cast<double>(rgb[0])};
}

struct LegendEntry {
  std::string text;
  cv::Scalar colour;
};

/** Draws the legend's rows from y downwards. */
void
drawLegend(cv::Mat& image, int y0, const std::vector<LegendEntry>& legend)
{
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const int y = y0 + static_cast<int>(i) * legend_row_height;
    cv::rectangle(image, cv::Rect(4, y + 2, 12, 12), legend[i].colour, cv::FILLED);
    cv::putText(image, legend[i].text, {22, y + 13}, cv::FONT_HERSHEY_SIMPLEX, 0.42, text_colour, 1, cv::LINE_AA);
  }
}

/** The legend rows of the classes marked present. */
std::vector<LegendEntry>
legendOf(const std::vector<std::string>& class_names, const std::vector<bool>& present)
{
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < class_names.size(); ++i)
    if (present[i])
      legend.push_back({class_names[i], bgr(classColour(class_names[i], static_cast<int>(i)))});
  return legend;
}

/** The class of object `o`, checked against the class list. */
int
objectClass(const ClassifiedObjects& objects, std::size_t o, const std::vector<std::string>& class_names,
            const char* where)
{
  const int c = objects.classes[o];
  if (c < 0 || c >= static_cast<int>(class_names.size()))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] object " << o << " has class " << c << " of "
                                            << class_names.size());
  return c;
}

/** `body` with a title bar above and the legend below. */
cv::Mat
framed(const cv::Mat& body, const std::string& title, const std::vector<LegendEntry>& legend)
{
  const int width = std::max(body.cols, 220);
  const int height = title_height + body.rows + legend_row_height * static_cast<int>(legend.size()) + 6;
  cv::Mat out(height, width, CV_8UC3, background);
  cv::putText(out, title, {4, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, text_colour, 1, cv::LINE_AA);
  body.copyTo(out(cv::Rect(0, title_height, body.cols, body.rows)));
  drawLegend(out, title_height + body.rows + 4, legend);
  return out;
}

/** Draws the cells with `colourOf` (nullopt-like: return false to leave a cell black), a title
 * bar above and the legend below. */
cv::Mat
drawGrid(const TerrainGrid& grid,
         const GridImageOptions& options,
         const std::string& title,
         const std::function<bool(int, cv::Scalar&)>& colourOf,
         const std::vector<LegendEntry>& legend)
{
  check::atLeast("pcl_terrain::grid_image", "pixels_per_cell", options.pixels_per_cell, 1);
  const int s = options.pixels_per_cell;
  const int grid_width = std::max(grid.cols() * s, 1);
  const int grid_height = std::max(grid.rows() * s, 1);
  const int width = std::max(grid_width, 220);
  const int height = title_height + grid_height + legend_row_height * static_cast<int>(legend.size()) + 6;
  cv::Mat image(height, width, CV_8UC3, background);
  cv::putText(image, title, {4, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, text_colour, 1, cv::LINE_AA);

  const int x0 = (width - grid_width) / 2;
  for (int cell = 0; cell < grid.size(); ++cell) {
    cv::Scalar colour;
    if (!colourOf(cell, colour))
      continue;
    // Row (x, forward) grows upwards, column (y, left) grows to the left.
    const int px = x0 + (grid.cols() - 1 - cell % grid.cols()) * s;
    const int py = title_height + (grid.rows() - 1 - cell / grid.cols()) * s;
    cv::rectangle(image, cv::Rect(px, py, s, s), colour, cv::FILLED);
    if (s >= 4)
      cv::rectangle(image, cv::Rect(px, py, s, s), border, 1);
  }

  // The sensor footprint (ground-frame origin), clamped onto the grid's edge when outside it.
  const GridGeometry& g = grid.geometry();
  const float origin_col = g.y_max / g.cell_size;  // columns from the left edge
  const float origin_row = -g.x_min / g.cell_size; // rows from the near edge
  const cv::Point origin(
      std::clamp(x0 + static_cast<int>(origin_col * static_cast<float>(s)), x0, x0 + grid_width - 1),
      std::clamp(title_height + grid_height - static_cast<int>(origin_row * static_cast<float>(s)), title_height,
                 title_height + grid_height - 1));
  cv::drawMarker(image, origin, {255, 255, 255}, cv::MARKER_TRIANGLE_UP, 10, 2);

  drawLegend(image, title_height + grid_height + 4, legend);
  return image;
}

std::string
metres(float value)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << value << " m";
  return text.str();
}

} // namespace

cv::Scalar
heightColour(float height, const GridImageOptions& options)
{
  // OpenCV's jet colour map, looked up once.
  static const cv::Mat jet = [] {
    cv::Mat ramp(1, 256, CV_8UC1), coloured;
    for (int i = 0; i < 256; ++i)
      ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
    cv::applyColorMap(ramp, coloured, cv::COLORMAP_JET);
    return coloured;
  }();
  const float span = std::max(options.height_max - options.height_min, 1e-6f);
  const float t = std::clamp((height - options.height_min) / span, 0.0f, 1.0f);
  const auto pixel = jet.at<cv::Vec3b>(0, static_cast<int>(std::lround(t * 255.0f)));
  return {static_cast<double>(pixel[0]), static_cast<double>(pixel[1]), static_cast<double>(pixel[2])};
}

std::vector<std::pair<std::string, cv::Scalar>>
heightLegend(const GridImageOptions& options)
{
  const float middle = 0.5f * (options.height_min + options.height_max);
  return {{"<= " + metres(options.height_min), heightColour(options.height_min, options)},
          {metres(middle), heightColour(middle, options)},
          {">= " + metres(options.height_max), heightColour(options.height_max, options)}};
}

cv::Mat
height(const TerrainGrid& grid, const GridImageOptions& options)
{
  return drawGrid(
      grid, options, "height above ground",
      [&](int cell, cv::Scalar& colour) {
        if (grid.pointCount(cell) == 0)
          return false;
        colour = heightColour(grid.height(cell), options);
        return true;
      },
      [&] {
        std::vector<LegendEntry> legend;
        for (const auto& [text, colour] : heightLegend(options))
          legend.push_back({text, colour});
        return legend;
      }());
}

cv::Mat
obstacles(const TerrainGrid& grid, const GridImageOptions& options)
{
  const cv::Scalar obstacle = bgr(classColour(obstacle_class_name, 0));
  const cv::Scalar classifiable{60, 170, 60};
  const cv::Scalar sparse{120, 120, 120};
  return drawGrid(
      grid, options, "obstacles",
      [&](int cell, cv::Scalar& colour) {
        if (grid.pointCount(cell) == 0)
          return false;
        colour = grid.isObstacle(cell) ? obstacle : grid.isClassifiable(cell) ? classifiable : sparse;
        return true;
      },
      {{"obstacle", obstacle}, {"classifiable", classifiable}, {"too few points", sparse}});
}

cv::Mat
classes(const TerrainGrid& grid,
        const std::vector<int>& cell_classes,
        const std::vector<std::string>& class_names,
        const std::string& title,
        const GridImageOptions& options)
{
  if (cell_classes.size() != static_cast<std::size_t>(grid.size()))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::grid_image::classes] "
                                            << cell_classes.size() << " cell classes for a grid of "
                                            << grid.size() << " cells");
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < class_names.size(); ++i)
    legend.push_back({class_names[i], bgr(classColour(class_names[i], static_cast<int>(i)))});
  return drawGrid(
      grid, options, title,
      [&](int cell, cv::Scalar& colour) {
        const int c = cell_classes[cell];
        if (c == no_class)
          return false;
        if (c < 0 || c >= static_cast<int>(class_names.size()))
          PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::grid_image::classes] cell "
                                                  << cell << " has class " << c << " of "
                                                  << class_names.size());
        colour = legend[c].colour;
        return true;
      },
      legend);
}

cv::Mat
cameraOverlay(const cv::Mat& image,
              const std::vector<CellPatch>& patches,
              const std::vector<int>& cell_classes,
              const std::vector<std::string>& class_names,
              const std::string& title)
{
  constexpr const char* where = "pcl_terrain::grid_image::cameraOverlay";
  if (image.empty() || image.type() != CV_8UC3)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] needs a non-empty 8-bit BGR image");
  cv::Mat tinted = image.clone(), outlines(image.size(), CV_8UC1, cv::Scalar(0));
  std::vector<bool> present(class_names.size(), false);
  for (const auto& patch : patches) {
    if (!patch.usable || patch.cell < 0 || static_cast<std::size_t>(patch.cell) >= cell_classes.size())
      continue;
    const int c = cell_classes[static_cast<std::size_t>(patch.cell)];
    if (c == no_class)
      continue;
    if (c < 0 || c >= static_cast<int>(class_names.size()))
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] cell " << patch.cell << " has class " << c << " of "
                                              << class_names.size());
    present[static_cast<std::size_t>(c)] = true;
    tinted(patch.bounds).setTo(bgr(classColour(class_names[static_cast<std::size_t>(c)], c)), patch.mask);
    // The patch's border: mask minus its erosion.
    cv::Mat inner;
    cv::erode(patch.mask, inner, cv::Mat());
    outlines(patch.bounds).setTo(255, patch.mask - inner);
  }
  cv::Mat blended;
  cv::addWeighted(image, 0.55, tinted, 0.45, 0.0, blended);
  blended.setTo(border, outlines);
  return framed(blended, title, legendOf(class_names, present));
}

cv::Mat
objectsFromAbove(const pcl::PointCloud<pcl::PointXYZI>& cloud,
                 const Eigen::Isometry3f& ground_T_sensor,
                 const ClassifiedObjects& objects,
                 const std::vector<std::string>& class_names,
                 const ObjectImageOptions& options)
{
  constexpr const char* where = "pcl_terrain::grid_image::objectsFromAbove";
  check::greater(where, "pixels_per_metre", options.pixels_per_metre, 0.0f);
  check::greater(where, "range_m", options.range_m, 0.0f);
  const auto& boxes = objects.detected.features.boxes;
  if (objects.classes.size() != boxes.size() || objects.detected.clusters.size() != boxes.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << boxes.size() << " boxes, " << objects.classes.size()
                                            << " classes and " << objects.detected.clusters.size()
                                            << " clusters; expected one of each per object");
  // Ground frame x forward (up in the image), y left (left in the image); the sensor at the
  // bottom centre, `range_m` ahead and to either side.
  const float r = options.range_m, k = options.pixels_per_metre;
  const int side = static_cast<int>(std::ceil(2.0f * r * k)), depth = static_cast<int>(std::ceil(r * k));
  cv::Mat body(depth, side, CV_8UC3, background);
  const auto pixel = [&](const Eigen::Vector2f& xy) {
    return cv::Point2f((r - xy.y()) * k, (r - xy.x()) * k);
  };
  for (const auto& point : cloud)
    if (pcl::isXYZFinite(point))
      cv::circle(body, pixel((ground_T_sensor * point.getVector3fMap()).head<2>()), 1, {140, 140, 140}, cv::FILLED);
  std::vector<bool> present(class_names.size(), false);
  for (std::size_t o = 0; o < boxes.size(); ++o) {
    const int c = objectClass(objects, o, class_names, where);
    present[static_cast<std::size_t>(c)] = true;
    const cv::Scalar colour = bgr(classColour(class_names[static_cast<std::size_t>(c)], c));
    for (const auto index : objects.detected.clusters[o].indices)
      cv::circle(body, pixel((ground_T_sensor * cloud[static_cast<std::size_t>(index)].getVector3fMap()).head<2>()), 1,
                 colour, cv::FILLED);
    std::vector<cv::Point> corners;
    for (const auto& corner : boxes[o].footprint())
      corners.push_back(pixel(corner));
    cv::polylines(body, corners, true, colour, 2, cv::LINE_AA);
    cv::putText(body, std::to_string(o), pixel(boxes[o].centre) + cv::Point2f(4.0f, -4.0f), cv::FONT_HERSHEY_SIMPLEX,
                0.4, text_colour, 1, cv::LINE_AA);
  }
  cv::drawMarker(body, pixel(Eigen::Vector2f::Zero()) - cv::Point2f(0.0f, 6.0f), {255, 255, 255},
                 cv::MARKER_TRIANGLE_UP, 10, 2);
  return framed(body, "objects from above (" + std::to_string(boxes.size()) + ")", legendOf(class_names, present));
}

cv::Mat
objectsOverCamera(const cv::Mat& image,
                  const CameraModel& camera,
                  const Eigen::Isometry3f& ground_T_lidar,
                  const ClassifiedObjects& objects,
                  const std::vector<std::string>& class_names)
{
  constexpr const char* where = "pcl_terrain::grid_image::objectsOverCamera";
  if (image.empty() || image.type() != CV_8UC3)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] needs a non-empty 8-bit BGR image");
  const auto& boxes = objects.detected.features.boxes;
  if (objects.classes.size() != boxes.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << boxes.size() << " boxes and " << objects.classes.size()
                                            << " classes; expected one class per box");
  // The box's twelve edges: four at the bottom, four at the top, four upright (corners() order).
  constexpr int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  cv::Mat out = image.clone();
  std::vector<bool> present(class_names.size(), false);
  for (std::size_t o = 0; o < boxes.size(); ++o) {
    const int c = objectClass(objects, o, class_names, where);
    const auto corners = projectUprightBox(boxes[o], camera, ground_T_lidar);
    const cv::Scalar colour = bgr(classColour(class_names[static_cast<std::size_t>(c)], c));
    bool drawn = false;
    for (const auto& edge : edges) {
      const auto& a = corners[static_cast<std::size_t>(edge[0])];
      const auto& b = corners[static_cast<std::size_t>(edge[1])];
      if (!a || !b)
        continue; // a corner behind the camera
      cv::line(out, cv::Point2d(a->x(), a->y()), cv::Point2d(b->x(), b->y()), colour, 2, cv::LINE_AA);
      drawn = true;
    }
    present[static_cast<std::size_t>(c)] = present[static_cast<std::size_t>(c)] || drawn;
  }
  return framed(out, "objects over the camera image", legendOf(class_names, present));
}

cv::Mat
composePanels(const std::vector<cv::Mat>& panels)
{
  int height = 0;
  for (const auto& panel : panels)
    height = std::max(height, panel.rows);
  std::vector<cv::Mat> padded;
  for (const auto& panel : panels) {
    cv::Mat p;
    cv::copyMakeBorder(panel, p, 0, height - panel.rows, 0, 8, cv::BORDER_CONSTANT, background);
    padded.push_back(p);
  }
  cv::Mat image;
  if (!padded.empty())
    cv::hconcat(padded, image);
  return image;
}

void
writePng(const std::string& path, const cv::Mat& image)
{
  io::writeImageAtomically(path, image);
}

} // namespace pcl_terrain::grid_image
