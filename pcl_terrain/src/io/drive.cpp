// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/image_io.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/simulation/camera_renderer.h>

#include "yaml_blocks.h"
#include "yaml_reading.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>

namespace pcl_terrain::io {

namespace {

namespace fs = std::filesystem;

constexpr int drive_format_version = 1;
constexpr const char* object_field = "object";
constexpr const char* instance_field = "instance";
constexpr const char* frames_header =
    "index,stamp_s,x,y,z,qw,qx,qy,qz,odom_x,odom_y,odom_yaw,cloud,image,label_image,scan_pattern";
// Drives written before the scan pattern was recorded: every frame pattern 0.
constexpr const char* frames_header_without_pattern =
    "index,stamp_s,x,y,z,qw,qx,qy,qz,odom_x,odom_y,odom_yaw,cloud,image,label_image";

std::string
frameName(std::size_t index)
{
  char name[32];
  std::snprintf(name, sizeof(name), "frames/%06zu", index);
  return name;
}

std::string
number(double value)
{
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

void
writePng(const std::string& path, const cv::Mat& image)
{
  // Run-length strategy (zlib level 1): a camera image in 10 ms instead of 31 ms at level 3,
  // for 20 % more bytes; label images and the terrain map come out smaller than at level 3.
  writeImageAtomically(path, image, {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_RLE});
}

/** A drive frame's PCD: x y z intensity (float32), label and object (uint32, drive_no_label =
 * none), instance (uint32, drive_no_instance = none). */
void
writeFramePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZI>& cloud, const std::vector<int>& labels,
              const std::vector<int>& objects, const std::vector<int>& instances)
{
  pcl::PCLPointCloud2 blob;
  blob.width = cloud.width;
  blob.height = cloud.height;
  blob.is_dense = cloud.is_dense;
  const char* const names[] = {"x", "y", "z", "intensity", "label", object_field, instance_field};
  for (std::uint32_t k = 0; k < 7; ++k) {
    pcl::PCLPointField field;
    field.name = names[k];
    field.offset = 4 * k;
    field.datatype = k < 4 ? pcl::PCLPointField::FLOAT32 : pcl::PCLPointField::UINT32;
    field.count = 1;
    blob.fields.push_back(field);
  }
  blob.point_step = 28;
  blob.row_step = blob.point_step * blob.width;
  blob.data.resize(static_cast<std::size_t>(blob.row_step) * blob.height);
  auto raw = [](int value) { return value < 0 ? std::uint32_t{drive_no_label} : static_cast<std::uint32_t>(value); };
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZI& p = cloud[i];
    const float xyzi[4] = {p.x, p.y, p.z, p.intensity};
    const std::uint32_t ids[3] = {raw(labels[i]), raw(objects[i]),
                                  instances[i] < 0 ? drive_no_instance : static_cast<std::uint32_t>(instances[i])};
    std::uint8_t* out = blob.data.data() + i * blob.point_step;
    std::memcpy(out, xyzi, sizeof(xyzi));
    std::memcpy(out + 16, ids, sizeof(ids));
  }
  writePcdAtomically(path, blob);
}

/** A uint32 field of a drive frame's PCD, one value per point, `none` read as no_class (-1);
 * all no_class if the field is absent. Values from `limit` on (other than `none`) are corrupt. */
std::vector<int>
readIdField(const pcl::PCLPointCloud2& blob, const std::string& path, const char* name, std::uint32_t none,
            std::size_t limit, const std::string& limit_text)
{
  std::vector<int> ids(static_cast<std::size_t>(blob.width) * blob.height, no_class);
  const auto field = std::find_if(blob.fields.begin(), blob.fields.end(),
                                  [&](const pcl::PCLPointField& f) { return f.name == name; });
  if (field == blob.fields.end())
    return ids;
  if (field->datatype != pcl::PCLPointField::UINT32 || field->count != 1)
    PCL_TERRAIN_THROW(InvalidInput, path << ": field '" << name << "' is not one uint32");
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::uint32_t value;
    std::memcpy(&value, blob.data.data() + i * blob.point_step + field->offset, sizeof(value));
    if (value == none)
      continue;
    if (value >= limit)
      PCL_TERRAIN_THROW(InvalidInput, path << ": point " << i << " has " << name << " " << value << "; " << limit_text);
    ids[i] = static_cast<int>(value);
  }
  return ids;
}

/** A drive's image of exactly `type` (our own files: anything else is a damaged drive). */
cv::Mat
readPng(const std::string& path, int type)
{
  const cv::Mat image = readImage(path);
  if (image.type() != type)
    PCL_TERRAIN_THROW(InvalidInput, path << ": unexpected pixel type (channels " << image.channels() << ")");
  return image;
}

/** The (row, col) of a north-up raster holding world (x, y), or false outside it. */
bool
rasterCell(const cv::Mat& raster, const Eigen::Vector2d& origin_m, double resolution_m, double x, double y, cv::Point& cell)
{
  const double col = std::floor((x - origin_m.x()) / resolution_m);
  const double row_from_bottom = std::floor((y - origin_m.y()) / resolution_m);
  if (!(col >= 0 && row_from_bottom >= 0 && col < raster.cols && row_from_bottom < raster.rows))
    return false;
  cell = cv::Point(static_cast<int>(col), raster.rows - 1 - static_cast<int>(row_from_bottom));
  return true;
}

constexpr double millimetres_per_metre = 1000.0;

/** The YAML meta file of a raster: image, resolution and origin (+ what `extra` adds). */
void
writeRasterYaml(const fs::path& path, const char* image, double resolution_m, const Eigen::Vector2d& origin_m,
                const std::function<void(YAML::Emitter&)>& extra)
{
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "image" << YAML::Value << image;
  out << YAML::Key << "resolution_m" << YAML::Value << resolution_m;
  out << YAML::Key << "origin_m" << YAML::Value << YAML::Flow << YAML::BeginSeq << origin_m.x() << origin_m.y()
      << YAML::EndSeq;
  extra(out);
  out << YAML::EndMap;
  writeTextAtomically(path.string(), std::string(out.c_str()) + "\n");
}

/** Resolution and origin of a raster's YAML meta file, checked. */
void
readRasterGeometry(const YAML::Node& root, const std::string& yaml_path, double& resolution_m, Eigen::Vector2d& origin_m)
{
  resolution_m = get<double>(root, "resolution_m", yaml_path, "a number");
  if (!(resolution_m > 0.0))
    PCL_TERRAIN_THROW(InvalidInput, where(yaml_path, root["resolution_m"]) << ": resolution_m must be > 0");
  const auto origin = get<std::vector<double>>(root, "origin_m", yaml_path, "a list of 2 numbers");
  if (origin.size() != 2)
    PCL_TERRAIN_THROW(InvalidInput, where(yaml_path, root["origin_m"]) << ": origin_m needs 2 numbers");
  origin_m = Eigen::Vector2d(origin[0], origin[1]);
}

} // namespace

int
TerrainRaster::classAt(double x, double y) const
{
  cv::Point cell;
  if (!rasterCell(classes, origin_m, resolution_m, x, y, cell))
    return no_class;
  const std::uint8_t value = classes.at<std::uint8_t>(cell);
  return value == drive_no_label ? no_class : value;
}

float
ElevationRaster::heightAt(double x, double y) const
{
  cv::Point cell;
  return rasterCell(heights, origin_m, resolution_m, x, y, cell) ? heights.at<float>(cell)
                                                                 : std::numeric_limits<float>::quiet_NaN();
}

std::string
driveLabelMapYaml(const std::vector<std::string>& class_names)
{
  std::ostringstream out;
  out << "# Labels of this drive's PCDs: the `label` field is the class index, 255 = none.\n";
  out << "classes: [";
  for (std::size_t i = 0; i < class_names.size(); ++i)
    out << (i ? ", " : "") << class_names[i];
  out << "]\nlabels:\n";
  for (std::size_t i = 0; i < class_names.size(); ++i)
    out << "  " << i << ": " << class_names[i] << "\n";
  return out.str();
}

DriveInfo
readDriveInfo(const std::string& directory)
{
  if (!fs::is_directory(directory))
    PCL_TERRAIN_THROW(IoError, directory << ": no such drive directory");
  const std::string file = (fs::path(directory) / "drive.yaml").string();
  if (!fs::is_regular_file(file))
    PCL_TERRAIN_THROW(IoError, file << ": no such file (an incomplete drive: drive.yaml is written last)");
  const YAML::Node root = loadYaml(file);
  if (!root.IsMap())
    PCL_TERRAIN_THROW(InvalidInput, where(file, root) << ": expected a mapping (format_version, classes, lidar, …)");
  requireKnownKeys(root, {"format_version", "generator", "classes", "object_classes", "world", "terrain_map", "setting",
                          "seed", "rate_hz", "frame_count", "lidar", "camera"},
                   file);
  DriveInfo info;
  info.directory = directory;
  info.format_version = get<int>(root, "format_version", file, "an integer");
  if (info.format_version != drive_format_version)
    PCL_TERRAIN_THROW(InvalidInput, where(file, root["format_version"])
                                        << ": format_version " << info.format_version << " is not supported; expected "
                                        << drive_format_version);
  info.class_names = get<std::vector<std::string>>(root, "classes", file, "a list of class names");
  if (root["object_classes"])
    info.object_classes = get<std::vector<std::string>>(root, "object_classes", file, "a list of names");
  info.world_file = get<std::string>(root, "world", file, "a file name");
  info.setting = get<std::string>(root, "setting", file, "a string");
  try {
    simulation::parseLighting(info.setting);
  }
  catch (const InvalidParameter&) {
    PCL_TERRAIN_THROW(InvalidInput, where(file, root["setting"]) << ": setting '" << info.setting
                                                                 << "'; expected morning, midday, dusk or night");
  }
  info.seed = get<std::uint32_t>(root, "seed", file, "an unsigned integer");
  info.rate_hz = get<double>(root, "rate_hz", file, "a number");
  if (!(info.rate_hz > 0.0 && std::isfinite(info.rate_hz)))
    PCL_TERRAIN_THROW(InvalidInput, where(file, root["rate_hz"]) << ": rate_hz = " << info.rate_hz
                                                                 << "; expected a finite rate > 0");
  if (root["generator"])
    info.generator = get<std::string>(root, "generator", file, "a string");
  const auto frame_count = get<std::size_t>(root, "frame_count", file, "an unsigned integer");

  const YAML::Node lidar = required(root, "lidar", file);
  requireKnownKeys(lidar, {"rows", "columns", "min_range_m", "max_range_m", "robot_T_lidar"}, file);
  DriveCalibration& calibration = info.calibration;
  calibration.lidar_rows = get<int>(lidar, "rows", file, "an integer");
  calibration.lidar_columns = get<int>(lidar, "columns", file, "an integer");
  calibration.min_range_m = get<float>(lidar, "min_range_m", file, "a number");
  calibration.max_range_m = get<float>(lidar, "max_range_m", file, "a number");
  if (!(calibration.min_range_m >= 0.0f && calibration.max_range_m > calibration.min_range_m &&
        std::isfinite(calibration.max_range_m)))
    PCL_TERRAIN_THROW(InvalidInput, where(file, lidar) << ": min_range_m = " << calibration.min_range_m
                                                       << ", max_range_m = " << calibration.max_range_m
                                                       << "; expected 0 <= min_range_m < max_range_m, finite");
  calibration.robot_T_lidar = readTransform(lidar, "robot_T_lidar", file);
  const YAML::Node camera = required(root, "camera", file);
  calibration.has_camera = !camera.IsNull();
  if (calibration.has_camera)
    calibration.camera = readCameraBlock(camera, file, true);

  const std::string table = (fs::path(directory) / "frames.csv").string();
  requireRegularFile(table, "the frame table");
  std::ifstream in(table);
  if (!in)
    PCL_TERRAIN_THROW(IoError, table << ": cannot open");
  std::string line;
  if (!std::getline(in, line) || (line != frames_header && line != frames_header_without_pattern))
    PCL_TERRAIN_THROW(InvalidInput, table << ":1: header is not '" << frames_header << "'");
  const std::size_t columns = line == frames_header ? 16 : 15;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty())
      continue;
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');)
      fields.push_back(field);
    if (!line.empty() && line.back() == ',')
      fields.emplace_back();
    if (fields.size() != columns)
      PCL_TERRAIN_THROW(InvalidInput, table << ":" << line_number << ": " << fields.size()
                                            << " fields; expected " << columns);
    double values[12];
    for (int k = 0; k < 12; ++k) {
      char* end = nullptr;
      values[k] = std::strtod(fields[static_cast<std::size_t>(k)].c_str(), &end);
      if (fields[static_cast<std::size_t>(k)].empty() || *end != '\0')
        PCL_TERRAIN_THROW(InvalidInput, table << ":" << line_number << ": field " << k + 1 << " '"
                                              << fields[static_cast<std::size_t>(k)] << "' is not a number");
    }
    DriveFrameRecord record;
    record.index = static_cast<std::size_t>(values[0]);
    if (values[0] != static_cast<double>(info.frames.size()))
      PCL_TERRAIN_THROW(InvalidInput, table << ":" << line_number << ": frame index " << fields[0] << "; expected "
                                            << info.frames.size());
    for (int k = 1; k < 12; ++k)
      if (!std::isfinite(values[k]))
        PCL_TERRAIN_THROW(InvalidInput, table << ":" << line_number << ": field " << k + 1 << " '"
                                              << fields[static_cast<std::size_t>(k)]
                                              << "' is not finite; expected a finite stamp, pose and odometry");
    const Eigen::Quaterniond orientation(values[5], values[6], values[7], values[8]);
    if (std::abs(orientation.norm() - 1.0) > 1e-3)
      PCL_TERRAIN_THROW(InvalidInput, table << ":" << line_number << ": orientation (qw qx qy qz) = (" << values[5]
                                            << " " << values[6] << " " << values[7] << " " << values[8]
                                            << ") has norm " << orientation.norm() << "; expected a unit quaternion");
    record.stamp_s = values[1];
    record.world_T_robot = Eigen::Isometry3d::Identity();
    record.world_T_robot.translation() = Eigen::Vector3d(values[2], values[3], values[4]);
    record.world_T_robot.linear() = orientation.normalized().toRotationMatrix();
    record.odometry = Eigen::Vector3d(values[9], values[10], values[11]);
    record.cloud_file = fields[12];
    record.image_file = fields[13];
    record.label_image_file = fields[14];
    if (columns == 16) {
      const std::string& pattern = fields[15];
      if (pattern.empty() || pattern.find_first_not_of("0123456789") != std::string::npos || pattern.size() > 3)
        PCL_TERRAIN_THROW(InvalidInput, table << ":" << line_number << ": scan_pattern '" << pattern
                                              << "' is not a pattern index (0, 1, …)");
      record.scan_pattern = std::stoul(pattern);
    }
    info.frames.push_back(record);
  }
  if (info.frames.size() != frame_count)
    PCL_TERRAIN_THROW(InvalidInput, table << ": " << info.frames.size() << " frames; " << file << " says "
                                          << frame_count);
  return info;
}

DriveFrame
readDriveFrame(const DriveInfo& info, std::size_t index, bool load_images)
{
  if (index >= info.frames.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::readDriveFrame] index = "
                                            << index << "; expected < " << info.frames.size());
  const fs::path dir = info.directory;
  DriveFrame frame;
  frame.record = info.frames[index];
  CloudReadOptions options;
  options.label_map = (dir / "label_map.yaml").string();
  const std::string cloud_path = (dir / frame.record.cloud_file).string();
  LabeledCloud labeled = readCloud(cloud_path, options);
  const auto& c = info.calibration;
  if (labeled.cloud->width != static_cast<std::uint32_t>(c.lidar_columns) ||
      labeled.cloud->height != static_cast<std::uint32_t>(c.lidar_rows))
    PCL_TERRAIN_THROW(InvalidInput, cloud_path << ": " << labeled.cloud->width << " x " << labeled.cloud->height
                                               << " points; expected " << c.lidar_columns << " x " << c.lidar_rows);
  if (labeled.labels.size() != labeled.cloud->size())
    PCL_TERRAIN_THROW(InvalidInput, cloud_path << ": no label field");
  frame.cloud = labeled.cloud;
  frame.labels = std::move(labeled.labels);
  pcl::PCLPointCloud2 blob;
  if (pcl::io::loadPCDFile(cloud_path, blob) != 0)
    PCL_TERRAIN_THROW(InvalidInput, cloud_path << ": not a readable PCD file");
  frame.objects = readIdField(blob, cloud_path, object_field, drive_no_label, info.object_classes.size(),
                              "the drive has " + std::to_string(info.object_classes.size()) + " object classes");
  constexpr auto max_instance = static_cast<std::size_t>(std::numeric_limits<int>::max());
  frame.instances = readIdField(blob, cloud_path, instance_field, drive_no_instance, max_instance,
                                "expected below " + std::to_string(max_instance));
  frame.world_T_lidar = frame.record.world_T_robot * c.robot_T_lidar;
  if (load_images && c.has_camera && !frame.record.image_file.empty()) {
    frame.image = readPng((dir / frame.record.image_file).string(), CV_8UC3);
    frame.label_image = readPng((dir / frame.record.label_image_file).string(), CV_8UC1);
    for (const cv::Mat* image : {&frame.image, &frame.label_image})
      if (image->cols != c.camera.width || image->rows != c.camera.height)
        PCL_TERRAIN_THROW(InvalidInput, (dir / frame.record.image_file).string()
                                            << ": " << image->cols << " x " << image->rows << " pixels; expected "
                                            << c.camera.width << " x " << c.camera.height);
  }
  return frame;
}

TerrainRaster
readTerrainRaster(const std::string& yaml_path)
{
  const YAML::Node root = loadYaml(yaml_path);
  TerrainRaster raster;
  readRasterGeometry(root, yaml_path, raster.resolution_m, raster.origin_m);
  raster.class_names = get<std::vector<std::string>>(root, "classes", yaml_path, "a list of class names");
  const auto image = get<std::string>(root, "image", yaml_path, "a file name");
  raster.classes = readPng((fs::path(yaml_path).parent_path() / image).string(), CV_8UC1);
  return raster;
}

ElevationRaster
readElevationRaster(const std::string& yaml_path)
{
  const YAML::Node root = loadYaml(yaml_path);
  ElevationRaster raster;
  readRasterGeometry(root, yaml_path, raster.resolution_m, raster.origin_m);
  const auto image = get<std::string>(root, "image", yaml_path, "a file name");
  const cv::Mat millimetres = readImage16((fs::path(yaml_path).parent_path() / image).string());
  millimetres.convertTo(raster.heights, CV_32FC1, 1.0 / millimetres_per_metre);
  raster.heights.setTo(std::numeric_limits<float>::quiet_NaN(), millimetres == drive_no_height);
  return raster;
}

std::optional<ElevationRaster>
readDriveElevation(const std::string& directory)
{
  const fs::path yaml = fs::path(directory) / "elevation_map.yaml";
  if (!fs::exists(yaml))
    return std::nullopt;
  return readElevationRaster(yaml.string());
}

Drive
readDrive(const std::string& directory, bool load_images)
{
  Drive drive;
  drive.info = readDriveInfo(directory);
  drive.terrain_map = readTerrainRaster((fs::path(directory) / "terrain_map.yaml").string());
  drive.elevation_map = readDriveElevation(directory);
  drive.frames.reserve(drive.info.frames.size());
  for (std::size_t i = 0; i < drive.info.frames.size(); ++i)
    drive.frames.push_back(readDriveFrame(drive.info, i, load_images));
  return drive;
}

DriveWriter::DriveWriter(const std::string& directory, DriveInfo info, const std::string& world_yaml)
: info_(std::move(info))
{
  constexpr const char* where_name = "pcl_terrain::io::DriveWriter";
  if (info_.class_names.empty() || info_.class_names.size() >= drive_no_label)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where_name << "] " << info_.class_names.size()
                                            << " class names; expected 1 to 254");
  info_.directory = directory;
  info_.frames.clear();
  std::error_code error;
  fs::create_directories(fs::path(directory) / "frames", error);
  if (error || !fs::is_directory(fs::path(directory) / "frames"))
    PCL_TERRAIN_THROW(IoError, directory << ": cannot create the drive directory"
                                         << (error ? ": " + error.message() : std::string()));
  // A stale header from an earlier drive in the same place would make a half-written drive look complete.
  fs::remove(fs::path(directory) / "drive.yaml", error);
  writeTextAtomically((fs::path(directory) / info_.world_file).string(), world_yaml);
  writeTextAtomically((fs::path(directory) / "label_map.yaml").string(), driveLabelMapYaml(info_.class_names));
}

void
DriveWriter::writeTerrainMap(const TerrainRaster& raster)
{
  const fs::path dir = info_.directory;
  writePng((dir / "terrain_map.png").string(), raster.classes);
  writeRasterYaml(dir / "terrain_map.yaml", "terrain_map.png", raster.resolution_m, raster.origin_m, [&](YAML::Emitter& out) {
    out << YAML::Key << "classes" << YAML::Value << YAML::Flow << raster.class_names;
    out << YAML::Key << "no_label" << YAML::Value << static_cast<int>(drive_no_label);
  });
}

void
DriveWriter::writeElevationMap(const ElevationRaster& raster)
{
  if (raster.heights.type() != CV_32FC1)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::DriveWriter::writeElevationMap] heights of type "
                                            << raster.heights.type() << "; expected CV_32FC1 heights >= 0");
  cv::Mat millimetres(raster.heights.size(), CV_16UC1);
  for (int row = 0; row < raster.heights.rows; ++row)
    for (int col = 0; col < raster.heights.cols; ++col) {
      const float height = raster.heights.at<float>(row, col);
      if (height < 0.0f)
        PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::DriveWriter::writeElevationMap] height " << height
                                                << " m at row " << row << ", column " << col
                                                << "; expected CV_32FC1 heights >= 0");
      millimetres.at<std::uint16_t>(row, col) =
          std::isnan(height) ? drive_no_height
                             : static_cast<std::uint16_t>(std::min<double>(std::round(height * millimetres_per_metre), drive_no_height - 1));
    }
  const fs::path dir = info_.directory;
  writePng((dir / "elevation_map.png").string(), millimetres);
  writeRasterYaml(dir / "elevation_map.yaml", "elevation_map.png", raster.resolution_m, raster.origin_m, [](YAML::Emitter& out) {
    out << YAML::Key << "unit" << YAML::Value << "mm";
    out << YAML::Key << "no_height" << YAML::Value << static_cast<int>(drive_no_height);
  });
}

void
DriveWriter::writeFrame(const DriveFrame& frame)
{
  constexpr const char* where_name = "pcl_terrain::io::DriveWriter::writeFrame";
  if (frame.record.index != info_.frames.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where_name << "] index = " << frame.record.index << "; expected "
                                            << info_.frames.size());
  if (!frame.cloud || frame.labels.size() != frame.cloud->size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where_name << "] labels = " << frame.labels.size()
                                            << "; expected one per point");
  if (!frame.objects.empty() && frame.objects.size() != frame.cloud->size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where_name << "] objects = " << frame.objects.size()
                                            << "; expected one per point or none");
  if (!frame.instances.empty() && frame.instances.size() != frame.cloud->size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where_name << "] instances = " << frame.instances.size()
                                            << "; expected one per point or none");
  const fs::path dir = info_.directory;
  DriveFrameRecord record = frame.record;
  const std::string stem = frameName(record.index);
  record.cloud_file = stem + ".pcd";
  writeFramePcd((dir / record.cloud_file).string(), *frame.cloud, frame.labels,
                frame.objects.empty() ? std::vector<int>(frame.labels.size(), no_class) : frame.objects,
                frame.instances.empty() ? std::vector<int>(frame.labels.size(), -1) : frame.instances);
  if (info_.calibration.has_camera && !frame.image.empty()) {
    const CameraModel& camera = info_.calibration.camera;
    if (frame.image.type() != CV_8UC3 || frame.label_image.type() != CV_8UC1 || frame.image.cols != camera.width ||
        frame.image.rows != camera.height || frame.label_image.size() != frame.image.size())
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where_name << "] images must be " << camera.width << " x "
                                              << camera.height << " CV_8UC3 + CV_8UC1");
    record.image_file = stem + ".png";
    record.label_image_file = stem + "_labels.png";
    writePng((dir / record.image_file).string(), frame.image);
    writePng((dir / record.label_image_file).string(), frame.label_image);
  }
  else {
    record.image_file.clear();
    record.label_image_file.clear();
  }
  info_.frames.push_back(record);
}

void
DriveWriter::finish()
{
  const fs::path dir = info_.directory;
  std::ostringstream table;
  table << frames_header << "\n";
  for (const DriveFrameRecord& r : info_.frames) {
    const Eigen::Quaterniond q(r.world_T_robot.linear());
    const Eigen::Vector3d t = r.world_T_robot.translation();
    table << r.index << "," << number(r.stamp_s) << "," << number(t.x()) << "," << number(t.y()) << ","
          << number(t.z()) << "," << number(q.w()) << "," << number(q.x()) << "," << number(q.y()) << ","
          << number(q.z()) << "," << number(r.odometry.x()) << "," << number(r.odometry.y()) << ","
          << number(r.odometry.z()) << "," << r.cloud_file << "," << r.image_file << "," << r.label_image_file
          << "," << r.scan_pattern << "\n";
  }
  writeTextAtomically((dir / "frames.csv").string(), table.str());

  const DriveCalibration& c = info_.calibration;
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out.SetFloatPrecision(7);
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << drive_format_version;
  out << YAML::Key << "generator" << YAML::Value << info_.generator;
  out << YAML::Key << "classes" << YAML::Value << YAML::Flow << info_.class_names;
  out << YAML::Key << "object_classes" << YAML::Value << YAML::Flow << info_.object_classes;
  out << YAML::Key << "world" << YAML::Value << info_.world_file;
  out << YAML::Key << "terrain_map" << YAML::Value << "terrain_map.yaml";
  out << YAML::Key << "setting" << YAML::Value << info_.setting;
  out << YAML::Key << "seed" << YAML::Value << info_.seed;
  out << YAML::Key << "rate_hz" << YAML::Value << info_.rate_hz;
  out << YAML::Key << "frame_count" << YAML::Value << info_.frames.size();
  out << YAML::Key << "lidar" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rows" << YAML::Value << c.lidar_rows;
  out << YAML::Key << "columns" << YAML::Value << c.lidar_columns;
  out << YAML::Key << "min_range_m" << YAML::Value << c.min_range_m;
  out << YAML::Key << "max_range_m" << YAML::Value << c.max_range_m;
  emitTransform(out, "robot_T_lidar", c.robot_T_lidar);
  out << YAML::EndMap;
  out << YAML::Key << "camera" << YAML::Value;
  if (c.has_camera)
    emitCameraBlock(out, c.camera, true);
  else {
    out << YAML::Null;
  }
  out << YAML::EndMap;
  writeTextAtomically((dir / "drive.yaml").string(), std::string(out.c_str()) + "\n");
}

} // namespace pcl_terrain::io
