// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/colour_texture.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pcl_terrain {

namespace {

void
checkRegion(const char* where, const cv::Mat& image, int type, const char* expected, const cv::Rect& bounds, const cv::Mat& mask)
{
  if (image.type() != type)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::" << where << "] image type " << image.type() << "; expected " << expected);
  if (bounds.empty() || (bounds & cv::Rect(0, 0, image.cols, image.rows)) != bounds)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::" << where << "] region " << bounds << " is not inside the " << image.cols
                                                     << " × " << image.rows << " image");
  if (!mask.empty() && (mask.size() != bounds.size() || mask.type() != CV_8U))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::" << where << "] mask of " << mask.cols << " × " << mask.rows
                                                     << " px; expected CV_8U of the region's " << bounds.width << " × "
                                                     << bounds.height);
}

/** One neighbour of a circular pattern: the top-left pixel (dx, dy) of its 2 × 2 bilinear
 * footprint relative to the centre, and the footprint's weights in 1/256 (1/16 per axis: a
 * weighted sum of 8-bit values less 128 fits a signed 16-bit integer, so that the loops below
 * run 8 pixels per SSE2 instruction). */
struct Tap {
  int dx, dy;
  std::int32_t w00, w01, w10, w11; // (dx, dy), (dx + 1, dy), (dx, dy + 1), (dx + 1, dy + 1)
};
constexpr int axis_one = 16;
constexpr std::int32_t weight_one = axis_one * axis_one;
using Ring = std::array<Tap, 8>;

/** Footprint of a neighbour at (x, y), |x|, |y| <= radius, kept within [−radius, radius]. */
void
axisWeights(double position, int radius, int& first, std::int32_t& w0, std::int32_t& w1)
{
  const double snapped = std::abs(position - std::round(position)) < 1e-9 ? std::round(position) : position;
  first = static_cast<int>(std::floor(snapped));
  w1 = static_cast<std::int32_t>(std::lround(axis_one * (snapped - first)));
  if (first + 1 > radius) { // an integer position on the border: use it as the footprint's right end
    first = radius - 1;
    w1 = axis_one;
  }
  w0 = axis_one - w1;
}

Tap
tapAt(double x, double y, int radius)
{
  Tap tap{};
  std::int32_t x0, x1, y0, y1;
  axisWeights(x, radius, tap.dx, x0, x1);
  axisWeights(y, radius, tap.dy, y0, y1);
  tap.w00 = x0 * y0;
  tap.w01 = x1 * y0;
  tap.w10 = x0 * y1;
  tap.w11 = x1 * y1;
  return tap;
}

/** The 8 neighbours at angles 2πi/8 from the right, clockwise on screen (y down). */
Ring
circularRing(int radius)
{
  Ring ring;
  for (int i = 0; i < 8; ++i) {
    const double angle = 2.0 * M_PI * i / 8.0;
    ring[static_cast<std::size_t>(i)] = tapAt(radius * std::cos(angle), radius * std::sin(angle), radius);
  }
  return ring;
}

/** The 8 pixels around the centre in lbpHistogram()'s order (Eq. 2.4). */
Ring
squareRing()
{
  constexpr int offsets[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  Ring ring;
  for (int i = 0; i < 8; ++i)
    ring[static_cast<std::size_t>(i)] = tapAt(offsets[i][0], offsets[i][1], 1);
  return ring;
}

/** Counts the 8-bit patterns (bit i = neighbour i >= centre) of the masked pixels of bounds whose
 * footprint lies inside the image into counts[256]; returns the pixels counted. Row by row, one
 * neighbour at a time, so that the inner loops vectorize. Values are compared less `offset`, which
 * changes no comparison, and Sample holds weight_one × any value of T less offset. */
template <typename T, typename Sample, int offset>
int
countPatterns(const cv::Mat& channel, const cv::Rect& bounds, const cv::Mat& mask, const Ring& ring, int radius,
              std::uint32_t* counts)
{
  const int x_first = std::max(bounds.x, radius), x_last = std::min(bounds.x + bounds.width, channel.cols - radius);
  const int y_first = std::max(bounds.y, radius), y_last = std::min(bounds.y + bounds.height, channel.rows - radius);
  if (x_first >= x_last || y_first >= y_last)
    return 0;
  const int width = x_last - x_first;
  std::vector<Sample> centre(static_cast<std::size_t>(width)), scaled_centre(static_cast<std::size_t>(width));
  std::vector<std::uint8_t> code(static_cast<std::size_t>(width));
  int count = 0;
  for (int y = y_first; y < y_last; ++y) {
    const T* c = channel.ptr<T>(y) + x_first;
    for (int x = 0; x < width; ++x) {
      centre[static_cast<std::size_t>(x)] = static_cast<Sample>(c[x]);
      scaled_centre[static_cast<std::size_t>(x)] = static_cast<Sample>((c[x] - offset) * weight_one);
    }
    std::fill(code.begin(), code.end(), std::uint8_t{0});
    for (int i = 0; i < 8; ++i) {
      const Tap& tap = ring[static_cast<std::size_t>(i)];
      const T* top = channel.ptr<T>(y + tap.dy) + x_first + tap.dx;
      const T* bottom = channel.ptr<T>(y + tap.dy + 1) + x_first + tap.dx;
      const auto bit = static_cast<std::uint8_t>(1u << i);
      const Sample* centre_row = centre.data();
      const Sample* scaled_row = scaled_centre.data();
      std::uint8_t* code_row = code.data();
      if (tap.w00 == weight_one || tap.w01 == weight_one || tap.w10 == weight_one || tap.w11 == weight_one) {
        // A pixel position: compare directly.
        const T* p = tap.w00 == weight_one ? top : tap.w01 == weight_one ? top + 1 : tap.w10 == weight_one ? bottom : bottom + 1;
        for (int x = 0; x < width; ++x)
          code_row[x] |= p[x] >= centre_row[x] ? bit : std::uint8_t{0};
      }
      else {
        const auto w00 = static_cast<Sample>(tap.w00), w01 = static_cast<Sample>(tap.w01);
        const auto w10 = static_cast<Sample>(tap.w10), w11 = static_cast<Sample>(tap.w11);
        for (int x = 0; x < width; ++x) {
          const auto sample = static_cast<Sample>(w00 * (top[x] - offset) + w01 * (top[x + 1] - offset) +
                                                  w10 * (bottom[x] - offset) + w11 * (bottom[x + 1] - offset));
          code_row[x] |= sample >= scaled_row[x] ? bit : std::uint8_t{0};
        }
      }
    }
    const std::uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y - bounds.y) + (x_first - bounds.x);
    for (int x = 0; x < width; ++x)
      if (!mask_row || mask_row[x] != 0) {
        ++counts[code[static_cast<std::size_t>(x)]];
        ++count;
      }
  }
  return count;
}

void
writeNormalized(const std::uint32_t* counts, int bins, int count, float* out)
{
  const float scale = count > 0 ? 1.0f / static_cast<float>(count) : 0.0f;
  for (int i = 0; i < bins; ++i)
    out[i] = static_cast<float>(counts[i]) * scale;
}

/** riu2 bin of each 8-bit pattern. */
std::array<std::uint8_t, 256>
riu2Bins()
{
  std::array<std::uint8_t, 256> bins{};
  for (unsigned code = 0; code < 256; ++code) {
    const unsigned rotated = ((code >> 1) | (code << 7)) & 0xffu;
    const auto changes = std::bitset<8>(code ^ rotated).count();
    bins[code] = static_cast<std::uint8_t>(changes <= 2 ? std::bitset<8>(code).count() : riu2_bins - 1);
  }
  return bins;
}

} // namespace

void
chromaticityStatistics(const cv::Mat& bgr, const cv::Rect& bounds, const cv::Mat& mask, float* out)
{
  checkRegion("chromaticityStatistics", bgr, CV_8UC3, "8-bit BGR", bounds, mask);
  std::fill(out, out + chromaticity_length, 0.0f);
  cv::Mat lab;
  cv::cvtColor(bgr(bounds), lab, cv::COLOR_BGR2Lab);
  constexpr int bin_width = 2 * chromaticity_range / chromaticity_bins;
  const auto bin = [](int value) {
    return (std::clamp(value, -chromaticity_range, chromaticity_range - 1) + chromaticity_range) / bin_width;
  };
  std::int64_t sum_a = 0, sum_b = 0, sum_aa = 0, sum_bb = 0;
  std::uint32_t counts[chromaticity_bins * chromaticity_bins] = {};
  int count = 0;
  for (int y = 0; y < bounds.height; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    const std::uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < bounds.width; ++x) {
      if (mask_row && mask_row[x] == 0)
        continue;
      const int a = row[x][1] - 128, b = row[x][2] - 128;
      sum_a += a;
      sum_b += b;
      sum_aa += a * a;
      sum_bb += b * b;
      ++counts[bin(a) * chromaticity_bins + bin(b)];
      ++count;
    }
  }
  if (count == 0)
    return;
  const double n = count;
  const double mean_a = sum_a / n, mean_b = sum_b / n;
  out[0] = static_cast<float>(mean_a);
  out[1] = static_cast<float>(std::sqrt(std::max(0.0, sum_aa / n - mean_a * mean_a)));
  out[2] = static_cast<float>(mean_b);
  out[3] = static_cast<float>(std::sqrt(std::max(0.0, sum_bb / n - mean_b * mean_b)));
  writeNormalized(counts, chromaticity_bins * chromaticity_bins, count, out + 4);
}

void
opponentLbpHistograms(const cv::Mat& bgr, const cv::Rect& bounds, const cv::Mat& mask, float* out)
{
  checkRegion("opponentLbpHistograms", bgr, CV_8UC3, "8-bit BGR", bounds, mask);
  // The region with its one-pixel ring of neighbours, as far as the image reaches.
  const cv::Rect region = cv::Rect(bounds.x - 1, bounds.y - 1, bounds.width + 2, bounds.height + 2) &
                          cv::Rect(0, 0, bgr.cols, bgr.rows);
  std::array<cv::Mat, 3> opponent;
  for (auto& channel : opponent)
    channel.create(region.size(), CV_16S);
  for (int y = 0; y < region.height; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(region.y + y) + region.x;
    std::int16_t* o1 = opponent[0].ptr<std::int16_t>(y);
    std::int16_t* o2 = opponent[1].ptr<std::int16_t>(y);
    std::int16_t* o3 = opponent[2].ptr<std::int16_t>(y);
    for (int x = 0; x < region.width; ++x) {
      const int b = row[x][0], g = row[x][1], r = row[x][2];
      o1[x] = static_cast<std::int16_t>(r - g);
      o2[x] = static_cast<std::int16_t>(r + g - 2 * b);
      o3[x] = static_cast<std::int16_t>(r + g + b);
    }
  }
  // In region coordinates: a pixel at the image border stays without its outer neighbours.
  const cv::Rect inner(bounds.x - region.x, bounds.y - region.y, bounds.width, bounds.height);
  static const Ring ring = squareRing();
  for (std::size_t c = 0; c < opponent.size(); ++c) {
    std::uint32_t counts[256] = {};
    const int count = countPatterns<std::int16_t, std::int32_t, 0>(opponent[c], inner, mask, ring, 1, counts);
    writeNormalized(counts, 256, count, out + 256 * c);
  }
}

void
multiRadiusRiu2Histograms(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask, float* out)
{
  checkRegion("multiRadiusRiu2Histograms", grey, CV_8U, "8-bit grey", bounds, mask);
  static const std::array<std::uint8_t, 256> bins = riu2Bins();
  static const std::array<Ring, riu2_radii.size()> rings = [] {
    std::array<Ring, riu2_radii.size()> all;
    for (std::size_t r = 0; r < riu2_radii.size(); ++r)
      all[r] = circularRing(riu2_radii[r]);
    return all;
  }();
  for (std::size_t r = 0; r < riu2_radii.size(); ++r) {
    std::uint32_t patterns[256] = {};
    const int count = countPatterns<std::uint8_t, std::int16_t, 128>(grey, bounds, mask, rings[r], riu2_radii[r], patterns);
    std::uint32_t counts[riu2_bins] = {};
    for (int code = 0; code < 256; ++code)
      counts[bins[static_cast<std::size_t>(code)]] += patterns[code];
    writeNormalized(counts, riu2_bins, count, out + riu2_bins * r);
  }
}

} // namespace pcl_terrain
