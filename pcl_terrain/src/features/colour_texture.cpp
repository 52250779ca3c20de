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

/** The 8-bit patterns (bit i = neighbour i >= centre) of the `width` pixels of row y from x_first
 * into code; their footprints must lie inside the channel. One neighbour at a time over the row, so
 * that the inner loops vectorize. Values are compared less `offset`, which changes no comparison,
 * and Sample holds weight_one × any value of T less offset. centre and scaled_centre: scratch of
 * `width` values. */
template <typename T, typename Sample, int offset>
void
patternRow(const cv::Mat& channel, int y, int x_first, int width, const Ring& ring, Sample* centre, Sample* scaled_centre,
           std::uint8_t* code)
{
  const T* c = channel.ptr<T>(y) + x_first;
  for (int x = 0; x < width; ++x) {
    centre[x] = static_cast<Sample>(c[x]);
    scaled_centre[x] = static_cast<Sample>((c[x] - offset) * weight_one);
  }
  std::fill(code, code + width, std::uint8_t{0});
  for (int i = 0; i < 8; ++i) {
    const Tap& tap = ring[static_cast<std::size_t>(i)];
    const T* top = channel.ptr<T>(y + tap.dy) + x_first + tap.dx;
    const T* bottom = channel.ptr<T>(y + tap.dy + 1) + x_first + tap.dx;
    const auto bit = static_cast<std::uint8_t>(1u << i);
    if (tap.w00 == weight_one || tap.w01 == weight_one || tap.w10 == weight_one || tap.w11 == weight_one) {
      // A pixel position: compare directly.
      const T* p = tap.w00 == weight_one ? top : tap.w01 == weight_one ? top + 1 : tap.w10 == weight_one ? bottom : bottom + 1;
      for (int x = 0; x < width; ++x)
        code[x] |= p[x] >= centre[x] ? bit : std::uint8_t{0};
    }
    else {
      const auto w00 = static_cast<Sample>(tap.w00), w01 = static_cast<Sample>(tap.w01);
      const auto w10 = static_cast<Sample>(tap.w10), w11 = static_cast<Sample>(tap.w11);
      for (int x = 0; x < width; ++x) {
        const auto sample = static_cast<Sample>(w00 * (top[x] - offset) + w01 * (top[x + 1] - offset) +
                                                w10 * (bottom[x] - offset) + w11 * (bottom[x + 1] - offset));
        code[x] |= sample >= scaled_centre[x] ? bit : std::uint8_t{0};
      }
    }
  }
}

/** The columns [first, last) of a row of `cols` pixels whose circle of `radius` fits, clipped to
 * [x0, x1); empty when first >= last. */
void
fittingColumns(int x0, int x1, int cols, int radius, int& first, int& last)
{
  first = std::max(x0, radius);
  last = std::min(x1, cols - radius);
}

/** Counts the patterns of the masked pixels of bounds whose footprint lies inside the image into
 * counts[256]; returns the pixels counted. */
template <typename T, typename Sample, int offset>
int
countPatterns(const cv::Mat& channel, const cv::Rect& bounds, const cv::Mat& mask, const Ring& ring, int radius,
              std::uint32_t* counts)
{
  int x_first, x_last, y_first, y_last;
  fittingColumns(bounds.x, bounds.x + bounds.width, channel.cols, radius, x_first, x_last);
  fittingColumns(bounds.y, bounds.y + bounds.height, channel.rows, radius, y_first, y_last);
  if (x_first >= x_last || y_first >= y_last)
    return 0;
  const auto width = static_cast<std::size_t>(x_last - x_first);
  std::vector<Sample> centre(width), scaled_centre(width);
  std::vector<std::uint8_t> code(width);
  int count = 0;
  for (int y = y_first; y < y_last; ++y) {
    patternRow<T, Sample, offset>(channel, y, x_first, static_cast<int>(width), ring, centre.data(), scaled_centre.data(),
                                  code.data());
    const std::uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y - bounds.y) + (x_first - bounds.x);
    for (std::size_t x = 0; x < width; ++x)
      if (!mask_row || mask_row[x] != 0) {
        ++counts[code[x]];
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
makeRiu2Bins()
{
  std::array<std::uint8_t, 256> bins{};
  for (unsigned code = 0; code < 256; ++code) {
    const unsigned rotated = ((code >> 1) | (code << 7)) & 0xffu;
    const auto changes = std::bitset<8>(code ^ rotated).count();
    bins[code] = static_cast<std::uint8_t>(changes <= 2 ? std::bitset<8>(code).count() : riu2_bins - 1);
  }
  return bins;
}

const std::array<std::uint8_t, 256>&
riu2Bins()
{
  static const std::array<std::uint8_t, 256> bins = makeRiu2Bins();
  return bins;
}

const std::array<Ring, riu2_radii.size()>&
riu2Rings()
{
  static const std::array<Ring, riu2_radii.size()> rings = [] {
    std::array<Ring, riu2_radii.size()> all;
    for (std::size_t r = 0; r < riu2_radii.size(); ++r)
      all[r] = circularRing(riu2_radii[r]);
    return all;
  }();
  return rings;
}

/** Chromaticity statistics (chromaticityStatistics()) of the masked pixels of a Lab image of the
 * mask's size. */
void
chromaticityOfLab(const cv::Mat& lab, const cv::Mat& mask, float* out)
{
  std::fill(out, out + chromaticity_length, 0.0f);
  constexpr int bin_width = 2 * chromaticity_range / chromaticity_bins;
  const auto bin = [](int value) {
    return (std::clamp(value, -chromaticity_range, chromaticity_range - 1) + chromaticity_range) / bin_width;
  };
  std::int64_t sum_a = 0, sum_b = 0, sum_aa = 0, sum_bb = 0;
  std::uint32_t counts[chromaticity_bins * chromaticity_bins] = {};
  int count = 0;
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    const std::uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < lab.cols; ++x) {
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

/** Throws unless bounds lies in the coded region and mask matches it. */
void
checkCoded(const char* where, const cv::Rect& region, const cv::Rect& bounds, const cv::Mat& mask)
{
  if (bounds.empty() || (bounds & region) != bounds)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::PixelCodeMaps::" << where << "] region " << bounds
                                                                     << " is not inside the coded region " << region);
  if (!mask.empty() && (mask.size() != bounds.size() || mask.type() != CV_8U))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::PixelCodeMaps::" << where << "] mask of " << mask.cols << " × "
                                                                     << mask.rows << " px; expected CV_8U of the region's "
                                                                     << bounds.width << " × " << bounds.height);
}

} // namespace

void
chromaticityStatistics(const cv::Mat& bgr, const cv::Rect& bounds, const cv::Mat& mask, float* out)
{
  checkRegion("chromaticityStatistics", bgr, CV_8UC3, "8-bit BGR", bounds, mask);
  cv::Mat lab;
  cv::cvtColor(bgr(bounds), lab, cv::COLOR_BGR2Lab);
  chromaticityOfLab(lab, mask, out);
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
  const auto& bins = riu2Bins();
  const auto& rings = riu2Rings();
  for (std::size_t r = 0; r < riu2_radii.size(); ++r) {
    std::uint32_t patterns[256] = {};
    const int count = countPatterns<std::uint8_t, std::int16_t, 128>(grey, bounds, mask, rings[r], riu2_radii[r], patterns);
    std::uint32_t counts[riu2_bins] = {};
    for (int code = 0; code < 256; ++code)
      counts[bins[static_cast<std::size_t>(code)]] += patterns[code];
    writeNormalized(counts, riu2_bins, count, out + riu2_bins * r);
  }
}

void
PixelCodeMaps::computeRiu2(const cv::Mat& grey, const cv::Rect& region)
{
  checkRegion("PixelCodeMaps::computeRiu2", grey, CV_8U, "8-bit grey", region, cv::Mat());
  riu2_region_ = region;
  const auto width = static_cast<std::size_t>(region.width);
  centre_.resize(width);
  scaled_centre_.resize(width);
  code_.resize(width);
  const auto& bins = riu2Bins();
  const auto& rings = riu2Rings();
  for (std::size_t r = 0; r < riu2_radii.size(); ++r) {
    const int radius = riu2_radii[r];
    cv::Mat& map = riu2_[r];
    map.create(region.size(), CV_8U);
    int x_first, x_last, y_first, y_last;
    fittingColumns(region.x, region.x + region.width, grey.cols, radius, x_first, x_last);
    fittingColumns(region.y, region.y + region.height, grey.rows, radius, y_first, y_last);
    const int fitting = std::max(0, x_last - x_first);
    for (int y = region.y; y < region.y + region.height; ++y) {
      std::uint8_t* row = map.ptr<std::uint8_t>(y - region.y);
      if (fitting == 0 || y < y_first || y >= y_last) {
        std::fill(row, row + region.width, std::uint8_t{riu2_bins}); // no circle fits
        continue;
      }
      std::fill(row, row + (x_first - region.x), std::uint8_t{riu2_bins});
      std::fill(row + (x_last - region.x), row + region.width, std::uint8_t{riu2_bins});
      patternRow<std::uint8_t, std::int16_t, 128>(grey, y, x_first, fitting, rings[r], centre_.data(), scaled_centre_.data(),
                                                  code_.data());
      row += x_first - region.x;
      for (int x = 0; x < fitting; ++x)
        row[x] = bins[code_[static_cast<std::size_t>(x)]];
    }
  }
}

void
PixelCodeMaps::computeChromaticity(const cv::Mat& bgr, const cv::Rect& region)
{
  checkRegion("PixelCodeMaps::computeChromaticity", bgr, CV_8UC3, "8-bit BGR", region, cv::Mat());
  lab_region_ = region;
  cv::cvtColor(bgr(region), lab_, cv::COLOR_BGR2Lab);
}

void
PixelCodeMaps::riu2Histograms(const cv::Rect& bounds, const cv::Mat& mask, float* out) const
{
  checkCoded("riu2Histograms", riu2_region_, bounds, mask);
  static_assert(riu2_radii.size() == 3, "one code row per radius below");
  constexpr int outside = riu2_bins;
  std::uint32_t counts[riu2_radii.size()][riu2_bins + 1] = {};
  int pixels = 0;
  const int x0 = bounds.x - riu2_region_.x, y0 = bounds.y - riu2_region_.y;
  for (int y = 0; y < bounds.height; ++y) {
    const std::uint8_t* r1 = riu2_[0].ptr<std::uint8_t>(y0 + y) + x0;
    const std::uint8_t* r2 = riu2_[1].ptr<std::uint8_t>(y0 + y) + x0;
    const std::uint8_t* r3 = riu2_[2].ptr<std::uint8_t>(y0 + y) + x0;
    const std::uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < bounds.width; ++x)
      if (!mask_row || mask_row[x] != 0) {
        ++counts[0][r1[x]];
        ++counts[1][r2[x]];
        ++counts[2][r3[x]];
        ++pixels;
      }
  }
  for (std::size_t r = 0; r < riu2_radii.size(); ++r)
    writeNormalized(counts[r], riu2_bins, pixels - static_cast<int>(counts[r][outside]), out + riu2_bins * r);
}

void
PixelCodeMaps::chromaticityStatistics(const cv::Rect& bounds, const cv::Mat& mask, float* out) const
{
  checkCoded("chromaticityStatistics", lab_region_, bounds, mask);
  chromaticityOfLab(lab_(bounds - lab_region_.tl()), mask, out);
}

} // namespace pcl_terrain
