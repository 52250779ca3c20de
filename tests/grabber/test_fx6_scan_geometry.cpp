// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>

#include <gtest/gtest.h>

#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>

using namespace pcl_terrain;
using namespace pcl_terrain::fx6;

namespace {

constexpr double degree = M_PI / 180.0;

double
azimuthDeg(const Eigen::Vector3f& d)
{
  return std::atan2(d.y(), d.x()) / degree;
}

double
elevationDeg(const Eigen::Vector3f& d)
{
  return std::asin(d.z() / d.norm()) / degree;
}

// Direction of cell (column, row) of frame `frame` in the synthesized pattern.
std::vector<Eigen::Vector3f>
cellDirections(const ScanGeometry& geometry, unsigned frame)
{
  const ScanPattern pattern(geometry, frame, geometry.synthesizeXyRecords(frame));
  std::vector<Eigen::Vector3f> by_cell(pixel_count);
  for (std::size_t i = 0; i < pixel_count; ++i)
    by_cell[pattern.cells()[i]] = pattern.directions()[i];
  return by_cell;
}

MessageView
rangingView(const std::vector<std::uint8_t>& bytes)
{
  MessageView view;
  view.type = MessageType::ranging_data;
  view.header = bytes.data() + sync_size;
  view.payload = bytes.data() + sync_size + header_size;
  view.payload_size = data_payload_size;
  view.host_stamp_us = 123456;
  return view;
}

} // namespace

TEST(Fx6ScanGeometry, TheOpticalAxisIsForward)
{
  ScanGeometry::Parameters p;
  p.tx_ticks = 10000.0;
  p.ty_ticks = 570000.0; // Ty / 2 = 28.5 Tx: both mirror angles are 0 at t = Ty / 2
  const ScanGeometry geometry(p);
  const Eigen::Vector3f d = geometry.direction(p.ty_ticks / 2.0, 0);
  EXPECT_NEAR(d.x(), 1.0f, 1e-6f);
  EXPECT_NEAR(d.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(d.z(), 0.0f, 1e-6f);
  EXPECT_NEAR(geometry.directionInDriverFrame(p.ty_ticks / 2.0, 0).norm(), 1.0, 1e-12);
}

TEST(Fx6ScanGeometry, TheGridSpans50By60DegreesWithRow0AtTheTopAndColumn0Left)
{
  const ScanGeometry geometry;
  const auto d = cellDirections(geometry, 0);
  auto at = [&](std::size_t column, std::size_t row) { return d[row * columns + column]; };
  // Columns: left (+y, positive azimuth) to right; rows: top (positive elevation) to bottom.
  EXPECT_GT(azimuthDeg(at(0, rows / 2)), 20.0);
  EXPECT_LT(azimuthDeg(at(columns - 1, rows / 2)), -20.0);
  EXPECT_GT(elevationDeg(at(columns / 2, 0)), 25.0);
  EXPECT_LT(elevationDeg(at(columns / 2, rows - 1)), -25.0);
  for (const auto& v : d) {
    EXPECT_GT(v.x(), 0.7f) << "every beam looks forward";
    EXPECT_NEAR(v.norm(), 1.0f, 1e-5f);
  }
  // The mirror model gives 50° across the middle row and about 56° down the middle column (the
  // nominal 60° of the data sheet; the outer axis deflects a little less than twice).
  const double width = azimuthDeg(at(0, rows / 2)) - azimuthDeg(at(columns - 1, rows / 2));
  const double height = elevationDeg(at(columns / 2, 0)) - elevationDeg(at(columns / 2, rows - 1));
  EXPECT_NEAR(width, 50.0, 2.0);
  EXPECT_NEAR(height, 60.0, 5.0);
  // Monotonic along the middle row and column.
  for (std::size_t c = 1; c < columns; ++c)
    EXPECT_LT(azimuthDeg(at(c, rows / 2)), azimuthDeg(at(c - 1, rows / 2))) << c;
  for (std::size_t r = 1; r < rows; ++r)
    EXPECT_LT(elevationDeg(at(columns / 2, r)), elevationDeg(at(columns / 2, r - 1))) << r;
}

TEST(Fx6ScanGeometry, Frame1IsTheVerticalMirrorOfItsTimes)
{
  const ScanGeometry geometry;
  for (const double t : {0.0, 1234.0, 77777.0, 300000.0}) {
    const Eigen::Vector3f d0 = geometry.direction(t, 0);
    const Eigen::Vector3f d1 = geometry.direction(t, 1);
    EXPECT_NEAR(d1.x(), d0.x(), 1e-6f);
    EXPECT_NEAR(d1.y(), d0.y(), 1e-6f);
    EXPECT_NEAR(d1.z(), -d0.z(), 1e-6f);
  }
  // Both frames' synthesized patterns put each cell in nearly the same direction.
  const auto d0 = cellDirections(geometry, 0);
  const auto d1 = cellDirections(geometry, 1);
  for (std::size_t cell = 0; cell < pixel_count; ++cell)
    EXPECT_LT(std::acos(std::min(1.0f, d0[cell].dot(d1[cell]))) / degree, 1.5) << cell;
}

TEST(Fx6ScanGeometry, AFloorBelowAPitchedSensorIsAPlaneBelowIt)
{
  // Sensor 0.5 m above a floor, pitched 25° down (REP 103: positive pitch about +y is nose down).
  const ScanGeometry geometry;
  const Eigen::Matrix3f world_R_lidar =
      Eigen::AngleAxisf(static_cast<float>(25.0 * degree), Eigen::Vector3f::UnitY()).toRotationMatrix();
  const auto d = cellDirections(geometry, 0);
  std::vector<Eigen::Vector3f> floor(pixel_count, Eigen::Vector3f::Constant(NAN));
  for (std::size_t cell = 0; cell < pixel_count; ++cell) {
    const Eigen::Vector3f w = world_R_lidar * d[cell];
    if (w.z() < -0.03f)
      floor[cell] = d[cell] * (0.5f / -w.z());
  }
  // The bottom row hits the floor everywhere and closer than the rows above it.
  for (std::size_t c = 0; c < columns; ++c) {
    const Eigen::Vector3f& bottom = floor[(rows - 1) * columns + c];
    ASSERT_TRUE(bottom.allFinite());
    EXPECT_LT(bottom.z(), -0.2f) << "below the sensor";
    EXPECT_GT(bottom.x(), 0.0f) << "in front of it";
    const Eigen::Vector3f& above = floor[(rows / 2) * columns + c];
    ASSERT_TRUE(above.allFinite());
    EXPECT_LT(bottom.norm(), above.norm());
  }
  // Least-squares plane of the floor points in laser3d: normal = world up seen from the sensor.
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  int n = 0;
  for (const auto& p : floor)
    if (p.allFinite()) {
      centroid += p;
      ++n;
    }
  ASSERT_GT(n, 1000);
  centroid /= static_cast<float>(n);
  Eigen::Matrix3f scatter = Eigen::Matrix3f::Zero();
  for (const auto& p : floor)
    if (p.allFinite())
      scatter += (p - centroid) * (p - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver(scatter);
  Eigen::Vector3f normal = solver.eigenvectors().col(0);
  if (normal.z() < 0)
    normal = -normal;
  const Eigen::Vector3f up = world_R_lidar.transpose() * Eigen::Vector3f::UnitZ();
  EXPECT_GT(normal.dot(up), 0.9999f);
  EXPECT_NEAR(-normal.dot(centroid), 0.5f, 1e-3f) << "the sensor is 0.5 m above the plane";
  EXPECT_GT(up.z(), 0.0f);
  EXPECT_LT(up.x(), 0.0f) << "pitched down: world up leans back (towards −x) in laser3d";
}

TEST(Fx6ScanGeometry, SynthesizedPatternsCoverEveryCellOnceWithinOneFrame)
{
  const ScanGeometry geometry;
  for (unsigned frame = 0; frame < 2; ++frame) {
    const auto records = geometry.synthesizeXyRecords(frame);
    ASSERT_EQ(records.size(), pixel_count);
    const ScanPattern pattern(geometry, frame, records); // throws on a duplicate
    EXPECT_LE(pattern.times().back(), static_cast<std::uint64_t>(geometry.getParameters().ty_ticks));
    for (std::size_t i = 1; i < pixel_count; ++i)
      EXPECT_GE(pattern.times()[i], pattern.times()[i - 1]);
  }
}

TEST(Fx6ScanGeometry, RejectsInvalidParameters)
{
  ScanGeometry::Parameters p;
  p.tx_ticks = 0.0;
  try {
    ScanGeometry g(p);
    FAIL() << "expected InvalidParameter";
  }
  catch (const InvalidParameter& e) {
    EXPECT_NE(e.message().find("tx_ticks = 0; expected > 0"), std::string::npos) << e.message();
  }
  p = {};
  p.half_angle_y_deg = 50.0;
  EXPECT_THROW(ScanGeometry{p}, InvalidParameter);
  p = {};
  p.lidar_R_driver = Eigen::Matrix3d::Identity();
  p.lidar_R_driver(2, 2) = -1.0; // a reflection
  try {
    ScanGeometry g(p);
    FAIL() << "expected InvalidParameter";
  }
  catch (const InvalidParameter& e) {
    EXPECT_NE(e.message().find("lidar_R_driver is not a proper rotation"), std::string::npos);
  }
}

TEST(Fx6ScanGeometry, NanMirrorAnglesAreRejected)
{
  // alpha_deg: .nan in a recording.yaml replayed into frames without a valid point (issue 15).
  ScanGeometry::Parameters p;
  p.alpha_deg = std::numeric_limits<double>::quiet_NaN();
  try {
    ScanGeometry g(p);
    FAIL() << "expected InvalidParameter";
  }
  catch (const InvalidParameter& e) {
    EXPECT_NE(e.message().find("alpha_deg = nan; expected a finite angle"), std::string::npos) << e.message();
  }
  p = {};
  p.gamma_deg = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ScanGeometry{p}, InvalidParameter);
}

TEST(Fx6ScanPattern, RejectsImpossiblePatterns)
{
  const ScanGeometry geometry;
  auto records = geometry.synthesizeXyRecords(0);
  auto bad = records;
  bad[10].column = 29;
  try {
    ScanPattern pattern(geometry, 0, bad);
    FAIL() << "expected InvalidInput";
  }
  catch (const InvalidInput& e) {
    EXPECT_NE(e.message().find("XY record 10: column 29"), std::string::npos) << e.message();
  }
  bad = records;
  bad[11] = bad[12];
  EXPECT_THROW(ScanPattern(geometry, 0, bad), InvalidInput);
  bad.resize(100);
  EXPECT_THROW(ScanPattern(geometry, 0, bad), InvalidInput);
  EXPECT_THROW(ScanPattern(geometry, 2, records), InvalidInput);
}

TEST(Fx6FrameConverter, BuildsAnOrganizedCloudWithNaNForInvalidPixels)
{
  const ScanGeometry geometry;
  const ScanPattern pattern(geometry, 1, geometry.synthesizeXyRecords(1));
  FrameConverter converter;
  std::vector<RangingRecord> records(pixel_count);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    records[i].range = static_cast<std::uint16_t>(250 + i % 1000); // 1.0 m … 4.996 m
    records[i].intensity = static_cast<std::uint16_t>(1 + i % 4000);
  }
  records[0].intensity = 0; // invalid: no light
  records[1].range = 0;     // invalid: no return
  std::vector<std::uint8_t> bytes;
  appendRangingData(bytes, 1, records, 9);
  const MessageView view = rangingView(bytes);

  pcl::PointCloud<pcl::PointXYZI> cloud;
  EXPECT_FALSE(converter.convert(view, cloud, nullptr)) << "no pattern for frame 1 yet";
  converter.setPattern(pattern);
  Images images;
  ASSERT_TRUE(converter.convert(view, cloud, &images));
  EXPECT_EQ(cloud.width, columns);
  EXPECT_EQ(cloud.height, rows);
  EXPECT_TRUE(cloud.isOrganized());
  EXPECT_FALSE(cloud.is_dense);
  EXPECT_EQ(cloud.header.stamp, 123456u);
  EXPECT_EQ(images.sensor_timestamp, 9);
  EXPECT_EQ(images.frame_index, 1u);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const std::size_t cell = pattern.cells()[i];
    const pcl::PointXYZI& p = cloud.points[cell];
    if (i < 2) {
      EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z));
      EXPECT_EQ(p.intensity, 0.0f);
      EXPECT_TRUE(std::isnan(images.range_m.data()[cell]));
      continue;
    }
    const float range = records[i].range * range_unit_m;
    const Eigen::Vector3f expected = pattern.directions()[i] * range;
    EXPECT_FLOAT_EQ(p.x, expected.x());
    EXPECT_FLOAT_EQ(p.y, expected.y());
    EXPECT_FLOAT_EQ(p.z, expected.z());
    EXPECT_FLOAT_EQ(p.intensity, records[i].intensity / 4096.0f);
    EXPECT_FLOAT_EQ(images.range_m(cell / columns, cell % columns), range);
    EXPECT_FLOAT_EQ(images.intensity.data()[cell], p.intensity);
  }
}

TEST(Fx6FrameConverter, AnAllInvalidFrameIsAValidEmptyOutput)
{
  const ScanGeometry geometry;
  FrameConverter converter;
  converter.setPattern(ScanPattern(geometry, 0, geometry.synthesizeXyRecords(0)));
  std::vector<std::uint8_t> bytes;
  appendRangingData(bytes, 0, std::vector<RangingRecord>(pixel_count), 0);
  pcl::PointCloud<pcl::PointXYZI> cloud;
  ASSERT_TRUE(converter.convert(rangingView(bytes), cloud, nullptr));
  EXPECT_EQ(cloud.size(), pixel_count);
  for (const auto& p : cloud.points) {
    EXPECT_FALSE(std::isfinite(p.x));
    EXPECT_EQ(p.intensity, 0.0f);
  }
}

TEST(Fx6FrameConverter, RejectsAMessageOfAnotherType)
{
  FrameConverter converter;
  std::vector<std::uint8_t> bytes;
  appendResponse(bytes, true);
  MessageView view;
  view.type = MessageType::response;
  view.header = bytes.data() + sync_size;
  pcl::PointCloud<pcl::PointXYZI> cloud;
  EXPECT_THROW(converter.convert(view, cloud, nullptr), InvalidInput);
}
