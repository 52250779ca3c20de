// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain view`: clouds and drives rendered off-screen (VTK) to PNGs and, on request, a video.

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>
#include <pcl_terrain/simulation/world.h>
#include <pcl_terrain/visualization/grid_image.h>
#include <pcl_terrain/visualization/scene_renderer.h>

#include <opencv2/videoio.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  std::vector<std::string> inputs;
  std::string output{"view_output"};
  std::string what{"all"};
  std::string viewpoint{"follow"};
  std::string colour{"class"};
  std::string config_file;
  std::string video;
  int every{1};
  int width{960};
  int height{720};
  bool camera_panel{false};
  io::CloudReadOptions read;
  io::TerrainClassifierFiles model; ///< model.model empty: colour by the true classes
};

/** A drive opened for viewing: its header, and its true map and obstacles when asked for. */
struct ViewedDrive {
  io::DriveInfo info;
  std::shared_ptr<const SceneMap> map;
  std::vector<SceneBox> boxes;
};

/** One frame to render: a cloud file, frame `frame` of a drive, or a map directory. */
struct ViewedFrame {
  std::string name; ///< for messages
  std::string stem; ///< output file name
  std::string file; ///< the cloud file; empty for a drive frame
  std::shared_ptr<const ViewedDrive> drive;
  std::size_t frame{0};
  std::string map_directory; ///< a saved map (map.yaml) to view on its own
};

bool
isMapDirectory(const std::string& path)
{
  return fs::is_regular_file(fs::path(path) / "map.yaml");
}

/** The last component of a directory path, also when it ends in a slash. */
std::string
directoryName(const std::string& path)
{
  const fs::path normal = fs::path(path).lexically_normal();
  return normal.has_filename() ? normal.filename().string() : normal.parent_path().filename().string();
}

bool
shows(const ViewOptions& options, const std::string& part)
{
  return options.what == "all" || options.what == part;
}

std::shared_ptr<const ViewedDrive>
openDrive(const std::string& directory, const ViewOptions& options)
{
  auto drive = std::make_shared<ViewedDrive>();
  drive->info = io::readDriveInfo(directory);
  if (shows(options, "map")) {
    const simulation::World world = io::readWorld((fs::path(directory) / drive->info.world_file).string());
    const io::TerrainRaster raster = io::readTerrainRaster((fs::path(directory) / "terrain_map.yaml").string());
    drive->map = std::make_shared<const SceneMap>(scene::mapFromRaster(raster, &world));
    drive->boxes = scene::boxesFromWorld(world);
  }
  return drive;
}

std::vector<ViewedFrame>
framesToView(const ViewOptions& options)
{
  std::vector<ViewedFrame> frames;
  std::vector<std::string> files;
  for (const auto& input : options.inputs) {
    if (isMapDirectory(input)) {
      frames.push_back({input, directoryName(input), "", nullptr, 0, input});
      continue;
    }
    if (!fs::is_regular_file(fs::path(input) / "drive.yaml")) {
      files.push_back(input);
      continue;
    }
    const auto drive = openDrive(input, options);
    for (std::size_t f = 0; f < drive->info.frames.size(); f += static_cast<std::size_t>(options.every)) {
      std::ostringstream stem;
      stem << fs::path(input).filename().string() << "_" << std::setw(6) << std::setfill('0') << f;
      frames.push_back({input + "#" + std::to_string(f), stem.str(), "", drive, f, ""});
    }
  }
  if (files.empty())
    return frames;
  if (options.what == "map")
    PCL_TERRAIN_THROW(InvalidParameter, "--what map needs drive or map directories; " << files.front()
                                            << " is neither (no drive.yaml or map.yaml)");
  const FrameSource clouds = io::openFrameSource(files);
  for (std::size_t i = 0; i < clouds.size(); ++i)
    frames.push_back({clouds.name(i), clouds.stem(i), clouds.name(i), nullptr, 0, ""});
  return frames;
}

/** Where the output of a single view goes: OUT itself if it names a PNG, else OUT/STEM.png. */
std::string
pngPath(const ViewOptions& options, const std::string& stem)
{
  if (fs::path(options.output).extension() == ".png")
    return options.output;
  return (fs::path(options.output) / (stem + ".png")).string();
}

/** Renders frames one at a time, keeping the ground plane tracked along each drive. */
class FrameViewer {
public:
  FrameViewer(const ViewOptions& options, const PipelineConfig& config)
  : options_(options), config_(config), pipeline_(config), renderer_(rendererParameters(options)),
    viewpoint_(viewpointFromName(options.viewpoint))
  {
    if (!options.model.model.empty()) {
      classifier_.emplace(io::readTerrainClassifier(options.model));
      pipeline_.setFeatureSet(classifier_->lidarFeatureSet());
    }
  }

  cv::Mat
  render(const ViewedFrame& source, std::size_t position, std::size_t count)
  {
    if (!source.map_directory.empty())
      return renderMap(source);
    io::LabeledCloud cloud;
    std::optional<io::DriveFrame> drive_frame;
    if (source.drive) {
      const bool image = options_.camera_panel || (classifier_ && classifier_->usesImage());
      drive_frame = io::readDriveFrame(source.drive->info, source.frame, image);
      cloud.cloud = drive_frame->cloud;
      cloud.labels = drive_frame->labels;
      cloud.class_names = source.drive->info.class_names;
    }
    else {
      cloud = io::readCloud(source.file, options_.read);
    }
    // Frames of one drive follow each other; anything else starts from the configured mounting.
    if (!source.drive || source.drive != last_drive_)
      pipeline_.reset();
    last_drive_ = source.drive;

    const auto start = std::chrono::steady_clock::now();
    const LidarGridFrame frame = pipeline_.process(cloud.cloud);
    const double pipeline_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    if (classifier_)
      labelByModel(frame, drive_frame, source, cloud);

    Scene scene;
    scene.class_names = cloud.class_names;
    const Eigen::Isometry3f ground_T_sensor = frame.grid.groundFromSensor();
    // A lone cloud is shown in its ground frame, the robot standing at the sensor's footprint.
    const Eigen::Isometry3f world_T_sensor =
        drive_frame ? drive_frame->world_T_lidar.cast<float>() : ground_T_sensor;
    scene.world_T_sensor = world_T_sensor.cast<double>();
    if (drive_frame)
      scene.world_T_robot = drive_frame->record.world_T_robot;
    const bool labelled = !cloud.labels.empty();
    const std::vector<int> cell_classes =
        !model_cell_classes_.empty() ? model_cell_classes_
        : labelled ? majorityCellLabels(frame.grid, cloud.labels, static_cast<int>(cloud.class_names.size()))
                   : std::vector<int>();

    if (shows(options_, "cloud"))
      addCloud(scene, cloud, frame, world_T_sensor);
    if (shows(options_, "grid")) {
      scene.grid = SceneGrid{frame.grid, world_T_sensor * ground_T_sensor.inverse(), cell_classes};
      if (scene.legend.empty() && labelled)
        scene.legend = scene::classLegend(cloud.class_names);
    }
    // The drive's true map is in the drive's classes; with --model the scene is in the model's.
    if (source.drive && source.drive->map && !classifier_) {
      scene.map = source.drive->map;
      scene.boxes = source.drive->boxes;
      scene.localization.truth = poseOnGround(drive_frame->record.world_T_robot);
      if (scene.legend.empty())
        scene.legend = scene::classLegend(cloud.class_names);
      for (const auto& entry : scene::localizationLegend(scene.localization))
        scene.legend.push_back(entry);
    }
    if (options_.camera_panel && drive_frame && !drive_frame->image.empty()) {
      const std::vector<CellPatch> patches = projectCellPatches(frame.grid, source.drive->info.calibration.camera);
      const std::vector<int> overlay_classes = labelled ? cell_classes : std::vector<int>(frame.grid.size(), no_class);
      scene.camera_panel =
          grid_image::cameraOverlay(drive_frame->image, patches, overlay_classes, cloud.class_names, "camera, cells");
    }
    scene.title = title(source, drive_frame, position, count, pipeline_ms);

    const auto render_start = std::chrono::steady_clock::now();
    cv::Mat image = renderer_.render(scene, viewpoint_);
    last_render_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - render_start).count();
    return image;
  }

private:
  /** Replaces the true labels by the model's: each cell's spatial (else cell-wise) class, and
   * every point the class of its cell; the scene then shows the model's classes. */
  void
  labelByModel(const LidarGridFrame& frame,
               const std::optional<io::DriveFrame>& drive_frame,
               const ViewedFrame& source,
               io::LabeledCloud& cloud)
  {
    const TerrainClassification result =
        drive_frame ? classifier_->classify(frame, drive_frame->image, source.drive->info.calibration.camera)
                    : classifier_->classify(frame);
    model_cell_classes_ = result.spatial.empty() ? result.cellwise : result.spatial;
    cloud.labels = pointLabelsFromCells(frame.grid, model_cell_classes_);
    cloud.class_names = classifier_->lidarForest().schema().class_names;
  }

  /** A saved map on its own (scene::wholeMap()), the view scaled to show all of it. */
  cv::Mat
  renderMap(const ViewedFrame& source) const
  {
    const TerrainMap map = io::loadTerrainMap(source.map_directory);
    // τ of the obstacle cells: the one the map was built with, else the -c / default config's.
    const std::optional<PipelineConfig> built_with = io::readMapPipelineConfig(source.map_directory);
    const float obstacle_height = built_with.value_or(config_).elevation.obstacle_height;
    SceneRenderer renderer(wholeMapFraming(map, rendererParameters(options_)));
    return renderer.render(scene::wholeMap(map, obstacle_height, directoryName(source.map_directory)), viewpoint_);
  }

  static SceneRendererParameters
  rendererParameters(const ViewOptions& options)
  {
    SceneRendererParameters parameters;
    parameters.width = options.width;
    parameters.height = options.height;
    return parameters;
  }

  static Eigen::Vector3d
  poseOnGround(const Eigen::Isometry3d& world_T_robot)
  {
    const Eigen::Vector3d x_axis = world_T_robot.linear().col(0);
    return {world_T_robot.translation().x(), world_T_robot.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
  }

  void
  addCloud(Scene& scene, const io::LabeledCloud& cloud, const LidarGridFrame& frame, const Eigen::Isometry3f& world_T_sensor) const
  {
    if (options_.colour == "status") {
      scene.cloud = scene::cloudByStatus(*cloud.cloud, *frame.valid, frame.kept, world_T_sensor);
      scene.legend = scene::statusLegend();
    }
    else if (options_.colour == "class" && !cloud.labels.empty()) {
      scene.cloud = scene::cloudByClass(*cloud.cloud, world_T_sensor, cloud.labels, cloud.class_names);
      scene.legend = scene::classLegend(cloud.class_names);
    }
    else {
      // By height above the ground under the sensor: the ramp of the grid images.
      const float ground_z = (world_T_sensor * frame.grid.groundFromSensor().inverse()).translation().z();
      scene.cloud = scene::cloudByHeight(*cloud.cloud, world_T_sensor, ground_z - 0.1f, ground_z + 0.5f);
      scene.legend = scene::heightLegend(ground_z - 0.1f, ground_z + 0.5f);
    }
  }

  std::string
  title(const ViewedFrame& source,
        const std::optional<io::DriveFrame>& drive_frame,
        std::size_t position,
        std::size_t count,
        double pipeline_ms) const
  {
    std::ostringstream text;
    text << std::fixed << std::setprecision(2);
    if (drive_frame)
      text << fs::path(source.drive->info.directory).filename().string() << "  frame " << source.frame << "/"
           << source.drive->info.frames.size() << "  t = " << drive_frame->record.stamp_s << " s  LiDAR "
           << std::setprecision(0) << source.drive->info.rate_hz << " Hz";
    else
      text << fs::path(source.file).filename().string() << "  " << position + 1 << "/" << count;
    text << std::setprecision(1) << "  |  pipeline " << pipeline_ms << " ms";
    if (last_render_ms_ > 0.0)
      text << ", render " << last_render_ms_ << " ms";
    return text.str();
  }

  const ViewOptions& options_;
  PipelineConfig config_;
  LidarGridPipeline pipeline_;
  std::optional<TerrainClassifier> classifier_;
  std::vector<int> model_cell_classes_; ///< of the frame being rendered, with --model
  SceneRenderer renderer_;
  Viewpoint viewpoint_;
  std::shared_ptr<const ViewedDrive> last_drive_;
  double last_render_ms_{0.0};
};

/** Renders every frame to its PNG and hands it to `sink` (may be empty); returns the number that failed. */
std::size_t
renderAll(const ViewOptions& options,
          const std::vector<ViewedFrame>& frames,
          const std::function<void(const cv::Mat&)>& sink)
{
  const PipelineConfig config =
      options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  FrameViewer viewer(options, config);
  std::vector<std::string> names;
  for (const auto& frame : frames)
    names.push_back(frame.name);
  return processEachInput(
      names,
      [&](std::size_t i) {
        const cv::Mat image = viewer.render(frames[i], i, frames.size());
        grid_image::writePng(pngPath(options, frames[i].stem), image);
        if (sink)
          sink(image);
      },
      [&](std::size_t, const std::string&) {});
}

/** The views of all frames as one video, written atomically; returns the number of frames that failed. */
std::size_t
renderVideo(const ViewOptions& options, const std::vector<ViewedFrame>& frames)
{
  const std::string extension = fs::path(options.video).extension().string();
  if (extension != ".avi" && extension != ".mp4")
    PCL_TERRAIN_THROW(InvalidParameter, "--video " << options.video
                                                   << ": expected a .avi (Motion JPEG) or .mp4 (MPEG-4) file");
  const int fourcc = extension == ".avi" ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                         : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  const double rate_hz =
      frames.empty() || !frames.front().drive ? 8.0 : frames.front().drive->info.rate_hz / options.every;
  std::size_t failed = 0;
  io::writeAtomically(options.video, [&](const std::string& temporary) {
    cv::VideoWriter video;
    cv::Size size;
    bool unwritable = false;
    failed = renderAll(options, frames, [&](const cv::Mat& image) {
      // The size is known from the first view; the writer opens then.
      if (!video.isOpened() && !unwritable) {
        size = image.size();
        unwritable = !video.open(temporary, fourcc, rate_hz, size);
      }
      if (unwritable)
        return;
      // Views with and without a camera panel differ in width: each is fitted to the first.
      cv::Mat fitted(size, CV_8UC3, cv::Scalar(0, 0, 0));
      const cv::Rect common(0, 0, std::min(image.cols, size.width), std::min(image.rows, size.height));
      image(common).copyTo(fitted(common));
      video.write(fitted);
    });
    if (unwritable || !video.isOpened())
      PCL_TERRAIN_THROW(IoError, options.video << ": OpenCV's VideoWriter cannot write this file (no frame rendered, "
                                                  "or no encoder for " << extension << ")");
    video.release();
  });
  return failed;
}

void
runView(const ViewOptions& options)
{
  const std::vector<ViewedFrame> frames = framesToView(options);
  if (fs::path(options.output).extension() == ".png") {
    if (frames.size() != 1)
      PCL_TERRAIN_THROW(InvalidParameter, "-o " << options.output << " names one PNG for " << frames.size()
                                                << " frames; give a folder instead");
    const fs::path parent = fs::path(options.output).parent_path();
    if (!parent.empty())
      createOutputDirectory(parent.string());
  }
  else {
    createOutputDirectory(options.output);
  }
  const std::size_t failed = options.video.empty() ? renderAll(options, frames, {}) : renderVideo(options, frames);
  std::cout << "Rendered " << frames.size() - failed << " of " << frames.size() << " views to " << options.output
            << (options.video.empty() ? "" : " and " + options.video) << "\n";
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " of " << frames.size()
                                           << " frames failed (listed above); the others were written");
}

void
setupView(CLI::App& app)
{
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand("view", "Clouds and drives rendered off-screen (VTK) to PNG images and videos");
  view->add_option("inputs", options->inputs,
                   "PCD or KITTI-style .bin files, folders of them, drive directories, or map directories (map.yaml)")
      ->required()
      ->check(CLI::ExistingPath);
  view->add_option("-o,--output", options->output, "Output folder (one STEM.png per view), or a .png for a single view")
      ->capture_default_str();
  view->add_option("--what", options->what, "What to show: the cloud, the terrain grid, the map (drives), or all")
      ->check(CLI::IsMember({"cloud", "grid", "map", "all"}))
      ->capture_default_str();
  view->add_option("--viewpoint", options->viewpoint, "Behind the robot (follow), from above (top), or from the LiDAR (sensor)")
      ->check(CLI::IsMember({"follow", "top", "sensor"}))
      ->capture_default_str();
  view->add_option("--colour", options->colour,
                   "Cloud colours: by true class (class; height when the input has no labels), height, or filter status")
      ->check(CLI::IsMember({"class", "height", "status"}))
      ->capture_default_str();
  view->add_flag("--camera", options->camera_panel, "Add the drive's camera image with the projected cells beside the view");
  view->add_option("--every", options->every, "Render every N-th frame of a drive")->check(CLI::PositiveNumber)->capture_default_str();
  view->add_option("--video", options->video, "Also write the views as a video (.avi Motion JPEG or .mp4 MPEG-4)");
  view->add_option("--width", options->width, "View width, pixels")->check(CLI::Range(64, 4096))->capture_default_str();
  view->add_option("--height", options->height, "View height, pixels")->check(CLI::Range(64, 4096))->capture_default_str();
  view->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML, docs/parameters.md)");
  view->add_option("--labels", options->read.label_map, "Label map of cloud files: semantickitti, rellis3d, fx6sim or a YAML file");
  view->add_option("-m,--model", options->model.model, "Colour cloud and grid by this model's classes (`pcl_terrain train -f lidar`)")
      ->check(CLI::ExistingFile);
  view->add_option("--camera-model", options->model.camera_model, "With --model: fuse this camera forest on drive frames")
      ->check(CLI::ExistingFile);
  view->add_flag("--spatial", options->model.spatial, "With --model: colour by the CRF's labels (§5.3)");
  view->footer(R"(Renders without a screen: with DISPLAY unset a private Xvfb is started (package xvfb), or
run under `xvfb-run -a`. Drives are shown in their world frame with the true terrain map,
the world's obstacles and the true pose; a lone cloud in its ground frame; a map directory
(`pcl_terrain map`, `live --map-out`) whole, its cells in their most probable class at their
height, obstacle cells red. --model colours cloud and grid by the classifier instead of the truth.

Examples:
  pcl_terrain view samples/data/fx6_campus_frame.pcd --viewpoint top -o out/view.png
  pcl_terrain view samples/drives/campus_default --camera --every 4 -o out/views --video out/drive.mp4
  pcl_terrain view out/map --viewpoint top -o out/map_top.png
  pcl_terrain view samples/drives/campus_default -m campus.forest --spatial --every 10 -o out/predicted)");
  view->callback([options] { runView(*options); });
}

const bool view_registered = registerCommand("view", &setupView);

} // namespace
} // namespace pcl_terrain::apps
