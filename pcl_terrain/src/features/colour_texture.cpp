// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/colour_texture.h>

#include <opencv2/core/softfloat.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pcl_terrain {

namespace {

// The per-frame loops below are also compiled for AVX-512 (x86-64-v4: 32 lanes of 16 bits, and 32
// vector registers where AVX2's 16 spill the riu2 loop's weights) and AVX2 (16 lanes instead of
// SSE2's 8), and the one the CPU supports is chosen at load time (GCC's function multiversioning):
// the build targets plain x86-64, and all paths do the same integer arithmetic, so give the same
// codes. The AVX-512 path paid off only once rows ran in whole blocks (block_pixels): before, a
// row's remainder beyond its last full vector ran one pixel at a time.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && __GNUC__ >= 11
#define PCL_TERRAIN_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#elif defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define PCL_TERRAIN_SIMD_CLONES __attribute__((target_clones("avx2", "default"))) // no x86-64-v4 before GCC 11
#else
#define PCL_TERRAIN_SIMD_CLONES
#endif

/** Pixels of one block of the per-frame loops, a multiple of the widest vector (64 bytes). A row is
 * coded in whole blocks, its last block ending at the row's end and overlapping the one before it,
 * so that no pixel runs in the compiler's one-pixel-at-a-time remainder loop (which took a quarter
 * of the riu2 codes' time); each output depends on its own pixel alone, so a pixel coded twice gets
 * the same value twice. */
constexpr int block_pixels = 64;

/** Start of the block of a row of `width` >= block_pixels pixels that covers x: x, or for the last
 * block, width − block_pixels. */
inline int
blockStart(int x, int width)
{
  return std::min(x, width - block_pixels);
}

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

/** Number of ones of an 8-bit value, branch-free so that a loop over a row vectorizes. */
inline std::uint8_t
onesOf(std::uint8_t v)
{
  v = static_cast<std::uint8_t>(v - ((v >> 1) & 0x55u));
  v = static_cast<std::uint8_t>((v & 0x33u) + ((v >> 2) & 0x33u));
  return static_cast<std::uint8_t>((v + (v >> 4)) & 0x0fu);
}

/** riu2 bin of an 8-bit pattern: its number of ones if it has at most two 0/1 changes around the
 * circle, else riu2_bins − 1. */
inline std::uint8_t
riu2BinOf(std::uint8_t code)
{
  const auto rotated = static_cast<std::uint8_t>((code >> 1) | (code << 7));
  // At most two changes: clearing the lowest set bit of the changes twice leaves none (cheaper
  // than counting them).
  const auto changes = static_cast<std::uint8_t>(code ^ rotated);
  const auto but_one = static_cast<std::uint8_t>(changes & static_cast<std::uint8_t>(changes - 1));
  const auto but_two = static_cast<std::uint8_t>(but_one & static_cast<std::uint8_t>(but_one - 1));
  return but_two == 0 ? onesOf(code) : std::uint8_t{riu2_bins - 1};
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

/** The a*b* histogram bin of one axis (chromaticityStatistics()). */
inline int
chromaticityBin(int value)
{
  constexpr int bin_width = 2 * chromaticity_range / chromaticity_bins;
  return (std::clamp(value, -chromaticity_range, chromaticity_range - 1) + chromaticity_range) / bin_width;
}

/** Writes chromaticityStatistics() from the integer sums of count pixels and their histogram. */
void
writeChromaticity(std::int64_t sum_a, std::int64_t sum_b, std::int64_t sum_aa, std::int64_t sum_bb,
                  const std::uint32_t* counts, int count, float* out)
{
  std::fill(out, out + chromaticity_length, 0.0f);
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

/** Chromaticity statistics (chromaticityStatistics()) of the masked pixels of a Lab image of the
 * mask's size. */
void
chromaticityOfLab(const cv::Mat& lab, const cv::Mat& mask, float* out)
{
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
      ++counts[chromaticityBin(a) * chromaticity_bins + chromaticityBin(b)];
      ++count;
    }
  }
  writeChromaticity(sum_a, sum_b, sum_aa, sum_bb, counts, count, out);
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

/** OpenCV 4's fixed-point 8-bit sRGB → Lab (imgproc, RGB2Lab_b), each table computed with
 * cv::softfloat as OpenCV computes it, so that bgrToLabChroma() gives cv::cvtColor's a*, b*. */
struct LabTables {
  static constexpr int xyz_shift = 12, gamma_shift = 3, f_shift = 15;
  static constexpr int f_size = 256 * 3 / 2 * (1 << gamma_shift);
  std::array<std::int32_t, 256> linear{};  ///< sRGB value → linear, in 1/(255 · 2^gamma_shift)
  std::array<std::int32_t, f_size> f{};    ///< f(i / (255 · 2^gamma_shift)) of Lab, in 2^-f_shift
  std::array<std::int32_t, 9> bgr_to_xyz{}; ///< rows X/Xn, Y, Z/Zn; columns B, G, R; in 2^-xyz_shift
};

LabTables
makeLabTables()
{
  using cv::softdouble;
  using cv::softfloat;
  LabTables tables;
  const softdouble threshold = softdouble(809) / softdouble(20000), low_slope = softdouble(323) / softdouble(25);
  const softdouble power = softdouble(12) / softdouble(5), offset = softdouble(11) / softdouble(200);
  const softfloat f255(255), linear_scale(255 * (1 << LabTables::gamma_shift));
  for (int i = 0; i < 256; ++i) {
    const softdouble x = softfloat(i) / f255;
    const softfloat linear = x <= threshold ? x / low_slope : cv::pow((x + offset) / (softdouble::one() + offset), power);
    tables.linear[static_cast<std::size_t>(i)] = cvRound(linear_scale * linear);
  }
  const softfloat f_step = softfloat::one() / (f255 * softfloat(1 << LabTables::gamma_shift));
  const softfloat f_scale(1 << LabTables::f_shift), t0 = softfloat(216) / softfloat(24389);
  const softfloat slope = softfloat(841) / softfloat(108), bias = softfloat(16) / softfloat(116);
  for (int i = 0; i < LabTables::f_size; ++i) {
    const softfloat t = f_step * softfloat(i);
    tables.f[static_cast<std::size_t>(i)] = cvRound(f_scale * (t < t0 ? cv::mulAdd(t, slope, bias) : cv::cbrt(t)));
  }
  // sRGB → XYZ (D65) by rows, columns R, G, B, as OpenCV's sRGB2XYZ_D65, and the D65 white.
  constexpr double rgb_to_xyz[9] = {0.412453, 0.357580, 0.180423, 0.212671, 0.715160,
                                    0.072169, 0.019334, 0.119193, 0.950227};
  constexpr double white[3] = {0.950456, 1.0, 1.088754};
  const softdouble xyz_scale(1 << LabTables::xyz_shift);
  for (int row = 0; row < 3; ++row)
    for (int rgb = 0; rgb < 3; ++rgb)
      tables.bgr_to_xyz[static_cast<std::size_t>(row * 3 + 2 - rgb)] =
          cvRound(xyz_scale * softdouble(rgb_to_xyz[row * 3 + rgb]) / softdouble(white[row]));
  return tables;
}

const LabTables&
labTables()
{
  static const LabTables tables = makeLabTables();
  return tables;
}

/** One block of at most block_pixels pixels of labChromaRow(): the table look-ups one pixel at a
 * time, then the arithmetic over the block, which vectorizes. */
[[gnu::always_inline]] inline void
labChromaBlock(const LabTables& tables, const std::uint8_t* bgr, int count, std::int8_t* a_star, std::int8_t* b_star,
               std::uint8_t* bins)
{
  constexpr int xyz_half = 1 << (LabTables::xyz_shift - 1);
  constexpr int ab_offset = (128 << LabTables::f_shift) + (1 << (LabTables::f_shift - 1));
  std::int32_t fx[block_pixels], fy[block_pixels], fz[block_pixels];
  const std::int32_t* m = tables.bgr_to_xyz.data();
  for (int i = 0; i < count; ++i) {
    const std::int32_t b = tables.linear[bgr[3 * i]], g = tables.linear[bgr[3 * i + 1]], r = tables.linear[bgr[3 * i + 2]];
    fx[i] = tables.f[static_cast<std::size_t>((b * m[0] + g * m[1] + r * m[2] + xyz_half) >> LabTables::xyz_shift)];
    fy[i] = tables.f[static_cast<std::size_t>((b * m[3] + g * m[4] + r * m[5] + xyz_half) >> LabTables::xyz_shift)];
    fz[i] = tables.f[static_cast<std::size_t>((b * m[6] + g * m[7] + r * m[8] + xyz_half) >> LabTables::xyz_shift)];
  }
  for (int i = 0; i < count; ++i) {
    const int a = (500 * (fx[i] - fy[i]) + ab_offset) >> LabTables::f_shift;
    const int b = (200 * (fy[i] - fz[i]) + ab_offset) >> LabTables::f_shift;
    a_star[i] = static_cast<std::int8_t>(std::clamp(a, 0, 255) - 128);
    b_star[i] = static_cast<std::int8_t>(std::clamp(b, 0, 255) - 128);
  }
  if (bins)
    for (int i = 0; i < count; ++i)
      bins[i] = static_cast<std::uint8_t>(chromaticityBin(a_star[i]) * chromaticity_bins + chromaticityBin(b_star[i]));
}

/** bgrToLabChroma(), and each pixel's a*b* histogram bin into bins unless it is null. */
PCL_TERRAIN_SIMD_CLONES void
labChromaRow(const std::uint8_t* bgr, int count, std::int8_t* a_star, std::int8_t* b_star, std::uint8_t* bins)
{
  const LabTables& tables = labTables();
  if (count < block_pixels) {
    labChromaBlock(tables, bgr, count, a_star, b_star, bins);
    return;
  }
  for (int x = 0; x < count; x += block_pixels) {
    const int first = blockStart(x, count);
    labChromaBlock(tables, bgr + 3 * first, block_pixels, a_star + first, b_star + first, bins ? bins + first : nullptr);
  }
}

/** A diagonal neighbour of circularBinRow(): its footprint's rows and weights. */
struct Diagonal {
  const std::uint8_t* top;
  const std::uint8_t* bottom;
  std::int16_t w00, w01, w10, w11;

  Diagonal(const cv::Mat& grey, int y, int x_first, const Tap& tap)
  : top(grey.ptr<std::uint8_t>(y + tap.dy) + x_first + tap.dx)
  , bottom(grey.ptr<std::uint8_t>(y + tap.dy + 1) + x_first + tap.dx)
  , w00(static_cast<std::int16_t>(tap.w00))
  , w01(static_cast<std::int16_t>(tap.w01))
  , w10(static_cast<std::int16_t>(tap.w10))
  , w11(static_cast<std::int16_t>(tap.w11))
  {}

  /** Bit `bit` if the neighbour of pixel x is at least the centre (scaled as patternRow() scales it).
   * The weights sum to weight_one, so Σ w (v − 128) = Σ w v − 128 weight_one: one subtraction
   * instead of four, and in 16-bit lanes, where the sum of the w v may wrap, the difference does
   * not (it fits an int16). */
  std::uint8_t
  atLeast(int x, std::int16_t scaled_centre, int bit) const
  {
    const auto sample = static_cast<std::int16_t>(w00 * top[x] + w01 * top[x + 1] + w10 * bottom[x] +
                                                  w11 * bottom[x + 1] - 128 * weight_one);
    return sample >= scaled_centre ? static_cast<std::uint8_t>(1u << bit) : std::uint8_t{0};
  }
};

/** The riu2 bins of the `width` pixels of row y from x_first at one radius, whose circles must
 * lie inside the image: the comparisons of patternRow() with the ring's taps, but all eight in
 * registers in one pass over the pixels. On a circle of 8 neighbours the four on the axes (the
 * ring's even taps) lie on pixels and are compared directly; the four diagonal ones are bilinear. */
[[gnu::always_inline]] inline void
circularBins(const cv::Mat& grey, int y, int x_first, int width, int radius, const Ring& ring,
             std::uint8_t* __restrict bins)
{
  const std::uint8_t* centre = grey.ptr<std::uint8_t>(y) + x_first;
  const std::uint8_t* above = grey.ptr<std::uint8_t>(y - radius) + x_first;
  const std::uint8_t* below = grey.ptr<std::uint8_t>(y + radius) + x_first;
  const Diagonal d1(grey, y, x_first, ring[1]), d3(grey, y, x_first, ring[3]);
  const Diagonal d5(grey, y, x_first, ring[5]), d7(grey, y, x_first, ring[7]);
  for (int x = 0; x < width; ++x) {
    const std::uint8_t c = centre[x];
    const auto scaled = static_cast<std::int16_t>((c - 128) * weight_one);
    const auto code = static_cast<std::uint8_t>(
        (centre[x + radius] >= c ? 1u : 0u) | d1.atLeast(x, scaled, 1) | (below[x] >= c ? 4u : 0u) |
        d3.atLeast(x, scaled, 3) | (centre[x - radius] >= c ? 16u : 0u) | d5.atLeast(x, scaled, 5) |
        (above[x] >= c ? 64u : 0u) | d7.atLeast(x, scaled, 7));
    bins[x] = riu2BinOf(code);
  }
}

/** circularBins() of a row: whole blocks, then the last block ending at the row's end. */
[[gnu::always_inline]] inline void
circularBinRow(const cv::Mat& grey, int y, int x_first, int width, int radius, const Ring& ring, std::uint8_t* bins)
{
  const int whole = width - width % block_pixels;
  circularBins(grey, y, x_first, whole, radius, ring, bins);
  if (whole > 0 && whole < width)
    circularBins(grey, y, x_first + width - block_pixels, block_pixels, radius, ring, bins + width - block_pixels);
  else if (whole == 0)
    circularBins(grey, y, x_first, width, radius, ring, bins); // a row shorter than a block
}

/** The riu2 codes of PixelCodeMaps (its riu2_) of row y of region: each radius's bins where the
 * circle fits, then the three bins as one number. */
PCL_TERRAIN_SIMD_CLONES void
riu2CodeRow(const cv::Mat& grey, int y, const cv::Rect& region, std::uint8_t* radius_bins, std::uint16_t* code)
{
  const auto& rings = riu2Rings();
  const int width = region.width;
  for (std::size_t r = 0; r < riu2_radii.size(); ++r) {
    const int radius = riu2_radii[r];
    std::uint8_t* bins = radius_bins + r * static_cast<std::size_t>(width);
    int x_first, x_last, y_first, y_last;
    fittingColumns(region.x, region.x + width, grey.cols, radius, x_first, x_last);
    fittingColumns(region.y, region.y + region.height, grey.rows, radius, y_first, y_last);
    if (x_first >= x_last || y < y_first || y >= y_last) {
      std::fill(bins, bins + width, std::uint8_t{riu2_bins}); // no circle fits
      continue;
    }
    std::fill(bins, bins + (x_first - region.x), std::uint8_t{riu2_bins});
    std::fill(bins + (x_last - region.x), bins + width, std::uint8_t{riu2_bins});
    circularBinRow(grey, y, x_first, x_last - x_first, radius, rings[r], bins + (x_first - region.x));
  }
  static_assert(riu2_radii.size() == 3, "three bins per code below");
  const std::uint8_t *b1 = radius_bins, *b2 = b1 + width, *b3 = b2 + width;
  for (int x = 0; x < width; ++x)
    code[x] = static_cast<std::uint16_t>((b1[x] * (riu2_bins + 1) + b2[x]) * (riu2_bins + 1) + b3[x]);
}

/** Σa*, Σb*, Σa*², Σb*² of the masked pixels of one row (mask_row null: all). */
PCL_TERRAIN_SIMD_CLONES void
maskedChromaSums(const std::int8_t* a_star, const std::int8_t* b_star, const std::uint8_t* mask_row, int width,
                 std::int64_t* sums)
{
  std::int32_t a_sum = 0, b_sum = 0, aa_sum = 0, bb_sum = 0; // |Σ| <= 128² × the row's width
  for (int x = 0; x < width; ++x) {
    const std::int32_t keep = !mask_row || mask_row[x] != 0 ? -1 : 0;
    const std::int32_t a = a_star[x] & keep, b = b_star[x] & keep;
    a_sum += a;
    b_sum += b;
    aa_sum += a * a;
    bb_sum += b * b;
  }
  sums[0] += a_sum;
  sums[1] += b_sum;
  sums[2] += aa_sum;
  sums[3] += bb_sum;
}

/** The part of a patch's mask row to count: [first, last) from its first to its last masked pixel,
 * and the row's mask there (null for a patch without mask). A cell's box holds much that is not the
 * cell, and counting it into a dump entry costs as much as counting a pixel. */
struct MaskedSpan {
  int first, last;
  const std::uint8_t* mask;

  /** The span of row `mask_row` of `width` pixels (null: all of them). */
  MaskedSpan(const std::uint8_t* mask_row, int width) : first(0), last(width), mask(nullptr)
  {
    if (!mask_row)
      return;
    // Eight pixels at a time through the part of the box outside the cell, then one at a time.
    const auto eight_unmasked = [mask_row](int x) {
      std::uint64_t eight;
      std::memcpy(&eight, mask_row + x, sizeof eight);
      return eight == 0;
    };
    while (last - first >= 8 && eight_unmasked(first))
      first += 8;
    while (first < last && mask_row[first] == 0)
      ++first;
    while (last - first >= 8 && eight_unmasked(last - 8))
      last -= 8;
    while (last > first && mask_row[last - 1] == 0)
      --last;
    mask = mask_row + first;
  }

  int
  width() const
  {
    return last - first;
  }
};

/** Tables a patch's codes are counted into: pixel x of a row into table x % ways, so that runs of
 * one code — a smooth surface, or the clamped corner bins of a saturated one — do not wait on their
 * own increments; each table with a dump entry (index `codes`) for the unmasked pixels of a span. */
template <std::size_t codes, std::size_t ways>
class InterleavedCounts {
public:
  /** Counts codes[x] of the masked pixels of a row (mask_row null: all). */
  template <typename Code>
  void
  add(const Code* row_codes, const std::uint8_t* mask_row, int width)
  {
    int x = 0;
    for (; x + static_cast<int>(ways) <= width; x += static_cast<int>(ways))
      for (std::size_t way = 0; way < ways; ++way)
        ++counts_[way][codeAt(row_codes, mask_row, x + static_cast<int>(way))];
    for (; x < width; ++x)
      ++counts_[0][codeAt(row_codes, mask_row, x)];
  }

  /** Pixels counted with code c. */
  std::uint32_t
  operator[](std::size_t c) const
  {
    std::uint32_t sum = 0;
    for (const auto& table : counts_)
      sum += table[c];
    return sum;
  }

private:
  template <typename Code>
  static std::size_t
  codeAt(const Code* row_codes, const std::uint8_t* mask_row, int x)
  {
    return !mask_row || mask_row[x] != 0 ? row_codes[x] : codes;
  }

  std::array<std::array<std::uint32_t, codes + 1>, ways> counts_{};
};

/** InterleavedCounts' tables per patch: riu2's 1332 entries are zeroed and summed per patch, so
 * two; the colour bins' 65 are cheap, and a weakly saturated surface fills few of them, so four. */
constexpr std::size_t riu2_ways = 2, chroma_ways = 4;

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
  const auto& rings = riu2Rings();
  for (std::size_t r = 0; r < riu2_radii.size(); ++r) {
    std::uint32_t patterns[256] = {};
    const int count = countPatterns<std::uint8_t, std::int16_t, 128>(grey, bounds, mask, rings[r], riu2_radii[r], patterns);
    std::uint32_t counts[riu2_bins] = {};
    for (int code = 0; code < 256; ++code)
      counts[riu2BinOf(static_cast<std::uint8_t>(code))] += patterns[code];
    writeNormalized(counts, riu2_bins, count, out + riu2_bins * r);
  }
}

void
bgrToLabChroma(const std::uint8_t* bgr, int count, std::int8_t* a_star, std::int8_t* b_star)
{
  if (count < 0)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::bgrToLabChroma] count = " << count << "; expected >= 0");
  labChromaRow(bgr, count, a_star, b_star, nullptr);
}

void
PixelCodeMaps::computeRiu2(const cv::Mat& grey, const cv::Rect& region)
{
  checkRegion("PixelCodeMaps::computeRiu2", grey, CV_8U, "8-bit grey", region, cv::Mat());
  riu2_region_ = region;
  radius_bins_.resize(riu2_radii.size() * static_cast<std::size_t>(region.width));
  riu2_.create(region.size(), CV_16U);
  for (int y = region.y; y < region.y + region.height; ++y)
    riu2CodeRow(grey, y, region, radius_bins_.data(), riu2_.ptr<std::uint16_t>(y - region.y));
}

void
PixelCodeMaps::computeChromaticity(const cv::Mat& bgr, const cv::Rect& region)
{
  checkRegion("PixelCodeMaps::computeChromaticity", bgr, CV_8UC3, "8-bit BGR", region, cv::Mat());
  lab_region_ = region;
  a_star_.create(region.size(), CV_8S);
  b_star_.create(region.size(), CV_8S);
  chroma_bin_.create(region.size(), CV_8U);
  for (int y = 0; y < region.height; ++y)
    labChromaRow(bgr.ptr<std::uint8_t>(region.y + y) + 3 * region.x, region.width, a_star_.ptr<std::int8_t>(y),
                 b_star_.ptr<std::int8_t>(y), chroma_bin_.ptr<std::uint8_t>(y));
}

void
PixelCodeMaps::riu2Histograms(const cv::Rect& bounds, const cv::Mat& mask, float* out) const
{
  checkCoded("riu2Histograms", riu2_region_, bounds, mask);
  constexpr int per_radius = riu2_bins + 1; // the bins and "outside"
  InterleavedCounts<per_radius * per_radius * per_radius, riu2_ways> counts;
  const int x0 = bounds.x - riu2_region_.x, y0 = bounds.y - riu2_region_.y;
  const bool masked = !mask.empty();
  for (int y = 0; y < bounds.height; ++y) {
    const MaskedSpan span(masked ? mask.ptr<std::uint8_t>(y) : nullptr, bounds.width);
    counts.add(riu2_.ptr<std::uint16_t>(y0 + y) + x0 + span.first, span.mask, span.width());
  }
  std::uint32_t marginals[riu2_radii.size()][per_radius] = {};
  std::size_t code = 0;
  for (int b1 = 0; b1 < per_radius; ++b1)
    for (int b2 = 0; b2 < per_radius; ++b2) {
      std::uint32_t pair = 0;
      for (int b3 = 0; b3 < per_radius; ++b3, ++code) {
        const std::uint32_t count = counts[code];
        marginals[2][b3] += count;
        pair += count;
      }
      marginals[0][b1] += pair;
      marginals[1][b2] += pair;
    }
  std::uint32_t pixels = 0;
  for (const std::uint32_t count : marginals[0])
    pixels += count;
  for (std::size_t r = 0; r < riu2_radii.size(); ++r)
    writeNormalized(marginals[r], riu2_bins, static_cast<int>(pixels - marginals[r][riu2_bins]), out + riu2_bins * r);
}

void
PixelCodeMaps::chromaticityStatistics(const cv::Rect& bounds, const cv::Mat& mask, float* out) const
{
  checkCoded("chromaticityStatistics", lab_region_, bounds, mask);
  constexpr std::size_t bins = chromaticity_bins * chromaticity_bins;
  InterleavedCounts<bins, chroma_ways> counts;
  std::int64_t sums[4] = {}; // Σa*, Σb*, Σa*², Σb*²
  const int x0 = bounds.x - lab_region_.x, y0 = bounds.y - lab_region_.y;
  const bool masked = !mask.empty();
  for (int y = 0; y < bounds.height; ++y) {
    const MaskedSpan span(masked ? mask.ptr<std::uint8_t>(y) : nullptr, bounds.width);
    const int x = x0 + span.first;
    maskedChromaSums(a_star_.ptr<std::int8_t>(y0 + y) + x, b_star_.ptr<std::int8_t>(y0 + y) + x, span.mask, span.width(), sums);
    counts.add(chroma_bin_.ptr<std::uint8_t>(y0 + y) + x, span.mask, span.width());
  }
  std::uint32_t histogram[bins];
  int count = 0;
  for (std::size_t bin = 0; bin < bins; ++bin) {
    histogram[bin] = counts[bin];
    count += static_cast<int>(histogram[bin]);
  }
  writeChromaticity(sums[0], sums[1], sums[2], sums[3], histogram, count, out);
}

} // namespace pcl_terrain

#undef PCL_TERRAIN_SIMD_CLONES // a unity build compiles the next source in the same unit
