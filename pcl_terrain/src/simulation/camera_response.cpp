// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/simulation/camera_response.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain::simulation {

double
decodeSrgb(double srgb)
{
  const double c = std::clamp(srgb, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

CameraResponse::CameraResponse(const Parameters& parameters) : parameters_(parameters)
{
  constexpr const char* where = "pcl_terrain::simulation::CameraResponse";
  if (!(parameters_.target_mean > 0.0f && parameters_.target_mean < 1.0f))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] target_mean = " << parameters_.target_mean << "; expected in (0, 1)");
  check::greater(where, "exposure", parameters_.exposure, 0.0f);
  check::atLeast(where, "max_gain", parameters_.max_gain, 1.0f);
  check::greater(where, "full_well_electrons", parameters_.full_well_electrons, 0.0f);
  check::atLeast(where, "read_noise_electrons", parameters_.read_noise_electrons, 0.0f);
  check::atLeast(where, "max_white_balance_gain", parameters_.max_white_balance_gain, 1.0f);
  // Code k + 1 begins where the curve reaches (k + 0.5) / 255, so that encode() rounds to nearest.
  for (std::size_t k = 0; k < thresholds_.size(); ++k) {
    const double code = (static_cast<double>(k) + 0.5) / 255.0;
    thresholds_[k] = static_cast<float>(parameters_.encoding == Encoding::linear ? code : decodeSrgb(code));
  }
}

Exposure
CameraResponse::autoExposure(double mean_luminance) const
{
  const double wanted = !parameters_.auto_exposure ? parameters_.exposure
                        : mean_luminance > 0.0     ? parameters_.target_mean / mean_luminance
                                                   : std::numeric_limits<double>::infinity();
  Exposure e;
  e.shutter = static_cast<float>(std::min(wanted, 1.0));
  e.gain = static_cast<float>(std::clamp(wanted / e.shutter, 1.0, static_cast<double>(parameters_.max_gain)));
  return e;
}

std::array<float, 3>
CameraResponse::whiteBalance(const std::array<double, 3>& channel_statistic) const
{
  const double green = channel_statistic[1];
  if (parameters_.white_balance == WhiteBalance::none || !(green > 0.0))
    return {1.0f, 1.0f, 1.0f};
  const double limit = parameters_.max_white_balance_gain;
  auto gain = [&](double channel) {
    return static_cast<float>(channel > 0.0 ? std::clamp(green / channel, 1.0 / limit, limit) : limit);
  };
  return {gain(channel_statistic[0]), 1.0f, gain(channel_statistic[2])};
}

float
CameraResponse::noiseSigma(const Exposure& exposure, float scene) const
{
  const float electrons = std::max(scene, 0.0f) * exposure.shutter * parameters_.full_well_electrons;
  const float read = parameters_.read_noise_electrons;
  return exposure.gain * std::sqrt(electrons + read * read) / parameters_.full_well_electrons;
}

std::uint8_t
CameraResponse::encode(float y) const
{
  // The number of thresholds ≤ y: 0 for y ≤ 0, 255 for y ≥ 1.
  return static_cast<std::uint8_t>(std::upper_bound(thresholds_.begin(), thresholds_.end(), y) - thresholds_.begin());
}

} // namespace pcl_terrain::simulation
