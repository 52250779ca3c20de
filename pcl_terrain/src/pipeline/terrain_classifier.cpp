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

/** The most probable class of every seen, non-obstacle cell; no_class elsewhere. */
std::vector<int>
mostProbableLabels(const TerrainGrid& grid, const CellProbabilities& probabilities)
{
  std::vector<int> labels(static_cast<std::size_t>(grid.size()), no_class);
  for (int c = 0; c < grid.size(); ++c)
    if (probabilities.seen[static_cast<std::size_t>(c)] && !grid.isObstacle(c)) {
      Eigen::Index best = 0;
      probabilities.values.row(c).maxCoeff(&best);
      labels[static_cast<std::size_t>(c)] = static_cast<int>(best);
    }
  return labels;
}

/** A step's input must be a result of the same frame's grid. */
void
requireGridOf(const LidarGridFrame& frame, const TerrainClassification& result, const char* step)
{
  if (result.probabilities.values.rows() != frame.grid.size() || result.cellwise.size() != static_cast<std::size_t>(frame.grid.size()))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TerrainClassifier::" << step << "] the result has "
                                        << result.probabilities.values.rows() << " cells; expected the "
                                        << frame.grid.size() << " of this frame's grid (from classifyLidar(frame))");
}

} // namespace

TerrainClassifier::TerrainClassifier(RandomForest lidar)
: lidar_(std::move(lidar)), lidar_set_(lidarFeatureSetFromName(lidar_.schema().feature_set, "the LiDAR model"))
{
  lidar_.requireFeatures(lidar_.schema().feature_set, lidarFeatureSetColumns(lidar_set_));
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

bool
TerrainClassifier::usesImage() const
{
  return camera_ || (spatial_ && spatial_->appearance == crf::Appearance::mean_rgb);
}

TerrainClassification
TerrainClassifier::classify(const LidarGridFrame& frame, const cv::Mat& image, const CameraModel& camera) const
{
  TerrainClassification result = classifyLidar(frame);
  if (usesImage())
    addCamera(frame, image, camera, result);
  if (spatial_)
    refineSpatially(frame, result);
  return result;
}

TerrainClassification
TerrainClassifier::classifyLidar(const LidarGridFrame& frame) const
{
  const auto start = std::chrono::steady_clock::now();
  TerrainClassification result;
  std::vector<int> lidar_rows;
  for (std::size_t i = 0; i < frame.features.cells.size(); ++i)
    if (frame.grid.isClassifiable(frame.features.cells[i]))
      lidar_rows.push_back(static_cast<int>(i));
  const FeatureMatrix features = lidarFeatureMatrix(frame, lidar_set_); // the pipeline's own if of lidar_set_'s intensities
  result.probabilities = classifyRows(lidar_, features, lidar_rows, frame.features.cells, frame.grid.size());
  result.lidar_cells = static_cast<int>(lidar_rows.size());
  result.cellwise = mostProbableLabels(frame.grid, result.probabilities);
  result.lidar_ms = millisecondsSince(start);
  return result;
}

void
TerrainClassifier::addCamera(const LidarGridFrame& frame, const cv::Mat& image, const CameraModel& camera,
                             TerrainClassification& result) const
{
  if (!usesImage())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TerrainClassifier::addCamera] the classifier has neither a camera "
                                    "forest nor a mean_rgb spatial model; expected one of them to use the image");
  requireGridOf(frame, result, "addCamera");
  if (image.empty())
    return;
  const auto start = std::chrono::steady_clock::now();
  const TerrainGrid& grid = frame.grid;
  ImageFeatureParameters rgb_parameters;
  rgb_parameters.type = ImageFeatureType::mean_rgb;
  const bool wants_rgb = spatial_ && spatial_->appearance == crf::Appearance::mean_rgb;
  if (camera_) {
    const ImageCellFeatures features = ImageCellFeatureExtractor(camera_->features).compute(image, grid, camera);
    result.patches = features.patches;
    std::vector<int> rows(features.cells.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      rows[r] = static_cast<int>(r);
    const CellProbabilities seen_by_camera = classifyRows(camera_->forest, features.values, rows, features.cells, grid.size());
    result.camera_cells = static_cast<int>(rows.size());
    result.probabilities = fuseCellProbabilities(result.probabilities, seen_by_camera, camera_->fusion, camera_->k,
                                                 grid.size(), lidar_.classCount());
    result.cellwise = mostProbableLabels(grid, result.probabilities);
    if (wants_rgb)
      result.patch_colours = ImageCellFeatureExtractor(rgb_parameters).computePatches(image, usablePatches(result.patches));
  }
  else {
    const ImageCellFeatures features = ImageCellFeatureExtractor(rgb_parameters).compute(image, grid, camera);
    result.patches = features.patches;
    result.patch_colours = features.values;
  }
  result.camera_ms = millisecondsSince(start);
}

void
TerrainClassifier::refineSpatially(const LidarGridFrame& frame, TerrainClassification& result) const
{
  if (!spatial_)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::TerrainClassifier::refineSpatially] no spatial model; expected "
                                    "setSpatialModel() before");
  requireGridOf(frame, result, "refineSpatially");
  const auto start = std::chrono::steady_clock::now();
  const TerrainGrid& grid = frame.grid;
  const bool wants_rgb = spatial_->appearance == crf::Appearance::mean_rgb;
  // Variables: the classified cells; for mean_rgb only those whose colour the camera saw.
  // appearance_row: the row of a cell's appearance in patch_colours or in the LiDAR features.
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
  Eigen::MatrixXd probabilities(graph.size(), lidar_.classCount()), appearance(graph.size(), 3);
  for (int i = 0; i < graph.size(); ++i) {
    const int cell = graph.cell(i);
    probabilities.row(i) = result.probabilities.values.row(cell).cast<double>();
    const int row = appearance_row[static_cast<std::size_t>(cell)];
    for (int a = 0; a < 3; ++a)
      appearance(i, a) = wants_rgb ? crf::mean_rgb_appearance_scale * result.patch_colours(row, a)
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
}

} // namespace pcl_terrain
