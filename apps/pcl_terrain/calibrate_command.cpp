// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain calibrate`: checkerboard images (+ scans) → camera intrinsics and the LiDAR–camera
// extrinsic (§4.5).

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/io/camera_yaml.h>
#include <pcl_terrain/io/image_io.h>
#include <pcl_terrain/calibration/camera_intrinsics.h>
#include <pcl_terrain/calibration/checkerboard.h>
#include <pcl_terrain/calibration/lidar_boards.h>
#include <pcl_terrain/calibration/lidar_camera_extrinsic.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/frame_source.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CalibrateOptions {
  std::vector<std::string> inputs;
  std::vector<std::pair<std::string, std::string>> pairs;
  std::string output_dir{"calibration_output"};
  std::string intrinsics_file;
  std::string pattern{"7x7"};
  double square_m{0.0625};
  std::vector<double> box;
  bool intrinsics_only{false};
  int max_boards{8};
};

/** One calibration image and, for a pair, the scan taken with it. */
struct Sample {
  std::string image;                        ///< file, for messages and loading
  std::string cloud;                        ///< empty: image only
  const io::DriveInfo* drive{nullptr};      ///< set: the frame of a drive
  std::size_t frame{0};
};

/** What one sample gave. */
struct SampleResult {
  CalibrationImageCorners corners;
  bool has_scan{false};
  std::vector<LidarBoard> lidar_boards;
};

CheckerboardPattern
parsePattern(const std::string& text, double square_m)
{
  static const std::regex form(R"((\d+)[xX](\d+))");
  std::smatch match;
  CheckerboardPattern pattern;
  pattern.square_m = square_m;
  if (std::regex_match(text, match, form)) {
    pattern.columns = std::stoi(match[1]);
    pattern.rows = std::stoi(match[2]);
  }
  if (match.empty() || pattern.columns < 2 || pattern.rows < 2)
    throw CLI::ValidationError("--pattern", text + ": expected COLUMNSxROWS of inner corners, each >= 2, e.g. 7x5");
  return pattern;
}

std::vector<Sample>
collectSamples(const CalibrateOptions& options, std::vector<std::unique_ptr<io::DriveInfo>>& drives)
{
  std::vector<Sample> samples;
  std::vector<std::string> others;
  for (const auto& input : options.inputs) {
    if (io::isDriveDirectory(input)) {
      drives.push_back(std::make_unique<io::DriveInfo>(io::readDriveInfo(input)));
      const io::DriveInfo& info = *drives.back();
      if (!info.calibration.has_camera)
        PCL_TERRAIN_THROW(InvalidInput, input << ": the drive has no camera (drive.yaml camera: null)");
      for (const auto& record : info.frames)
        if (!record.image_file.empty())
          samples.push_back({(fs::path(input) / record.image_file).string(), (fs::path(input) / record.cloud_file).string(),
                             &info, record.index});
    }
    else {
      others.push_back(input);
    }
  }
  if (!others.empty())
    for (const auto& image : expandInputs(others, {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"})) {
      const fs::path cloud = fs::path(image).replace_extension(".pcd");
      samples.push_back({image, fs::exists(cloud) ? cloud.string() : std::string(), nullptr, 0});
    }
  for (const auto& [image, cloud] : options.pairs)
    samples.push_back({image, cloud, nullptr, 0});
  if (samples.empty())
    PCL_TERRAIN_THROW(InvalidInput, "no calibration images: give drive directories, images, folders of images or --pair");
  return samples;
}

SampleResult
processSample(const Sample& sample, const CheckerboardPattern& pattern, const CalibrateOptions& options,
              const LidarBoardSearch& search)
{
  SampleResult result;
  pcl::PointCloud<pcl::PointXYZI>::Ptr cloud;
  if (sample.drive != nullptr) {
    const io::DriveFrame frame = io::readDriveFrame(*sample.drive, sample.frame, true);
    result.corners = detectCheckerboards(frame.image, sample.image, pattern, options.max_boards);
    cloud = frame.cloud;
  }
  else {
    result.corners = detectCheckerboards(io::readImage(sample.image), sample.image, pattern, options.max_boards);
    if (!sample.cloud.empty() && !options.intrinsics_only)
      cloud = io::readCloud(sample.cloud).cloud;
  }
  const std::size_t image_boards = result.corners.boards.size();
  std::cout << "  " << result.corners.size.width << " x " << result.corners.size.height << " px, " << image_boards
            << " board" << (image_boards == 1 ? "" : "s") << " in the image";
  if (cloud && !options.intrinsics_only) {
    result.has_scan = true;
    if (options.box.empty()) {
      result.lidar_boards = findLidarBoards(*cloud, search);
    }
    else if (image_boards > 0) {
      const Eigen::AlignedBox3d box(Eigen::Vector3d(options.box[0], options.box[2], options.box[4]),
                                    Eigen::Vector3d(options.box[1], options.box[3], options.box[5]));
      result.lidar_boards.push_back(boardInBox(*cloud, box));
    }
    std::cout << ", " << result.lidar_boards.size() << " in the scan";
  }
  std::cout << "\n";
  return result;
}

json
transformJson(const Eigen::Isometry3d& transform)
{
  const Eigen::Quaterniond q(transform.linear());
  const Eigen::Vector3d t = transform.translation();
  return {{"translation", {t.x(), t.y(), t.z()}}, {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

/** The camera's mounting in the LiDAR frame (cameraMounting()). */
json
cameraInLidarJson(const Eigen::Isometry3d& camera_T_lidar)
{
  const CameraMounting mounting = cameraMounting(camera_T_lidar);
  const Eigen::Vector3d& t = mounting.translation_m;
  return {{"translation_m", {t.x(), t.y(), t.z()}},
          {"roll_deg", mounting.roll_deg},
          {"pitch_deg", mounting.pitch_deg},
          {"yaw_deg", mounting.yaw_deg}};
}

json
intrinsicsJson(const CameraModel& camera)
{
  return {{"width", camera.width}, {"height", camera.height}, {"fx", camera.fx}, {"fy", camera.fy},
          {"cx", camera.cx},       {"cy", camera.cy},         {"distortion", camera.distortion}};
}

void
runCalibrate(const CalibrateOptions& options)
{
  const CheckerboardPattern pattern = parsePattern(options.pattern, options.square_m);
  if (!options.box.empty() && (options.box[0] >= options.box[1] || options.box[2] >= options.box[3] ||
                               options.box[4] >= options.box[5]))
    throw CLI::ValidationError("--box", "expected xmin,xmax,ymin,ymax,zmin,zmax with each min < max");
  std::vector<std::unique_ptr<io::DriveInfo>> drives;
  const std::vector<Sample> samples = collectSamples(options, drives);
  createOutputDirectory(options.output_dir);
  LidarBoardSearch search;
  search.board_size_m = pattern.boardSize();

  std::vector<std::string> names;
  for (const Sample& sample : samples)
    names.push_back(sample.cloud.empty() || options.intrinsics_only ? sample.image : sample.image + " + " + sample.cloud);
  std::vector<std::optional<SampleResult>> results(samples.size());
  json failures = json::array();
  const std::size_t failed = processEachInput(
      names, [&](std::size_t i) { results[i] = processSample(samples[i], pattern, options, search); },
      [&](std::size_t i, const std::string& message) { failures.push_back({{"input", names[i]}, {"error", message}}); });

  std::vector<CalibrationImageCorners> found;
  for (const auto& result : results)
    if (result)
      found.push_back(result->corners);
  if (found.empty())
    PCL_TERRAIN_THROW(InvalidInput, "none of the " << samples.size() << " images could be read");
  const IntrinsicCalibration intrinsics =
      options.intrinsics_file.empty()
          ? calibrateIntrinsics(found, pattern)
          : knownIntrinsics(io::readCameraYaml(options.intrinsics_file), found, options.intrinsics_file);
  std::cout << std::fixed << std::setprecision(3) << "Intrinsics "
            << (options.intrinsics_file.empty() ? "from " + std::to_string(intrinsics.views) + " boards"
                                                : "of " + options.intrinsics_file)
            << ": fx " << intrinsics.camera.fx << ", fy " << intrinsics.camera.fy << ", cx " << intrinsics.camera.cx
            << ", cy " << intrinsics.camera.cy << " px; k1 " << intrinsics.camera.distortion[0] << ", k2 "
            << intrinsics.camera.distortion[1] << "; RMS re-projection error " << intrinsics.rms_reprojection_px << " px\n";

  // The first drive's calibration is the truth to compare with (a simulated drive's is exact).
  const io::DriveInfo* truth = drives.empty() ? nullptr : drives.front().get();
  json report{{"command", "calibrate"},
              {"pattern", {{"columns", pattern.columns}, {"rows", pattern.rows}, {"square_m", pattern.square_m}}},
              {"inputs", samples.size()},
              {"failed", failures}};
  json images = json::array();
  for (const auto& use : intrinsics.images)
    images.push_back({{"image", use.name}, {"boards", use.boards}, {"rms_reprojection_px", use.rms_reprojection_px}});
  report["intrinsics"] = intrinsicsJson(intrinsics.camera);
  report["intrinsics"]["rms_reprojection_px"] = intrinsics.rms_reprojection_px;
  report["intrinsics"]["views"] = intrinsics.views;
  if (!options.intrinsics_file.empty())
    report["intrinsics"]["from"] = options.intrinsics_file;
  report["intrinsics"]["images"] = images;
  if (truth != nullptr) {
    const CameraModel& t = truth->calibration.camera;
    report["truth"] = {{"drive", truth->directory}, {"intrinsics", intrinsicsJson(t)},
                       {"camera_T_lidar", transformJson(t.camera_T_lidar)}, {"camera_in_lidar", cameraInLidarJson(t.camera_T_lidar)}};
    report["intrinsics"]["error"] = {{"fx_percent", 100.0 * (intrinsics.camera.fx - t.fx) / t.fx},
                                     {"fy_percent", 100.0 * (intrinsics.camera.fy - t.fy) / t.fy},
                                     {"cx_px", intrinsics.camera.cx - t.cx},
                                     {"cy_px", intrinsics.camera.cy - t.cy}};
    std::cout << "  against the drive's calibration: fx " << std::showpos
              << report["intrinsics"]["error"]["fx_percent"].get<double>() << " %, fy "
              << report["intrinsics"]["error"]["fy_percent"].get<double>() << " %" << std::noshowpos << "\n";
  }

  CameraModel calibrated = intrinsics.camera;
  if (!options.intrinsics_only) {
    std::vector<BoardPair> board_pairs;
    json pairs = json::array();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!results[i] || !results[i]->has_scan)
        continue;
      BoardPair pair;
      json reprojection = json::array();
      for (const auto& corners : results[i]->corners.boards) {
        pair.image_boards.push_back(estimateBoardPose(corners, pattern, intrinsics.camera));
        reprojection.push_back(pair.image_boards.back().rms_reprojection_px);
      }
      pair.lidar_boards = results[i]->lidar_boards;
      pairs.push_back({{"image", samples[i].image},
                       {"scan", samples[i].cloud},
                       {"image_boards", pair.image_boards.size()},
                       {"lidar_boards", pair.lidar_boards.size()},
                       {"board_reprojection_px", reprojection}});
      board_pairs.push_back(std::move(pair));
    }
    if (pairs.empty())
      PCL_TERRAIN_THROW(InvalidInput, "no image-scan pairs among the inputs (a drive, IMAGE + IMAGE.pcd in one folder, or "
                                      "--pair IMAGE CLOUD); for the intrinsics alone use --intrinsics-only");
    const BoardPairCalibration paired = calibrateFromBoardPairs(board_pairs);
    const ExtrinsicCalibration& extrinsic = paired.extrinsic;
    calibrated.camera_T_lidar = extrinsic.camera_T_lidar;
    std::size_t boards = 0;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      pairs[p]["matched"] = paired.matched[p].size();
      pairs[p]["plane_rms_m"] = paired.plane_rms_m[p];
      boards += paired.matched[p].size();
    }
    std::cout << boards << " boards seen by both sensors in " << pairs.size() << " pairs (" << paired.rounds
              << " match-calibrate rounds, " << paired.rejected << " outliers dropped)\n";
    report["extrinsic"] = {{"camera_T_lidar", transformJson(extrinsic.camera_T_lidar)},
                           {"camera_in_lidar", cameraInLidarJson(extrinsic.camera_T_lidar)},
                           {"first_stage", transformJson(extrinsic.first_stage)},
                           {"rms_point_to_plane_m", extrinsic.rms_point_to_plane_m},
                           {"iterations", extrinsic.iterations},
                           {"normal_spread_deg", extrinsic.normal_spread_deg},
                           {"boards", boards},
                           {"rounds", paired.rounds},
                           {"outliers_dropped", paired.rejected},
                           {"pairs", pairs}};
    const json camera = cameraInLidarJson(extrinsic.camera_T_lidar);
    std::cout << std::setprecision(4) << "Extrinsic: camera at (" << camera["translation_m"][0].get<double>() << ", "
              << camera["translation_m"][1].get<double>() << ", " << camera["translation_m"][2].get<double>()
              << ") m in the LiDAR frame, roll " << std::setprecision(3) << camera["roll_deg"].get<double>() << ", pitch "
              << camera["pitch_deg"].get<double>() << ", yaw " << camera["yaw_deg"].get<double>()
              << " deg; RMS point-to-plane " << std::setprecision(4) << extrinsic.rms_point_to_plane_m << " m\n";
    if (truth != nullptr) {
      const Eigen::Isometry3d& t = truth->calibration.camera.camera_T_lidar;
      const double translation = (extrinsic.camera_T_lidar.translation() - t.translation()).norm();
      const double rotation = rotationErrorDeg(extrinsic.camera_T_lidar, t);
      report["extrinsic"]["error"] = {{"translation_m", translation}, {"rotation_deg", rotation}};
      std::cout << "  against the drive's calibration: " << std::setprecision(2) << 100.0 * translation << " cm, "
                << std::setprecision(3) << rotation << " deg\n";
    }
  }

  const std::string yaml_path = (fs::path(options.output_dir) / "calibration.yaml").string();
  const std::string report_path = (fs::path(options.output_dir) / "report.json").string();
  io::writeTextAtomically(
      yaml_path, io::cameraYaml(calibrated, !options.intrinsics_only,
                                 "pcl_terrain calibrate: " + std::to_string(intrinsics.views) + " board views, pattern " +
                                     options.pattern + " inner corners of " + std::to_string(options.square_m) +
                                     " m\nThe camera: block of a drive.yaml (docs/simulation.md, Drive format)" +
                                     (options.intrinsics_only ? "; intrinsics only, without camera_T_lidar" : "")));
  report["outputs"] = {{"calibration_yaml", yaml_path}, {"report", report_path}};
  io::writeTextAtomically(report_path, report.dump(2) + "\n");
  std::cout << "Wrote " << yaml_path << " and " << report_path << "\n";
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " of " << samples.size() << " inputs failed (listed above and in "
                                           << report_path << "); the calibration uses the others");
}

void
setupCalibrate(CLI::App& app)
{
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* calibrate = app.add_subcommand(
      "calibrate", "Checkerboard images (+ scans) → camera intrinsics and the LiDAR–camera extrinsic (§4.5)");
  calibrate->add_option("inputs", options->inputs,
                        "Drive directories (every frame with an image is a pair), images, or folders of images "
                        "(an image with a .pcd of the same name beside it is a pair)")
      ->check(CLI::ExistingPath);
  calibrate->add_option("--pair", options->pairs, "An image and the scan taken with it (repeatable)")
      ->check(CLI::ExistingPath);
  calibrate->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")->capture_default_str();
  calibrate->add_option("--pattern", options->pattern, "Inner corners of the checkerboard, COLUMNSxROWS")
      ->capture_default_str();
  calibrate->add_option("--square", options->square_m, "Side of a checkerboard square, metres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  calibrate->add_option("--box", options->box,
                        "The board's scan points are those inside this box of the LiDAR frame, metres "
                        "(default: found automatically)")
      ->delimiter(',')
      ->expected(6);
  calibrate->add_option("--intrinsics", options->intrinsics_file,
                        "Use these intrinsics (a calibration.yaml of this command, or a drive.yaml) instead of "
                        "calibrating them: the extrinsic alone")
      ->check(CLI::ExistingFile);
  calibrate->add_flag("--intrinsics-only", options->intrinsics_only, "Calibrate the camera alone; scans are ignored");
  calibrate->add_option("--max-boards", options->max_boards, "Boards searched per image")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  calibrate->footer(R"(Intrinsics (fx, fy, cx, cy, k1, k2, p1, p2; k3 = 0) by cv::calibrateCamera over every board
of every image; then, for the image-scan pairs, each board's plane in the camera from its corners
(cv::solvePnP), its points in the scan (inside --box, or planar segments of the board's size found
by sequential RANSAC, matched left to right), and the extrinsic by Unnikrishnan & Hebert's two
stages. Boards must be tilted about more than one axis (or the sensors tilted between pairs).
Outputs: OUTPUT/calibration.yaml (a drive.yaml camera: block), OUTPUT/report.json (RMS
re-projection error, per-pair plane residuals, the camera's pose in the LiDAR frame as translation
+ roll/pitch/yaw, and for a drive the error against its calibration). Images without a board are
listed and not used; an unreadable input is reported and skipped, and the exit code is then 1.

Examples:
  pcl_terrain simulate samples/worlds/calibration_intrinsics.yaml --setting morning --frames 40 \
      --image-every 2 -o out/intrinsics
  pcl_terrain calibrate out/intrinsics --intrinsics-only -o out/intrinsics_calibration
  pcl_terrain calibrate out/tilted_a out/tilted_b out/tilted_c -o out/calibration
  pcl_terrain calibrate out/tilted_a out/tilted_b out/tilted_c \
      --intrinsics out/intrinsics_calibration/calibration.yaml -o out/extrinsic
  pcl_terrain calibrate images/ --pattern 9x6 --square 0.025 --intrinsics-only
  pcl_terrain calibrate --pair board1.png board1.pcd --pair board2.png board2.pcd --pair board3.png board3.pcd \
      --box 1,4,-1,1,-0.5,1.5 --pattern 7x5 --square 0.1)");
  calibrate->callback([options] {
    if (options->inputs.empty() && options->pairs.empty())
      throw CLI::RequiredError("inputs or --pair");
    if (options->intrinsics_only && !options->intrinsics_file.empty())
      throw CLI::ValidationError("--intrinsics", "cannot be combined with --intrinsics-only");
    runCalibrate(*options);
  });
}

const bool calibrate_registered = registerCommand("calibrate", &setupCalibrate);

} // namespace
} // namespace pcl_terrain::apps
