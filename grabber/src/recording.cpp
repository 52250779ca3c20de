// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_codec.h>
#include <pcl_terrain/grabber/recording.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/input_limits.h>

#include <pcl/console/print.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

namespace pcl_terrain::fx6 {

namespace fs = std::filesystem;

namespace {

void
putLittleEndian(std::uint8_t* out, std::uint64_t value, std::size_t bytes)
{
  for (std::size_t i = 0; i < bytes; ++i)
    out[i] = static_cast<std::uint8_t>((value >> (8 * i)) & 0xFFu);
}

std::uint64_t
getLittleEndian(const std::uint8_t* in, std::size_t bytes)
{
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < bytes; ++i)
    value |= std::uint64_t{in[i]} << (8 * i);
  return value;
}

template <typename T>
T
field(const YAML::Node& root, const std::string& path, const char* name)
{
  const YAML::Node node = root[name];
  if (!node)
    PCL_TERRAIN_THROW(InvalidInput, path << ": field '" << name << "' is missing");
  try {
    return node.as<T>();
  }
  catch (const YAML::Exception&) {
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << node.Mark().line + 1 << ": field '" << name
                                         << "' = '" << YAML::Dump(node)
                                         << "'; expected a number");
  }
}

} // namespace

void
writeRecordingInfo(const std::string& directory, const RecordingInfo& info)
{
  const ScanGeometry::Parameters& g = info.geometry;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "pcl_terrain FX6 recording 1";
  out << YAML::Key << "source" << YAML::Value << info.source;
  out << YAML::Key << "rate_hz" << YAML::Value << info.rate_hz;
  out << YAML::Key << "tx_ticks" << YAML::Value << g.tx_ticks;
  out << YAML::Key << "ty_ticks" << YAML::Value << g.ty_ticks;
  out << YAML::Key << "half_angle_x_deg" << YAML::Value << g.half_angle_x_deg;
  out << YAML::Key << "half_angle_y_deg" << YAML::Value << g.half_angle_y_deg;
  out << YAML::Key << "alpha_deg" << YAML::Value << g.alpha_deg;
  out << YAML::Key << "gamma_deg" << YAML::Value << g.gamma_deg;
  out << YAML::Key << "lidar_R_driver" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out << g.lidar_R_driver(r, c);
  out << YAML::EndSeq;
  out << YAML::Key << "frames" << YAML::Value << info.frames;
  out << YAML::Key << "dropped" << YAML::Value << info.dropped;
  out << YAML::Key << "corrupt" << YAML::Value << info.corrupt;
  out << YAML::Key << "measured_rate_hz" << YAML::Value << info.measured_rate_hz;
  out << YAML::Key << "duration_s" << YAML::Value << info.duration_s;
  out << YAML::EndMap;
  io::writeTextAtomically((fs::path(directory) / recording_info_file_name).string(),
                          std::string(out.c_str()) + "\n");
}

RecordingInfo
readRecordingInfo(const std::string& directory)
{
  const std::string path = (fs::path(directory) / recording_info_file_name).string();
  if (!fs::exists(path))
    PCL_TERRAIN_THROW(IoError, path << ": missing; expected the description of an FX6 "
                                       "recording written by `pcl_terrain record`");
  io::requireRegularFile(path, "the recording description");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e) {
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << e.mark.line + 1 << ": " << e.msg);
  }
  if (!root.IsMap())
    PCL_TERRAIN_THROW(InvalidInput, path << ": expected a map of fields");
  RecordingInfo info;
  info.source = root["source"] ? root["source"].as<std::string>() : std::string();
  info.rate_hz = field<unsigned>(root, path, "rate_hz");
  info.geometry.tx_ticks = field<double>(root, path, "tx_ticks");
  info.geometry.ty_ticks = field<double>(root, path, "ty_ticks");
  info.geometry.half_angle_x_deg = field<double>(root, path, "half_angle_x_deg");
  info.geometry.half_angle_y_deg = field<double>(root, path, "half_angle_y_deg");
  info.geometry.alpha_deg = field<double>(root, path, "alpha_deg");
  info.geometry.gamma_deg = field<double>(root, path, "gamma_deg");
  const auto rotation = field<std::vector<double>>(root, path, "lidar_R_driver");
  if (rotation.size() != 9)
    PCL_TERRAIN_THROW(InvalidInput, path << ": field 'lidar_R_driver' has " << rotation.size()
                                         << " numbers; expected 9 (row-major 3 × 3)");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      info.geometry.lidar_R_driver(r, c) = rotation[static_cast<std::size_t>(r * 3 + c)];
  info.frames = root["frames"] ? field<std::uint64_t>(root, path, "frames") : 0;
  info.dropped = root["dropped"] ? field<std::uint64_t>(root, path, "dropped") : 0;
  info.corrupt = root["corrupt"] ? field<std::uint64_t>(root, path, "corrupt") : 0;
  info.measured_rate_hz =
      root["measured_rate_hz"] ? field<double>(root, path, "measured_rate_hz") : 0.0;
  info.duration_s = root["duration_s"] ? field<double>(root, path, "duration_s") : 0.0;
  try {
    ScanGeometry check(info.geometry);
    rateCommand(info.rate_hz);
  }
  catch (const InvalidParameter& e) {
    PCL_TERRAIN_THROW(InvalidInput, path << ": " << e.message());
  }
  return info;
}

RecordingTransport::RecordingTransport(Transport::Ptr inner, std::string path)
: inner_(std::move(inner)), path_(std::move(path))
{
  if (!inner_)
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::fx6::RecordingTransport] inner transport is null");
  if (path_.empty())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::fx6::RecordingTransport] path is empty");
}

RecordingTransport::~RecordingTransport() { close(); }

void
RecordingTransport::open()
{
  if (isOpen())
    return;
  inner_->open();
  const std::string part = path_ + ".part";
  file_.open(part, std::ios::binary | std::ios::trunc);
  if (!file_) {
    inner_->close();
    PCL_TERRAIN_THROW(IoError, part << ": cannot create the recording");
  }
  std::uint8_t header[raw_stream_header_size] = {};
  std::memcpy(header, raw_stream_magic, sizeof(raw_stream_magic));
  putLittleEndian(header + 8, raw_stream_version, 4);
  file_.write(reinterpret_cast<const char*>(header), sizeof(header));
  file_open_ = true;
  bytes_recorded_ = 0;
}

void
RecordingTransport::close() noexcept
{
  inner_->close();
  if (!file_open_)
    return;
  file_open_ = false;
  file_.flush();
  const bool good = static_cast<bool>(file_);
  file_.close();
  std::error_code error;
  if (good)
    fs::rename(path_ + ".part", path_, error);
  if (!good || error)
    PCL_WARN("[pcl_terrain::fx6::RecordingTransport] %s: could not complete the recording; the "
             "data written so far is in %s.part\n",
             path_.c_str(), path_.c_str());
}

void
RecordingTransport::append(ChunkDirection direction,
                           std::uint64_t stamp_us,
                           const std::uint8_t* data,
                           std::size_t size)
{
  if (!file_open_)
    return;
  std::uint8_t header[raw_chunk_header_size] = {};
  putLittleEndian(header, stamp_us, 8);
  putLittleEndian(header + 8, size, 4);
  header[12] = static_cast<std::uint8_t>(direction);
  file_.write(reinterpret_cast<const char*>(header), sizeof(header));
  file_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!file_)
    PCL_TERRAIN_THROW(IoError, path_ << ".part: write failed (disk full?)");
  bytes_recorded_ += size;
}

void
RecordingTransport::write(const std::uint8_t* data, std::size_t size)
{
  inner_->write(data, size);
  append(ChunkDirection::to_sensor, hostNowUs(), data, size);
}

Transport::ReadResult
RecordingTransport::read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout)
{
  const ReadResult result = inner_->read(buffer, capacity, timeout);
  if (result.size > 0)
    append(ChunkDirection::from_sensor, result.host_stamp_us, buffer, result.size);
  return result;
}

ReplayTransport::ReplayTransport(std::string path, bool realtime)
: path_(std::move(path)), realtime_(realtime)
{}

void
ReplayTransport::open()
{
  if (isOpen())
    return;
  file_.open(path_, std::ios::binary);
  if (!file_)
    PCL_TERRAIN_THROW(IoError, path_ << ": cannot open the recording");
  std::uint8_t header[raw_stream_header_size] = {};
  file_.read(reinterpret_cast<char*>(header), sizeof(header));
  const auto got = static_cast<std::size_t>(file_.gcount());
  if (got < sizeof(header) || std::memcmp(header, raw_stream_magic, sizeof(raw_stream_magic)) != 0) {
    file_.close();
    PCL_TERRAIN_THROW(InvalidInput, path_ << ":0: not an FX6 raw stream (expected the magic "
                                             "bytes 'PCLTFX6R' and a 16-byte header)");
  }
  const auto version = static_cast<std::uint32_t>(getLittleEndian(header + 8, 4));
  if (version != raw_stream_version) {
    file_.close();
    PCL_TERRAIN_THROW(InvalidInput, path_ << ":8: format version " << version << "; expected "
                                          << raw_stream_version);
  }
  offset_ = raw_stream_header_size;
  chunk_.clear();
  chunk_position_ = 0;
  end_ = false;
  passing_ = true;
  first_chunk_ = true;
  have_first_stamp_ = false;
  skipped_bytes_ = 0;
  start_steady_ = std::chrono::steady_clock::now();
}

void
ReplayTransport::close() noexcept
{
  if (file_.is_open())
    file_.close();
}

void
ReplayTransport::write(const std::uint8_t*, std::size_t)
{}

bool
ReplayTransport::loadChunk()
{
  const auto start_command = encodeCommand(Command::start_ranging);
  const auto stop_command = encodeCommand(Command::stop_ranging);
  while (true) {
    std::uint8_t header[raw_chunk_header_size];
    file_.read(reinterpret_cast<char*>(header), sizeof(header));
    const auto got = static_cast<std::size_t>(file_.gcount());
    if (got == 0) {
      end_ = true;
      return false;
    }
    if (got < sizeof(header))
      PCL_TERRAIN_THROW(InvalidInput, path_ << ": chunk at byte offset " << offset_
                                            << " truncated (header " << got << " of "
                                            << sizeof(header) << " bytes)");
    const std::uint64_t stamp = getLittleEndian(header, 8);
    const auto size = static_cast<std::uint32_t>(getLittleEndian(header + 8, 4));
    const std::uint8_t direction = header[12];
    if (direction > 1 || header[13] != 0 || header[14] != 0 || header[15] != 0)
      PCL_TERRAIN_THROW(InvalidInput, path_ << ": chunk at byte offset " << offset_
                                            << ": direction byte " << unsigned{direction}
                                            << " and reserved bytes " << unsigned{header[13]}
                                            << " " << unsigned{header[14]} << " "
                                            << unsigned{header[15]}
                                            << "; expected direction 0 or 1 and zeros");
    if (size > raw_chunk_max_size)
      PCL_TERRAIN_THROW(InvalidInput, path_ << ": chunk at byte offset " << offset_ << ": size "
                                            << size << "; expected at most "
                                            << raw_chunk_max_size);
    chunk_.resize(size);
    file_.read(reinterpret_cast<char*>(chunk_.data()), size);
    const auto payload = static_cast<std::size_t>(file_.gcount());
    if (payload < size)
      PCL_TERRAIN_THROW(InvalidInput, path_ << ": chunk at byte offset " << offset_
                                            << " truncated (payload " << payload << " of "
                                            << size << " bytes)");
    offset_ += sizeof(header) + size;
    if (first_chunk_) {
      first_chunk_ = false;
      // A grabber session begins with the host's commands: follow them.
      passing_ = direction == static_cast<std::uint8_t>(ChunkDirection::from_sensor);
    }
    if (direction == static_cast<std::uint8_t>(ChunkDirection::to_sensor)) {
      if (std::equal(chunk_.begin(), chunk_.end(), start_command.begin(), start_command.end()))
        passing_ = true;
      else if (std::equal(chunk_.begin(), chunk_.end(), stop_command.begin(), stop_command.end()))
        passing_ = false;
      continue;
    }
    if (!passing_) {
      skipped_bytes_ += size;
      continue;
    }
    if (!have_first_stamp_) {
      have_first_stamp_ = true;
      first_stamp_us_ = stamp;
      start_steady_ = std::chrono::steady_clock::now();
    }
    chunk_stamp_us_ = stamp;
    chunk_position_ = 0;
    if (size > 0)
      return true;
  }
}

Transport::ReadResult
ReplayTransport::read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout)
{
  ReadResult result;
  if (!isOpen())
    PCL_TERRAIN_THROW(DeviceError, describe() << ": read on a closed recording");
  if (end_ || (chunk_position_ == chunk_.size() && !loadChunk())) {
    result.end_of_stream = true;
    return result;
  }
  if (realtime_ && chunk_stamp_us_ > first_stamp_us_) {
    auto due = start_steady_ + std::chrono::microseconds(chunk_stamp_us_ - first_stamp_us_);
    const auto now = std::chrono::steady_clock::now();
    if (due - now > max_realtime_wait) {
      // A pause in the recording (the recorder stopped, the host clock jumped) is replayed as a
      // short wait rather than slept through: the schedule of the later chunks moves with it.
      const double gap_s = std::chrono::duration<double>(due - now).count();
      PCL_WARN("[pcl_terrain::fx6::ReplayTransport] %s: a gap of %.1f s in the timestamps before byte %llu; "
               "replayed as %.1f s\n",
               path_.c_str(), gap_s, static_cast<unsigned long long>(offset_),
               std::chrono::duration<double>(max_realtime_wait).count());
      start_steady_ -= (due - now) - max_realtime_wait;
      due = now + max_realtime_wait;
      ++shortened_gaps_;
    }
    if (now < due) {
      std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(due - now, timeout));
      if (std::chrono::steady_clock::now() < due)
        return result;
    }
  }
  result.size = std::min(capacity, chunk_.size() - chunk_position_);
  std::memcpy(buffer, chunk_.data() + chunk_position_, result.size);
  chunk_position_ += result.size;
  result.host_stamp_us = chunk_stamp_us_;
  return result;
}

} // namespace pcl_terrain::fx6
