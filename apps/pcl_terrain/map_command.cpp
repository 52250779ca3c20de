// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain map`: a drive → the spatio-temporal terrain + elevation map of §6.3–6.4.

#include "command.h"

#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct MapOptions {
  std::vector<std::string> inputs;
  std::string model_file;
  std::string camera_model_file;
  std::string object_model_file;
  bool spatial{false};
  bool true_poses{false};
  std::string config_file;
  std::string output_dir;
  std::string report_file;
};

/** The frames of a drive in order, with the sensor pose to map them at: odometry (the map is
 * then in the odometry frame, §6.3) or the true pose. The one place frames are read, so that a
 * FrameSource can replace it. */
void
forEachDriveFrame(const io::DriveInfo& info, bool load_images, bool true_poses,
                  const std::function<void(const io::DriveFrame&, const Eigen::Isometry3d&)>& use)
{
  for (std::size_t i = 0; i < info.frames.size(); ++i) {
    const io::DriveFrame frame = io::readDriveFrame(info, i, load_images);
    const Eigen::Vector3d& odometry = frame.record.odometry;
    Eigen::Isometry3d odom_T_robot = Eigen::Isometry3d::Identity();
    odom_T_robot.translation() = Eigen::Vector3d(odometry.x(), odometry.y(), 0.0);
    odom_T_robot.linear() = Eigen::AngleAxisd(odometry.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    use(frame, true_poses ? frame.world_T_lidar : odom_T_robot * info.calibration.robot_T_lidar);
  }
}

/** Mean per-class true-positive rate (§4.6) of the map's cells against the drive's true terrain
 * raster, by the class under each cell's centre; NaN where nothing is scored. */
nlohmann::json
mapRate(const TerrainMap& map, const io::Drive& truth_source)
{
  const auto& names = map.parameters().class_names;
  ConfusionMatrix confusion(map.classCount());
  int scored = 0;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int label = map.mostProbableClass(it.linearIndex());
    const TerrainMap::Position centre = map.position(*it);
    const int truth = truth_source.terrain_map.classAt(centre.x(), centre.y());
    if (label == no_class || truth == no_class)
      continue;
    const auto model_class = std::find(names.begin(), names.end(), truth_source.terrain_map.class_names[static_cast<std::size_t>(truth)]);
    if (model_class == names.end())
      continue; // a class the model does not know (e.g. obstacle) is not scored
    confusion.add(static_cast<int>(model_class - names.begin()), label);
    ++scored;
  }
  const double rate = confusion.classificationRate();
  return {{"classification_rate", std::isnan(rate) ? nlohmann::json() : nlohmann::json(rate)}, {"scored_cells", scored}};
}

void
runMap(const MapOptions& options)
{
  if (options.inputs.size() != 1 || !fs::is_regular_file(fs::path(options.inputs[0]) / "drive.yaml"))
    PCL_TERRAIN_THROW(InvalidInput, "map: expected one drive directory (with drive.yaml); got " << options.inputs.size()
                                        << " input(s), first '" << options.inputs[0]
                                        << "' (SemanticKITTI sequences are not read yet)");
  const TerrainClassifier classifier =
      io::readTerrainClassifier({options.model_file, options.camera_model_file, options.spatial});
  const PipelineConfig config = options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  SpatioTemporalPipeline pipeline(config, classifier, io::readObjectClassifier(options.object_model_file));
  const io::DriveInfo info = io::readDriveInfo(options.inputs[0]);
  const std::size_t frames = info.frames.size();
  double total_ms = 0.0;
  std::size_t failed = 0;
  forEachDriveFrame(info, classifier.usesImage(), options.true_poses, [&](const io::DriveFrame& frame, const Eigen::Isometry3d& map_T_sensor) {
    try {
      const auto result = pipeline.process(frame.cloud, map_T_sensor, frame.record.stamp_s, frame.image, info.calibration.camera);
      total_ms += result.times.total();
      std::cout << "frame " << frame.record.index + 1 << "/" << frames << ": " << result.observation.cells.size()
                << " map cells updated in " << std::fixed << std::setprecision(3) << result.times.total() << " ms; map "
                << pipeline.map().size().x() << " x " << pipeline.map().size().y() << " cells\n";
    }
    catch (const InvalidInput& error) {
      // A bad frame is reported and skipped; the map built so far survives it.
      ++failed;
      std::cout << "frame " << frame.record.index + 1 << "/" << frames << ": skipped: " << error.message() << "\n";
    }
  });
  if (!pipeline.hasMap())
    PCL_TERRAIN_THROW(InvalidInput, options.inputs[0] << ": no frame could be mapped");
  TerrainMap& map = pipeline.map();
  map.shrinkToFit();
  io::MapSaveOptions save;
  save.obstacle_height = config.elevation.obstacle_height;
  save.config_yaml = io::pipelineConfigToYaml(config);
  io::saveTerrainMap(map, options.output_dir, save);

  nlohmann::json report{{"command", "map"},
                        {"input", options.inputs[0]},
                        {"model", options.model_file},
                        {"spatial", options.spatial},
                        {"poses", options.true_poses ? "true" : "odometry"},
                        {"frames", frames},
                        {"failed", failed},
                        {"mean_frame_ms", frames > failed ? total_ms / static_cast<double>(frames - failed) : 0.0},
                        {"map", {{"directory", options.output_dir}, {"size", {map.size().x(), map.size().y()}}}}};
  report.update(mapRate(map, io::readDrive(options.inputs[0], false)));
  const std::string report_path = options.report_file.empty() ? (fs::path(options.output_dir) / "report.json").string() : options.report_file;
  io::writeTextAtomically(report_path, report.dump(2) + "\n");
  std::cout << "Mapped " << frames - failed << " of " << frames << " frames into " << options.output_dir << "/ ("
            << map.size().x() << " x " << map.size().y() << " cells); report: " << report_path << "\n";
}

void
setupMap(CLI::App& app)
{
  auto options = std::make_shared<MapOptions>();
  CLI::App* map = app.add_subcommand("map", "A drive → terrain + elevation map (spatio-temporal classification, §6.3–6.4)");
  map->add_option("inputs", options->inputs, "A drive directory")->required()->check(CLI::ExistingPath);
  map->add_option("-m,--model", options->model_file, "Model of `pcl_terrain train -f lidar` (with --spatial for the CRF)")
      ->required()
      ->check(CLI::ExistingFile);
  map->add_option("--camera-model", options->camera_model_file, "Camera model on the same classes, fused where a frame has an image")
      ->check(CLI::ExistingFile);
  map->add_option("--object-model", options->object_model_file,
                  "Object model (train --objects): fills the map's object layer with the frames' objects (§6.6)")
      ->check(CLI::ExistingFile);
  map->add_flag("--spatial", options->spatial, "CRF and Eq. 6.7 before the map update (spatio-temporal; else temporal)");
  map->add_flag("--true-poses", options->true_poses, "Map at the simulator's true poses instead of odometry");
  map->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML; map: and elevation: sections)");
  map->add_option("-o,--output", options->output_dir, "Map directory (created if missing)")->required();
  map->add_option("--report", options->report_file, "JSON summary (default: OUTPUT/report.json)");
  map->footer(R"(Writes the map directory of docs/formats.md ("Map directory") and a report with the
classification rate of the final map against the drive's true terrain raster (the class under
each observed map cell's centre; with odometry poses the drift counts against the map).

Example:
  pcl_terrain map out/drive -m campus_crf.forest --spatial -c samples/config/fx6_dataset2.yaml -o out/map)");
  map->callback([options] { runMap(*options); });
}

const bool registered = registerCommand(&setupMap);

} // namespace
} // namespace pcl_terrain::apps
