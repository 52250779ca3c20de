// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/image_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/training/training_data.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace pcl_terrain::training {

namespace {

namespace fs = std::filesystem;

std::string
lowerExtension(const fs::path& path)
{
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension;
}

/** One labelled sample before the class list is fixed. */
struct RawSample {
  std::vector<float> values;
  std::string class_name;
  std::string group;
  int cell{-1}; ///< grid cell, -1 for a whole image
};

std::string
groupOf(const std::string& input, float x, float y, float tile)
{
  if (tile <= 0.0f)
    return input;
  std::ostringstream key;
  key << "tile(" << static_cast<long>(std::floor(x / tile)) << "," << static_cast<long>(std::floor(y / tile)) << ")";
  return key.str();
}

std::vector<std::string>
splitCsv(const std::string& line)
{
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ','))
    fields.push_back(field);
  if (!line.empty() && line.back() == ',')
    fields.emplace_back();
  return fields;
}

void
readCellTable(const std::string& path, const TrainingDataOptions& options, std::vector<RawSample>& out)
{
  io::requireRegularFile(path, "the feature CSV");
  std::ifstream in(path);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open the feature CSV");
  std::string line;
  if (!std::getline(in, line))
    PCL_TERRAIN_THROW(InvalidInput, path << ": empty feature CSV (no header)");
  const std::vector<std::string> header = splitCsv(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      PCL_TERRAIN_THROW(InvalidInput, path << ":1: no column '" << name
                                           << "'; expected a cell table of `pcl_terrain grid` (docs/classification.md)");
    return static_cast<std::size_t>(it - header.begin());
  };
  std::vector<std::size_t> feature_columns;
  for (const char* name : lidar_feature_names)
    feature_columns.push_back(column(name));
  const std::size_t cell_column = column("cell"), x_column = column("x"), y_column = column("y"), classifiable_column = column("classifiable"),
                    truth_column = column("ground_truth");
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty())
      continue;
    const std::vector<std::string> fields = splitCsv(line);
    if (fields.size() != header.size())
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << line_number << ": " << fields.size() << " fields; the header has "
                                           << header.size());
    if (fields[classifiable_column] != "1" || fields[truth_column].empty())
      continue;
    RawSample sample;
    const auto number = [&](std::size_t c) {
      char* end = nullptr;
      const float value = std::strtof(fields[c].c_str(), &end);
      if (fields[c].empty() || *end != '\0' || !std::isfinite(value))
        PCL_TERRAIN_THROW(InvalidInput, path << ":" << line_number << ": column '" << header[c] << "' = '" << fields[c]
                                             << "'; expected a finite number");
      return value;
    };
    for (const std::size_t c : feature_columns)
      sample.values.push_back(number(c));
    sample.class_name = fields[truth_column];
    sample.group = groupOf(path, number(x_column), number(y_column), options.tile_size_m);
    sample.cell = static_cast<int>(number(cell_column));
    out.push_back(std::move(sample));
  }
}

void
readLabelledCloud(const std::string& path, const TrainingDataOptions& options, const LidarFeatureSet& set,
                  std::vector<RawSample>& out)
{
  const io::LabeledCloud labelled = io::readCloud(path, options.read);
  if (labelled.labels.empty())
    PCL_TERRAIN_THROW(InvalidInput, path << ": the cloud has no point labels (a .label file or a PCD `label` field)");
  LidarGridPipeline pipeline(options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file));
  pipeline.setFeatureSet(set);
  const LidarGridFrame frame = pipeline.process(labelled.cloud);
  const std::vector<int> cell_labels =
      majorityCellLabels(frame.grid, labelled.labels, static_cast<int>(labelled.class_names.size()));
  const FeatureMatrix values = lidarFeatureMatrix(frame, set);
  for (std::size_t i = 0; i < frame.features.cells.size(); ++i) {
    const int cell = frame.features.cells[i];
    const int label = cell_labels[static_cast<std::size_t>(cell)];
    if (!frame.grid.isClassifiable(cell) || label == no_class)
      continue;
    RawSample sample;
    const auto row = values.row(static_cast<Eigen::Index>(i));
    sample.values.assign(row.data(), row.data() + row.size());
    sample.class_name = labelled.class_names[static_cast<std::size_t>(label)];
    const Eigen::Vector3f centre = frame.grid.cellCentre(cell);
    sample.group = groupOf(path, centre.x(), centre.y(), options.tile_size_m);
    sample.cell = cell;
    out.push_back(std::move(sample));
  }
}

/** The true class of a cell patch: the majority class of its labelled pixels (no_class if none). */
int
patchLabel(const cv::Mat& label_image, const CellPatch& patch, int classes)
{
  std::vector<int> counts(static_cast<std::size_t>(classes), 0);
  for (int y = 0; y < patch.bounds.height; ++y) {
    const std::uint8_t* labels = label_image.ptr<std::uint8_t>(patch.bounds.y + y) + patch.bounds.x;
    const std::uint8_t* mask = patch.mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < patch.bounds.width; ++x)
      if (mask[x] != 0 && labels[x] < classes)
        ++counts[labels[x]];
  }
  const auto best = std::max_element(counts.begin(), counts.end());
  return *best > 0 ? static_cast<int>(best - counts.begin()) : no_class;
}

/** A labelled drive (io/drive.h): LiDAR cells of every frame, or image cells of the frames with
 * an image; one group per frame, or world tiles. */
void
readDriveSamples(const std::string& directory,
                 const TrainingDataOptions& options,
                 const ImageCellFeatureExtractor* extractor,
                 const LidarFeatureSet& lidar_set,
                 std::vector<RawSample>& out)
{
  io::FrameSourceOptions source_options;
  source_options.load_images = extractor != nullptr;
  const FrameSource source = io::openFrameSource({directory}, source_options);
  LidarGridPipeline pipeline(options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file));
  pipeline.setFeatureSet(lidar_set);
  for (std::size_t f = 0; f < source.size(); ++f) {
    // Every frame goes through the pipeline, so that the ground plane is tracked along the drive.
    const SourceFrame frame = source.read(f);
    if (extractor && !frame.camera)
      PCL_TERRAIN_THROW(InvalidInput, directory << ": the drive has no camera; image features need one");
    const int classes = static_cast<int>(frame.class_names.size());
    const LidarGridFrame grid_frame = pipeline.process(frame.cloud);
    const TerrainGrid& grid = grid_frame.grid;
    const Eigen::Isometry3f world_T_ground =
        (frame.world_T_lidar.value_or(Eigen::Isometry3d::Identity()) * grid.groundFromSensor().inverse().cast<double>())
            .cast<float>();
    const auto add = [&](const float* values, int count, int label, int cell) {
      const Eigen::Vector3f centre = world_T_ground * grid.cellCentre(cell);
      out.push_back({std::vector<float>(values, values + count), frame.class_names[static_cast<std::size_t>(label)],
                     groupOf(frame.name, centre.x(), centre.y(), options.tile_size_m), cell});
    };
    if (extractor) {
      if (frame.image.empty() || frame.label_image.empty())
        continue;
      const ImageCellFeatures features = extractor->compute(frame.image, grid, *frame.camera);
      std::size_t row = 0;
      for (const auto& patch : features.patches) {
        if (!patch.usable)
          continue;
        const int label = patchLabel(frame.label_image, patch, classes);
        if (label != no_class)
          add(features.values.row(static_cast<Eigen::Index>(row)).data(), static_cast<int>(features.values.cols()), label,
              patch.cell);
        ++row;
      }
      continue;
    }
    const std::vector<int> cell_labels = majorityCellLabels(grid, frame.labels, classes);
    const FeatureMatrix values = lidarFeatureMatrix(grid_frame, lidar_set);
    for (std::size_t i = 0; i < grid_frame.features.cells.size(); ++i) {
      const int cell = grid_frame.features.cells[i];
      const int label = cell_labels[static_cast<std::size_t>(cell)];
      if (grid.isClassifiable(cell) && label != no_class)
        add(values.row(static_cast<Eigen::Index>(i)).data(), static_cast<int>(values.cols()), label, cell);
    }
  }
}

} // namespace

bool
isImageClassFolders(const std::string& path)
{
  if (!fs::is_directory(path) || io::isDriveDirectory(path))
    return false;
  for (const auto& entry : fs::directory_iterator(path))
    if (entry.is_directory())
      return true;
  return false;
}

std::string
defaultFeatureSet(const std::vector<std::string>& inputs)
{
  const bool images = !inputs.empty() && std::all_of(inputs.begin(), inputs.end(), isImageClassFolders);
  return images ? std::string(recommended_image_feature_set) : std::string();
}

SampleSet
loadTrainingData(const std::vector<std::string>& inputs, const TrainingDataOptions& options, const InputReport& report)
{
  const std::string features = options.features.empty() ? defaultFeatureSet(inputs) : options.features;
  const bool lidar = features.empty() || isLidarFeatureSet(features);
  ImageFeatureParameters image_parameters = options.image;
  if (!lidar)
    image_parameters.type = imageFeatureType(features);
  const ImageCellFeatureExtractor extractor(image_parameters);

  // Expand folders into the files of their kind.
  std::vector<std::pair<std::string, std::string>> files; // (path, class folder or empty)
  for (const auto& input : inputs) {
    const fs::path path(input);
    if (!fs::is_directory(path) || io::isDriveDirectory(input)) {
      files.emplace_back(input, std::string());
      continue;
    }
    std::vector<std::pair<std::string, std::string>> found;
    if (!lidar && isImageClassFolders(input)) {
      for (const auto& class_dir : fs::directory_iterator(path))
        if (class_dir.is_directory())
          for (const auto& entry : fs::directory_iterator(class_dir.path()))
            if (entry.is_regular_file())
              found.emplace_back(entry.path().string(), class_dir.path().filename().string());
    }
    else {
      for (const auto& entry : fs::directory_iterator(path)) {
        const std::string extension = lowerExtension(entry.path());
        if (entry.is_regular_file() && (extension == ".csv" || extension == ".pcd" || extension == ".bin"))
          found.emplace_back(entry.path().string(), std::string());
      }
    }
    if (found.empty())
      PCL_TERRAIN_THROW(InvalidInput, input << ": no inputs for feature set '" << features << "' in this folder"
                                            << (lidar ? " (expected .csv, .pcd or .bin files)"
                                                      : " (expected one folder of images per class)"));
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }

  // Cell tables hold only the 11 features of Eq. 4.4, so without -f they stay on them.
  const bool any_table = std::any_of(files.begin(), files.end(), [](const auto& file) { return lowerExtension(file.first) == ".csv"; });
  const std::string set_name =
      !features.empty() ? features : any_table ? lidar_feature_set : recommended_lidar_feature_set;
  const LidarFeatureSet lidar_set = lidar ? lidarFeatureSetFromName(set_name, "the training options") : LidarFeatureSet();
  if (any_table && !(lidar_set == LidarFeatureSet()))
    PCL_TERRAIN_THROW(InvalidParameter, "feature set '" << set_name << "': cell tables (.csv) hold the 11 features of "
                                                           "Eq. 4.4 only; expected -f lidar, or the clouds instead of the tables");

  std::vector<RawSample> raw;
  for (const auto& [file, class_folder] : files) {
    const std::size_t before = raw.size();
    try {
      if (fs::is_directory(file)) {
        readDriveSamples(file, options, lidar ? nullptr : &extractor, lidar_set, raw);
      }
      else if (lidar) {
        const std::string extension = lowerExtension(file);
        if (extension == ".csv")
          readCellTable(file, options, raw);
        else if (extension == ".pcd" || extension == ".bin")
          readLabelledCloud(file, options, lidar_set, raw);
        else
          PCL_TERRAIN_THROW(InvalidParameter, file << ": LiDAR features come from .csv cell tables or .pcd/.bin clouds");
      }
      else {
        if (class_folder.empty())
          PCL_TERRAIN_THROW(InvalidParameter, file << ": image features need a folder of class folders of images");
        const Eigen::VectorXf values = extractor.computeImage(io::readImage(file, options.max_image_pixels));
        raw.push_back({std::vector<float>(values.data(), values.data() + values.size()), class_folder, file, -1});
      }
      if (report)
        report(file, static_cast<int>(raw.size() - before), std::string());
    }
    catch (const Error& error) {
      raw.resize(before);
      if (report)
        report(file, 0, error.message());
    }
  }

  // Classes: renamed, then chosen.
  for (auto& sample : raw) {
    const auto it = options.class_map.find(sample.class_name);
    if (it != options.class_map.end())
      sample.class_name = it->second;
  }
  std::vector<std::string> classes = options.classes;
  if (classes.empty()) {
    std::set<std::string> found;
    for (const auto& sample : raw)
      if (sample.class_name != obstacle_class_name)
        found.insert(sample.class_name);
    classes.assign(found.begin(), found.end());
  }

  SampleSet samples;
  samples.schema.feature_set = lidar ? lidarFeatureSetName(lidar_set) : imageFeatureSetName(image_parameters);
  samples.schema.feature_names = lidar ? lidarFeatureSetColumns(lidar_set) : imageFeatureNames(image_parameters.type);
  samples.schema.class_names = classes;
  std::map<std::string, int> group_index;
  std::vector<const RawSample*> kept;
  for (const auto& sample : raw) {
    const auto it = std::find(classes.begin(), classes.end(), sample.class_name);
    if (it == classes.end())
      continue;
    kept.push_back(&sample);
    samples.labels.push_back(static_cast<int>(it - classes.begin()));
    const auto [group, inserted] = group_index.emplace(sample.group, static_cast<int>(samples.group_names.size()));
    if (inserted)
      samples.group_names.push_back(sample.group);
    samples.groups.push_back(group->second);
    samples.cells.push_back(sample.cell);
  }
  if (kept.empty())
    PCL_TERRAIN_THROW(InvalidInput, "empty training set: no labelled sample of the classes ["
                                        << [&] {
                                             std::string list;
                                             for (const auto& c : classes)
                                               list += (list.empty() ? "" : ", ") + c;
                                             return list;
                                           }()
                                        << "] in " << files.size() << " input(s)");
  samples.values.resize(static_cast<Eigen::Index>(kept.size()), static_cast<Eigen::Index>(samples.schema.feature_names.size()));
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = 0; j < kept[i]->values.size(); ++j)
      samples.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = kept[i]->values[j];
  for (std::size_t k = 0; k < classes.size(); ++k)
    if (std::find(samples.labels.begin(), samples.labels.end(), static_cast<int>(k)) == samples.labels.end())
      PCL_TERRAIN_THROW(InvalidInput, "class '" << classes[k] << "' has no samples in the " << files.size()
                                                << " input(s); drop it from --classes or add data");
  return samples;
}

} // namespace pcl_terrain::training
