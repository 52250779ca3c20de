// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>

#include "yaml_reading.h"

#include <cpl_error.h>
#include <gdal_frmts.h>
#include <gdal_priv.h>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

namespace pcl_terrain::io {

namespace fs = std::filesystem;

namespace {

constexpr int map_format_version = 1;
constexpr const char* map_yaml = "map.yaml";
constexpr const char* terrain_layer = "terrain.tif";
constexpr const char* objects_layer = "objects.tif";
constexpr const char* height_layer = "height.tif";
constexpr const char* height_variance_layer = "height_variance.tif";
constexpr const char* observations_layer = "observations.tif";
constexpr const char* stamps_layer = "stamps.tif";
constexpr const char* classes_image = "classes.png";
constexpr const char* elevation_image = "elevation.png";
constexpr const char* obstacles_image = "obstacles.pgm";
constexpr const char* obstacles_yaml = "obstacles.yaml";
// ROS map_server trinary values.
constexpr std::uint8_t occupied_value = 0, free_value = 254, unknown_value = 205;

template <typename T>
GDALDataType
gdalType();
template <>
GDALDataType
gdalType<float>()
{
  return GDT_Float32;
}
template <>
GDALDataType
gdalType<double>()
{
  return GDT_Float64;
}
template <>
GDALDataType
gdalType<std::uint32_t>()
{
  return GDT_UInt32;
}

/** GDAL reports through a global handler that prints to stderr; ours become exceptions. */
class QuietGdal {
public:
  QuietGdal()
  {
    static std::once_flag registered;
    std::call_once(registered, [] { GDALRegister_GTiff(); });
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal&
  operator=(const QuietGdal&) = delete;

  static std::string
  lastError()
  {
    const std::string message = CPLGetLastErrorMsg();
    return message.empty() ? "no GDAL message" : message;
  }
};

struct DatasetCloser {
  void
  operator()(GDALDataset* dataset) const
  {
    GDALClose(dataset);
  }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

/** The map's geotransform: north-up rows, x to the east of the origin. */
std::array<double, 6>
geoTransform(const TerrainMap& map)
{
  return {map.origin().x(), map.resolution(), 0.0, map.origin().y() + map.length().y(), 0.0, -map.resolution()};
}

/** Raster position (row-major, north-up) of a map cell. */
std::size_t
rasterIndex(const TerrainMap& map, int cell)
{
  const TerrainMap::Index index = map.indexOf(cell);
  return static_cast<std::size_t>(map.size().y() - 1 - index.y()) * static_cast<std::size_t>(map.size().x()) +
         static_cast<std::size_t>(index.x());
}

/** Writes `bands` bands of value(band, cell) as an uncompressed GeoTIFF (NaN = no data). */
template <typename T, typename Value>
void
writeGeoTiff(const std::string& path, const TerrainMap& map, int bands, Value value)
{
  writeAtomically(path, [&](const std::string& temporary) {
    const QuietGdal quiet;
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    Dataset dataset(driver ? driver->Create(temporary.c_str(), map.size().x(), map.size().y(), bands, gdalType<T>(), nullptr)
                           : nullptr);
    if (!dataset)
      PCL_TERRAIN_THROW(IoError, path << ": cannot write the GeoTIFF (" << QuietGdal::lastError() << ")");
    std::array<double, 6> transform = geoTransform(map);
    dataset->SetGeoTransform(transform.data());
    std::vector<T> raster(static_cast<std::size_t>(map.cellCount()));
    for (int band = 0; band < bands; ++band) {
      for (int cell = 0; cell < map.cellCount(); ++cell)
        raster[rasterIndex(map, cell)] = value(band, cell);
      GDALRasterBand* out = dataset->GetRasterBand(band + 1);
      if constexpr (std::is_floating_point_v<T>)
        out->SetNoDataValue(std::numeric_limits<double>::quiet_NaN());
      if (out->RasterIO(GF_Write, 0, 0, map.size().x(), map.size().y(), raster.data(), map.size().x(), map.size().y(),
                        gdalType<T>(), 0, 0) != CE_None)
        PCL_TERRAIN_THROW(IoError, path << ": cannot write band " << band + 1 << " (" << QuietGdal::lastError() << ")");
    }
    dataset.reset(); // flushes
    if (CPLGetLastErrorType() >= CE_Failure)
      PCL_TERRAIN_THROW(IoError, path << ": cannot write the GeoTIFF (" << QuietGdal::lastError() << ")");
  });
}

/** Refuses a layer file that cannot hold `bands` bands of size_x × size_y values of `value_bytes`
 * uncompressed: checked for every layer before the map is allocated, so that a few bytes of
 * map.yaml cannot ask for the memory of a map the layers do not hold. */
void
requireLayerHolds(const std::string& path, long long size_x, long long size_y, int bands, std::size_t value_bytes)
{
  const std::uintmax_t held = requireRegularFile(path, "map layer");
  const std::uintmax_t needed = static_cast<std::uintmax_t>(size_x) * static_cast<std::uintmax_t>(size_y) *
                                static_cast<std::uintmax_t>(bands) * value_bytes;
  if (held < needed)
    PCL_TERRAIN_THROW(InvalidInput, path << ": truncated layer (" << held << " bytes; " << bands << " band(s) of " << size_x
                                         << " x " << size_y << " cells need " << needed << ")");
}

/** Reads a layer written by writeGeoTiff(), whose size requireLayerHolds() checked, into
 * store(band, cell, value), checking it against the map. */
template <typename T, typename Store>
void
readGeoTiff(const std::string& path, const TerrainMap& map, int bands, Store store)
{
  const QuietGdal quiet;
  Dataset dataset(static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly)));
  if (!dataset)
    PCL_TERRAIN_THROW(InvalidInput, path << ": corrupt layer, not a readable GeoTIFF (" << QuietGdal::lastError() << ")");
  if (dataset->GetRasterXSize() != map.size().x() || dataset->GetRasterYSize() != map.size().y() ||
      dataset->GetRasterCount() != bands)
    PCL_TERRAIN_THROW(InvalidInput, path << ": layer of " << dataset->GetRasterXSize() << " x " << dataset->GetRasterYSize()
                                         << " cells and " << dataset->GetRasterCount() << " band(s); expected "
                                         << map.size().x() << " x " << map.size().y() << " and " << bands << " (map.yaml)");
  std::array<double, 6> transform{};
  if (dataset->GetGeoTransform(transform.data()) != CE_None || transform != geoTransform(map))
    PCL_TERRAIN_THROW(InvalidInput, path << ": layer placed elsewhere (geotransform differs from map.yaml's origin and resolution)");
  std::vector<T> raster(static_cast<std::size_t>(map.cellCount()));
  for (int band = 0; band < bands; ++band) {
    GDALRasterBand* in = dataset->GetRasterBand(band + 1);
    if (in->GetRasterDataType() != gdalType<T>())
      PCL_TERRAIN_THROW(InvalidInput, path << ": band " << band + 1 << " is " << GDALGetDataTypeName(in->GetRasterDataType())
                                           << "; expected " << GDALGetDataTypeName(gdalType<T>()));
    if (in->RasterIO(GF_Read, 0, 0, map.size().x(), map.size().y(), raster.data(), map.size().x(), map.size().y(),
                     gdalType<T>(), 0, 0) != CE_None)
      PCL_TERRAIN_THROW(InvalidInput, path << ": corrupt layer, band " << band + 1 << " unreadable (" << QuietGdal::lastError() << ")");
    for (int cell = 0; cell < map.cellCount(); ++cell)
      store(band, cell, raster[rasterIndex(map, cell)]);
  }
}

/** The image row and column of a cell (rows north-up). */
cv::Point
imageCell(const TerrainMap& map, int cell)
{
  const std::size_t at = rasterIndex(map, cell);
  const auto width = static_cast<std::size_t>(map.size().x());
  return {static_cast<int>(at % width), static_cast<int>(at / width)};
}

/** The colour of a class, BGR. */
cv::Vec3b
classBgr(const TerrainMap& map, int label)
{
  const Rgb rgb = classColour(map.parameters().class_names[static_cast<std::size_t>(label)], label);
  return {rgb[2], rgb[1], rgb[0]};
}

void
writeImages(const TerrainMap& map, const fs::path& directory, const MapSaveOptions& options)
{
  const int width = map.size().x(), height = map.size().y();
  cv::Mat classes(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat elevation(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat obstacles(height, width, CV_8UC1, cv::Scalar(unknown_value));
  float highest = 0.0f;
  for (int cell = 0; cell < map.cellCount(); ++cell)
    if (std::isfinite(map.heights()[cell]))
      highest = std::max(highest, map.heights()[cell]);
  for (int cell = 0; cell < map.cellCount(); ++cell) {
    const cv::Point at = imageCell(map, cell);
    const int row = at.y, col = at.x;
    const int label = map.mostProbableClass(cell);
    if (label != no_class) {
      classes.at<cv::Vec3b>(row, col) = classBgr(map, label);
      obstacles.at<std::uint8_t>(row, col) = free_value;
    }
    const float h = map.heights()[cell];
    if (std::isfinite(h)) {
      cv::Mat level(1, 1, CV_8UC1, cv::Scalar(highest > 0.0f ? std::clamp(h / highest, 0.0f, 1.0f) * 255.0f : 0.0f));
      cv::Mat colour;
      cv::applyColorMap(level, colour, cv::COLORMAP_JET);
      elevation.at<cv::Vec3b>(row, col) = colour.at<cv::Vec3b>(0, 0);
      obstacles.at<std::uint8_t>(row, col) = h > options.obstacle_height ? occupied_value : free_value;
    }
  }
  writeImageAtomically((directory / classes_image).string(), classes);
  writeImageAtomically((directory / elevation_image).string(), elevation);
  writeImageAtomically((directory / obstacles_image).string(), obstacles);

  YAML::Emitter ros;
  ros.SetDoublePrecision(17);
  ros << YAML::BeginMap << YAML::Key << "image" << YAML::Value << obstacles_image << YAML::Key << "mode" << YAML::Value
      << "trinary" << YAML::Key << "resolution" << YAML::Value << map.resolution() << YAML::Key << "origin" << YAML::Value
      << YAML::Flow << YAML::BeginSeq << map.origin().x() << map.origin().y() << 0.0 << YAML::EndSeq << YAML::Key
      << "negate" << YAML::Value << 0 << YAML::Key << "occupied_thresh" << YAML::Value << 0.65 << YAML::Key
      << "free_thresh" << YAML::Value << 0.196 << YAML::EndMap;
  writeTextAtomically((directory / obstacles_yaml).string(), std::string(ros.c_str()) + "\n");
}

} // namespace

void
saveTerrainMap(const TerrainMap& map, const std::string& directory, const MapSaveOptions& options)
{
  std::error_code error;
  fs::create_directories(directory, error);
  if (error)
    PCL_TERRAIN_THROW(IoError, directory << ": cannot create the map directory (" << error.message() << ")");
  const fs::path dir(directory);
  const int classes = map.classCount(), objects = map.objectClassCount();
  writeGeoTiff<float>((dir / terrain_layer).string(), map, classes,
                      [&](int band, int cell) { return map.classProbabilities()(band, cell); });
  if (objects > 0)
    writeGeoTiff<float>((dir / objects_layer).string(), map, objects,
                        [&](int band, int cell) { return map.objectProbabilities()(band, cell); });
  writeGeoTiff<float>((dir / height_layer).string(), map, 1, [&](int, int cell) { return map.heights()[cell]; });
  writeGeoTiff<float>((dir / height_variance_layer).string(), map, 1, [&](int, int cell) { return map.heightVariances()[cell]; });
  writeGeoTiff<std::uint32_t>((dir / observations_layer).string(), map, 1, [&](int, int cell) { return map.observations()[cell]; });
  writeGeoTiff<double>((dir / stamps_layer).string(), map, 1, [&](int, int cell) { return map.stamps()[cell]; });
  writeImages(map, dir, options);

  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out.SetFloatPrecision(9);
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << map_format_version;
  out << YAML::Key << "frame" << YAML::Value << map.parameters().frame_id;
  out << YAML::Key << "resolution" << YAML::Value << map.resolution();
  out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << map.origin().x() << map.origin().y() << YAML::EndSeq;
  out << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << map.size().x() << map.size().y() << YAML::EndSeq;
  out << YAML::Key << "classes" << YAML::Value << YAML::BeginSeq;
  for (int k = 0; k < classes; ++k) {
    const std::string& name = map.parameters().class_names[static_cast<std::size_t>(k)];
    const Rgb rgb = classColour(name, k);
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name << YAML::Key << "colour" << YAML::Value
        << YAML::Flow << YAML::BeginSeq << int(rgb[0]) << int(rgb[1]) << int(rgb[2]) << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "object_classes" << YAML::Value << YAML::Flow << map.parameters().object_class_names;
  out << YAML::Key << "obstacle_height" << YAML::Value << options.obstacle_height;
  out << YAML::Key << "layers" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "terrain" << YAML::Value << terrain_layer;
  if (objects > 0)
    out << YAML::Key << "objects" << YAML::Value << objects_layer;
  out << YAML::Key << "height" << YAML::Value << height_layer << YAML::Key << "height_variance" << YAML::Value
      << height_variance_layer << YAML::Key << "observations" << YAML::Value << observations_layer << YAML::Key << "stamps"
      << YAML::Value << stamps_layer << YAML::EndMap;
  out << YAML::Key << "images" << YAML::Value << YAML::BeginMap << YAML::Key << "classes" << YAML::Value << classes_image
      << YAML::Key << "elevation" << YAML::Value << elevation_image << YAML::EndMap;
  out << YAML::Key << "obstacles" << YAML::Value << obstacles_yaml;
  if (!options.config_yaml.empty())
    out << YAML::Key << "config" << YAML::Value << YAML::Literal << options.config_yaml;
  out << YAML::EndMap;
  writeTextAtomically((dir / map_yaml).string(), std::string(out.c_str()) + "\n");
}

void
writeMapImage(const TerrainMap& map, const std::string& path, float obstacle_height, int pixels_per_cell)
{
  if (pixels_per_cell < 1 || pixels_per_cell > 16)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::writeMapImage] pixels_per_cell = " << pixels_per_cell
                                                                                             << "; expected 1 to 16");
  cv::Mat image(map.size().y(), map.size().x(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int cell = 0; cell < map.cellCount(); ++cell) {
    const int label = map.mostProbableClass(cell);
    if (map.heights()[cell] > obstacle_height)
      image.at<cv::Vec3b>(imageCell(map, cell)) = cv::Vec3b(0, 0, 255);
    else if (label != no_class)
      image.at<cv::Vec3b>(imageCell(map, cell)) = classBgr(map, label);
  }
  if (pixels_per_cell > 1)
    cv::resize(image, image, cv::Size(), pixels_per_cell, pixels_per_cell, cv::INTER_NEAREST);
  writeImageAtomically(path, image);
}

TerrainMap
loadTerrainMap(const std::string& directory, const std::vector<std::string>& expected_classes, std::size_t max_cells)
{
  const fs::path dir(directory);
  const std::string file = (dir / map_yaml).string();
  const YAML::Node root = loadYaml(file);
  const int version = get<int>(root, "format_version", file, "an integer");
  if (version != map_format_version)
    PCL_TERRAIN_THROW(InvalidInput, where(file, root["format_version"]) << ": format_version " << version << " is not supported; expected "
                                                                        << map_format_version);
  TerrainMapParameters parameters;
  parameters.frame_id = get<std::string>(root, "frame", file, "a string");
  parameters.resolution = get<double>(root, "resolution", file, "a number");
  const auto origin = get<std::vector<double>>(root, "origin", file, "a list of numbers");
  const auto size = get<std::vector<long long>>(root, "size", file, "a list of integers");
  if (origin.size() != 2 || size.size() != 2 || !std::isfinite(origin[0]) || !std::isfinite(origin[1]))
    PCL_TERRAIN_THROW(InvalidInput, where(file, root["origin"]) << ": origin and size must be [x, y] (finite) and [cells x, cells y]");
  if (size[0] < 1 || size[1] < 1 || static_cast<double>(size[0]) * static_cast<double>(size[1]) > static_cast<double>(max_cells))
    PCL_TERRAIN_THROW(InvalidInput, where(file, root["size"]) << ": size = " << size[0] << " x " << size[1]
                                                              << " cells; expected at least 1 x 1 and at most max_cells = " << max_cells);
  if (!(parameters.resolution > 0.0) || !std::isfinite(parameters.resolution))
    PCL_TERRAIN_THROW(InvalidInput, where(file, root["resolution"]) << ": resolution = " << parameters.resolution << "; expected > 0");
  const YAML::Node classes = required(root, "classes", file);
  if (!classes.IsSequence() || classes.size() == 0)
    PCL_TERRAIN_THROW(InvalidInput, where(file, classes) << ": 'classes' is not a non-empty list");
  for (const auto& entry : classes)
    parameters.class_names.push_back(get<std::string>(entry, "name", file, "a string"));
  parameters.object_class_names = get<std::vector<std::string>>(root, "object_classes", file, "a list of names");
  if (!expected_classes.empty() && parameters.class_names != expected_classes) {
    std::ostringstream has, wanted;
    for (const auto& name : parameters.class_names)
      has << " " << name;
    for (const auto& name : expected_classes)
      wanted << " " << name;
    PCL_TERRAIN_THROW(InvalidInput, where(file, classes) << ": the map's classes (" << has.str().substr(1) << ") differ from the model's ("
                                                          << wanted.str().substr(1) << "); expected the same classes in the same order");
  }
  parameters.max_cells = max_cells;
  const int class_count = static_cast<int>(parameters.class_names.size());
  const int object_count = static_cast<int>(parameters.object_class_names.size());
  requireLayerHolds((dir / terrain_layer).string(), size[0], size[1], class_count, sizeof(float));
  if (object_count > 0)
    requireLayerHolds((dir / objects_layer).string(), size[0], size[1], object_count, sizeof(float));
  requireLayerHolds((dir / height_layer).string(), size[0], size[1], 1, sizeof(float));
  requireLayerHolds((dir / height_variance_layer).string(), size[0], size[1], 1, sizeof(float));
  requireLayerHolds((dir / observations_layer).string(), size[0], size[1], 1, sizeof(std::uint32_t));
  requireLayerHolds((dir / stamps_layer).string(), size[0], size[1], 1, sizeof(double));

  TerrainMap map(parameters, TerrainMap::Position(origin[0], origin[1]),
                 TerrainMap::Size(static_cast<int>(size[0]), static_cast<int>(size[1])));
  readGeoTiff<float>((dir / terrain_layer).string(), map, map.classCount(),
                     [&](int band, int cell, float value) { map.classProbabilities()(band, cell) = value; });
  if (map.objectClassCount() > 0)
    readGeoTiff<float>((dir / objects_layer).string(), map, map.objectClassCount(),
                       [&](int band, int cell, float value) { map.objectProbabilities()(band, cell) = value; });
  readGeoTiff<float>((dir / height_layer).string(), map, 1, [&](int, int cell, float value) { map.heights()[cell] = value; });
  readGeoTiff<float>((dir / height_variance_layer).string(), map, 1,
                     [&](int, int cell, float value) { map.heightVariances()[cell] = value; });
  readGeoTiff<std::uint32_t>((dir / observations_layer).string(), map, 1,
                             [&](int, int cell, std::uint32_t value) { map.observations()[cell] = value; });
  readGeoTiff<double>((dir / stamps_layer).string(), map, 1, [&](int, int cell, double value) { map.stamps()[cell] = value; });
  return map;
}

std::string
readMapConfig(const std::string& directory)
{
  const std::string file = (fs::path(directory) / map_yaml).string();
  const YAML::Node root = loadYaml(file);
  return root["config"] ? as<std::string>(root["config"], "config", file, "a text") : std::string();
}

std::optional<PipelineConfig>
readMapPipelineConfig(const std::string& directory)
{
  const std::string text = readMapConfig(directory);
  if (text.empty())
    return std::nullopt;
  return parsePipelineConfig(text, (fs::path(directory) / map_yaml).string());
}

} // namespace pcl_terrain::io
