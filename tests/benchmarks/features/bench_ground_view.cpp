// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The ground-rectified camera set for one FX6 frame (issue 16, "Texture at a fixed metric scale"):
// the bird's-eye view of the usable cells (rectifyGroundCells) beside OpenCV's own inverse
// perspective mapping of the same view (cv::warpPerspective with the ground homography), and the
// whole grid's colour_texture_rectified beside colour_texture on the image patches.

#include "campus_camera_frame.h"

#include <benchmark_inputs.h>

#include <pcl_terrain/features/ground_view.h>
#include <pcl_terrain/features/image_cell_features.h>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <vector>

namespace {

using pcl_terrain::ImageFeatureType;
using pcl_terrain_test::benchmarkFailure;

/** The campus camera frame (without distortion, so that a homography maps the ground exactly)
 * and the view of its usable cells. */
struct GroundInput : pcl_terrain_test::CampusCameraFrame {
  std::vector<int> usable_cells;
  float resolution_m{0.001f * pcl_terrain::ImageFeatureParameters().ground_resolution_mm};
  int margin_px{3};
  cv::Matx33d image_from_view; // the ground homography of the view rectifyGroundCells makes
  cv::Size view_size;
};

const GroundInput&
groundInput()
{
  static const GroundInput input = [] {
    GroundInput in;
    pcl_terrain_test::loadCampusCameraFrame(in);
    for (const auto& patch : pcl_terrain::projectCellPatches(in.grid, in.camera))
      if (patch.usable)
        in.usable_cells.push_back(patch.cell);
    if (in.usable_cells.size() < 50)
      benchmarkFailure("fewer than 50 usable cell patches: the camera does not see the grid");
    const auto view = pcl_terrain::rectifyGroundCells(in.image, in.grid, in.camera, in.usable_cells, in.resolution_m,
                                                      in.margin_px);
    in.view_size = view.image.size();
    // View pixel (u, v) → ground (x_top − (v + ½) r, y_left − (u + ½) r, 0) → K [R | t].
    const Eigen::Isometry3d camera_T_ground =
        in.camera.camera_T_lidar * in.grid.groundFromSensor().inverse().cast<double>();
    Eigen::Matrix3d ground_from_view; // (u, v, 1) → (x, y, 1)
    const double r = in.resolution_m;
    ground_from_view << 0, -r, view.x_top - 0.5 * r, -r, 0, view.y_left - 0.5 * r, 0, 0, 1;
    Eigen::Matrix3d plane; // camera coordinates of ground (x, y, 1): columns R e_x, R e_y, t
    plane << camera_T_ground.linear().col(0), camera_T_ground.linear().col(1), camera_T_ground.translation();
    Eigen::Matrix3d k;
    k << in.camera.fx, 0, in.camera.cx, 0, in.camera.fy, in.camera.cy, 0, 0, 1;
    const Eigen::Matrix3d h = k * plane * ground_from_view;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        in.image_from_view(i, j) = h(i, j);
    // Checked once, outside timing: OpenCV's warp of the homography gives the same view where the
    // camera sees the ground. Both interpolate bilinearly in 1/32 px steps from coordinates
    // computed in double, so they differ only where rounding to the step differs.
    cv::Mat stock;
    cv::warpPerspective(in.image, stock, in.image_from_view, in.view_size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                        cv::BORDER_REPLICATE);
    cv::Mat difference;
    cv::absdiff(stock.reshape(1), view.image.reshape(1), difference);
    cv::Mat seen;
    cv::merge(std::vector<cv::Mat>{view.seen, view.seen, view.seen}, seen);
    seen = seen.reshape(1);
    double worst = 0.0;
    cv::minMaxLoc(difference, nullptr, &worst, nullptr, nullptr, seen);
    const double off = cv::countNonZero((difference > 1) & seen) / static_cast<double>(cv::countNonZero(seen));
    if (worst > 8.0 || off > 0.01) // measured: 7 grey levels (one 1/32 px step on noise), 0.04 % of the values
      benchmarkFailure("the view differs from cv::warpPerspective of the ground homography");
    return in;
  }();
  return input;
}

/** Cells and view pixels of the default resolution's view. */
void
setCounters(benchmark::State& state, const GroundInput& in)
{
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(in.usable_cells.size()));
  state.counters["cells"] = static_cast<double>(in.usable_cells.size());
  state.counters["view_pixels"] = in.view_size.area();
}

/** The bird's-eye view of the usable cells, as colour_texture_rectified makes it. */
void
BM_GroundView(benchmark::State& state)
{
  const auto& in = groundInput();
  for (auto _ : state) {
    const auto view =
        pcl_terrain::rectifyGroundCells(in.image, in.grid, in.camera, in.usable_cells, in.resolution_m, in.margin_px);
    benchmark::DoNotOptimize(view.image.data);
  }
  setCounters(state, in);
}
BENCHMARK(BM_GroundView)->Unit(benchmark::kMicrosecond);

/** Stock OpenCV: the same view by cv::warpPerspective (no lens distortion, no seen mask). */
void
BM_GroundViewStockWarpPerspective(benchmark::State& state)
{
  const auto& in = groundInput();
  cv::Mat view;
  for (auto _ : state) {
    cv::warpPerspective(in.image, view, in.image_from_view, in.view_size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                        cv::BORDER_REPLICATE);
    benchmark::DoNotOptimize(view.data);
  }
  setCounters(state, in);
}
BENCHMARK(BM_GroundViewStockWarpPerspective)->Unit(benchmark::kMicrosecond);

/** The camera step of a frame: cell patches and one descriptor for the usable cells. */
void
BM_CameraFeaturesOfTheGrid(benchmark::State& state, ImageFeatureType type)
{
  const auto& in = groundInput();
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = type;
  if (state.range(0) > 0)
    parameters.ground_resolution_mm = static_cast<float>(state.range(0));
  const pcl_terrain::ImageCellFeatureExtractor extractor(parameters);
  for (auto _ : state) {
    const auto features = extractor.compute(in.image, in.grid, in.camera);
    benchmark::DoNotOptimize(features.values.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(in.usable_cells.size()));
  state.counters["cells"] = static_cast<double>(in.usable_cells.size());
  state.SetLabel(pcl_terrain::imageFeatureSetName(parameters));
}
BENCHMARK_CAPTURE(BM_CameraFeaturesOfTheGrid, colour_texture, ImageFeatureType::colour_texture)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond);
// The default 4 mm, and 8 mm: a quarter of the view's pixels.
BENCHMARK_CAPTURE(BM_CameraFeaturesOfTheGrid, colour_texture_rectified, ImageFeatureType::colour_texture_rectified)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
