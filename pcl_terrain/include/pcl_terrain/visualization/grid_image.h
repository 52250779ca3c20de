// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/grid/terrain_grid.h>
#include <pcl_terrain/objects/object_classifier.h>

#include <opencv2/core/mat.hpp>

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain {

/** \brief How bird's-eye grid images are drawn. */
struct GridImageOptions {
  int pixels_per_cell{8};  ///< side of a cell in the image, pixels (>= 1)
  float height_min{-0.1f}; ///< height mapped to the first colour of the height ramp, metres
  float height_max{0.5f};  ///< height mapped to the last colour
};

/** \brief Draws terrain grids seen from above: forward (x) is up, left (y) is left, the sensor
 * footprint is marked at the near edge; empty cells are black, cell borders dark grey.
 * \details Each function returns an 8-bit BGR image (OpenCV's order) with a title bar and a
 * legend. Use composePanels() to put several side by side.
 * \ingroup visualization
 */
/** \brief How grid_image::objectsFromAbove() draws a frame's objects. \ingroup visualization */
struct ObjectImageOptions {
  float range_m{16.0f};          ///< shown ahead and to either side of the sensor, metres (the FX6's range)
  float pixels_per_metre{30.0f}; ///< scale
};

namespace grid_image {

/** \brief The colour of a height on the ramp of height(): OpenCV's jet colour map from
 * options.height_min (blue) to options.height_max (red), clamped; BGR. */
cv::Scalar
heightColour(float height, const GridImageOptions& options);

/** \brief The legend of that ramp: its two ends and its middle, as text (metres) and BGR colour. */
std::vector<std::pair<std::string, cv::Scalar>>
heightLegend(const GridImageOptions& options);

/** \brief Cells coloured by height above ground (blue low … red high). */
cv::Mat
height(const TerrainGrid& grid, const GridImageOptions& options = {});

/** \brief Obstacle cells red, classifiable cells green, other non-empty cells grey. */
cv::Mat
obstacles(const TerrainGrid& grid, const GridImageOptions& options = {});

/** \brief Cells coloured by class (classColour()).
 * \param[in] cell_classes a class index per cell (no_class for none), grid.size() entries
 * \param[in] class_names names of the class indices
 * \param[in] title the title bar text, e.g. "ground truth"
 * \throws InvalidParameter if cell_classes has the wrong size or an index out of range
 */
cv::Mat
classes(const TerrainGrid& grid,
        const std::vector<int>& cell_classes,
        const std::vector<std::string>& class_names,
        const std::string& title,
        const GridImageOptions& options = {});

/** \brief The grid over the camera image: each usable cell patch tinted with its class colour
 * (half transparent) and outlined, with a title bar and the legend.
 * \param[in] image CV_8UC3 BGR camera image
 * \param[in] patches the cells' patches (ImageCellFeatures::patches); unusable ones are skipped
 * \param[in] cell_classes a class index per grid cell (no_class: not drawn)
 * \throws InvalidParameter for an empty or non-BGR image, or a class index out of range
 */
cv::Mat
cameraOverlay(const cv::Mat& image,
              const std::vector<CellPatch>& patches,
              const std::vector<int>& cell_classes,
              const std::vector<std::string>& class_names,
              const std::string& title);

/** \brief A frame's objects from above (§6.6): the points in grey, each cluster's points and
 * upright box (its footprint) in its class colour and numbered by its row of
 * io::objectTableCsv(), the sensor at the bottom centre, x forward up, y left to the left.
 * \param[in] cloud the frame (sensor frame)
 * \param[in] ground_T_sensor the frame's sensor → ground transform
 * \param[in] objects its classified objects
 * \param[in] class_names the object classes
 * \throws InvalidParameter for options out of range, or objects whose boxes, clusters and classes
 * do not match, or a class index out of range
 */
cv::Mat
objectsFromAbove(const pcl::PointCloud<pcl::PointXYZI>& cloud,
                 const Eigen::Isometry3f& ground_T_sensor,
                 const ClassifiedObjects& objects,
                 const std::vector<std::string>& class_names,
                 const ObjectImageOptions& options = {});

/** \brief The objects' upright boxes projected into the camera image (Fig. 6.5a,
 * projectUprightBox()), their edges in their class colour; edges with a corner behind the camera
 * are left out.
 * \param[in] image CV_8UC3 BGR camera image of the frame
 * \param[in] camera the camera model (intrinsics, camera_T_lidar)
 * \param[in] ground_T_lidar the frame's sensor → ground transform
 * \throws InvalidParameter for an empty or non-BGR image, or a class index out of range
 */
cv::Mat
objectsOverCamera(const cv::Mat& image,
                  const CameraModel& camera,
                  const Eigen::Isometry3f& ground_T_lidar,
                  const ClassifiedObjects& objects,
                  const std::vector<std::string>& class_names);

/** \brief Places images side by side on a common height (shorter ones padded black). */
cv::Mat
composePanels(const std::vector<cv::Mat>& panels);

/** \brief Writes an image as PNG atomically (io::writeAtomically()).
 * \throws IoError if it cannot be written
 */
void
writePng(const std::string& path, const cv::Mat& image);

} // namespace grid_image
} // namespace pcl_terrain
