// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace pcl_terrain::fx6 {

namespace {

constexpr double pi = 3.14159265358979323846;

double
radians(double degrees)
{
  return degrees * pi / 180.0;
}

} // namespace

Eigen::Matrix3d
ScanGeometry::defaultLidarRDriver()
{
  Eigen::Matrix3d lidar_R_driver;
  lidar_R_driver << 0.0, 0.0, 1.0, //
      0.0, 1.0, 0.0,               //
      -1.0, 0.0, 0.0;
  return lidar_R_driver;
}

ScanGeometry::ScanGeometry(const Parameters& parameters) : parameters_(parameters)
{
  const char* where = "pcl_terrain::fx6::ScanGeometry";
  if (!(parameters.tx_ticks > 0.0) || !std::isfinite(parameters.tx_ticks))
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[" << where << "] tx_ticks = " << parameters.tx_ticks << "; expected > 0");
  if (!(parameters.ty_ticks > 0.0) || !std::isfinite(parameters.ty_ticks))
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[" << where << "] ty_ticks = " << parameters.ty_ticks << "; expected > 0");
  for (const auto& [name, value] : {std::make_pair("half_angle_x_deg", parameters.half_angle_x_deg),
                                    std::make_pair("half_angle_y_deg", parameters.half_angle_y_deg)})
    if (!(value > 0.0 && value < 45.0))
      PCL_TERRAIN_THROW(InvalidParameter,
                        "[" << where << "] " << name << " = " << value << "; expected in (0, 45)");
  for (const auto& [name, value] : {std::make_pair("alpha_deg", parameters.alpha_deg),
                                    std::make_pair("gamma_deg", parameters.gamma_deg)})
    if (!std::isfinite(value))
      PCL_TERRAIN_THROW(InvalidParameter,
                        "[" << where << "] " << name << " = " << value << "; expected a finite angle");
  const Eigen::Matrix3d& r = parameters.lidar_R_driver;
  if (!r.allFinite() || !(r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6) ||
      std::abs(r.determinant() - 1.0) > 1e-6)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] lidar_R_driver is not a proper "
                                               "rotation; expected orthonormal with determinant +1");
  cos_alpha_ = std::cos(radians(parameters.alpha_deg));
  sin_alpha_ = std::sin(radians(parameters.alpha_deg));
  cos_gamma_ = std::cos(radians(parameters.gamma_deg));
  sin_gamma_ = std::sin(radians(parameters.gamma_deg));
}

Eigen::Vector3d
ScanGeometry::directionInDriverFrame(double t_ticks, unsigned frame_index) const
{
  const double phi_x = -radians(parameters_.half_angle_x_deg) *
                       std::sin(2.0 * pi * t_ticks / (2.0 * parameters_.tx_ticks) - pi / 2.0);
  const double phi_y = radians(parameters_.half_angle_y_deg) *
                       std::sin(2.0 * pi * t_ticks / (2.0 * parameters_.ty_ticks) - pi / 2.0);
  const double nx = std::sin(phi_y) * std::cos(phi_x);
  const double ny = -std::sin(phi_x) * cos_alpha_ - std::cos(phi_x) * std::cos(phi_y) * sin_alpha_;
  const double nz = -std::sin(phi_x) * sin_alpha_ + std::cos(phi_x) * std::cos(phi_y) * cos_alpha_;
  const double k = -2.0 * (-cos_gamma_ * ny - sin_gamma_ * nz);
  const double sign = frame_index == 0 ? 1.0 : -1.0;
  return {sign * k * nx, -cos_gamma_ + k * ny, -sin_gamma_ + k * nz};
}

Eigen::Vector3f
ScanGeometry::direction(double t_ticks, unsigned frame_index) const
{
  return (parameters_.lidar_R_driver * directionInDriverFrame(t_ticks, frame_index))
      .normalized()
      .cast<float>();
}

std::vector<XyRecord>
ScanGeometry::synthesizeXyRecords(unsigned frame_index) const
{
  const double tx = parameters_.tx_ticks;
  const double ty = parameters_.ty_ticks;
  // Column 0 is on the left (+y): find which sign of the inner-axis angle points there. At
  // t = 0 the inner axis is at +A_x (cos(π t / Tx) = 1).
  const bool positive_is_left = direction(0.0, 0).y() > direction(tx, 0).y();

  std::vector<std::tuple<std::uint64_t, std::uint16_t>> timed; // (time, cell)
  timed.reserve(pixel_count);
  for (std::size_t row = 0; row < rows; ++row) {
    // Frame 1 is the return sweep of the outer axis; the driver mirrors it vertically.
    const std::size_t source_row = frame_index == 0 ? row : rows - 1 - row;
    const double v = -1.0 + 2.0 * static_cast<double>(source_row) / (rows - 1);
    const double t_row = ty / pi * std::acos(std::clamp(-v, -1.0, 1.0));
    for (std::size_t column = 0; column < columns; ++column) {
      double w = 1.0 - 2.0 * static_cast<double>(column) / (columns - 1);
      if (!positive_is_left)
        w = -w;
      const double theta = std::acos(std::clamp(w, -1.0, 1.0)) / pi; // in half-periods
      const double period = std::floor(t_row / (2.0 * tx));
      double best = 0.0;
      double best_distance = std::numeric_limits<double>::infinity();
      for (double k = period - 1.0; k <= period + 1.0; k += 1.0)
        for (const double t : {tx * (2.0 * k + theta), tx * (2.0 * k - theta)})
          if (t >= 0.0 && t <= ty && std::abs(t - t_row) < best_distance) {
            best_distance = std::abs(t - t_row);
            best = t;
          }
      timed.emplace_back(static_cast<std::uint64_t>(std::llround(best)),
                         static_cast<std::uint16_t>(row * columns + column));
    }
  }
  std::sort(timed.begin(), timed.end());
  std::vector<XyRecord> records(pixel_count);
  std::uint64_t previous = 0;
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const auto [time, cell] = timed[i];
    records[i].time_increment = static_cast<std::uint32_t>(time - previous);
    records[i].column = static_cast<std::uint8_t>(cell % columns);
    records[i].row = static_cast<std::uint8_t>(cell / columns);
    previous = time;
  }
  return records;
}

ScanPattern::ScanPattern(const ScanGeometry& geometry,
                         unsigned frame_index,
                         const std::vector<XyRecord>& records)
: frame_index_(frame_index)
{
  const char* where = "pcl_terrain::fx6::ScanPattern";
  if (frame_index > 1)
    PCL_TERRAIN_THROW(InvalidInput,
                      "[" << where << "] frame index " << frame_index << "; expected 0 or 1");
  if (records.size() != pixel_count)
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] " << records.size()
                                        << " XY records; expected " << pixel_count);
  std::vector<bool> seen(pixel_count, false);
  cells_.resize(pixel_count);
  directions_.resize(pixel_count);
  times_.resize(pixel_count);
  std::uint64_t time = 0;
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const XyRecord& record = records[i];
    if (record.column >= columns || record.row >= rows)
      PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] XY record " << i << ": column "
                                          << unsigned{record.column} << ", row "
                                          << unsigned{record.row} << "; expected column < "
                                          << columns << " and row < " << rows);
    const std::size_t cell = std::size_t{record.row} * columns + record.column;
    if (seen[cell])
      PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] XY record " << i << ": cell (column "
                                          << unsigned{record.column} << ", row "
                                          << unsigned{record.row}
                                          << ") occurs twice; expected every cell once");
    seen[cell] = true;
    time += record.time_increment;
    cells_[i] = static_cast<std::uint16_t>(cell);
    times_[i] = time;
    directions_[i] = geometry.direction(static_cast<double>(time), frame_index);
  }
}

void
FrameConverter::setPattern(const ScanPattern& pattern)
{
  patterns_[pattern.frameIndex()] = std::make_shared<const ScanPattern>(pattern);
}

void
FrameConverter::clear() noexcept
{
  patterns_[0].reset();
  patterns_[1].reset();
}

bool
FrameConverter::convert(const MessageView& message,
                        pcl::PointCloud<pcl::PointXYZI>& cloud,
                        Images* images) const
{
  if (message.type != MessageType::ranging_data || message.payload_size != data_payload_size)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::fx6::FrameConverter::convert] message type 0x"
                                        << std::hex << unsigned(message.type)
                                        << "; expected a ranging message (0x85)");
  const unsigned frame_index = message.frameIndex();
  if (frame_index > 1)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::fx6::FrameConverter::convert] frame index "
                                        << frame_index << "; expected 0 or 1");
  if (!hasPattern(frame_index))
    return false;
  const ScanPattern& pattern = *patterns_[frame_index];

  cloud.resize(columns, rows); // width, height: organized
  cloud.header.stamp = message.host_stamp_us;
  cloud.sensor_origin_ = Eigen::Vector4f(0.0f, 0.0f, 0.0f, 1.0f);
  cloud.sensor_orientation_ = Eigen::Quaternionf::Identity();
  if (images) {
    images->range_m.resize(rows, columns);
    images->intensity.resize(rows, columns);
    images->stamp_us = message.host_stamp_us;
    images->frame_index = frame_index;
    images->sensor_timestamp = message.sensorTimestamp();
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  bool dense = true;
  const std::uint16_t* cells = pattern.cells().data();
  const Eigen::Vector3f* directions = pattern.directions().data();
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const RangingRecord record = decodeRangingRecord(message.payload + i * record_size);
    pcl::PointXYZI& point = cloud.points[cells[i]];
    float range = nan;
    if (record.range != 0 && record.intensity != 0) {
      range = static_cast<float>(record.range) * range_unit_m;
      point.x = directions[i].x() * range;
      point.y = directions[i].y() * range;
      point.z = directions[i].z() * range;
      point.intensity = static_cast<float>(record.intensity) * intensity_scale;
    }
    else {
      point.x = point.y = point.z = nan;
      point.intensity = 0.0f;
      dense = false;
    }
    if (images) {
      images->range_m.data()[cells[i]] = range;
      images->intensity.data()[cells[i]] = point.intensity;
    }
  }
  cloud.is_dense = dense;
  return true;
}

} // namespace pcl_terrain::fx6
