// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/input_limits.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace pcl_terrain {

namespace fs = std::filesystem;

FrameSource::FrameSource(std::vector<Entry> entries) : entries_(std::move(entries)) { makeStemsUnique(); }

void
FrameSource::append(FrameSource other)
{
  entries_.insert(entries_.end(), std::make_move_iterator(other.entries_.begin()), std::make_move_iterator(other.entries_.end()));
  makeStemsUnique();
}

void
FrameSource::makeStemsUnique()
{
  // From the entries' own stems every time, so that append() numbers each clash once.
  std::map<std::string, int> seen;
  stems_.clear();
  for (const auto& entry : entries_) {
    const int count = ++seen[entry.stem];
    stems_.push_back(count == 1 ? entry.stem : entry.stem + "_" + std::to_string(count));
  }
}

const std::string&
FrameSource::name(std::size_t index) const
{
  requireIndex(index, "name");
  return entries_[index].name;
}

const std::string&
FrameSource::stem(std::size_t index) const
{
  requireIndex(index, "stem");
  return stems_[index];
}

void
FrameSource::requireIndex(std::size_t index, const char* method) const
{
  if (index >= entries_.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::FrameSource::" << method << "] index = " << index
                                                                       << "; expected < " << entries_.size());
}

std::vector<std::string>
FrameSource::names() const
{
  std::vector<std::string> names;
  names.reserve(entries_.size());
  for (const auto& entry : entries_)
    names.push_back(entry.name);
  return names;
}

SourceFrame
FrameSource::read(std::size_t index) const
{
  requireIndex(index, "read");
  const Entry& entry = entries_[index];
  SourceFrame frame = entry.read();
  frame.name = entry.name;
  frame.stem = stems_[index];
  frame.index = index;
  frame.continues_previous = entry.continues_previous;
  return frame;
}

namespace io {

namespace {

std::string
lowerExtension(const fs::path& path)
{
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension;
}

/** The `.pcd` and `.bin` files of a folder, sorted by name. */
std::vector<std::string>
cloudFiles(const fs::path& folder)
{
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string extension = lowerExtension(entry.path());
    if (entry.is_regular_file() && (extension == ".pcd" || extension == ".bin"))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

FrameSource::Entry
cloudEntry(const std::string& path, const FrameSourceOptions& options, bool continues_previous)
{
  return {path, fs::path(path).stem().string(), continues_previous, [path, read = options.read] {
            LabeledCloud labelled = readCloud(path, read);
            SourceFrame frame;
            frame.cloud = labelled.cloud;
            frame.labels = std::move(labelled.labels);
            frame.class_names = std::move(labelled.class_names);
            frame.instances = std::move(labelled.instances);
            return frame;
          }};
}

FrameSource
openDrive(const std::string& directory, const FrameSourceOptions& options)
{
  const auto info = std::make_shared<const DriveInfo>(readDriveInfo(directory));
  const auto camera =
      info->calibration.has_camera ? std::make_shared<const CameraModel>(info->calibration.camera) : nullptr;
  const std::string drive_name = fs::path(directory).filename().string().empty()
                                     ? fs::path(directory).parent_path().filename().string()
                                     : fs::path(directory).filename().string();
  std::vector<FrameSource::Entry> entries;
  for (std::size_t f = 0; f < info->frames.size(); ++f) {
    std::ostringstream stem;
    stem << drive_name << "_" << std::setw(6) << std::setfill('0') << f;
    entries.push_back({directory + "#" + std::to_string(f), stem.str(), f > 0,
                       [info, camera, f, load_images = options.load_images] {
                         DriveFrame loaded = readDriveFrame(*info, f, load_images);
                         SourceFrame frame;
                         frame.cloud = loaded.cloud;
                         frame.labels = std::move(loaded.labels);
                         frame.class_names = info->class_names;
                         frame.instances = std::move(loaded.instances);
                         frame.objects = std::move(loaded.objects);
                         frame.object_class_names = info->object_classes;
                         frame.image = loaded.image;
                         frame.label_image = loaded.label_image;
                         frame.camera = camera;
                         frame.world_T_lidar = loaded.world_T_lidar;
                         frame.odometry = loaded.record.odometry;
                         frame.robot_T_lidar = info->calibration.robot_T_lidar;
                         frame.stamp_s = loaded.record.stamp_s;
                         return frame;
                       }});
  }
  return FrameSource(std::move(entries));
}

/** The finite numbers of one line, or an InvalidInput naming FILE:LINE. */
std::vector<double>
numbersOfLine(const std::string& line, const std::string& path, int line_number)
{
  std::istringstream stream(line);
  std::vector<double> numbers;
  std::string token;
  while (stream >> token) {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (*end != '\0' || !std::isfinite(value))
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << line_number << ": '" << token << "'; expected a finite number");
    numbers.push_back(value);
  }
  return numbers;
}

Eigen::Isometry3d
isometryOfRow(const std::vector<double>& numbers)
{
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      matrix(r, c) = numbers[static_cast<std::size_t>(4 * r + c)];
  return Eigen::Isometry3d(matrix);
}

/** The non-empty lines of a KITTI text file, each of `count` finite numbers (`what` says what
 * they are, for messages). */
std::vector<std::vector<double>>
readNumberRows(const std::string& path, const char* what, std::size_t count, const char* expected)
{
  requireRegularFile(path, std::string("the ") + what);
  std::ifstream in(path);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open the " << what);
  std::vector<std::vector<double>> rows;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::vector<double> numbers = numbersOfLine(line, path, line_number);
    if (numbers.empty())
      continue;
    if (numbers.size() != count)
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << line_number << ": " << numbers.size() << " numbers; expected " << expected);
    rows.push_back(std::move(numbers));
  }
  return rows;
}

std::vector<double>
readStamps(const std::string& path)
{
  std::vector<double> stamps;
  for (const auto& row : readNumberRows(path, "stamps", 1, "one stamp in seconds"))
    stamps.push_back(row.front());
  return stamps;
}

FrameSource
openKittiSequence(const std::string& directory, const FrameSourceOptions& options)
{
  const fs::path root(directory);
  std::vector<std::string> scans;
  for (const auto& scan : cloudFiles(root / "velodyne"))
    if (lowerExtension(scan) == ".bin")
      scans.push_back(scan);
  if (scans.empty())
    PCL_TERRAIN_THROW(InvalidInput, (root / "velodyne").string() << ": no .bin scans in the sequence");
  const std::string poses_file = (root / "poses.txt").string();
  const std::vector<Eigen::Isometry3d> cam0_poses = readKittiPoses(poses_file);
  if (cam0_poses.size() < scans.size())
    PCL_TERRAIN_THROW(InvalidInput, poses_file << ": " << cam0_poses.size() << " poses for " << scans.size()
                                               << " scans; expected one line per scan");
  const fs::path calib_file = root / "calib.txt";
  const Eigen::Isometry3d cam0_T_lidar =
      fs::exists(calib_file) ? readKittiLidarToCamera(calib_file.string()) : Eigen::Isometry3d::Identity();
  const fs::path times_file = root / "times.txt";
  const std::vector<double> stamps = fs::exists(times_file) ? readStamps(times_file.string()) : std::vector<double>();
  if (!stamps.empty() && stamps.size() < scans.size())
    PCL_TERRAIN_THROW(InvalidInput, times_file.string() << ": " << stamps.size() << " stamps for " << scans.size()
                                                        << " scans; expected one line per scan");

  std::vector<FrameSource::Entry> entries;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    FrameSource::Entry entry = cloudEntry(scans[i], options, i > 0);
    // The poses are of camera 0 in the first frame's camera 0: world_T_lidar = inv(Tr) · P_i · Tr.
    const Eigen::Isometry3d world_T_lidar = cam0_T_lidar.inverse() * cam0_poses[i] * cam0_T_lidar;
    const std::optional<double> stamp = stamps.empty() ? std::nullopt : std::optional<double>(stamps[i]);
    entry.read = [read = std::move(entry.read), world_T_lidar, stamp] {
      SourceFrame frame = read();
      frame.world_T_lidar = world_T_lidar;
      frame.stamp_s = stamp;
      return frame;
    };
    entries.push_back(std::move(entry));
  }
  return FrameSource(std::move(entries));
}

} // namespace

bool
isDriveDirectory(const std::string& path)
{
  return fs::is_directory(path) && fs::is_regular_file(fs::path(path) / "drive.yaml");
}

bool
isKittiSequenceDirectory(const std::string& path)
{
  return fs::is_directory(fs::path(path) / "velodyne") && fs::is_regular_file(fs::path(path) / "poses.txt");
}

std::vector<Eigen::Isometry3d>
readKittiPoses(const std::string& path)
{
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& row : readNumberRows(path, "poses", 12, "12 (a row-major 3 x 4 [R|t])"))
    poses.push_back(isometryOfRow(row));
  return poses;
}

Eigen::Isometry3d
readKittiLidarToCamera(const std::string& path)
{
  requireRegularFile(path, "the calibration");
  std::ifstream in(path);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open the calibration");
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind("Tr:", 0) != 0)
      continue;
    const std::vector<double> numbers = numbersOfLine(line.substr(3), path, line_number);
    if (numbers.size() != 12)
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << line_number << ": Tr has " << numbers.size()
                                           << " numbers; expected 12 (a row-major 3 x 4 [R|t])");
    return isometryOfRow(numbers);
  }
  PCL_TERRAIN_THROW(InvalidInput, path << ": no 'Tr:' line; expected the LiDAR-to-camera-0 transform of KITTI odometry");
}

FrameSource
openFrameSource(const std::vector<std::string>& inputs, const FrameSourceOptions& options)
{
  FrameSource source;
  for (const auto& input : inputs) {
    if (!fs::exists(input))
      PCL_TERRAIN_THROW(IoError, input << ": no such file or directory");
    if (isDriveDirectory(input)) {
      source.append(openDrive(input, options));
      continue;
    }
    if (isKittiSequenceDirectory(input)) {
      source.append(openKittiSequence(input, options));
      continue;
    }
    std::vector<std::string> files{input};
    if (fs::is_directory(input)) {
      files = cloudFiles(input);
      if (files.empty())
        PCL_TERRAIN_THROW(InvalidInput, input << ": folder holds no input file (.pcd, .bin)");
    }
    std::vector<FrameSource::Entry> entries;
    for (std::size_t i = 0; i < files.size(); ++i)
      entries.push_back(cloudEntry(files[i], options, options.clouds_in_sequence && (i > 0 || source.size() > 0)));
    source.append(FrameSource(std::move(entries)));
  }
  return source;
}

} // namespace io
} // namespace pcl_terrain
