// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain grid`: point clouds → terrain grids with the LiDAR cell features of Eq. 4.4.

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/grid_output.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/visualization/grid_image.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct GridOptions {
  std::vector<std::string> inputs;
  std::string output_dir{"grid_output"};
  std::string config_file;
  std::string report_file;
  io::CloudReadOptions read;
  bool sequence{false};
  bool save_cloud{false};
  bool no_png{false};
  int pixels_per_cell{0}; // 0: as many as keep a panel within about 1000 pixels, at most 8
};

json
vectorJson(const Eigen::Vector3f& v)
{
  return json::array({v.x(), v.y(), v.z()});
}

/** Processes one frame and writes its outputs; returns its report entry. */
json
processFrame(const SourceFrame& input, const GridOptions& options, LidarGridPipeline& pipeline)
{
  const std::string& stem = input.stem;
  const LidarGridFrame frame = pipeline.process(input.cloud);
  const TerrainGrid& grid = frame.grid;

  const bool has_labels = !input.labels.empty();
  const std::vector<int> cell_labels =
      has_labels ? majorityCellLabels(grid, input.labels, static_cast<int>(input.class_names.size()))
                 : std::vector<int>();

  const fs::path out = options.output_dir;
  json outputs;
  const std::string csv_path = (out / (stem + ".cells.csv")).string();
  io::writeTextAtomically(csv_path, io::cellTableCsv(grid, frame.features, cell_labels, input.class_names));
  outputs["cells_csv"] = csv_path;
  if (!options.no_png) {
    GridImageOptions image_options;
    image_options.pixels_per_cell =
        options.pixels_per_cell > 0 ? options.pixels_per_cell : std::clamp(1000 / std::max(grid.rows(), grid.cols()), 1, 8);
    std::vector<cv::Mat> panels{grid_image::height(grid, image_options), grid_image::obstacles(grid, image_options)};
    if (has_labels)
      panels.push_back(grid_image::classes(grid, cell_labels, input.class_names, "ground truth", image_options));
    const std::string png_path = (out / (stem + ".grid.png")).string();
    grid_image::writePng(png_path, grid_image::composePanels(panels));
    outputs["png"] = png_path;
  }
  if (options.save_cloud) {
    const std::string cloud_path = (out / (stem + ".cloud.pcd")).string();
    io::writeGridCloud(cloud_path, *input.cloud, frame.kept, grid, input.labels);
    outputs["cloud_pcd"] = cloud_path;
  }

  int non_empty = 0, obstacle = 0, classifiable = 0;
  for (int c = 0; c < grid.size(); ++c) {
    non_empty += grid.pointCount(c) > 0;
    obstacle += grid.isObstacle(c);
    classifiable += grid.isClassifiable(c);
  }
  json report{{"input", input.name},
              {"status", "ok"},
              {"points", {{"input", frame.input_points}, {"valid", frame.valid_points}, {"kept", frame.kept.size()},
                          {"in_grid", frame.kept.size() - grid.pointsOutside()}}},
              {"ground",
               {{"normal", vectorJson(frame.ground.plane.normal)},
                {"distance_m", frame.ground.plane.distance},
                {"fitted", frame.ground.fitted},
                {"reference_updated", frame.ground.reference_updated},
                {"candidate_fraction", frame.ground.candidate_fraction},
                {"inliers", frame.ground.inliers.size()},
                {"height_variance_m2", frame.ground.height_variance}}},
              {"cells", {{"total", grid.size()}, {"non_empty", non_empty}, {"obstacle", obstacle},
                         {"classifiable", classifiable}}},
              {"times_ms", {{"filter", frame.times.filter_ms}, {"ground", frame.times.ground_ms},
                            {"grid", frame.times.grid_ms}, {"features", frame.times.features_ms},
                            {"total", frame.times.total()}}},
              {"outputs", outputs}};
  if (has_labels) {
    std::vector<int> counts(input.class_names.size(), 0);
    for (int c = 0; c < grid.size(); ++c)
      if (grid.pointCount(c) > 0 && cell_labels[static_cast<std::size_t>(c)] != no_class)
        ++counts[static_cast<std::size_t>(cell_labels[static_cast<std::size_t>(c)])];
    json by_class = json::object();
    for (std::size_t k = 0; k < counts.size(); ++k)
      by_class[input.class_names[k]] = counts[k];
    report["ground_truth_cells"] = by_class;
  }
  std::cout << "  " << frame.input_points << " points, " << frame.valid_points << " valid, " << frame.kept.size()
            << " kept; ground " << std::fixed << std::setprecision(3) << frame.ground.plane.distance << " m below the sensor"
            << (frame.ground.fitted ? "" : " (reference, no fit)") << "; " << non_empty << " cells with points, "
            << classifiable << " classifiable, " << obstacle << " obstacle; " << std::setprecision(2)
            << frame.times.total() << " ms\n";
  return report;
}

void
runGrid(const GridOptions& options)
{
  const PipelineConfig config =
      options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  const FrameSource source = io::openFrameSource(options.inputs, {options.read, false, options.sequence});
  const std::vector<std::string> inputs = source.names();
  createOutputDirectory(options.output_dir);
  io::writeTextAtomically((fs::path(options.output_dir) / "config.yaml").string(), io::pipelineConfigToYaml(config));

  LidarGridPipeline pipeline(config);
  json entries = json::array();
  const std::size_t failed = processEachInput(
      inputs,
      [&](std::size_t i) {
        const SourceFrame frame = source.read(i);
        if (!frame.continues_previous)
          pipeline.reset();
        entries.push_back(processFrame(frame, options, pipeline));
      },
      [&](std::size_t i, const std::string& message) {
        entries.push_back({{"input", inputs[i]}, {"status", "failed"}, {"error", message}});
      });

  const std::string report_path =
      options.report_file.empty() ? (fs::path(options.output_dir) / "report.json").string() : options.report_file;
  const json report{{"command", "grid"},
                    {"inputs", inputs.size()},
                    {"succeeded", inputs.size() - failed},
                    {"failed", failed},
                    {"config", (fs::path(options.output_dir) / "config.yaml").string()},
                    {"frames", entries}};
  io::writeTextAtomically(report_path, report.dump(2) + "\n");
  std::cout << "Wrote " << inputs.size() - failed << " of " << inputs.size() << " grids to " << options.output_dir
            << "/ (per input: .cells.csv" << (options.no_png ? "" : ", .grid.png")
            << (options.save_cloud ? ", .cloud.pcd" : "") << "); report: " << report_path << "\n";
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " of " << inputs.size() << " inputs failed (listed above and in "
                                           << report_path << "); the others were written");
}

void
setupGrid(CLI::App& app)
{
  auto options = std::make_shared<GridOptions>();
  CLI::App* grid = app.add_subcommand("grid", "Point clouds → terrain grids with the 11 LiDAR cell features (§4.3)");
  grid->add_option("inputs", options->inputs,
                   "PCD files, KITTI/SemanticKITTI/RELLIS-3D .bin files, folders of them, or drive directories")
      ->required()
      ->check(CLI::ExistingPath);
  grid->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")
      ->capture_default_str();
  grid->add_option("-c,--config", options->config_file,
                   "Pipeline parameters (YAML, docs/parameters.md); defaults are the dissertation's");
  grid->add_option("--labels", options->read.label_map,
                   "Label map: semantickitti, rellis3d, fx6sim or a YAML file (default: by input kind)");
  grid->add_option("--intensity-scale", options->read.intensity_scale,
                   "Multiply intensities by this (e.g. 100 for RELLIS-3D's Ouster)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  grid->add_flag("--sequence", options->sequence,
                 "Inputs are consecutive frames of one drive: the ground plane is tracked across them");
  grid->add_flag("--save-cloud", options->save_cloud,
                 "Also write each cloud with per-point cell, label and status (.cloud.pcd)");
  grid->add_flag("--no-png", options->no_png, "Do not draw the bird's-eye PNG");
  grid->add_option("--pixels-per-cell", options->pixels_per_cell,
                   "Cell size in the PNG, pixels (default: fit a panel into about 1000 pixels)")
      ->check(CLI::Range(1, 64));
  grid->add_option("--report", options->report_file, "JSON summary (default: OUTPUT/report.json)");
  grid->footer(R"(Outputs, per input STEM: STEM.cells.csv (one row per non-empty cell: centre, the 11
features of Eq. 4.4, obstacle/classifiable flags, ground-truth class), STEM.grid.png (height,
obstacles, ground truth from above), optionally STEM.cloud.pcd; plus config.yaml and report.json.
A failing input is reported and skipped; the exit code is then 1.

Examples:
  pcl_terrain grid samples/data/fx6_campus_frame.pcd -o out/grid
  pcl_terrain grid samples/drives/campus_default -c samples/config/fx6_dataset2.yaml --sequence -o out/drive
  pcl_terrain grid ../shared/data/semantickitti-00-mini/velodyne -c samples/config/semantickitti.yaml \
      --sequence -o out/kitti
  pcl_terrain grid 000104.bin --labels rellis3d --intensity-scale 100 -c samples/config/rellis3d.yaml -o out/rellis)");
  grid->callback([options] { runGrid(*options); });
}

const bool grid_registered = registerCommand("grid", &setupGrid);

} // namespace
} // namespace pcl_terrain::apps
