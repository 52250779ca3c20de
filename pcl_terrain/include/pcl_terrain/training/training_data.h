// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/features/lidar_feature_set.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/input_limits.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::training {

/** \brief How loadTrainingData() turns inputs into labelled samples.
 * \ingroup training
 */
struct TrainingDataOptions {
  /** \brief A LiDAR feature set (lidar_feature_set_names: `lidar` = Eq. 4.4, for cells of clouds,
   * drives or feature CSVs; the others for clouds and drives) or an image descriptor
   * (imageFeatureType(): `lbp`, `ltp`, `tsurf`, `mean_rgb`, `colour`, …) for images in class
   * folders or camera patches of drives. Empty (default): chosen by the inputs,
   * defaultFeatureSet(). */
  std::string features;
  ImageFeatureParameters image;      ///< LTP threshold, TSURF scale (image features only)
  /** \brief Classes, in model order; empty = every class found (after class_map) but `obstacle`,
   * sorted by name. Samples of other classes are left out. */
  std::vector<std::string> classes;
  /** \brief Renames ground-truth classes or class folders (raw → class), e.g. sett → cobblestones. */
  std::map<std::string, std::string> class_map;
  io::CloudReadOptions read;         ///< label map and intensity scale for labelled clouds
  std::string config_file;           ///< pipeline config for labelled clouds (empty: defaults)
  /** \brief > 0: cells are grouped by square tiles of this side (metres, ground frame of each cloud)
   * shared by all inputs, so that cross-validation folds are spatially disjoint; 0 (default):
   * one group per grid. Image samples are always one group per image. */
  float tile_size_m{0.0f};
  /** \brief Images with more pixels are refused before they are decoded (a 1 MB PNG can
   * declare 20000 x 20000 pixels); default 64 Mpx. */
  std::uint64_t max_image_pixels{io::default_max_image_pixels};
};

/** \brief Progress of loadTrainingData(): called once per input with its path and its sample
 * count, or with the error message if it failed (it is then skipped). Tools print it; the library
 * itself writes nothing. */
using InputReport = std::function<void(const std::string& input, int samples, const std::string& error)>;

/** \brief Loads labelled samples from any mix of the input kinds of `pcl_terrain train`.
 * \details Kinds, by path: `*.csv` = a cell table of `pcl_terrain grid` (classifiable cells with a
 * ground-truth class; the 11 feature columns are found by name); `*.pcd`, `*.bin` = a labelled
 * cloud, run through LidarGridPipeline and labelled by majorityCellLabels() (classifiable cells);
 * a folder of class folders of images (deep-pavements layout: `ROOT/<class>/<image>`, decoded by
 * content, alpha = mask) for image features; a labelled drive (a folder with `drive.yaml`,
 * io/drive.h): the LiDAR cells of every frame, or for image features the usable camera patches of
 * the frames with an image, labelled by the majority class of their pixels in the label image,
 * one group per frame (tiles in world coordinates); any other folder = its csv/pcd/bin files.
 * A failing input is reported through `report` and skipped.
 * \throws InvalidParameter for an unknown feature set or an input kind that does not fit it
 * \throws InvalidInput if no sample remains (empty training set), or with explicit `classes`
 * when the data have none of one class (the message names it)
 * \ingroup training
 */
SampleSet
loadTrainingData(const std::vector<std::string>& inputs,
                 const TrainingDataOptions& options,
                 const InputReport& report = InputReport());

/** \brief Whether `path` is a folder of class folders of images to loadTrainingData(): a folder,
 * not a drive, with at least one subfolder. */
bool
isImageClassFolders(const std::string& path);

/** \brief The feature set for inputs when the user names none: recommended_image_feature_set if
 * every input is a folder of class folders of images, else empty — a LiDAR set that
 * loadTrainingData() chooses by the inputs: recommended_lidar_feature_set, or `lidar` when an
 * input is a cell table (.csv), which holds only the 11 features of Eq. 4.4.
 * \code
 * options.features = pcl_terrain::training::defaultFeatureSet({"deep-pavements/images"}); // colour_texture
 * \endcode
 * \ingroup training
 */
std::string
defaultFeatureSet(const std::vector<std::string>& inputs);

} // namespace pcl_terrain::training
