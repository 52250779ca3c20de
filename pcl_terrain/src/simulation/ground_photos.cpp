// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/simulation/camera_response.h>
#include <pcl_terrain/simulation/ground_photos.h>
#include <pcl_terrain/simulation/noise.h>

#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>

namespace pcl_terrain::simulation {

namespace {

constexpr float two_pi = 6.28318530717958647692f;

/** Mirror-repeat of a coordinate onto [0, n − 1] (period 2n: edge pixels are not doubled twice). */
float
mirror(float t, int n)
{
  if (n == 1)
    return 0.0f;
  const float period = 2.0f * static_cast<float>(n - 1);
  float m = std::fmod(t, period);
  if (m < 0.0f)
    m += period;
  return m <= static_cast<float>(n - 1) ? m : period - m;
}

} // namespace

float
srgbToLinear(std::uint8_t value)
{
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i)
      t[static_cast<std::size_t>(i)] = static_cast<float>(decodeSrgb(i / 255.0));
    return t;
  }();
  return table[value];
}

GroundPhoto
GroundPhoto::fromImage(const cv::Mat& image, const std::string& name)
{
  if (image.empty() || image.depth() != CV_8U || !(image.channels() == 1 || image.channels() == 3 || image.channels() == 4))
    PCL_TERRAIN_THROW(InvalidInput, name << ": a ground photo of " << image.channels() << " channel(s) of depth "
                                         << image.depth() << "; expected 8-bit grey, BGR or BGRA");
  cv::Mat bgr, opaque;
  if (image.channels() == 4) {
    cv::Mat alpha;
    cv::extractChannel(image, alpha, 3);
    opaque = alpha >= ground_photo_opaque_alpha;
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  }
  else {
    opaque = cv::Mat(image.size(), CV_8UC1, cv::Scalar(255));
    bgr = image.channels() == 3 ? image : cv::Mat();
    if (image.channels() == 1)
      cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  }
  const cv::Rect box = cv::boundingRect(opaque);
  if (box.area() == 0)
    PCL_TERRAIN_THROW(InvalidInput, name << ": the ground photo has no opaque pixel (alpha >= " << ground_photo_opaque_alpha
                                         << "); expected a surface to show");
  const cv::Mat crop = bgr(box), crop_opaque = opaque(box);
  // The nearest opaque pixel of every pixel: distanceTransform labels each pixel with the nearest
  // zero of its input, so the input is zero on the opaque pixels.
  cv::Mat distance, labels;
  cv::distanceTransform(~crop_opaque, distance, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  std::vector<cv::Point> source_of_label(static_cast<std::size_t>(crop.total()) + 1);
  for (int v = 0; v < crop.rows; ++v)
    for (int u = 0; u < crop.cols; ++u)
      if (crop_opaque.at<std::uint8_t>(v, u))
        source_of_label[static_cast<std::size_t>(labels.at<int>(v, u))] = cv::Point(u, v);
  GroundPhoto photo;
  photo.linear_rgb.create(crop.rows, crop.cols, CV_32FC3);
  for (int v = 0; v < crop.rows; ++v)
    for (int u = 0; u < crop.cols; ++u) {
      const cv::Point from =
          crop_opaque.at<std::uint8_t>(v, u) ? cv::Point(u, v) : source_of_label[static_cast<std::size_t>(labels.at<int>(v, u))];
      const cv::Vec3b p = crop.at<cv::Vec3b>(from);
      photo.linear_rgb.at<cv::Vec3f>(v, u) = cv::Vec3f(srgbToLinear(p[2]), srgbToLinear(p[1]), srgbToLinear(p[0]));
    }
  return photo;
}

Eigen::Vector3f
GroundPhoto::sample(float u, float v) const
{
  const float mu = mirror(u, linear_rgb.cols), mv = mirror(v, linear_rgb.rows);
  const int u0 = static_cast<int>(mu), v0 = static_cast<int>(mv);
  const int u1 = std::min(u0 + 1, linear_rgb.cols - 1), v1 = std::min(v0 + 1, linear_rgb.rows - 1);
  const float fu = mu - static_cast<float>(u0), fv = mv - static_cast<float>(v0);
  auto at = [&](int r, int c) {
    const cv::Vec3f& p = linear_rgb.at<cv::Vec3f>(r, c);
    return Eigen::Vector3f(p[0], p[1], p[2]);
  };
  return (1.0f - fv) * ((1.0f - fu) * at(v0, u0) + fu * at(v0, u1)) + fv * ((1.0f - fu) * at(v1, u0) + fu * at(v1, u1));
}

GroundPhotoLibrary::GroundPhotoLibrary(std::uint32_t seed, const Parameters& parameters)
: seed_(seed), parameters_(parameters)
{
  constexpr const char* where = "pcl_terrain::simulation::GroundPhotoLibrary";
  check::greater(where, "tile_m", parameters_.tile_m, 0.0f);
  check::inRange(where, "scale_jitter", parameters_.scale_jitter, 0.0f, 0.5f);
}

void
GroundPhotoLibrary::addClass(int class_index, std::vector<GroundPhoto> photos, float metres_per_pixel)
{
  constexpr const char* where = "pcl_terrain::simulation::GroundPhotoLibrary::addClass";
  check::atLeast(where, "class_index", class_index, 0);
  check::greater(where, "metres_per_pixel", metres_per_pixel, 0.0f);
  if (photos.empty())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] class " << class_index << ": no photos; expected at least one");
  if (static_cast<std::size_t>(class_index) >= classes_.size())
    classes_.resize(static_cast<std::size_t>(class_index) + 1);
  classes_[static_cast<std::size_t>(class_index)] = {std::move(photos), metres_per_pixel};
}

bool
GroundPhotoLibrary::hasPhotos(int class_index) const noexcept
{
  return class_index >= 0 && static_cast<std::size_t>(class_index) < classes_.size() &&
         !classes_[static_cast<std::size_t>(class_index)].photos.empty();
}

const GroundPhotoLibrary::ClassPhotos&
GroundPhotoLibrary::classPhotos(int class_index) const
{
  if (!hasPhotos(class_index))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::GroundPhotoLibrary] class " << class_index
                                                                                              << " has no photos");
  return classes_[static_cast<std::size_t>(class_index)];
}

const std::vector<GroundPhoto>&
GroundPhotoLibrary::photos(int class_index) const
{
  static const std::vector<GroundPhoto> none;
  return hasPhotos(class_index) ? classes_[static_cast<std::size_t>(class_index)].photos : none;
}

PhotoPlacement
GroundPhotoLibrary::placement(int class_index, int region, float x, float y) const
{
  const ClassPhotos& cls = classPhotos(class_index);
  const float tile = parameters_.tile_m;
  const float tx = std::floor(x / tile), ty = std::floor(y / tile);
  // One key per (region, tile); the salts tell the draws apart.
  const std::uint32_t key = static_cast<std::uint32_t>(region + 1) * 0x27D4EB2Fu ^
                            static_cast<std::uint32_t>(static_cast<std::int32_t>(tx)) * 0x165667B1u ^
                            static_cast<std::uint32_t>(static_cast<std::int32_t>(ty));
  auto draw = [&](std::uint32_t salt) { return hashUnit(seed_, key, salt); };
  PhotoPlacement p;
  p.photo = std::min(static_cast<int>(draw(61u) * static_cast<float>(cls.photos.size())),
                     static_cast<int>(cls.photos.size()) - 1);
  const float yaw = two_pi * draw(62u);
  p.cos_yaw = std::cos(yaw);
  p.sin_yaw = std::sin(yaw);
  p.pixels_per_metre = 1.0f / (cls.metres_per_pixel * (1.0f + parameters_.scale_jitter * (2.0f * draw(63u) - 1.0f)));
  const cv::Mat& image = cls.photos[static_cast<std::size_t>(p.photo)].linear_rgb;
  p.offset_px = Eigen::Vector2f(draw(64u) * static_cast<float>(image.cols), draw(65u) * static_cast<float>(image.rows));
  p.tile_centre = Eigen::Vector2f((tx + 0.5f) * tile, (ty + 0.5f) * tile);
  return p;
}

Eigen::Vector2f
GroundPhotoLibrary::photoPixel(const PhotoPlacement& placement, float x, float y)
{
  const float dx = x - placement.tile_centre.x(), dy = y - placement.tile_centre.y();
  // The photo's u axis along the turned world x, its v axis (image rows, down) along the turned −y.
  const float along = placement.cos_yaw * dx + placement.sin_yaw * dy;
  const float across = -placement.sin_yaw * dx + placement.cos_yaw * dy;
  return placement.offset_px + placement.pixels_per_metre * Eigen::Vector2f(along, -across);
}

Eigen::Vector3f
GroundPhotoLibrary::colour(int class_index, int region, float x, float y) const
{
  return colourUnder(placement(class_index, region, x, y), class_index, x, y);
}

Eigen::Vector3f
GroundPhotoLibrary::colourUnder(const PhotoPlacement& placement, int class_index, float x, float y) const
{
  const Eigen::Vector2f uv = photoPixel(placement, x, y);
  return classPhotos(class_index).photos[static_cast<std::size_t>(placement.photo)].sample(uv.x(), uv.y());
}

Eigen::Vector3f
GroundPhotoSampler::colour(int class_index, int region, float x, float y)
{
  // The tile as GroundPhotoLibrary::placement() finds it.
  const float tile = library_.parameters().tile_m;
  const float tx = std::floor(x / tile), ty = std::floor(y / tile);
  if (class_index != class_index_ || region != region_ || tx != tile_x_ || ty != tile_y_) {
    placement_ = library_.placement(class_index, region, x, y);
    class_index_ = class_index;
    region_ = region;
    tile_x_ = tx;
    tile_y_ = ty;
  }
  return library_.colourUnder(placement_, class_index, x, y);
}

} // namespace pcl_terrain::simulation
