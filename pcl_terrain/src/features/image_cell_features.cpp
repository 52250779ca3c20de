// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/features/colour_texture.h>
#include <pcl_terrain/features/ground_view.h>
#include <pcl_terrain/features/image_cell_features.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

void
CellPatchParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::CellPatchParameters";
  check::atLeast(where, prefix + "min_pixels", min_pixels, 1);
  check::atLeast(where, prefix + "min_side", min_side, 1);
  check::inRange(where, prefix + "edge_samples", edge_samples, 1, 64);
}

void
ImageFeatureParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::ImageFeatureParameters";
  check::inRange(where, prefix + "ltp_threshold", ltp_threshold, 0, 255);
  check::inRange(where, prefix + "tsurf_scale", tsurf_scale, 0.5f, 1000.0f);
  check::inRange(where, prefix + "ground_resolution_mm", ground_resolution_mm, 0.5f, 100.0f);
}

CellPatch
rasterizePolygon(const std::vector<Eigen::Vector2d>& polygon, int width, int height, const CellPatchParameters& parameters)
{
  CellPatch patch;
  if (polygon.size() < 3 || width <= 0 || height <= 0)
    return patch;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double v_min = polygon[0].y(), v_max = polygon[0].y();
  for (const auto& p : polygon) {
    centre += p;
    v_min = std::min(v_min, p.y());
    v_max = std::max(v_max, p.y());
  }
  patch.centre = (centre / static_cast<double>(polygon.size())).cast<float>();
  // Scanline fill, even-odd rule: pixel (u, v) is inside when its centre (u + 0.5, v + 0.5) is.
  const int row_first = std::max(0, static_cast<int>(std::ceil(v_min - 0.5)));
  const int row_last = std::min(height - 1, static_cast<int>(std::floor(v_max - 0.5)));
  if (row_first > row_last)
    return patch;
  // One flat list of row spans [first, last): a list per image row cost an allocation per row,
  // and every grid cell in view is rasterized each frame.
  struct Span {
    int v, first, last;
  };
  std::vector<Span> spans;
  std::vector<double> crossings;
  int u_min = width, u_max = -1;
  for (int v = row_first; v <= row_last; ++v) {
    const double y = v + 0.5;
    crossings.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d& a = polygon[i];
      const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
      if ((a.y() <= y) != (b.y() <= y))
        crossings.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
      const int first = std::max(0, static_cast<int>(std::ceil(crossings[i] - 0.5)));
      const int last = std::min(width, static_cast<int>(std::ceil(crossings[i + 1] - 0.5)));
      if (first < last) {
        spans.push_back({v, first, last});
        u_min = std::min(u_min, first);
        u_max = std::max(u_max, last - 1);
      }
    }
  }
  if (u_max < u_min)
    return patch;
  // Spans come in row order: the first and the last hold the patch's top and bottom rows.
  const int v_first = spans.front().v, v_last = spans.back().v;
  patch.bounds = cv::Rect(u_min, v_first, u_max - u_min + 1, v_last - v_first + 1);
  patch.mask = cv::Mat::zeros(patch.bounds.size(), CV_8U);
  for (const Span& span : spans) {
    std::memset(patch.mask.ptr<std::uint8_t>(span.v - v_first) + (span.first - u_min), 255,
                static_cast<std::size_t>(span.last - span.first));
    patch.pixel_count += span.last - span.first;
  }
  patch.usable = patch.pixel_count >= parameters.min_pixels && patch.bounds.width >= parameters.min_side &&
                 patch.bounds.height >= parameters.min_side;
  return patch;
}

std::vector<CellPatch>
projectCellPatches(const TerrainGrid& grid, const CameraModel& camera, const CellPatchParameters& parameters)
{
  camera.validate("camera.");
  parameters.validate();
  std::vector<CellPatch> patches;
  std::vector<Eigen::Vector2d> polygon;
  const Eigen::Isometry3d camera_T_ground =
      camera.camera_T_lidar * grid.groundFromSensor().inverse().cast<double>();
  for (int cell = 0; cell < grid.size(); ++cell) {
    const auto corners = grid.cellPolygon(cell);
    polygon.clear();
    bool in_front = true;
    for (std::size_t i = 0; i < corners.size() && in_front; ++i) {
      const Eigen::Vector3d a = corners[i].cast<double>(), b = corners[(i + 1) % corners.size()].cast<double>();
      for (int s = 0; s < parameters.edge_samples; ++s) {
        const Eigen::Vector3d point = a + (b - a) * (static_cast<double>(s) / parameters.edge_samples);
        const auto pixel = camera.projectCamera(camera_T_ground * point);
        if (!pixel) {
          in_front = false;
          break;
        }
        polygon.push_back(*pixel);
      }
    }
    if (!in_front)
      continue;
    CellPatch patch = rasterizePolygon(polygon, camera.width, camera.height, parameters);
    if (patch.pixel_count == 0)
      continue;
    patch.cell = cell;
    const auto centre = camera.projectCamera(camera_T_ground * grid.cellCentre(cell).cast<double>());
    if (centre)
      patch.centre = centre->cast<float>();
    patches.push_back(std::move(patch));
  }
  return patches;
}

ImageFeatureType
imageFeatureType(const std::string& name)
{
  std::ostringstream expected;
  for (std::size_t i = 0; i < image_feature_set_names.size(); ++i) {
    if (name == image_feature_set_names[i])
      return static_cast<ImageFeatureType>(i);
    expected << (i == 0 ? "" : i + 1 < image_feature_set_names.size() ? ", " : " or ") << image_feature_set_names[i];
  }
  PCL_TERRAIN_THROW(InvalidParameter, "image feature '" << name << "'; expected " << expected.str());
}

std::string
imageFeatureTypeName(ImageFeatureType type)
{
  return image_feature_set_names.at(static_cast<std::size_t>(type));
}

std::vector<ImageFeatureType>
imageFeatureParts(ImageFeatureType type)
{
  // Chosen by the ablation in docs/results-cellwise.md ("Camera descriptors beyond the dissertation").
  if (type == ImageFeatureType::colour_texture || type == ImageFeatureType::colour_texture_rectified)
    return {ImageFeatureType::lbp_riu2, ImageFeatureType::colour};
  if (type == ImageFeatureType::colour_texture_tsurf)
    return {ImageFeatureType::lbp_riu2, ImageFeatureType::colour, ImageFeatureType::tsurf};
  return {type};
}

int
imageFeatureLength(ImageFeatureType type)
{
  switch (type) {
  case ImageFeatureType::lbp:
    return 256;
  case ImageFeatureType::ltp:
    return 512;
  case ImageFeatureType::tsurf:
    return 64;
  case ImageFeatureType::mean_rgb:
    return 3;
  case ImageFeatureType::colour:
    return chromaticity_length;
  case ImageFeatureType::opponent_lbp:
    return opponent_lbp_length;
  case ImageFeatureType::lbp_riu2:
    return multi_radius_riu2_length;
  case ImageFeatureType::colour_texture:
  case ImageFeatureType::colour_texture_tsurf:
  case ImageFeatureType::colour_texture_rectified: {
    int length = 0;
    for (const auto part : imageFeatureParts(type))
      length += imageFeatureLength(part);
    return length;
  }
  }
  return 0;
}

std::vector<std::string>
imageFeatureNames(ImageFeatureType type)
{
  std::vector<std::string> names;
  char text[32];
  switch (type) {
  case ImageFeatureType::lbp:
    for (int i = 0; i < 256; ++i) {
      std::snprintf(text, sizeof(text), "lbp_%03d", i);
      names.emplace_back(text);
    }
    break;
  case ImageFeatureType::ltp:
    for (const char* half : {"upper", "lower"})
      for (int i = 0; i < 256; ++i) {
        std::snprintf(text, sizeof(text), "ltp_%s_%03d", half, i);
        names.emplace_back(text);
      }
    break;
  case ImageFeatureType::tsurf:
    for (int r = 0; r < 16; ++r)
      for (const char* part : {"sum_dx", "sum_dy", "sum_abs_dx", "sum_abs_dy"}) {
        std::snprintf(text, sizeof(text), "tsurf_%02d_%s", r, part);
        names.emplace_back(text);
      }
    break;
  case ImageFeatureType::mean_rgb:
    names = {"mean_r", "mean_g", "mean_b"};
    break;
  case ImageFeatureType::colour:
    names = {"colour_a_mean", "colour_a_std", "colour_b_mean", "colour_b_std"};
    for (int a = 0; a < chromaticity_bins; ++a)
      for (int b = 0; b < chromaticity_bins; ++b) {
        std::snprintf(text, sizeof(text), "colour_ab_%d_%d", a, b);
        names.emplace_back(text);
      }
    break;
  case ImageFeatureType::opponent_lbp:
    for (const char* channel : {"o1", "o2", "o3"})
      for (int i = 0; i < 256; ++i) {
        std::snprintf(text, sizeof(text), "opponent_lbp_%s_%03d", channel, i);
        names.emplace_back(text);
      }
    break;
  case ImageFeatureType::lbp_riu2:
    for (const int radius : riu2_radii)
      for (int i = 0; i < riu2_bins; ++i) {
        std::snprintf(text, sizeof(text), "lbp_riu2_r%d_%d", radius, i);
        names.emplace_back(text);
      }
    break;
  case ImageFeatureType::colour_texture:
  case ImageFeatureType::colour_texture_tsurf:
  case ImageFeatureType::colour_texture_rectified:
    for (const auto part : imageFeatureParts(type)) {
      const auto part_names = imageFeatureNames(part);
      names.insert(names.end(), part_names.begin(), part_names.end());
    }
    break;
  }
  return names;
}

namespace {
bool
hasPart(ImageFeatureType type, ImageFeatureType part)
{
  const auto parts = imageFeatureParts(type);
  return std::find(parts.begin(), parts.end(), part) != parts.end();
}
} // namespace

std::string
imageFeatureSetName(const ImageFeatureParameters& parameters)
{
  std::ostringstream name;
  name << imageFeatureTypeName(parameters.type);
  if (hasPart(parameters.type, ImageFeatureType::ltp))
    name << " k=" << parameters.ltp_threshold;
  if (hasPart(parameters.type, ImageFeatureType::tsurf))
    name << " sigma=" << parameters.tsurf_scale << (parameters.tsurf_gaussian ? "" : " flat")
         << (parameters.tsurf_isolated ? " isolated" : "");
  if (parameters.type == ImageFeatureType::colour_texture_rectified)
    name << " mm=" << parameters.ground_resolution_mm;
  return name.str();
}

std::string
featureSetKind(const std::string& feature_set)
{
  std::istringstream words(feature_set);
  std::string kind;
  words >> kind;
  return kind;
}

ImageFeatureParameters
imageFeatureSetParameters(const std::string& feature_set, const std::string& source)
{
  std::istringstream words(feature_set);
  std::string kind, word;
  words >> kind;
  ImageFeatureParameters parameters;
  try {
    parameters.type = imageFeatureType(kind);
  }
  catch (const InvalidParameter&) {
    PCL_TERRAIN_THROW(InvalidInput, source << ": a model of " << feature_set << " features, not of camera features");
  }
  // The value of a word `key=value`: the whole rest must be a number, else the model is not one
  // this library wrote.
  const auto value = [&](const std::string& key_value, std::size_t key_length) {
    std::size_t used = 0;
    float number = 0.0f;
    try {
      number = std::stof(key_value.substr(key_length), &used);
    }
    catch (const std::logic_error&) { // invalid_argument, out_of_range
      used = 0;
    }
    if (used == 0 || used != key_value.size() - key_length)
      PCL_TERRAIN_THROW(InvalidInput, source << ": no number in '" << key_value << "' of the feature set '" << feature_set
                                             << "'");
    return number;
  };
  while (words >> word) {
    if (word.rfind("k=", 0) == 0)
      parameters.ltp_threshold = static_cast<int>(value(word, 2));
    else if (word.rfind("sigma=", 0) == 0)
      parameters.tsurf_scale = value(word, 6);
    else if (word == "flat")
      parameters.tsurf_gaussian = false;
    else if (word == "isolated")
      parameters.tsurf_isolated = true;
    else if (word.rfind("mm=", 0) == 0)
      parameters.ground_resolution_mm = value(word, 3);
    else
      PCL_TERRAIN_THROW(InvalidInput, source << ": unknown word '" << word << "' in the feature set '" << feature_set << "'");
  }
  return parameters;
}

namespace {

/** Calls visit(row pointer, x) for every masked pixel of bounds with all 8 neighbours inside the
 * image; returns the number of pixels visited. */
template <typename Visit>
int
forMaskedInterior(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask, Visit visit)
{
  const int x_first = std::max(bounds.x, 1), x_last = std::min(bounds.x + bounds.width, grey.cols - 1);
  const int y_first = std::max(bounds.y, 1), y_last = std::min(bounds.y + bounds.height, grey.rows - 1);
  int count = 0;
  for (int y = y_first; y < y_last; ++y) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
    const std::uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y - bounds.y) - bounds.x;
    const std::ptrdiff_t step = static_cast<std::ptrdiff_t>(grey.step[0]);
    for (int x = x_first; x < x_last; ++x) {
      if (mask_row && mask_row[x] == 0)
        continue;
      visit(row + x, step);
      ++count;
    }
  }
  return count;
}

// The eight neighbours of a pixel, bit i = neighbour i: right, then clockwise on screen (y down).
#define PCL_TERRAIN_NEIGHBOURS(p, step)                                                                 \
  const int n0 = p[1], n1 = p[step + 1], n2 = p[step], n3 = p[step - 1], n4 = p[-1], n5 = p[-step - 1], \
            n6 = p[-step], n7 = p[-step + 1]

void
normalize(float* histogram, int bins, int count)
{
  const float scale = count > 0 ? 1.0f / static_cast<float>(count) : 0.0f;
  for (int i = 0; i < bins; ++i)
    histogram[i] *= scale;
}

} // namespace

void
lbpHistogram(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask, float* histogram)
{
  std::fill(histogram, histogram + 256, 0.0f);
  std::uint32_t counts[256] = {};
  const int count = forMaskedInterior(grey, bounds, mask, [&counts](const std::uint8_t* p, std::ptrdiff_t step) {
    const int c = p[0];
    PCL_TERRAIN_NEIGHBOURS(p, step);
    const unsigned code = (n0 >= c) | (n1 >= c) << 1 | (n2 >= c) << 2 | (n3 >= c) << 3 | (n4 >= c) << 4 |
                          (n5 >= c) << 5 | (n6 >= c) << 6 | (n7 >= c) << 7;
    ++counts[code];
  });
  for (int i = 0; i < 256; ++i)
    histogram[i] = static_cast<float>(counts[i]);
  normalize(histogram, 256, count);
}

void
ltpHistogram(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask, int k, float* histogram)
{
  std::uint32_t counts[512] = {};
  const int count = forMaskedInterior(grey, bounds, mask, [&counts, k](const std::uint8_t* p, std::ptrdiff_t step) {
    const int high = p[0] + k, low = p[0] - k;
    PCL_TERRAIN_NEIGHBOURS(p, step);
    const unsigned upper = (n0 > high) | (n1 > high) << 1 | (n2 > high) << 2 | (n3 > high) << 3 | (n4 > high) << 4 |
                           (n5 > high) << 5 | (n6 > high) << 6 | (n7 > high) << 7;
    const unsigned lower = (n0 < low) | (n1 < low) << 1 | (n2 < low) << 2 | (n3 < low) << 3 | (n4 < low) << 4 |
                           (n5 < low) << 5 | (n6 < low) << 6 | (n7 < low) << 7;
    ++counts[upper];
    ++counts[256 + lower];
  });
  for (int i = 0; i < 512; ++i)
    histogram[i] = static_cast<float>(counts[i]);
  normalize(histogram, 512, count);
}

#undef PCL_TERRAIN_NEIGHBOURS

void
tsurfDescriptor(const cv::Mat& integral, const Eigen::Vector2f& centre, float sigma, bool gaussian, float* descriptor)
{
  std::fill(descriptor, descriptor + 64, 0.0f);
  const int s = std::max(1, static_cast<int>(std::lround(sigma)));
  const int cols = integral.cols - 1, rows = integral.rows - 1;
  // Sum of the pixels [x0, x1) × [y0, y1).
  const auto box = [&integral](int x0, int y0, int x1, int y1) {
    return integral.at<int>(y1, x1) - integral.at<int>(y0, x1) - integral.at<int>(y1, x0) + integral.at<int>(y0, x0);
  };
  const int cu = static_cast<int>(std::lround(centre.x())), cv_ = static_cast<int>(std::lround(centre.y()));
  const double inv_two_sigma2 = 1.0 / (2.0 * (3.3 * s) * (3.3 * s));
  double values[64] = {};
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      // Sample (i, j) of the 20 × 20 grid, spaced s, centred on the keypoint.
      const int x = cu + (2 * j - 19) * s / 2, y = cv_ + (2 * i - 19) * s / 2;
      if (x - s < 0 || y - s < 0 || x + s > cols || y + s > rows)
        continue;
      double dx = box(x, y - s, x + s, y + s) - box(x - s, y - s, x, y + s);
      double dy = box(x - s, y, x + s, y + s) - box(x - s, y - s, x + s, y);
      if (gaussian) {
        const double du = x - centre.x(), dv = y - centre.y();
        const double w = std::exp(-(du * du + dv * dv) * inv_two_sigma2);
        dx *= w;
        dy *= w;
      }
      double* v = values + 4 * ((i / 5) * 4 + j / 5);
      v[0] += dx;
      v[1] += dy;
      v[2] += std::abs(dx);
      v[3] += std::abs(dy);
    }
  double norm = 0.0;
  for (const double v : values)
    norm += v * v;
  if (norm <= 0.0)
    return;
  const double scale = 1.0 / std::sqrt(norm);
  for (int i = 0; i < 64; ++i)
    descriptor[i] = static_cast<float>(values[i] * scale);
}

cv::Mat
isolatedPatchImage(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask)
{
  const cv::Mat region = grey(bounds);
  const double mean = mask.empty() ? cv::mean(region)[0] : cv::mean(region, mask)[0];
  cv::Mat isolated(grey.size(), CV_8U, cv::Scalar(static_cast<double>(std::lround(mean))));
  if (mask.empty())
    region.copyTo(isolated(bounds));
  else
    region.copyTo(isolated(bounds), mask);
  return isolated;
}

void
meanRgb(const cv::Mat& bgr, const cv::Rect& bounds, const cv::Mat& mask, float* rgb)
{
  double sum[3] = {0.0, 0.0, 0.0};
  int count = 0;
  for (int y = 0; y < bounds.height; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(bounds.y + y) + bounds.x;
    const std::uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < bounds.width; ++x) {
      if (mask_row && mask_row[x] == 0)
        continue;
      for (int c = 0; c < 3; ++c)
        sum[c] += row[x][2 - c];
      ++count;
    }
  }
  for (int c = 0; c < 3; ++c)
    rgb[c] = count > 0 ? static_cast<float>(sum[c] / count) : 0.0f;
}

bool
ImageCellFeatureExtractor::needsImageIntegral() const
{
  return !parameters_.tsurf_isolated && hasPart(parameters_.type, ImageFeatureType::tsurf);
}

ImageCellFeatureExtractor::ImageCellFeatureExtractor(const ImageFeatureParameters& parameters,
                                                     const CellPatchParameters& patch_parameters)
: parameters_(parameters), patch_parameters_(patch_parameters)
{
  parameters_.validate();
  patch_parameters_.validate();
}

namespace {
void
toBgrAndGrey(const cv::Mat& image, cv::Mat& bgr, cv::Mat& grey, const char* where)
{
  if (image.empty())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ImageCellFeatureExtractor::" << where << "] empty image");
  if (image.type() == CV_8UC3) {
    bgr = image;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  }
  else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  }
  else if (image.type() == CV_8UC1) {
    grey = image;
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  }
  else {
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ImageCellFeatureExtractor::" << where << "] image type " << image.type()
                                                                                << "; expected 8-bit grey, BGR or BGRA");
  }
}
} // namespace

void
ImageCellFeatureExtractor::describe(const cv::Mat& bgr,
                                    const cv::Mat& grey,
                                    const cv::Mat& integral,
                                    const CellPatch& patch,
                                    float* out) const
{
  for (const auto part : imageFeatureParts(parameters_.type)) {
    describePart(part, bgr, grey, integral, patch, out);
    out += imageFeatureLength(part);
  }
}

void
ImageCellFeatureExtractor::describePart(ImageFeatureType part,
                                        const cv::Mat& bgr,
                                        const cv::Mat& grey,
                                        const cv::Mat& integral,
                                        const CellPatch& patch,
                                        float* out) const
{
  switch (part) {
  case ImageFeatureType::lbp:
    lbpHistogram(grey, patch.bounds, patch.mask, out);
    break;
  case ImageFeatureType::ltp:
    ltpHistogram(grey, patch.bounds, patch.mask, parameters_.ltp_threshold, out);
    break;
  case ImageFeatureType::tsurf:
    if (parameters_.tsurf_isolated) {
      cv::Mat isolated_integral;
      cv::integral(isolatedPatchImage(grey, patch.bounds, patch.mask), isolated_integral, CV_32S);
      tsurfDescriptor(isolated_integral, patch.centre, parameters_.tsurf_scale, parameters_.tsurf_gaussian, out);
    }
    else {
      tsurfDescriptor(integral, patch.centre, parameters_.tsurf_scale, parameters_.tsurf_gaussian, out);
    }
    break;
  case ImageFeatureType::mean_rgb:
    meanRgb(bgr, patch.bounds, patch.mask, out);
    break;
  case ImageFeatureType::colour:
    chromaticityStatistics(bgr, patch.bounds, patch.mask, out);
    break;
  case ImageFeatureType::opponent_lbp:
    opponentLbpHistograms(bgr, patch.bounds, patch.mask, out);
    break;
  case ImageFeatureType::lbp_riu2:
    multiRadiusRiu2Histograms(grey, patch.bounds, patch.mask, out);
    break;
  case ImageFeatureType::colour_texture:
  case ImageFeatureType::colour_texture_tsurf:
  case ImageFeatureType::colour_texture_rectified:
    break; // never a part: imageFeatureParts() expands it
  }
}

FeatureMatrix
ImageCellFeatureExtractor::computePatches(const cv::Mat& image, const std::vector<CellPatch>& patches) const
{
  if (parameters_.type == ImageFeatureType::colour_texture_rectified)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ImageCellFeatureExtractor::computePatches] "
                                        << imageFeatureTypeName(parameters_.type)
                                        << " is measured on the ground, not on image patches: use compute() with the grid and camera");
  cv::Mat bgr, grey, integral;
  toBgrAndGrey(image, bgr, grey, "computePatches");
  const cv::Rect whole(0, 0, image.cols, image.rows);
  cv::Rect region; // the union of the patches' bounds: what the pixel codes must cover
  for (const auto& patch : patches) {
    if ((patch.bounds & whole) != patch.bounds || patch.bounds.empty())
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ImageCellFeatureExtractor::computePatches] patch of cell "
                                          << patch.cell << " at " << patch.bounds << " lies outside the " << image.cols
                                          << " × " << image.rows << " image");
    if (!patch.mask.empty() && (patch.mask.size() != patch.bounds.size() || patch.mask.type() != CV_8U))
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ImageCellFeatureExtractor::computePatches] mask of cell "
                                          << patch.cell << " does not match its bounds");
    region = region.empty() ? patch.bounds : region | patch.bounds;
  }
  if (needsImageIntegral())
    cv::integral(grey, integral, CV_32S);
  // The recommended set's histograms are counted from per-pixel codes computed once for the frame:
  // neighbouring patches' boxes overlap, and coding each box anew cost most of the frame's time.
  // The codes' buffers are kept per thread (fresh pages cost a fault each, frame after frame), so
  // const methods stay thread-safe.
  thread_local PixelCodeMaps codes;
  if (!region.empty() && hasPart(parameters_.type, ImageFeatureType::lbp_riu2))
    codes.computeRiu2(grey, region);
  if (!region.empty() && hasPart(parameters_.type, ImageFeatureType::colour))
    codes.computeChromaticity(bgr, region);
  FeatureMatrix values(static_cast<Eigen::Index>(patches.size()), imageFeatureLength(parameters_.type));
  const auto parts = imageFeatureParts(parameters_.type);
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const CellPatch& patch = patches[i];
    float* out = values.row(static_cast<Eigen::Index>(i)).data();
    for (const auto part : parts) {
      if (part == ImageFeatureType::lbp_riu2)
        codes.riu2Histograms(patch.bounds, patch.mask, out);
      else if (part == ImageFeatureType::colour)
        codes.chromaticityStatistics(patch.bounds, patch.mask, out);
      else
        describePart(part, bgr, grey, integral, patch, out);
      out += imageFeatureLength(part);
    }
  }
  return values;
}

ImageCellFeatures
ImageCellFeatureExtractor::compute(const cv::Mat& image, const TerrainGrid& grid, const CameraModel& camera) const
{
  if (image.cols != camera.width || image.rows != camera.height)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ImageCellFeatureExtractor::compute] image is " << image.cols << " × "
                                                                                                  << image.rows
                                                                                                  << " px; the camera calibration is "
                                                                                                  << camera.width << " × "
                                                                                                  << camera.height);
  ImageCellFeatures features;
  features.patches = projectCellPatches(grid, camera, patch_parameters_);
  std::vector<CellPatch> usable;
  for (const auto& patch : features.patches)
    if (patch.usable) {
      usable.push_back(patch);
      features.cells.push_back(patch.cell);
    }
  features.values = parameters_.type == ImageFeatureType::colour_texture_rectified
                        ? computeGroundView(image, grid, camera, features.cells)
                        : computePatches(image, usable);
  return features;
}

FeatureMatrix
ImageCellFeatureExtractor::computeGroundView(const cv::Mat& image,
                                             const TerrainGrid& grid,
                                             const CameraModel& camera,
                                             const std::vector<int>& cells) const
{
  // The view keeps the image's type (grey or BGR); computePatches() converts the view as it would
  // convert the image. The margin lets the patterns' largest circle at a cell's edge read the
  // ground beyond it, as they read the image around a patch.
  const GroundView view =
      rectifyGroundCells(image, grid, camera, cells, 0.001f * parameters_.ground_resolution_mm, riu2_radii.back());
  std::vector<CellPatch> squares(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    squares[i].cell = cells[i];
    squares[i].bounds = view.cells[i];
    squares[i].mask = view.masks[i];
  }
  ImageFeatureParameters on_the_view = parameters_;
  on_the_view.type = ImageFeatureType::colour_texture;
  return ImageCellFeatureExtractor(on_the_view, patch_parameters_).computePatches(view.image, squares);
}

Eigen::VectorXf
ImageCellFeatureExtractor::computeImage(const cv::Mat& image) const
{
  cv::Mat bgr, grey;
  toBgrAndGrey(image, bgr, grey, "computeImage");
  CellPatch patch;
  patch.bounds = cv::Rect(0, 0, image.cols, image.rows);
  if (image.type() == CV_8UC4)
    cv::extractChannel(image, patch.mask, 3);
  patch.centre = Eigen::Vector2f(0.5f * static_cast<float>(image.cols), 0.5f * static_cast<float>(image.rows));
  cv::Mat integral;
  if (needsImageIntegral())
    cv::integral(grey, integral, CV_32S);
  Eigen::VectorXf values(imageFeatureLength(parameters_.type));
  describe(bgr, grey, integral, patch, values.data());
  return values;
}

} // namespace pcl_terrain
