// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>

#include <chrono>

namespace pcl_terrain {

namespace {

double
millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/** Scatters the forest's probabilities of `rows` (rows of `features`) onto the grid's cells. */
CellProbabilities
classifyRows(const RandomForest& forest, const FeatureMatrix& features, const std::vector<int>& rows,
             const std::vector<int>& cells, int grid_cells)
{
  CellProbabilities out;
  out.values = FeatureMatrix::Zero(grid_cells, forest.classCount());
  out.seen.assign(static_cast<std::size_t>(grid_cells), false);
  FeatureMatrix samples(static_cast<Eigen::Index>(rows.size()), features.cols());
  for (std::size_t r = 0; r < rows.size(); ++r)
    samples.row(static_cast<Eigen::Index>(r)) = features.row(rows[r]);
  const FeatureMatrix p = rows.empty() ? FeatureMatrix(0, forest.classCount()) : forest.probabilities(samples);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto cell = cells[static_cast<std::size_t>(rows[r])];
    out.values.row(cell) = p.row(static_cast<Eigen::Index>(r));
    out.seen[static_cast<std::size_t>(cell)] = true;
  }
  return out;
}

std::vector<CellPatch>
usablePatches(const std::vector<CellPatch>& patches)
{
  std::vector<CellPatch> usable;
  for (const auto& patch : patches)
    if (patch.usable)
      usable.push_back(patch);
  return usable;
}

} // namespace

TerrainClassifier::TerrainClassifier(RandomForest lidar) : lidar_(std::move(lidar))
{
  lidar_.requireFeatures(lidar_feature_set, std::vector<std::string>(lidar_feature_names.begin(), lidar_feature_names.end()));
}

void
TerrainClassifier::setCamera(CameraClassifier camera)
{
  check::inRange("pcl_terrain::TerrainClassifier", "k", camera.k, 0.0f, 1.0f);
  camera.forest.requireFeatures(imageFeatureSetName(camera.features), imageFeatureNames(camera.features.type));
  if (camera.forest.schema().class_names != lidar_.schema().class_names)
    PCL_TERRAIN_THROW(InvalidInput, "the camera model's classes differ from the LiDAR model's: fusion needs the same "
                                    "classes in the same order");
  camera_ = std::move(camera);
}

void
TerrainClassifier::setSpatialModel(const crf::SpatialModel& model)
{
  model.validate(lidar_.classCount());
  spatial_ = model;
}

TerrainClassification
TerrainClassifier::classify(const LidarGridFrame& frame, const cv::Mat& image, const CameraModel& camera) const
{
  const TerrainGrid& grid = frame.grid;
  const int classes = lidar_.classCount();
  TerrainClassification result;

  auto start = std::chrono::steady_clock::now();
  std::vector<int> lidar_rows;
  for (std::size_t i = 0; i < frame.features.cells.size(); ++i)
    if (grid.isClassifiable(frame.features.cells[i]))
      lidar_rows.push_back(static_cast<int>(i));
  result.probabilities = classifyRows(lidar_, frame.features.values, lidar_rows, frame.features.cells, grid.size());
  result.lidar_cells = static_cast<int>(lidar_rows.size());
  result.lidar_ms = millisecondsSince(start);

  FeatureMatrix rgb; // mean colour per usable patch, for a mean_rgb CRF
  const bool wants_rgb = spatial_ && spatial_->appearance == crf::Appearance::mean_rgb;
  if ((camera_ || wants_rgb) && !image.empty()) {
    start = std::chrono::steady_clock::now();
    ImageFeatureParameters rgb_parameters;
    rgb_parameters.type = ImageFeatureType::mean_rgb;
    if (camera_) {
      const ImageCellFeatures features = ImageCellFeatureExtractor(camera_->features).compute(image, grid, camera);
      result.patches = features.patches;
      std::vector<int> rows(features.cells.size());
      for (std::size_t r = 0; r < rows.size(); ++r)
        rows[r] = static_cast<int>(r);
      const CellProbabilities seen_by_camera = classifyRows(camera_->forest, features.values, rows, features.cells, grid.size());
      result.camera_cells = static_cast<int>(rows.size());
      result.probabilities =
          fuseCellProbabilities(result.probabilities, seen_by_camera, camera_->fusion, camera_->k, grid.size(), classes);
      if (wants_rgb)
        rgb = ImageCellFeatureExtractor(rgb_parameters).computePatches(image, usablePatches(result.patches));
    }
    else {
      const ImageCellFeatures features = ImageCellFeatureExtractor(rgb_parameters).compute(image, grid, camera);
      result.patches = features.patches;
      rgb = features.values;
    }
    result.camera_ms = millisecondsSince(start);
  }

  result.cellwise.assign(static_cast<std::size_t>(grid.size()), no_class);
  for (int c = 0; c < grid.size(); ++c)
    if (result.probabilities.seen[static_cast<std::size_t>(c)] && !grid.isObstacle(c)) {
      Eigen::Index best = 0;
      result.probabilities.values.row(c).maxCoeff(&best);
      result.cellwise[static_cast<std::size_t>(c)] = static_cast<int>(best);
    }
  if (!spatial_)
    return result;

  start = std::chrono::steady_clock::now();
  // Variables: the classified cells; for mean_rgb only those whose colour the camera saw.
  // appearance_row: the row of a cell's appearance in `rgb` or in the LiDAR features.
  std::vector<int> appearance_row(static_cast<std::size_t>(grid.size()), -1);
  if (wants_rgb) {
    int row = 0;
    for (const auto& patch : result.patches)
      if (patch.usable)
        appearance_row[static_cast<std::size_t>(patch.cell)] = row++;
  }
  else
    for (std::size_t r = 0; r < frame.features.cells.size(); ++r)
      appearance_row[static_cast<std::size_t>(frame.features.cells[r])] = static_cast<int>(r);
  std::vector<bool> is_variable(static_cast<std::size_t>(grid.size()), false);
  for (std::size_t c = 0; c < is_variable.size(); ++c)
    is_variable[c] = result.cellwise[c] != no_class && appearance_row[c] >= 0;
  const crf::GridGraph graph(grid.rows(), grid.cols(), is_variable, spatial_->neighbourhood);
  Eigen::MatrixXd probabilities(graph.size(), classes), appearance(graph.size(), 3);
  for (int i = 0; i < graph.size(); ++i) {
    const int cell = graph.cell(i);
    probabilities.row(i) = result.probabilities.values.row(cell).cast<double>();
    const int row = appearance_row[static_cast<std::size_t>(cell)];
    for (int a = 0; a < 3; ++a)
      appearance(i, a) = wants_rgb ? crf::mean_rgb_appearance_scale * rgb(row, a)
                                   : frame.features.values(row, crf::lidar_appearance_columns[static_cast<std::size_t>(a)]);
  }
  result.spatial = result.cellwise;
  result.spatial_probabilities = result.probabilities.values;
  result.crf_variables = graph.size();
  if (graph.size() > 0) {
    const crf::SpatialClassification refined = crf::classifySpatially(*spatial_, graph, probabilities, appearance);
    for (int i = 0; i < graph.size(); ++i) {
      result.spatial[static_cast<std::size_t>(graph.cell(i))] = refined.inference.labels[static_cast<std::size_t>(i)];
      result.spatial_probabilities.row(graph.cell(i)) = refined.probabilities.row(i).cast<float>();
    }
    result.inference = refined.inference;
  }
  result.crf_ms = millisecondsSince(start);
  return result;
}

} // namespace pcl_terrain
