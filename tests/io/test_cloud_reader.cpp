// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <file_text.h>
#include <scratch_directory.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/label_map.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::no_class;
using pcl_terrain::io::CloudReadOptions;
using pcl_terrain::io::LabeledCloud;
using pcl_terrain::io::readCloud;

constexpr float quiet_nan = std::numeric_limits<float>::quiet_NaN();
constexpr float inf = std::numeric_limits<float>::infinity();

void
appendLittleEndian(std::string& bytes, std::uint32_t value)
{
  for (int shift = 0; shift < 32; shift += 8)
    bytes.push_back(static_cast<char>((value >> shift) & 0xFFu));
}

void
appendLittleEndian(std::string& bytes, float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  appendLittleEndian(bytes, bits);
}

/** KITTI `.bin` bytes: float32 x y z intensity per point, little-endian. */
std::string
binRecords(std::initializer_list<std::array<float, 4>> points)
{
  std::string bytes;
  for (const auto& point : points)
    for (const float value : point)
      appendLittleEndian(bytes, value);
  return bytes;
}

/** SemanticKITTI `.label` bytes: uint32 per point, little-endian. */
std::string
labelRecords(std::initializer_list<std::uint32_t> labels)
{
  std::string bytes;
  for (const std::uint32_t label : labels)
    appendLittleEndian(bytes, label);
  return bytes;
}

/** A PCD header for F 4 fields x y z intensity; lines: FIELDS 2, SIZE 3, … POINTS 9, DATA 10. */
std::string
xyziHeader(std::size_t width, std::size_t height, const std::string& data)
{
  return "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " +
         std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " + data + "\n";
}

/** A 3 × 2 organized cloud with fields x y z intensity (F 4) and label (U 4): point (col, row)
 * is at (col, row, 1) with intensity 10 (row + 1) + col and label row·3 + col, except the last
 * point, whose z is NaN and whose label 7 is not in the fx6sim map. */
pcl::PCLPointCloud2
organizedLabeledCloud()
{
  pcl::PCLPointCloud2 cloud;
  const char* names[] = {"x", "y", "z", "intensity", "label"};
  for (std::uint32_t i = 0; i < 5; ++i) {
    pcl::PCLPointField field;
    field.name = names[i];
    field.offset = 4 * i;
    field.datatype = i < 4 ? pcl::PCLPointField::FLOAT32 : pcl::PCLPointField::UINT32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.width = 3;
  cloud.height = 2;
  cloud.point_step = 20;
  cloud.row_step = 60;
  cloud.is_dense = false;
  std::string bytes;
  for (std::uint32_t row = 0; row < 2; ++row)
    for (std::uint32_t col = 0; col < 3; ++col) {
      const bool last = row == 1 && col == 2;
      appendLittleEndian(bytes, static_cast<float>(col));
      appendLittleEndian(bytes, static_cast<float>(row));
      appendLittleEndian(bytes, last ? quiet_nan : 1.0f);
      appendLittleEndian(bytes, static_cast<float>(10 * (row + 1) + col));
      appendLittleEndian(bytes, last ? 7u : row * 3 + col);
    }
  cloud.data.assign(bytes.begin(), bytes.end());
  return cloud;
}

void
expectOrganizedLabeledCloud(const LabeledCloud& scan)
{
  ASSERT_EQ(scan.cloud->width, 3u);
  ASSERT_EQ(scan.cloud->height, 2u);
  ASSERT_TRUE(scan.cloud->isOrganized());
  EXPECT_FALSE(scan.cloud->is_dense);
  EXPECT_EQ(scan.class_names, pcl_terrain::io::LabelMap::builtin("fx6sim").classNames());
  ASSERT_EQ(scan.labels.size(), 6u);
  for (std::uint32_t row = 0; row < 2; ++row)
    for (std::uint32_t col = 0; col < 3; ++col) {
      const pcl::PointXYZI& point = scan.cloud->at(col, row);
      EXPECT_EQ(point.x, static_cast<float>(col));
      EXPECT_EQ(point.y, static_cast<float>(row));
      EXPECT_EQ(point.intensity, static_cast<float>(10 * (row + 1) + col));
      const int label = scan.labels[row * 3 + col];
      if (row == 1 && col == 2) {
        EXPECT_TRUE(std::isnan(point.z));
        EXPECT_EQ(label, no_class);
      }
      else {
        EXPECT_EQ(point.z, 1.0f);
        EXPECT_EQ(label, static_cast<int>(row * 3 + col));
      }
    }
}

class CloudReaderTest : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  /** Expects readCloud(path, options) to throw ExceptionT whose message contains every part. */
  template <typename ExceptionT>
  void
  expectReadError(const std::string& path,
                  const CloudReadOptions& options,
                  std::initializer_list<std::string> parts) const
  {
    std::string message;
    try {
      readCloud(path, options);
      ADD_FAILURE() << path << ": read without an exception";
    }
    catch (const ExceptionT& e) {
      message = e.message();
    }
    for (const auto& part : parts)
      EXPECT_PRED_FORMAT2(testing::IsSubstring, part, message);
  }
};

} // namespace

// ----------------------------------------------------------------------------------------------
// KITTI .bin and .label

TEST_F(CloudReaderTest, BinThreePointsReadBackExactly)
{
  const std::string path =
      write("scan.bin", binRecords({{1.5f, -2.25f, 3.125f, 0.5f},
                                    {0.1f, 0.2f, 0.3f, 0.99f},
                                    {-40.0f, 7.75f, -1.73f, 0.0f}}));
  const LabeledCloud scan = readCloud(path);
  ASSERT_EQ(scan.cloud->size(), 3u);
  EXPECT_EQ(scan.cloud->width, 3u);
  EXPECT_EQ(scan.cloud->height, 1u);
  EXPECT_TRUE(scan.cloud->is_dense);
  const auto& p = scan.cloud->points;
  EXPECT_EQ(p[0].x, 1.5f);
  EXPECT_EQ(p[0].y, -2.25f);
  EXPECT_EQ(p[0].z, 3.125f);
  EXPECT_EQ(p[0].intensity, 0.5f);
  EXPECT_EQ(p[1].x, 0.1f);
  EXPECT_EQ(p[1].y, 0.2f);
  EXPECT_EQ(p[1].z, 0.3f);
  EXPECT_EQ(p[1].intensity, 0.99f);
  EXPECT_EQ(p[2].x, -40.0f);
  EXPECT_EQ(p[2].y, 7.75f);
  EXPECT_EQ(p[2].z, -1.73f);
  EXPECT_EQ(p[2].intensity, 0.0f);
  EXPECT_TRUE(scan.labels.empty());
  EXPECT_TRUE(scan.class_names.empty());
  EXPECT_EQ(scan.source, path);
}

TEST_F(CloudReaderTest, BinIsLittleEndian)
{
  // 1.0f = 0x3F800000, 2.0f = 0x40000000, -0.5f = 0xBF000000, 0.25f = 0x3E800000.
  const std::string bytes{"\x00\x00\x80\x3F\x00\x00\x00\x40\x00\x00\x00\xBF\x00\x00\x80\x3E", 16};
  const LabeledCloud scan = readCloud(write("le.bin", bytes));
  ASSERT_EQ(scan.cloud->size(), 1u);
  EXPECT_EQ(scan.cloud->points[0].x, 1.0f);
  EXPECT_EQ(scan.cloud->points[0].y, 2.0f);
  EXPECT_EQ(scan.cloud->points[0].z, -0.5f);
  EXPECT_EQ(scan.cloud->points[0].intensity, 0.25f);
}

TEST_F(CloudReaderTest, LabelsNextToBinMapThroughSemanticKitti)
{
  const std::string path = write("000042.bin", binRecords({{1, 0, 0, 0.1f},
                                                           {2, 0, 0, 0.1f},
                                                           {3, 0, 0, 0.1f},
                                                           {4, 0, 0, 0.1f},
                                                           {5, 0, 0, 0.1f},
                                                           {6, 0, 0, 0.1f}}));
  // Upper 16 bits: instance id, dropped.
  write("000042.label", labelRecords({40u | (7u << 16), 60u, 0u, 1u, 72u, 10u | (3u << 16)}));
  const LabeledCloud scan = readCloud(path);
  const auto map = pcl_terrain::io::LabelMap::builtin("semantickitti");
  EXPECT_EQ(scan.class_names, map.classNames());
  const int road = map.classIndex("road");
  ASSERT_NE(road, no_class);
  EXPECT_EQ(scan.labels,
            (std::vector<int>{road, road, no_class, no_class, map.classIndex("terrain"), map.classIndex("obstacle")}));
  EXPECT_EQ(scan.class_names[static_cast<std::size_t>(scan.labels[0])], "road");
}

TEST_F(CloudReaderTest, LabelsDiscoveredInSemanticKittiLayout)
{
  const std::string path = write("sequences/00/velodyne/000000.bin", binRecords({{1, 2, 3, 0.5f}}));
  write("sequences/00/labels/000000.label", labelRecords({48u}));
  const LabeledCloud scan = readCloud(path);
  ASSERT_EQ(scan.labels.size(), 1u);
  EXPECT_EQ(scan.class_names[static_cast<std::size_t>(scan.labels[0])], "sidewalk");
}

TEST_F(CloudReaderTest, LabelFileBesideTheBinWinsOverLabelsFolder)
{
  const std::string path = write("velodyne/000000.bin", binRecords({{1, 2, 3, 0.5f}}));
  write("velodyne/000000.label", labelRecords({40u}));
  write("labels/000000.label", labelRecords({48u}));
  const LabeledCloud scan = readCloud(path);
  ASSERT_EQ(scan.labels.size(), 1u);
  EXPECT_EQ(scan.class_names[static_cast<std::size_t>(scan.labels[0])], "road");
}

TEST_F(CloudReaderTest, ExplicitLabelFileAndMap)
{
  const std::string path = write("a.bin", binRecords({{1, 0, 0, 0.1f}, {2, 0, 0, 0.1f}, {3, 0, 0, 0.1f}}));
  CloudReadOptions options;
  options.label_file = write("other/name.label", labelRecords({3u, 23u | (1u << 16), 7u}));
  options.label_map = "rellis3d";
  const LabeledCloud scan = readCloud(path, options);
  const auto map = pcl_terrain::io::LabelMap::builtin("rellis3d");
  EXPECT_EQ(scan.class_names, map.classNames());
  EXPECT_EQ(scan.labels, (std::vector<int>{map.classIndex("grass"), map.classIndex("concrete"), no_class}));
}

TEST_F(CloudReaderTest, LabelMapFromYamlFile)
{
  const std::string path = write("a.bin", binRecords({{1, 0, 0, 0.1f}, {2, 0, 0, 0.1f}}));
  write("a.label", labelRecords({5u, 6u}));
  CloudReadOptions options;
  options.label_map = write("two.yaml", "classes: [low, high]\nlabels: {5: high, 6: low}\n");
  const LabeledCloud scan = readCloud(path, options);
  EXPECT_EQ(scan.class_names, (std::vector<std::string>{"low", "high"}));
  EXPECT_EQ(scan.labels, (std::vector<int>{1, 0}));
}

TEST_F(CloudReaderTest, NoLabelsButExplicitMapGivesClassNamesOnly)
{
  CloudReadOptions options;
  options.label_map = "semantickitti";
  const LabeledCloud scan = readCloud(write("a.bin", binRecords({{1, 0, 0, 0.1f}})), options);
  EXPECT_TRUE(scan.labels.empty());
  EXPECT_EQ(scan.class_names, pcl_terrain::io::LabelMap::builtin("semantickitti").classNames());
}

TEST_F(CloudReaderTest, ZeroPointsOfBinBecomeNaNInPlace)
{
  const std::string path =
      write("a.bin", binRecords({{1, 2, 3, 0.5f}, {0, 0, 0, 0.0f}, {-0.0f, 0, 0, 0.0f}, {0, 0, 1, 0.25f}}));
  write("a.label", labelRecords({40u, 0u, 0u, 48u}));
  const LabeledCloud scan = readCloud(path);
  ASSERT_EQ(scan.cloud->size(), 4u);
  EXPECT_FALSE(scan.cloud->is_dense);
  EXPECT_EQ(scan.cloud->points[0].x, 1.0f);
  for (const std::size_t i : {1u, 2u}) {
    EXPECT_TRUE(std::isnan(scan.cloud->points[i].x)) << i;
    EXPECT_TRUE(std::isnan(scan.cloud->points[i].y)) << i;
    EXPECT_TRUE(std::isnan(scan.cloud->points[i].z)) << i;
  }
  EXPECT_EQ(scan.cloud->points[3].z, 1.0f); // only exactly (0, 0, 0) is a no-return
  EXPECT_EQ(scan.class_names[static_cast<std::size_t>(scan.labels[3])], "sidewalk");
}

TEST_F(CloudReaderTest, NonFiniteBinRecordsAreCorruption)
{
  // A .bin marks a no-return as (0, 0, 0); NaN or Inf in a record means a damaged file.
  expectReadError<pcl_terrain::InvalidInput>(write("nan.bin", binRecords({{1, 2, 3, 0.5f}, {quiet_nan, 1, 2, 0.5f}})), {},
                                {"nan.bin", "record 1 (byte 16)", "non-finite"});
  expectReadError<pcl_terrain::InvalidInput>(write("inf.bin", binRecords({{1, -inf, 2, 0.5f}})), {}, {"inf.bin", "record 0"});
  expectReadError<pcl_terrain::InvalidInput>(write("intensity.bin", binRecords({{1, 2, 3, quiet_nan}})), {},
                                {"intensity.bin", "record 0"});
}

TEST_F(CloudReaderTest, PcdNanPointsAreNoReturnsButInfIsCorruption)
{
  const std::string header = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
                             "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n";
  const LabeledCloud scan = readCloud(write("nan.pcd", header + "nan nan nan 0\n1 2 3 0.5\n"));
  ASSERT_EQ(scan.cloud->size(), 2u);
  EXPECT_FALSE(scan.cloud->is_dense);
  EXPECT_TRUE(std::isnan(scan.cloud->points[0].x));
  EXPECT_EQ(scan.cloud->points[1].z, 3.0f);

  expectReadError<pcl_terrain::InvalidInput>(write("inf.pcd", header + "1 2 3 0.5\n1 inf 3 0.5\n"), {},
                                {"inf.pcd", "point 1", "expected finite values"});
  expectReadError<pcl_terrain::InvalidInput>(write("intensity.pcd", header + "1 2 3 nan\n1 2 3 0.5\n"), {},
                                {"intensity.pcd", "point 0"});
}

TEST_F(CloudReaderTest, IntensityScaleMultiplies)
{
  CloudReadOptions options;
  options.intensity_scale = 100.0f;
  const LabeledCloud scan = readCloud(write("a.bin", binRecords({{1, 2, 3, 0.003f}, {1, 2, 4, 0.012f}})), options);
  EXPECT_EQ(scan.cloud->points[0].intensity, 0.003f * 100.0f);
  EXPECT_EQ(scan.cloud->points[1].intensity, 0.012f * 100.0f);
}

TEST_F(CloudReaderTest, InvalidIntensityScaleIsInvalidParameter)
{
  const std::string path = write("a.bin", binRecords({{1, 2, 3, 0.5f}}));
  for (const float scale : {0.0f, -1.0f, quiet_nan, inf}) {
    CloudReadOptions options;
    options.intensity_scale = scale;
    expectReadError<pcl_terrain::InvalidParameter>(path, options, {"intensity_scale", "expected > 0"});
  }
}

TEST_F(CloudReaderTest, EmptyBinIsAnEmptyCloud)
{
  const LabeledCloud scan = readCloud(write("empty.bin", ""));
  EXPECT_TRUE(scan.cloud->empty());
  EXPECT_TRUE(scan.cloud->is_dense);
  EXPECT_TRUE(scan.labels.empty());
}

TEST_F(CloudReaderTest, TruncatedBinIsInvalidInputWithSize)
{
  std::string bytes = binRecords({{1, 2, 3, 0.5f}});
  bytes += "\x01\x02\x03\x04";
  const std::string path = write("cut.bin", bytes);
  expectReadError<pcl_terrain::InvalidInput>(
      path, {}, {path, "size 20 bytes is not a multiple of the 16-byte record", "truncated?"});
}

TEST_F(CloudReaderTest, TruncatedLabelFileNamesBothFiles)
{
  const std::string path = write("a.bin", binRecords({{1, 2, 3, 0.5f}, {1, 2, 3, 0.5f}}));
  const std::string label = write("a.label", labelRecords({40u}) + "\x01\x02\x03");
  expectReadError<pcl_terrain::InvalidInput>(
      path, {}, {label, path, "size 7 bytes is not a multiple of the 4-byte label"});
}

TEST_F(CloudReaderTest, LabelCountMismatchNamesBothFilesAndCounts)
{
  const std::string path = write("a.bin", binRecords({{1, 2, 3, 0.5f}, {1, 2, 3, 0.5f}, {1, 2, 3, 0.5f}}));
  const std::string label = write("a.label", labelRecords({40u, 40u}));
  expectReadError<pcl_terrain::InvalidInput>(path, {}, {label + " has 2 labels", path + " has 3 points"});
}

TEST_F(CloudReaderTest, MissingFilesAreIoErrors)
{
  const std::string missing = (dir_ / "missing.bin").string();
  expectReadError<pcl_terrain::IoError>(missing, {}, {missing});
  CloudReadOptions options;
  options.label_file = (dir_ / "missing.label").string();
  expectReadError<pcl_terrain::IoError>(write("a.bin", binRecords({{1, 2, 3, 0.5f}})), options,
                                        {options.label_file});
  const std::string directory = (dir_ / "folder.pcd").string();
  fs::create_directories(directory);
  expectReadError<pcl_terrain::IoError>(directory, {}, {directory, "is a directory"});
}

TEST_F(CloudReaderTest, UnknownExtensionListsSupportedOnes)
{
  const std::string path = write("scan.ply", "ply\n");
  expectReadError<pcl_terrain::InvalidInput>(path, {}, {path, "'.ply'", ".pcd", ".bin"});
}

TEST_F(CloudReaderTest, UnknownLabelMapIsInvalidParameter)
{
  CloudReadOptions options;
  options.label_map = "kitti";
  expectReadError<pcl_terrain::InvalidParameter>(write("a.bin", binRecords({{1, 2, 3, 0.5f}})), options,
                                                 {"'kitti'", "semantickitti"});
}

// ----------------------------------------------------------------------------------------------
// PCD

class PcdWriterModes : public CloudReaderTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(PcdWriterModes, OrganizedCloudWithLabelsPreserved)
{
  const std::string path = (dir_ / ("organized_" + GetParam() + ".pcd")).string();
  const pcl::PCLPointCloud2 cloud = organizedLabeledCloud();
  const Eigen::Vector4f origin(0.5f, -1.0f, 2.0f, 0.0f);
  const Eigen::Quaternionf orientation(0.0f, 1.0f, 0.0f, 0.0f);
  pcl::PCDWriter writer;
  const int written = GetParam() == "ascii"    ? writer.writeASCII(path, cloud, origin, orientation)
                      : GetParam() == "binary" ? writer.writeBinary(path, cloud, origin, orientation)
                                               : writer.writeBinaryCompressed(path, cloud, origin, orientation);
  ASSERT_EQ(written, 0);
  const LabeledCloud scan = readCloud(path);
  expectOrganizedLabeledCloud(scan);
  EXPECT_EQ(scan.cloud->sensor_origin_, origin);
  EXPECT_EQ(scan.cloud->sensor_orientation_.coeffs(), orientation.coeffs());

  // Stock PCL's loader as the oracle for the coordinates and intensities.
  pcl::PointCloud<pcl::PointXYZI> stock;
  ASSERT_EQ(pcl::io::loadPCDFile(path, stock), 0);
  ASSERT_EQ(stock.size(), scan.cloud->size());
  for (std::size_t i = 0; i < stock.size(); ++i) {
    EXPECT_EQ(stock[i].x, scan.cloud->points[i].x);
    EXPECT_EQ(stock[i].intensity, scan.cloud->points[i].intensity);
  }
}

INSTANTIATE_TEST_SUITE_P(CloudReader,
                         PcdWriterModes,
                         ::testing::Values("ascii", "binary", "binary_compressed"));

TEST_F(CloudReaderTest, PcdBinaryWrittenByHand)
{
  std::string bytes = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity label\nSIZE 4 4 4 4 4\n"
                      "TYPE F F F F U\nCOUNT 1 1 1 1 1\nWIDTH 3\nHEIGHT 2\nPOINTS 6\nDATA binary\n";
  const pcl::PCLPointCloud2 cloud = organizedLabeledCloud();
  bytes.append(cloud.data.begin(), cloud.data.end());
  expectOrganizedLabeledCloud(readCloud(write("hand.pcd", bytes)));
}

TEST_F(CloudReaderTest, PcdIntegerFieldsAndSignedLabels)
{
  // z as float64, an unused field, intensity as uint16 counts, a signed label with -1 for
  // "no class", and a blank line (skipped, as PCL does).
  const std::string text = "VERSION 0.7\nFIELDS x y z rgb intensity label\nSIZE 4 4 8 4 2 4\n"
                           "TYPE F F F F U I\nCOUNT 1 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n"
                           "1.5 2.5 3.5 0 4000 2\n"
                           "-1 -2 -3 0 65535 -1\n"
                           "\n"
                           "0 0 1e-3 0 0 5\n";
  CloudReadOptions options;
  options.intensity_scale = 0.5f;
  const LabeledCloud scan = readCloud(write("int.PCD", text), options);
  ASSERT_EQ(scan.cloud->size(), 3u);
  EXPECT_EQ(scan.cloud->points[0].z, 3.5f);
  EXPECT_EQ(scan.cloud->points[0].intensity, 2000.0f);
  EXPECT_EQ(scan.cloud->points[1].intensity, 32767.5f);
  EXPECT_EQ(scan.cloud->points[2].z, 1e-3f);
  EXPECT_EQ(scan.labels, (std::vector<int>{2, no_class, 5}));
}

TEST_F(CloudReaderTest, PcdWithoutLabelFieldHasNoLabels)
{
  pcl::PointCloud<pcl::PointXYZI> cloud;
  cloud.push_back(pcl_terrain_test::makePoint(1.0f, 2.0f, 3.0f, 40.0f));
  const std::string path = (dir_ / "plain.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, cloud), 0);
  const LabeledCloud scan = readCloud(path);
  ASSERT_EQ(scan.cloud->size(), 1u);
  EXPECT_EQ(scan.cloud->points[0].intensity, 40.0f);
  EXPECT_TRUE(scan.labels.empty());
  EXPECT_TRUE(scan.class_names.empty());
}

TEST_F(CloudReaderTest, ExplicitLabelFileReplacesPcdLabelField)
{
  std::string bytes = "VERSION 0.7\nFIELDS x y z intensity label\nSIZE 4 4 4 4 4\n"
                      "TYPE F F F F U\nCOUNT 1 1 1 1 1\nWIDTH 3\nHEIGHT 2\nPOINTS 6\nDATA binary\n";
  const pcl::PCLPointCloud2 cloud = organizedLabeledCloud();
  bytes.append(cloud.data.begin(), cloud.data.end());
  CloudReadOptions options;
  options.label_file = write("six.label", labelRecords({40u, 40u, 48u, 48u, 0u, 72u}));
  const LabeledCloud scan = readCloud(write("hand.pcd", bytes), options);
  const auto map = pcl_terrain::io::LabelMap::builtin("semantickitti");
  EXPECT_EQ(scan.class_names, map.classNames());
  EXPECT_EQ(scan.labels[0], map.classIndex("road"));
  EXPECT_EQ(scan.labels[3], map.classIndex("sidewalk"));
  EXPECT_EQ(scan.labels[4], no_class);
}

TEST_F(CloudReaderTest, EmptyPcdIsAnEmptyCloud)
{
  const LabeledCloud scan = readCloud(write("empty.pcd", xyziHeader(0, 1, "ascii")));
  EXPECT_TRUE(scan.cloud->empty());
  EXPECT_TRUE(scan.labels.empty());
}

namespace {

/** A PCD file that must be rejected with InvalidInput, and what follows its path in the message. */
struct BadPcd {
  const char* name;
  std::string content;
  std::string after_path;
};

std::string
replaced(std::string text, const std::string& from, const std::string& to)
{
  return text.replace(text.find(from), from.size(), to);
}

const BadPcd bad_pcds[] = {
    {"NoIntensity",
     "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
     "DATA ascii\n1 2 3\n",
     ": no field 'intensity' (FIELDS x y z); expected x y z intensity"},
    {"FloatLabel",
     "VERSION 0.7\nFIELDS x y z intensity label\nSIZE 4 4 4 4 4\nTYPE F F F F F\nCOUNT 1 1 1 1 1\n"
     "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 4 5\n",
     ": field 'label' is TYPE F 4 COUNT 1; expected an integer id"},
    {"VectorX", replaced(xyziHeader(1, 1, "ascii"), "COUNT 1", "COUNT 2") + "1 1 2 3 4\n",
     ": field 'x' has COUNT 2; expected 1"},
    {"SizeCountDiffers", replaced(xyziHeader(1, 1, "ascii"), "SIZE 4 4 4 4", "SIZE 4 4 4") + "1 2 3 4\n",
     ":3: SIZE has 3 entries but FIELDS has 4"},
    {"PointsNotWidthTimesHeight", replaced(xyziHeader(3, 2, "ascii"), "POINTS 6", "POINTS 5"),
     ":9: WIDTH 3 x HEIGHT 2 = 6 but POINTS = 5"},
    {"InvalidFieldType", replaced(xyziHeader(1, 1, "ascii"), "SIZE 4 4 4 4", "SIZE 4 4 4 3") + "1 2 3 4\n",
     ":3: SIZE '3' of field 'intensity'; expected 1, 2, 4 or 8 bytes"},
    {"PlainText", "hello world\nthis is not a point cloud\n", ": not a PCD file: no FIELDS line"},
    {"ZeroBytes", "", ": not a PCD file: no FIELDS line"},
    {"UnknownDataKind", xyziHeader(1, 1, "binaryish") + "1 2 3 4\n",
     ":10: DATA 'binaryish'; expected ascii, binary or binary_compressed"},
    {"NoDataLine", replaced(xyziHeader(1, 1, "ascii"), "DATA ascii\n", ""), ": no DATA line in the header"},
    {"AsciiTooFewRows", xyziHeader(3, 1, "ascii") + "1 2 3 4\n5 6 7 8\n",
     ": 2 data rows; expected POINTS = 3 (truncated?)"},
    {"AsciiTooManyRows", xyziHeader(1, 1, "ascii") + "1 2 3 4\n5 6 7 8\n", ":12: more data rows than POINTS = 1"},
    {"AsciiNotANumber", xyziHeader(2, 1, "ascii") + "1 2 3 4\n5 abc 7 8\n",
     ":12: 'abc' is not a value of type F 4 for field 'y'"},
    {"AsciiShortRow", xyziHeader(2, 1, "ascii") + "1 2 3 4\n5 6 7\n",
     ":12: point 1 has 3 values; expected 4 (FIELDS x y z intensity)"},
    {"AsciiIntegerOutOfRange",
     replaced(replaced(xyziHeader(1, 1, "ascii"), "SIZE 4 4 4 4", "SIZE 4 4 4 1"), "TYPE F F F F", "TYPE F F F U") +
         "1 2 3 256\n",
     ":11: '256' is not a value of type U 1 for field 'intensity'"},
    {"BinaryTruncated", xyziHeader(3, 1, "binary") + std::string(40, '\0'),
     ": binary data truncated: 40 bytes after the header; expected 48 (3 points x 16 bytes)"},
    // Claims checked against the file before PCL sizes its buffer from them (issue 15).
    {"PointsBillionInATinyBinaryFile", xyziHeader(1000000000, 1, "binary") + std::string(40, '\0'),
     ": header claims 1000000000 points of 16 bytes: count 1000000000 needs at least 1.6e+10 bytes but only 40 "
     "remain"},
    {"PointsBillionInATinyAsciiFile", xyziHeader(1000000000, 1, "ascii") + "1 2 3 4\n",
     ": header claims 1000000000 points of 4 values: count 1000000000 needs at least 8e+09 bytes"},
    {"PointsBillionInATinyCompressedFile", xyziHeader(1000000000, 1, "binary_compressed") + std::string(40, '\0'),
     ": header claims 1000000000 points of 16 bytes, and the 40 compressed bytes decompress to at most 3520: "
     "count 1000000000 needs at least 1.6e+10 bytes"},
    {"HugeFieldCount", replaced(xyziHeader(100000, 1, "binary"), "COUNT 1 1 1 1", "COUNT 1 1 1 1000000") +
         std::string(64, '\0'),
     ": header claims 100000 points of 4000012 bytes"},
    {"PointsNegative", replaced(xyziHeader(1, 1, "ascii"), "POINTS 1", "POINTS -1") + "1 2 3 4\n",
     ":9: POINTS '-1'; expected a non-negative integer"},
    // pcl::PCDReader::readHeader reads the kind with vector::at(1) and threw std::out_of_range
    // (fuzz_pcd, corpus pcd/readheader_out_of_range).
    {"DataLineWithoutKind", replaced(xyziHeader(1, 1, "ascii"), "DATA ascii\n", "DATA\n") + "1 2 3 4\n",
     ":10: DATA without a kind; expected ascii, binary or binary_compressed"},
    // PCL sizes its buffer from SIZE x COUNT in int: a size of 10^50 became 2^31 bytes a point, and
    // 4 points of it took 8.6 GB before the field was refused (fuzz_pcd, corpus pcd/size_beyond_int).
    {"SizeBeyondIntInAnAsciiFile", replaced(xyziHeader(4, 1, "ascii"), "SIZE 4 4 4 4", "SIZE 4 4 4 1" + std::string(50, '0')),
     ":3: SIZE '1" + std::string(50, '0') + "' of field 'intensity'; expected 1, 2, 4 or 8 bytes"},
    {"NegativeSize", replaced(xyziHeader(1, 1, "binary"), "SIZE 4 4 4 4", "SIZE 4 -4 4 4") + std::string(16, '\0'),
     ":3: SIZE '-4' of field 'y'; expected 1, 2, 4 or 8 bytes"},
    {"CountBeyondInt", replaced(xyziHeader(1, 1, "binary"), "COUNT 1 1 1 1", "COUNT 1 1 1 2147483648") + std::string(16, '\0'),
     ":5: COUNT '2147483648' of field 'intensity'; expected a count from 1 to 2147483647"},
    {"NoDataLineAfterAHugeClaim", replaced(xyziHeader(1000000000, 1, "ascii"), "DATA ascii\n", ""),
     ": no DATA line in the header"},
};

/** Test names and failure messages show the case's name, not its bytes. */
void
PrintTo(const BadPcd& bad, std::ostream* out)
{
  *out << bad.name;
}

class CloudReaderRejectsPcd : public CloudReaderTest, public ::testing::WithParamInterface<BadPcd> {};

} // namespace

TEST_P(CloudReaderRejectsPcd, AsInvalidInputNamingFileAndProblem)
{
  const std::string path = write(std::string(GetParam().name) + ".pcd", GetParam().content);
  expectReadError<pcl_terrain::InvalidInput>(path, {}, {path + GetParam().after_path});
}

INSTANTIATE_TEST_SUITE_P(CloudReader,
                         CloudReaderRejectsPcd,
                         ::testing::ValuesIn(bad_pcds),
                         [](const ::testing::TestParamInfo<BadPcd>& param_info) { return param_info.param.name; });

TEST_F(CloudReaderTest, PcdBinaryCompressedTruncatedGivesFigures)
{
  const std::string full = (dir_ / "full.pcd").string();
  pcl::PCDWriter writer;
  ASSERT_EQ(writer.writeBinaryCompressed(full, organizedLabeledCloud()), 0);
  const std::string bytes = pcl_terrain_test::fileText(full);
  // PCL pads the file to a page: cut inside the compressed block (after its two size words).
  const std::size_t body = bytes.find("DATA binary_compressed\n") + 23;
  const std::string path = write("cut.pcd", bytes.substr(0, body + 8 + 5));
  expectReadError<pcl_terrain::InvalidInput>(path, {}, {path, "binary_compressed data truncated"});
}

TEST_F(CloudReaderTest, FolderFifoAndDeviceNamedPcdAreIoErrorsNamingThePath)
{
  const fs::path folder = dir_ / "folder.pcd";
  fs::create_directories(folder);
  expectReadError<pcl_terrain::IoError>(folder.string(), {},
                                        {folder.string() + ": cannot read cloud: is a directory; expected a regular file"});
  const fs::path fifo = dir_ / "fifo.pcd";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectReadError<pcl_terrain::IoError>(fifo.string(), {},
                                        {fifo.string() + ": cannot read cloud: is a FIFO; expected a regular file"});
  const fs::path zero = dir_ / "zero.pcd";
  fs::create_symlink("/dev/zero", zero);
  expectReadError<pcl_terrain::IoError>(
      zero.string(), {}, {zero.string() + ": cannot read cloud: is a character device; expected a regular file"});
}

TEST_F(CloudReaderTest, LabelPathBesideTheBinThatIsAFolderIsAnIoError)
{
  const std::string cloud = write("scan.bin", binRecords({{1, 2, 3, 4}}));
  fs::create_directories(dir_ / "scan.label");
  expectReadError<pcl_terrain::IoError>(
      cloud, {}, {(dir_ / "scan.label").string() + ": cannot read label file: is a directory; expected a regular file"});
}

// ----------------------------------------------------------------------------------------------
// Real data (../shared/data), skipped when absent

namespace {

std::string
sharedData(const std::string& relative)
{
  return std::string(PCL_TERRAIN_SHARED_DATA_DIR) + "/" + relative;
}

/** The raw uint32 values of a .label file, read here without the reader under test. */
std::vector<std::uint32_t>
rawLabels(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint32_t> labels(fs::file_size(path) / 4);
  in.read(reinterpret_cast<char*>(labels.data()), static_cast<std::streamsize>(labels.size() * 4));
  return labels;
}

std::size_t
countOf(const std::vector<int>& labels, int index)
{
  return static_cast<std::size_t>(std::count(labels.begin(), labels.end(), index));
}

} // namespace

TEST(CloudReaderRealData, SemanticKittiScan0RoadPoints)
{
  const std::string bin = sharedData("semantickitti-00-mini/velodyne/000000.bin");
  const std::string label = sharedData("semantickitti-00-mini/labels/000000.label");
  if (!fs::exists(bin) || !fs::exists(label))
    GTEST_SKIP() << "real data not found at " << bin
                 << " (set PCL_TERRAIN_SHARED_DATA_DIR to the shared data folder to run this test)";
  const LabeledCloud scan = readCloud(bin);
  const std::size_t points = fs::file_size(bin) / 16;
  EXPECT_EQ(points, 124668u);
  ASSERT_EQ(scan.cloud->size(), points);
  ASSERT_EQ(scan.labels.size(), points);
  EXPECT_EQ(scan.cloud->height, 1u);

  // The data README: road 34228 + lane-marking 1053 (both "road" here), sidewalk 26360,
  // parking 3268, terrain 2964 (no other-ground in frame 0).
  const auto map = pcl_terrain::io::LabelMap::builtin("semantickitti");
  EXPECT_EQ(countOf(scan.labels, map.classIndex("road")), 34228u + 1053u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("sidewalk")), 26360u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("parking")), 3268u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("terrain")), 2964u);

  // Against the raw file: every point's class is the map's class of its semantic id.
  const std::vector<std::uint32_t> raw = rawLabels(label);
  ASSERT_EQ(raw.size(), points);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < points; ++i)
    mismatches += scan.labels[i] != map.classOf(raw[i] & 0xFFFFu) ? 1 : 0;
  EXPECT_EQ(mismatches, 0u);

  // First record, read here by hand.
  std::ifstream in(bin, std::ios::binary);
  float first[4];
  in.read(reinterpret_cast<char*>(first), sizeof first);
  EXPECT_EQ(scan.cloud->points[0].x, first[0]);
  EXPECT_EQ(scan.cloud->points[0].y, first[1]);
  EXPECT_EQ(scan.cloud->points[0].z, first[2]);
  EXPECT_EQ(scan.cloud->points[0].intensity, first[3]);
}

TEST(CloudReaderRealData, Rellis3dNoReturnsAreNaNAndLabelsAligned)
{
  const std::string bin = sharedData("rellis3d-000104/000104.bin");
  if (!fs::exists(bin))
    GTEST_SKIP() << "real data not found at " << bin
                 << " (set PCL_TERRAIN_SHARED_DATA_DIR to the shared data folder to run this test)";
  CloudReadOptions options;
  options.label_map = "rellis3d";
  const LabeledCloud scan = readCloud(bin, options);
  ASSERT_EQ(scan.cloud->size(), 131072u);
  EXPECT_EQ(scan.cloud->width, 131072u);
  EXPECT_EQ(scan.cloud->height, 1u);
  EXPECT_FALSE(scan.cloud->is_dense);
  ASSERT_EQ(scan.labels.size(), 131072u);

  std::size_t nan_points = 0;
  std::size_t labelled_nan_points = 0;
  float max_intensity = 0.0f;
  for (std::size_t i = 0; i < scan.cloud->size(); ++i) {
    const auto& point = scan.cloud->points[i];
    if (std::isnan(point.x)) {
      ++nan_points;
      labelled_nan_points += scan.labels[i] != no_class ? 1 : 0;
    }
    max_intensity = std::max(max_intensity, point.intensity);
  }
  EXPECT_EQ(nan_points, 53364u);
  EXPECT_EQ(labelled_nan_points, 0u); // the no-returns are all "void" (id 0)
  EXPECT_LE(max_intensity, 0.0125f);  // the README: max 0.012

  // The data README's point counts per RELLIS id, through the rellis3d map.
  const auto map = pcl_terrain::io::LabelMap::builtin("rellis3d");
  EXPECT_EQ(countOf(scan.labels, no_class), 68284u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("grass")), 18040u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("concrete")), 20242u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("puddle")), 1269u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("mud")), 100u);
  EXPECT_EQ(countOf(scan.labels, map.classIndex("obstacle")), 17872u + 1310u + 595u + 3360u);
}
