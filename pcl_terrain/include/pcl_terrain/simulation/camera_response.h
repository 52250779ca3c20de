// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstdint>

namespace pcl_terrain::simulation {

/** \brief A frame's exposure: shutter (relative to the longest, ≤ 1), gain (≥ 1) and white-balance gains.
 * \ingroup simulation */
struct Exposure {
  float shutter{1.0f}; ///< fraction of the longest shutter, (0, 1]
  float gain{1.0f};    ///< analogue gain, [1, max_gain]
  /// per-channel gains R, G, B applied after the sensor (green 1; all 1 without white balance)
  std::array<float, 3> white_balance{1.0f, 1.0f, 1.0f};

  /** \brief T = shutter · gain. */
  float
  total() const noexcept
  {
    return shutter * gain;
  }
};

/** \brief How the simulated colour camera turns the light on its sensor into 8-bit pixels: auto
 * exposure (shutter, then gain), sensor noise (shot + read, amplified by the gain) and the output
 * encoding (`camera` of a world file).
 * \details The dissertation's AVT Marlin F-046C runs with auto shutter, auto gain and auto white
 * balance enabled (§3.2.1: "We enable all three auto functions"), because the light changes by
 * orders of magnitude between the settings of §4.6. The scene value E of a pixel (linear RGB from
 * CameraRenderer's lighting) is the fraction of the sensor's full well that the pixel collects at
 * the longest shutter and unit gain.
 * An exposure T (auto: T = target_mean / mean luminance of the frame at T = 1, BT.709 weights;
 * else the fixed `exposure`) is split as a camera does it: the shutter first, up to its longest
 * (s = min(T, 1)), then the gain (g = clamp(T / s, 1, max_gain)). A pixel then holds
 * e = E · s · full_well electrons, with shot noise √e and read noise r electrons; the output is
 * \code
 *   y = g · (e + N(0, e + r²)) / full_well        (per channel, clamped to [0, 1])
 * \endcode
 * encoded as 8 bits, linearly (round(255 y)) or with the sRGB curve (IEC 61966-2-1) as a colour
 * camera's output is. Auto white balance (optional, off by default) scales the channels after the
 * sensor, noise included, by gains w = (S_G / S_R, 1, S_G / S_B) of a per-frame statistic S of the
 * scene: the channel means (grey world: the frame's average is taken for grey) or the channel
 * maxima (white patch: its brightest value per channel is taken for white), each gain held to
 * [1 / max_white_balance_gain, max_white_balance_gain]; the auto exposure then meters the
 * balanced frame. Without a `camera` block CameraRenderer keeps its linear camera with the
 * lighting's own output noise (docs/simulation.md), so older worlds render unchanged.
 * \code
 * simulation::CameraResponse response;              // sRGB, auto exposure to a mean of 0.18
 * const simulation::Exposure exposure = response.autoExposure(0.02);   // a night frame
 * const std::uint8_t pixel = response.encode(exposure.total() * 0.02f);
 * \endcode
 * \ingroup simulation
 */
class CameraResponse {
public:
  /** \brief The output curve. */
  enum class Encoding : std::uint8_t {
    linear, ///< round(255 y)
    srgb    ///< the sRGB transfer curve (IEC 61966-2-1), as colour cameras deliver
  };

  /** \brief How the white balance is found per frame. */
  enum class WhiteBalance : std::uint8_t {
    none,       ///< no white balance (gains 1): the light's colour cast stays in the image
    grey_world, ///< the frame's channel means are made equal (the average scene is grey)
    white_patch ///< the frame's channel maxima are made equal (the brightest value is white)
  };

  /** \brief The camera's settings. */
  struct Parameters {
    Encoding encoding{Encoding::srgb};   ///< `response`: linear or srgb
    bool auto_exposure{true};            ///< whether each frame is exposed to target_mean
    float target_mean{0.18f};            ///< auto exposure: mean linear luminance aimed at, (0, 1) (18 % grey)
    float exposure{1.0f};                ///< without auto exposure: the fixed exposure T, > 0
    float max_gain{16.0f};               ///< gain limit (16 = 24 dB), ≥ 1
    float full_well_electrons{20000.0f}; ///< electrons at E = 1 (longest shutter, unit gain), > 0
    float read_noise_electrons{12.0f};   ///< read noise, electrons, ≥ 0
    WhiteBalance white_balance{WhiteBalance::none}; ///< auto white balance, off by default
    float max_white_balance_gain{4.0f};  ///< limit of a channel's white-balance gain and of its inverse, ≥ 1
  };

  /** \brief The default Parameters. */
  CameraResponse() : CameraResponse(Parameters{}) {}

  /** \brief A camera of `parameters`.
   * \throws InvalidParameter for target_mean outside (0, 1), exposure ≤ 0, max_gain < 1,
   * full_well_electrons ≤ 0, read_noise_electrons < 0 or max_white_balance_gain < 1 */
  explicit CameraResponse(const Parameters& parameters);

  /** \brief The exposure of a frame whose mean linear luminance at T = 1 is `mean_luminance`:
   * the fixed one without auto exposure; a black frame gets the longest shutter and max_gain. */
  Exposure
  autoExposure(double mean_luminance) const;

  /** \brief The white-balance gains (R, G, B) of a frame whose statistic at T = 1 is
   * `channel_statistic` (R, G, B): the channel means for grey_world, the channel maxima for
   * white_patch.
   * \return (S_G / S_R, 1, S_G / S_B), each held to [1 / max_white_balance_gain,
   * max_white_balance_gain] (a channel of 0 gets the upper limit); (1, 1, 1) without white
   * balance or when S_G is 0 (a black frame has no colour to balance). */
  std::array<float, 3>
  whiteBalance(const std::array<double, 3>& channel_statistic) const;

  /** \brief The noise's standard deviation in output units (y) of a pixel of scene value `scene`. */
  float
  noiseSigma(const Exposure& exposure, float scene) const;

  /** \brief The 8-bit code of output value `y` (clamped to [0, 1]), rounded to the nearest code
   * of the encoding. */
  std::uint8_t
  encode(float y) const;

  /** \brief The parameters. */
  const Parameters&
  parameters() const noexcept
  {
    return parameters_;
  }

private:
  Parameters parameters_;
  std::array<float, 255> thresholds_{}; // the y at which code k + 1 begins
};

/** \brief sRGB value → linear light, both in [0, 1] (IEC 61966-2-1; clamped).
 * \ingroup simulation */
double
decodeSrgb(double srgb);

} // namespace pcl_terrain::simulation
