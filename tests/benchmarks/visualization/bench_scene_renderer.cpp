// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
//
// One off-screen view (DESIGN.md target ≤ 30 ms), 960 × 720, of the bundled FX6 frame
// (samples/data/fx6_campus_frame.pcd, 29 × 59 points) after the LiDAR pipeline: the cloud
// coloured by class, the terrain grid with raised obstacles, legend and title, from each
// viewpoint; beside it stock PCL's PCLVisualizer drawing the same coloured cloud off-screen and
// our renderer drawing the cloud alone. Also the frame of the bundled drive with its true map
// (1280 × 880 cells), obstacle boxes and pose, to show what a map costs, also at 640 × 480. Each iteration builds the
// scene's actors, renders and reads the image back. Checked once, outside timing: the views
// show the class colours where the pipeline put the cells.

#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/simulation/world.h>
#include <pcl_terrain/visualization/headless_display.h>
#include <pcl_terrain/visualization/scene_renderer.h>

#include <benchmark/benchmark.h>
#include <pcl/visualization/pcl_visualizer.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace {

using namespace pcl_terrain;

constexpr int width = 960;
constexpr int height = 720;

[[noreturn]] void
fail(const std::string& what)
{
  std::fprintf(stderr, "BENCHMARK SETUP CHECK FAILED: %s\n", what.c_str());
  std::abort();
}

/** The sample frame through the LiDAR pipeline, as a scene of cloud, grid, legend and title. */
Scene
fx6Scene()
{
  const io::LabeledCloud cloud = io::readCloud(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/data/fx6_campus_frame.pcd");
  LidarGridPipeline pipeline;
  const LidarGridFrame frame = pipeline.process(cloud.cloud);
  Scene scene;
  scene.class_names = cloud.class_names;
  const Eigen::Isometry3f world_T_sensor = frame.grid.groundFromSensor();
  scene.world_T_sensor = world_T_sensor.cast<double>();
  scene.cloud = scene::cloudByClass(*cloud.cloud, world_T_sensor, cloud.labels, cloud.class_names);
  scene.grid = SceneGrid{frame.grid, Eigen::Isometry3f::Identity(),
                         majorityCellLabels(frame.grid, cloud.labels, static_cast<int>(cloud.class_names.size()))};
  scene.legend = scene::classLegend(cloud.class_names);
  scene.title = "fx6_campus_frame.pcd  frame 1/1  |  pipeline 0.3 ms, render 12.0 ms";
  return scene;
}

/** Frame 20 of the bundled drive with its true map, the world's obstacles and the true pose. */
Scene
driveScene()
{
  const std::string directory = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";
  const io::DriveInfo info = io::readDriveInfo(directory);
  const io::DriveFrame drive_frame = io::readDriveFrame(info, 20, false);
  const simulation::World world = io::readWorld(directory + "/" + info.world_file);
  LidarGridPipeline pipeline;
  const LidarGridFrame frame = pipeline.process(drive_frame.cloud);
  Scene scene;
  scene.class_names = info.class_names;
  const Eigen::Isometry3f world_T_sensor = drive_frame.world_T_lidar.cast<float>();
  scene.world_T_sensor = drive_frame.world_T_lidar;
  scene.world_T_robot = drive_frame.record.world_T_robot;
  scene.cloud = scene::cloudByClass(*drive_frame.cloud, world_T_sensor, drive_frame.labels, info.class_names);
  scene.grid = SceneGrid{frame.grid, world_T_sensor * frame.grid.groundFromSensor().inverse(),
                         majorityCellLabels(frame.grid, drive_frame.labels, static_cast<int>(info.class_names.size()))};
  scene.map = std::make_shared<const SceneMap>(
      scene::mapFromRaster(io::readTerrainRaster(directory + "/terrain_map.yaml"), &world));
  scene.boxes = scene::boxesFromWorld(world);
  const Eigen::Vector3d x_axis = scene.world_T_robot.linear().col(0);
  scene.localization.truth = Eigen::Vector3d(scene.world_T_robot.translation().x(),
                                             scene.world_T_robot.translation().y(), std::atan2(x_axis.y(), x_axis.x()));
  scene.legend = scene::classLegend(info.class_names);
  scene.title = "campus_default  frame 20/43  t = 2.50 s  LiDAR 8 Hz";
  return scene;
}

SceneRendererParameters
viewSize(int view_width = width, int view_height = height)
{
  SceneRendererParameters parameters;
  parameters.width = view_width;
  parameters.height = view_height;
  return parameters;
}

/** Pixels of `image` within 6 of `colour` (BGR order of the image, RGB colour). */
int
countColour(const cv::Mat& image, const Rgb& colour)
{
  int count = 0;
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) {
      const cv::Vec3b p = image.at<cv::Vec3b>(v, u);
      count += std::abs(p[2] - colour[0]) <= 6 && std::abs(p[1] - colour[1]) <= 6 && std::abs(p[0] - colour[2]) <= 6;
    }
  return count;
}

void
checkViews(const Scene& fx6)
{
  SceneRenderer renderer(viewSize());
  const cv::Mat top = renderer.render(fx6, Viewpoint::top_down);
  if (top.cols != width || top.rows != height)
    fail("the top-down view is " + std::to_string(top.cols) + " × " + std::to_string(top.rows));
  // Every class with cells shows its colour, and the obstacle cells their red.
  std::vector<int> cells(fx6.class_names.size(), 0);
  for (const int c : fx6.grid->cell_classes)
    if (c != no_class)
      ++cells[static_cast<std::size_t>(c)];
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (cells[c] > 0 && countColour(top, classColour(fx6.class_names[c], static_cast<int>(c))) < 50)
      fail("the top-down view lacks the colour of " + fx6.class_names[c]);
}

/** Stock PCL: PCLVisualizer without interactor, its render window off-screen, the same
 * coloured cloud updated and read back with vtkWindowToImageFilter (saveScreenshot needs an
 * interactor). */
class PclVisualizerView {
public:
  explicit PclVisualizerView(const ScenePoints& points)
  : display_(HeadlessDisplay::acquire()), viewer_(std::make_unique<pcl::visualization::PCLVisualizer>("bench", false))
  {
    for (std::size_t i = 0; i < points.positions.size(); ++i) {
      pcl::PointXYZRGB p;
      p.getVector3fMap() = points.positions[i];
      p.r = points.colours[i][0];
      p.g = points.colours[i][1];
      p.b = points.colours[i][2];
      cloud_->push_back(p);
    }
    vtkRenderWindow* window = viewer_->getRenderWindow();
    window->SetOffScreenRendering(1);
    window->SetSize(width, height);
    viewer_->addPointCloud<pcl::PointXYZRGB>(cloud_, "cloud");
    viewer_->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, 3, "cloud");
    viewer_->setCameraPosition(-4.0, 0.0, 3.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    grabber_->SetInput(window);
    grabber_->SetInputBufferTypeToRGB();
    grabber_->ReadFrontBufferOff();
    grabber_->ShouldRerenderOff();
  }

  const void*
  render()
  {
    viewer_->updatePointCloud<pcl::PointXYZRGB>(cloud_, "cloud");
    viewer_->getRenderWindow()->Render();
    grabber_->Modified();
    grabber_->Update();
    return grabber_->GetOutput()->GetScalarPointer();
  }

private:
  HeadlessDisplay::Ptr display_;
  std::unique_ptr<pcl::visualization::PCLVisualizer> viewer_;
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud_{new pcl::PointCloud<pcl::PointXYZRGB>};
  vtkNew<vtkWindowToImageFilter> grabber_;
};

void
registerView(const std::string& name,
             std::shared_ptr<const Scene> scene,
             Viewpoint viewpoint,
             const SceneRendererParameters& parameters = viewSize())
{
  benchmark::RegisterBenchmark(name.c_str(), [scene, viewpoint, parameters](benchmark::State& state) {
    SceneRenderer renderer(parameters);
    renderer.render(*scene, viewpoint); // first render: window, shaders, the map's surface
    for (auto _ : state)
      benchmark::DoNotOptimize(renderer.render(*scene, viewpoint).data);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(scene->cloud.positions.size()));
  })
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime(); // Mesa renders on threads of its own
}

} // namespace

int
main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  const auto fx6 = std::make_shared<const Scene>(fx6Scene());
  checkViews(*fx6);
  registerView("render/fx6_frame/ours_cloud_grid_legend/follow", fx6, Viewpoint::follow);
  registerView("render/fx6_frame/ours_cloud_grid_legend/top", fx6, Viewpoint::top_down);
  registerView("render/fx6_frame/ours_cloud_grid_legend/sensor", fx6, Viewpoint::sensor);

  auto cloud_only = std::make_shared<Scene>();
  cloud_only->cloud = fx6->cloud;
  registerView("render/fx6_frame/ours_cloud/follow", cloud_only, Viewpoint::follow);
  benchmark::RegisterBenchmark("render/fx6_frame/pcl_visualizer_cloud/follow", [fx6](benchmark::State& state) {
    PclVisualizerView view(fx6->cloud);
    view.render();
    for (auto _ : state)
      benchmark::DoNotOptimize(view.render());
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fx6->cloud.positions.size()));
  })
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime(); // Mesa renders on threads of its own

  const auto drive = std::make_shared<const Scene>(driveScene());
  registerView("render/drive_frame/ours_map_boxes_cloud_grid/follow", drive, Viewpoint::follow);
  auto drive_without_boxes = std::make_shared<Scene>(*drive);
  drive_without_boxes->boxes.clear();
  registerView("render/drive_frame/ours_map_cloud_grid/follow", drive_without_boxes, Viewpoint::follow);
  // A smaller view for a map: the software renderer's cost is fill, about proportional to the pixels.
  registerView("render/drive_frame/ours_map_boxes_cloud_grid/follow_640x480", drive, Viewpoint::follow, viewSize(640, 480));

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
