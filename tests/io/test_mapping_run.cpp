// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The library frame loops of `pcl_terrain map` (io::mapFrames) on a SemanticKITTI-style sequence
// written in the test from the bundled drive's frames, and the map scores against its truth; and
// of `pcl_terrain localize` (io::localizeFrames) on the bundled drive.
#include <error_message.h>

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/localization_frames.h>
#include <pcl_terrain/io/mapping_run.h>

#include "campus_drive.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::MappingSession;
using pcl_terrain::TerrainClassifier;
using pcl_terrain_test::CampusDrive;
using pcl_terrain_test::errorMessage;
constexpr auto npos = std::string::npos;

class MappingRun : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  /** The drive's first `scans` frames as a KITTI-style sequence: finite points in .bin files,
   * labels (the drive's ids) for the first `labelled` scans, the true LiDAR poses in poses.txt
   * (no calib.txt: the poses are the LiDAR's) and the stamps in times.txt. */
  fs::path
  writeSequence(std::size_t scans, std::size_t labelled) const
  {
    const auto& drive = CampusDrive::get().drive;
    const fs::path sequence = dir_ / "sequence";
    fs::create_directories(sequence / "velodyne");
    fs::create_directories(sequence / "labels");
    std::ofstream poses(sequence / "poses.txt");
    std::ofstream times(sequence / "times.txt");
    for (std::size_t f = 0; f < scans; ++f) {
      const auto& frame = drive.frames[f];
      char name[21]; // room for any size_t, which gcc -O1 cannot bound by `scans`
      std::snprintf(name, sizeof(name), "%06zu", f);
      std::ofstream bin(sequence / "velodyne" / (std::string(name) + ".bin"), std::ios::binary);
      std::ofstream label_file;
      if (f < labelled)
        label_file.open(sequence / "labels" / (std::string(name) + ".label"), std::ios::binary);
      for (std::size_t i = 0; i < frame.cloud->size(); ++i) {
        const auto& p = (*frame.cloud)[i];
        if (!std::isfinite(p.x))
          continue;
        const float record[4] = {p.x, p.y, p.z, p.intensity};
        bin.write(reinterpret_cast<const char*>(record), sizeof(record));
        const std::uint32_t id = frame.labels[i] == pcl_terrain::no_class ? 255u : static_cast<std::uint32_t>(frame.labels[i]);
        if (label_file)
          label_file.write(reinterpret_cast<const char*>(&id), sizeof(id));
      }
      const Eigen::Matrix4d pose = frame.world_T_lidar.matrix();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
          poses << pose(r, c) << (r == 2 && c == 3 ? "\n" : " ");
      times << frame.record.stamp_s << "\n";
    }
    poses.close();
    return sequence;
  }

  pcl_terrain::FrameSource
  open(const fs::path& sequence) const
  {
    pcl_terrain::io::FrameSourceOptions options;
    options.read.label_map = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default/label_map.yaml";
    return pcl_terrain::io::openFrameSource({sequence.string()}, options);
  }

  static TerrainClassifier
  spatialClassifier()
  {
    const CampusDrive& campus = CampusDrive::get();
    TerrainClassifier classifier(campus.lidar_forest);
    classifier.setSpatialModel(campus.spatial);
    return classifier;
  }
};

TEST_F(MappingRun, SequenceFramesWithoutLabelsAreMappedButNotScoredAndTheLoopEqualsTheSessionByHand)
{
  const fs::path sequence = writeSequence(6, 2);
  const CampusDrive& campus = CampusDrive::get();
  MappingSession session(campus.config, spatialClassifier(), {true, true});
  pcl_terrain::io::MappingRunOptions options;
  options.poses = pcl_terrain::io::MapPoses::true_pose;
  options.png_every = 4;
  options.png_directory = dir_.string();
  std::size_t reported = 0;
  options.progress = [&](const pcl_terrain::io::MappingProgress& progress) {
    EXPECT_EQ(progress.index, reported++);
    EXPECT_EQ(progress.labelled, progress.index < 2);
    EXPECT_NE(progress.result, nullptr) << progress.error;
  };
  const auto summary = pcl_terrain::io::mapFrames(open(sequence), session, options);
  EXPECT_EQ(reported, 6u);
  EXPECT_EQ(summary.frames, 6u);
  EXPECT_EQ(summary.mapped, 6u);
  EXPECT_EQ(summary.labelled, 2u);
  EXPECT_TRUE(summary.failures.empty());
  // After frames 4 and 6 (the last).
  EXPECT_EQ(summary.pngs, 2u);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "map_000004.png"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "map_000006.png"));
  EXPECT_EQ(session.methodConfusions().frames, 2);

  // The same frames through the session by hand, from the drive itself: the same map and scores.
  MappingSession by_hand(campus.config, spatialClassifier(), {true, true});
  const auto classes = by_hand.pipeline().mapParameters().class_names;
  for (std::size_t f = 0; f < 6; ++f) {
    const auto& frame = campus.drive.frames[f];
    pcl::PointCloud<pcl::PointXYZI>::Ptr finite(new pcl::PointCloud<pcl::PointXYZI>);
    std::vector<int> labels;
    for (std::size_t i = 0; i < frame.cloud->size(); ++i)
      if (std::isfinite((*frame.cloud)[i].x)) {
        finite->push_back((*frame.cloud)[i]);
        const int label = frame.labels[i];
        const auto name = label == pcl_terrain::no_class ? std::string() : campus.drive.info.class_names[static_cast<std::size_t>(label)];
        const auto found = std::find(classes.begin(), classes.end(), name);
        labels.push_back(found == classes.end() ? pcl_terrain::no_class : static_cast<int>(found - classes.begin()));
      }
    by_hand.process(finite, frame.world_T_lidar, frame.record.stamp_s, f < 2 ? labels : std::vector<int>());
  }
  EXPECT_EQ(session.methodConfusions().cellwise.counts(), by_hand.methodConfusions().cellwise.counts());
  EXPECT_EQ(session.methodConfusions().spatio_temporal.counts(), by_hand.methodConfusions().spatio_temporal.counts());
  EXPECT_GT(session.methodConfusions().cellwise.counts().sum(), 40.0); // about 30 classified cells per FX6 frame
  EXPECT_EQ(session.pointTruth().cellCount(), by_hand.pointTruth().cellCount());
  EXPECT_TRUE((session.map().size() == by_hand.map().size()).all());

  // The map against the labelled points (no drive among the inputs).
  const auto score = pcl_terrain::io::scoreMap(session.map(), {sequence.string()}, &session.pointTruth(), 0.15f);
  EXPECT_EQ(score.truth, "labelled points");
  EXPECT_GT(score.terrain.counts().sum(), 40.0);
  EXPECT_FALSE(score.elevation.has_value());
  // The spatial and spatio-temporal labels are those of a CRF run: the four methods were all scored on the same cells.
  const auto& methods = session.methodConfusions();
  EXPECT_EQ(methods.spatial.counts().sum(), methods.cellwise.counts().sum());
  EXPECT_EQ(methods.temporal.counts().sum(), methods.cellwise.counts().sum());
  EXPECT_EQ(methods.spatio_temporal.counts().sum(), methods.cellwise.counts().sum());
}

TEST_F(MappingRun, AFrameThatCannotBeReadIsReportedAndTheOthersAreMapped)
{
  const fs::path sequence = writeSequence(3, 0);
  const pcl_terrain::FrameSource source = open(sequence);
  fs::resize_file(sequence / "velodyne" / "000001.bin", 10); // not a whole record
  MappingSession session(CampusDrive::get().config, TerrainClassifier(CampusDrive::get().lidar_forest), {});
  pcl_terrain::io::MappingRunOptions options;
  options.poses = pcl_terrain::io::MapPoses::true_pose;
  const auto summary = pcl_terrain::io::mapFrames(source, session, options);
  EXPECT_EQ(summary.mapped, 2u);
  ASSERT_EQ(summary.failures.size(), 1u);
  EXPECT_NE(summary.failures[0].find("000001.bin"), npos) << summary.failures[0];
  EXPECT_TRUE(session.hasMap());
}

TEST_F(MappingRun, BadInputsThrowOrFailWithClearMessages)
{
  pcl_terrain::SourceFrame bare;
  bare.name = "scan.pcd";
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] {
              pcl_terrain::io::mapPoseOf(bare, pcl_terrain::io::MapPoses::odometry);
            }).find("scan.pcd: no odometry or true pose; expected a drive frame or a sequence with poses.txt"),
            npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] {
              MappingSession(CampusDrive::get().config, TerrainClassifier(CampusDrive::get().lidar_forest), {true, false});
            }).find("compare_methods needs a classifier with a spatial model"),
            npos);
  MappingSession session(CampusDrive::get().config, TerrainClassifier(CampusDrive::get().lidar_forest), {});
  const auto& frame = CampusDrive::get().drive.frames[0];
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] {
              session.process(frame.cloud, frame.world_T_lidar, 0.0, {0, 1});
            }).find("2 labels for 1711 points; expected one per point or none"),
            npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { session.methodConfusions(); }).find("only with compare_methods"), npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { session.pointTruth(); }).find("expected collect_point_truth"), npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { session.temporalMap(); }).find("no temporal map: expected compare_methods"),
            npos);
}

TEST(MappingScore, DrivesAreScoredOnTheirTrueRasters)
{
  const CampusDrive& campus = CampusDrive::get();
  MappingSession session(campus.config, TerrainClassifier(campus.lidar_forest), {});
  const std::string drive = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";
  pcl_terrain::io::MappingRunOptions options;
  options.poses = pcl_terrain::io::MapPoses::true_pose;
  const auto summary = pcl_terrain::io::mapFrames(pcl_terrain::io::openFrameSource({drive}), session, options);
  EXPECT_EQ(summary.mapped, campus.drive.frames.size());
  EXPECT_EQ(summary.labelled, campus.drive.frames.size());
  const auto score = pcl_terrain::io::scoreMap(session.map(), {drive}, nullptr, 0.15f);
  EXPECT_EQ(score.truth, "terrain raster of " + drive);
  // The same count as scoreTerrainMap() with the raster by hand (classes by name).
  const auto& names = session.map().parameters().class_names;
  const auto by_hand = pcl_terrain::scoreTerrainMap(session.map(), [&](const pcl_terrain::TerrainMap::Position& centre) {
    const int truth = campus.drive.terrain_map.classAt(centre.x(), centre.y());
    if (truth == pcl_terrain::no_class)
      return pcl_terrain::no_class;
    const auto found = std::find(names.begin(), names.end(), campus.drive.info.class_names[static_cast<std::size_t>(truth)]);
    return found == names.end() ? pcl_terrain::no_class : static_cast<int>(found - names.begin());
  });
  EXPECT_EQ(score.terrain.counts(), by_hand.counts());
  EXPECT_GT(score.terrain.classificationRate(), 0.6);
}

} // namespace

TEST_F(MappingRun, LocalizeFramesWalksADriveAsMapFramesDoesAndSkipsAFrameThatCannotBeRead)
{
  const CampusDrive& campus = CampusDrive::get();
  const std::string bundled = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";
  MappingSession session(campus.config, TerrainClassifier(campus.lidar_forest), {});
  pcl_terrain::io::MappingRunOptions mapping;
  mapping.poses = pcl_terrain::io::MapPoses::true_pose;
  pcl_terrain::io::mapFrames(pcl_terrain::io::openFrameSource({bundled}), session, mapping);

  const fs::path drive = dir_ / "drive";
  fs::copy(bundled, drive, fs::copy_options::recursive);
  fs::resize_file(drive / "frames" / "000005.pcd", 10); // not a whole header
  const pcl_terrain::FrameSource source = pcl_terrain::io::openFrameSource({drive.string()});
  const pcl_terrain::SourceFrame first = source.read(0);
  const pcl_terrain::LocalizationFrameInput input = pcl_terrain::io::localizationInputOf(first);
  const auto& record = campus.drive.frames[0].record;
  EXPECT_TRUE(input.odometry.isApprox(record.odometry, 1e-12)) << input.odometry.transpose();
  ASSERT_TRUE(input.true_pose);
  EXPECT_TRUE(input.true_pose->isApprox(pcl_terrain::planarPose(record.world_T_robot), 1e-9)) << input.true_pose->transpose();

  pcl_terrain::LocalizationRunParameters parameters;
  parameters.filter.particles = 200;
  parameters.initial_pose = pcl_terrain::Pose2d(11.5, 0.0, 0.0); // the map starts 0.2 m ahead of the true start
  pcl_terrain::LocalizationRun run(campus.config, TerrainClassifier(campus.lidar_forest), session.map(), std::nullopt, parameters);
  std::vector<std::size_t> recorded, skipped;
  const auto failures = pcl_terrain::io::localizeFrames(source, run, [&](const pcl_terrain::io::LocalizationProgress& progress) {
    EXPECT_EQ(progress.frames, campus.drive.frames.size());
    (progress.record != nullptr ? recorded : skipped).push_back(progress.index);
    if (progress.record != nullptr) {
      EXPECT_DOUBLE_EQ(progress.stamp_s, campus.drive.frames[progress.index].record.stamp_s);
    }
  });
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_NE(failures[0].find("000005.pcd"), npos) << failures[0];
  EXPECT_EQ(skipped, std::vector<std::size_t>{5});
  EXPECT_EQ(recorded.size(), campus.drive.frames.size() - 1);
  EXPECT_EQ(run.records().size(), campus.drive.frames.size() - 1);
}

TEST(LocalizationOutput, OdometryDriftAndCsvRowsByHand)
{
  pcl_terrain::io::DriveInfo info;
  info.frames.resize(2);
  info.frames[0].world_T_robot.translation() = Eigen::Vector3d(3.0, 4.0, 0.5); // odometry (0, 0): 5 m off
  info.frames[1].odometry = Eigen::Vector3d(1.0, 2.0, 0.3);
  info.frames[1].world_T_robot.translation() = Eigen::Vector3d(1.0, 2.0, 0.0); // on the truth
  const pcl_terrain::io::OdometryDrift drift = pcl_terrain::io::odometryDrift(info);
  EXPECT_DOUBLE_EQ(drift.mean_m, 2.5);
  EXPECT_DOUBLE_EQ(drift.max_m, 5.0);
  EXPECT_DOUBLE_EQ(drift.final_m, 0.0);
  EXPECT_DOUBLE_EQ(pcl_terrain::io::odometryDrift(pcl_terrain::io::DriveInfo()).mean_m, 0.0);

  // Without truth the true pose and both errors are empty; the row has the header's columns.
  pcl_terrain::LocalizationFrameRecord record;
  record.frame = 7;
  record.object_cells = 3;
  std::ostringstream out;
  pcl_terrain::io::writeLocalizationCsvRow(out, record, 0.875);
  const std::string row = out.str(), header = pcl_terrain::io::localizationCsvHeader();
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_EQ(row.substr(0, 10), "7,0.875,0,");
  EXPECT_NE(row.find(",0,0,0,0,0,,,,,"), npos) << row; // injected, then no truth
  EXPECT_EQ(row.substr(row.size() - 3), ",3\n");
}
