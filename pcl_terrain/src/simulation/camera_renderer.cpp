// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/simulation/camera_renderer.h>
#include <pcl_terrain/simulation/noise.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace pcl_terrain::simulation {

namespace {

constexpr float deg = 3.14159265358979f / 180.0f;
constexpr float max_distance_m = 60.0f;
// World::occluded() stops a shadow ray once it is above the tallest obstacle anyway.
constexpr float shadow_length_m = 80.0f;
constexpr float lamp_spacing_m = 12.0f;
constexpr float lamp_height_m = 5.0f;

struct Light {
  Eigen::Vector3f ambient;
  Eigen::Vector3f sun_colour{0.0f, 0.0f, 0.0f};
  Eigen::Vector3f sun_direction{0.0f, 0.0f, 1.0f}; // toward the sun
  Eigen::Vector3f sky;
  float noise;
  bool lamps{false};
};

Light
lightFor(Lighting lighting, double stamp_s)
{
  auto sun = [](float elevation_deg, float azimuth_deg) {
    return Eigen::Vector3f(std::cos(elevation_deg * deg) * std::cos(azimuth_deg * deg),
                           std::cos(elevation_deg * deg) * std::sin(azimuth_deg * deg), std::sin(elevation_deg * deg));
  };
  Light light;
  switch (lighting) {
  case Lighting::morning:
    light.ambient = {0.92f, 0.94f, 1.0f};
    light.sky = {0.78f, 0.80f, 0.84f};
    light.noise = 0.012f;
    break;
  case Lighting::midday:
    light.ambient = {0.38f, 0.40f, 0.46f};
    light.sun_colour = {0.95f, 0.92f, 0.84f};
    light.sun_direction = sun(58.0f, 135.0f);
    light.sky = {0.55f, 0.72f, 0.95f};
    light.noise = 0.008f;
    break;
  case Lighting::dusk: {
    // Rapidly changing illumination (§4.6): the light falls to a third within about a minute.
    const float f = 0.35f + 0.65f * std::exp(-static_cast<float>(stamp_s) / 60.0f);
    light.ambient = Eigen::Vector3f(0.45f, 0.36f, 0.38f) * f;
    light.sun_colour = Eigen::Vector3f(1.0f, 0.60f, 0.33f) * f;
    light.sun_direction = sun(9.0f, 250.0f);
    light.sky = Eigen::Vector3f(0.80f, 0.50f, 0.40f) * f;
    light.noise = 0.02f;
    break;
  }
  case Lighting::night:
    light.ambient = {0.05f, 0.05f, 0.06f};
    light.sky = {0.03f, 0.03f, 0.06f};
    light.noise = 0.035f;
    light.lamps = true;
    break;
  }
  return light;
}

Eigen::Vector3f
toLinear(const Rgb& c)
{
  return Eigen::Vector3f(c[0], c[1], c[2]) / 255.0f;
}

constexpr float mask_cell_m = 0.5f;
// Luminance of linear RGB (ITU-R BT.709), what the auto exposure meters.
const Eigen::Vector3d bt709_luma(0.2126, 0.7152, 0.0722);

/** Runs rows(v0, v1) over [0, rows) in `threads` bands of rows; the first exception is rethrown. */
void
inBands(unsigned threads, int rows, const std::function<void(int, int)>& band)
{
  if (threads <= 1) {
    band(0, rows);
    return;
  }
  std::vector<std::thread> workers;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  for (unsigned k = 0; k < threads; ++k) {
    const int v0 = rows * static_cast<int>(k) / static_cast<int>(threads);
    const int v1 = rows * static_cast<int>(k + 1) / static_cast<int>(threads);
    workers.emplace_back([&, v0, v1] {
      try {
        band(v0, v1);
      }
      catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        failure = std::current_exception();
      }
    });
  }
  for (std::thread& worker : workers)
    worker.join();
  if (failure)
    std::rethrow_exception(failure);
}

/** The mean BT.709 luminance of a linear scene: row sums added in row order, so that it does not
 * depend on how the rows were rendered. */
double
meanLuminance(const cv::Mat& scene)
{
  double sum = 0.0;
  for (int v = 0; v < scene.rows; ++v) {
    const auto* linear = scene.ptr<cv::Vec3f>(v);
    double row = 0.0;
    for (int u = 0; u < scene.cols; ++u)
      row += bt709_luma.dot(Eigen::Vector3d(linear[u][0], linear[u][1], linear[u][2]));
    sum += row;
  }
  return sum / static_cast<double>(scene.total());
}

/** The channel means (R, G, B) of a linear scene, row sums added in row order. */
std::array<double, 3>
channelMeans(const cv::Mat& scene)
{
  std::array<double, 3> sum{0.0, 0.0, 0.0};
  for (int v = 0; v < scene.rows; ++v) {
    const auto* linear = scene.ptr<cv::Vec3f>(v);
    std::array<double, 3> row{0.0, 0.0, 0.0};
    for (int u = 0; u < scene.cols; ++u)
      for (int c = 0; c < 3; ++c)
        row[static_cast<std::size_t>(c)] += linear[u][c];
    for (std::size_t c = 0; c < 3; ++c)
      sum[c] += row[c];
  }
  for (double& s : sum)
    s /= static_cast<double>(scene.total());
  return sum;
}

/** The channel maxima (R, G, B) of a linear scene. */
std::array<double, 3>
channelMaxima(const cv::Mat& scene)
{
  std::array<double, 3> maxima{0.0, 0.0, 0.0};
  for (int v = 0; v < scene.rows; ++v) {
    const auto* linear = scene.ptr<cv::Vec3f>(v);
    for (int u = 0; u < scene.cols; ++u)
      for (int c = 0; c < 3; ++c) {
        double& maximum = maxima[static_cast<std::size_t>(c)];
        maximum = std::max(maximum, static_cast<double>(linear[u][c]));
      }
  }
  return maxima;
}

/** Approximately normal noise of variance 1 per (seed, pixel, salt): Irwin–Hall of three hashes. */
float
pixelNoise(std::uint32_t seed, std::uint32_t pixel, std::uint32_t salt)
{
  return 2.0f * (hashUnit(seed, pixel, salt) + hashUnit(seed, pixel, salt + 1u) + hashUnit(seed, pixel, salt + 2u) - 1.5f);
}

} // namespace

CameraRenderer::OcclusionMask
CameraRenderer::occlusionMask(const Eigen::Vector3f& toward_light) const
{
  OcclusionMask mask;
  const Eigen::Vector2f lo = world_.map_min, hi = world_.map_max;
  mask.origin = lo;
  mask.cols = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / mask_cell_m)));
  mask.rows = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / mask_cell_m)));
  mask.cells.assign(static_cast<std::size_t>(mask.cols) * static_cast<std::size_t>(mask.rows), 0);
  if (!(toward_light.z() > 0.0f))
    return mask;
  const float ground_z = world_.lowestGround();
  for (const Obstacle& ob : world_.obstacles) {
    // The obstacle's bounds, swept along the light's cast onto the ground in steps of half a
    // cell: every ground point whose ray toward the light meets the obstacle lies in the sweep.
    const float radius = (ob.shape == Shape::box ? 0.5f * ob.size.norm() : ob.size.x()) + 0.5f * mask_cell_m;
    const float reach = std::max(ob.z_max_m - ground_z, 0.0f) / toward_light.z();
    const Eigen::Vector2f cast = -reach * toward_light.head<2>();
    const int steps = static_cast<int>(std::ceil(cast.norm() / (0.5f * mask_cell_m)));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2f centre = ob.centre + (steps > 0 ? static_cast<float>(k) / static_cast<float>(steps) : 0.0f) * cast;
      const int c0 = std::max(0, static_cast<int>(std::floor((centre.x() - radius - lo.x()) / mask_cell_m)));
      const int c1 = std::min(mask.cols - 1, static_cast<int>(std::floor((centre.x() + radius - lo.x()) / mask_cell_m)));
      const int r0 = std::max(0, static_cast<int>(std::floor((centre.y() - radius - lo.y()) / mask_cell_m)));
      const int r1 = std::min(mask.rows - 1, static_cast<int>(std::floor((centre.y() + radius - lo.y()) / mask_cell_m)));
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c)
          mask.cells[static_cast<std::size_t>(r * mask.cols + c)] = 1;
    }
  }
  return mask;
}

bool
CameraRenderer::OcclusionMask::mayBeOccluded(float x, float y) const
{
  const float gx = (x - origin.x()) / mask_cell_m, gy = (y - origin.y()) / mask_cell_m;
  if (!(gx >= 0.0f && gy >= 0.0f && gx < static_cast<float>(cols) && gy < static_cast<float>(rows)))
    return true; // outside the map: no shortcut
  return cells[static_cast<std::size_t>(static_cast<int>(gy) * cols + static_cast<int>(gx))] != 0;
}

std::string
lightingName(Lighting lighting)
{
  switch (lighting) {
  case Lighting::morning:
    return "morning";
  case Lighting::midday:
    return "midday";
  case Lighting::dusk:
    return "dusk";
  case Lighting::night:
    return "night";
  }
  return "morning";
}

Lighting
parseLighting(const std::string& name)
{
  for (const Lighting l : {Lighting::morning, Lighting::midday, Lighting::dusk, Lighting::night})
    if (lightingName(l) == name)
      return l;
  PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::parseLighting] setting = '"
                                          << name << "'; expected morning, midday, dusk or night");
}

CameraRenderer::CameraRenderer(const World& world, const CameraModel& camera, Lighting lighting)
: world_(world), camera_(camera), lighting_(lighting)
{
  camera_.validate();
  sky_mask_ = occlusionMask(Eigen::Vector3f::UnitZ());
  sun_mask_ = occlusionMask(lightFor(lighting_, 0.0).sun_direction);
  // Patches of one class differ in brightness and hue: one base colour per region (index region + 1).
  const std::uint32_t seed = world_.texture_seed;
  for (int region = -1; region < static_cast<int>(world_.regions.size()); ++region) {
    const int class_index = region < 0 ? world_.default_class : world_.regions[static_cast<std::size_t>(region)].class_index;
    const auto r = static_cast<std::uint32_t>(region + 1);
    Eigen::Vector3f base = toLinear(world_.materials[static_cast<std::size_t>(class_index)].colour) *
                           (1.0f + 0.24f * (hashUnit(seed, r, 21u) - 0.5f));
    base += 0.06f * Eigen::Vector3f(hashUnit(seed, r, 22u) - 0.5f, hashUnit(seed, r, 23u) - 0.5f,
                                    hashUnit(seed, r, 24u) - 0.5f);
    patch_colours_.push_back(base);
  }
  rays_camera_.reserve(static_cast<std::size_t>(camera_.width) * static_cast<std::size_t>(camera_.height));
  for (int v = 0; v < camera_.height; ++v)
    for (int u = 0; u < camera_.width; ++u)
      rays_camera_.push_back(camera_.pixelRay(Eigen::Vector2d(u, v)).cast<float>().normalized());
}

Eigen::Vector3f
CameraRenderer::groundColour(int class_index, int region, float x, float y, GroundPhotoSampler* photos) const
{
  if (photos && world_.ground_photos->hasPhotos(class_index))
    return photos->colour(class_index, region, x, y);
  const Material& m = world_.materials[static_cast<std::size_t>(class_index)];
  const float var = m.colour_variation;
  Eigen::Vector3f base = patch_colours_[static_cast<std::size_t>(region + 1)];
  float g = 1.0f;
  const float s = m.scale_m;
  switch (m.relief) {
  case Relief::smooth:
    g = 1.0f + var * (1.2f * (hashUnit(latticeIndex(x * 150.0f), latticeIndex(y * 150.0f), 31u) - 0.5f) +
                      0.8f * (valueNoise(x / 0.5f, y / 0.5f, 32u) - 0.5f));
    break;
  case Relief::tiles: {
    const float u = x / s - std::floor(x / s), v = y / s - std::floor(y / s);
    const float joint = 0.012f / s;
    g = (u < joint || v < joint) ? 0.6f
                                 : 1.0f + var * (2.0f * (hashUnit(latticeIndex(x / s), latticeIndex(y / s), 33u) - 0.5f) +
                                                 0.3f * (hashUnit(latticeIndex(x * 200.0f), latticeIndex(y * 200.0f), 34u) - 0.5f));
    break;
  }
  case Relief::cobblestones: {
    const float row = std::floor(y / s);
    const float shifted = x / s + 0.5f * (static_cast<int>(row) & 1);
    const float u = shifted - std::floor(shifted), v = y / s - row;
    const float d = 2.0f * std::max(std::abs(u - 0.5f), std::abs(v - 0.5f));
    g = d > 0.8f ? 0.42f
                 : (1.0f + var * 2.0f * (hashUnit(latticeIndex(shifted), latticeIndex(row), 35u) - 0.5f)) *
                       (0.82f + 0.18f * (1.0f - d * d / 0.64f)) +
                       0.08f * (hashUnit(latticeIndex(x * 200.0f), latticeIndex(y * 200.0f), 36u) - 0.5f);
    break;
  }
  case Relief::gravel:
    g = 1.0f + var * (2.4f * (hashUnit(latticeIndex(x * 70.0f), latticeIndex(y * 70.0f), 37u) - 0.5f) +
                      0.8f * (valueNoise(x / 0.3f, y / 0.3f, 38u) - 0.5f));
    break;
  case Relief::grass: {
    const float blade = hashUnit(latticeIndex(x * 250.0f), latticeIndex(y * 50.0f), 39u);
    const float patch = valueNoise(x / 0.8f, y / 0.8f, 40u);
    g = 0.7f + 0.6f * blade * (1.0f - var) + var * (patch - 0.5f) * 2.0f * 0.5f;
    // Dry patches: toward yellow.
    base += (patch - 0.5f) * Eigen::Vector3f(0.12f, 0.05f, -0.02f);
    break;
  }
  }
  return (base * g).cwiseMax(0.0f).cwiseMin(1.0f);
}

CameraImage
CameraRenderer::render(const Eigen::Isometry3d& world_T_camera, double stamp_s, std::uint32_t seed) const
{
  CameraImage out;
  out.image.create(camera_.height, camera_.width, CV_8UC3);
  out.labels.create(camera_.height, camera_.width, CV_8UC1);
  cv::Mat scene(camera_.height, camera_.width, CV_32FC3);
  const unsigned threads = std::min(threads_, static_cast<unsigned>(camera_.height));
  inBands(threads, camera_.height,
          [&](int v0, int v1) { renderRows(world_T_camera, stamp_s, v0, v1, scene, out.labels); });
  if (!world_.camera) {
    const float noise = lightFor(lighting_, stamp_s).noise;
    inBands(threads, camera_.height, [&](int v0, int v1) { encodeLinearCamera(noise, seed, v0, v1, scene, out.image); });
    return out;
  }
  out.exposure = meter(scene);
  inBands(threads, camera_.height, [&](int v0, int v1) { exposeRows(out.exposure, seed, v0, v1, scene, out.image); });
  return out;
}

Exposure
CameraRenderer::meter(const cv::Mat& scene) const
{
  const CameraResponse& response = *world_.camera;
  const CameraResponse::WhiteBalance balance = response.parameters().white_balance;
  if (balance == CameraResponse::WhiteBalance::none)
    return response.autoExposure(meanLuminance(scene));
  const std::array<double, 3> means = channelMeans(scene);
  const std::array<float, 3> gains =
      response.whiteBalance(balance == CameraResponse::WhiteBalance::grey_world ? means : channelMaxima(scene));
  // The mean luminance of the balanced frame: the gains are linear, so they scale the means.
  double luminance = 0.0;
  for (std::size_t c = 0; c < 3; ++c)
    luminance += bt709_luma[static_cast<Eigen::Index>(c)] * gains[c] * means[c];
  Exposure exposure = response.autoExposure(luminance);
  exposure.white_balance = gains;
  return exposure;
}

void
CameraRenderer::setThreads(unsigned threads)
{
  if (threads == 0)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::CameraRenderer::setThreads] threads = 0; expected >= 1");
  threads_ = threads;
}

void
CameraRenderer::renderRows(const Eigen::Isometry3d& world_T_camera, double stamp_s, int v0, int v1, cv::Mat& scene,
                           cv::Mat& labels) const
{
  const Light light = lightFor(lighting_, stamp_s);
  const Eigen::Matrix3f world_R_camera = world_T_camera.linear().cast<float>();
  const Eigen::Vector3f origin = world_T_camera.translation().cast<float>();
  const bool sun = light.sun_colour.squaredNorm() > 0.0f;
  std::optional<GroundPhotoSampler> photos;
  if (world_.ground_photos)
    photos.emplace(*world_.ground_photos);

  for (int v = v0; v < v1; ++v) {
    auto* linear = scene.ptr<cv::Vec3f>(v);
    auto* label = labels.ptr<std::uint8_t>(v);
    std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(camera_.width);
    for (int u = 0; u < camera_.width; ++u, ++i) {
      const Eigen::Vector3f ray = world_R_camera * rays_camera_[i];
      const WorldHit hit = world_.castRay(origin, ray, max_distance_m);
      Eigen::Vector3f colour;
      if (hit.label == no_class) {
        // Sky, brighter toward the horizon; the ground beyond the far limit fades into it.
        colour = light.sky * (0.85f + 0.15f * (1.0f - std::max(ray.z(), 0.0f)));
        label[u] = 255;
      }
      else {
        Eigen::Vector3f albedo;
        if (hit.obstacle >= 0) {
          const Obstacle& ob = world_.obstacles[static_cast<std::size_t>(hit.obstacle)];
          albedo = toLinear(ob.colour);
          if (ob.checkerboard_squares > 0 && ob.shape == Shape::box) {
            // The board's face: squares of side width / n in the box's (y, z) plane.
            const float c = std::cos(ob.yaw_rad), s = std::sin(ob.yaw_rad);
            const float local_y = -s * (hit.point.x() - ob.centre.x()) + c * (hit.point.y() - ob.centre.y());
            const float side = ob.size.y() / static_cast<float>(ob.checkerboard_squares);
            const int a = static_cast<int>(std::floor((local_y + 0.5f * ob.size.y()) / side));
            const int b = static_cast<int>(std::floor((hit.point.z() - ob.z_min_m) / side));
            albedo = ((a + b) & 1) ? Eigen::Vector3f(0.05f, 0.05f, 0.05f) : Eigen::Vector3f(0.92f, 0.92f, 0.92f);
          }
          else {
            albedo *= 0.9f + 0.2f * hashUnit(latticeIndex(hit.point.x() * 20.0f + hit.point.z() * 7.0f),
                                             latticeIndex(hit.point.y() * 20.0f + hit.point.z() * 13.0f), 41u);
          }
        }
        else {
          albedo = groundColour(hit.label, hit.region, hit.point.x(), hit.point.y(), photos ? &*photos : nullptr);
        }
        const Eigen::Vector3f lift = hit.point + 0.01f * hit.normal;
        // Sky visibility: under a roof only light from the sides arrives.
        // Ground points far from every obstacle skip the occlusion rays (the masks).
        const bool on_ground = hit.obstacle < 0;
        const float sky_view = (!on_ground || sky_mask_.mayBeOccluded(hit.point.x(), hit.point.y())) &&
                                       world_.occluded(lift, Eigen::Vector3f::UnitZ(), 20.0f)
                                   ? 0.45f
                                   : 1.0f;
        Eigen::Vector3f irradiance = light.ambient * sky_view * (0.75f + 0.25f * std::max(hit.normal.z(), 0.0f));
        if (sun) {
          const float n_dot_l = hit.normal.dot(light.sun_direction);
          if (n_dot_l > 0.0f && !((!on_ground || sun_mask_.mayBeOccluded(hit.point.x(), hit.point.y())) &&
                                  world_.occluded(lift, light.sun_direction, shadow_length_m)))
            irradiance += light.sun_colour * n_dot_l;
        }
        if (light.lamps) {
          // The nearest street lamps of a lattice; the lamps are not solids.
          const float lx = std::round(hit.point.x() / lamp_spacing_m), ly = std::round(hit.point.y() / lamp_spacing_m);
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
              const Eigen::Vector3f lamp((lx + dx) * lamp_spacing_m, (ly + dy) * lamp_spacing_m, lamp_height_m);
              const Eigen::Vector3f to_lamp = lamp - hit.point;
              const float d2 = to_lamp.squaredNorm();
              const float cosine = std::max(hit.normal.dot(to_lamp) / std::sqrt(d2), 0.0f);
              irradiance += Eigen::Vector3f(1.0f, 0.72f, 0.38f) * (4.0f * cosine / (d2 + 1.0f));
            }
        }
        colour = albedo.cwiseProduct(irradiance);
        label[u] = static_cast<std::uint8_t>(hit.label);
      }
      linear[u] = cv::Vec3f(colour[0], colour[1], colour[2]);
    }
  }
}

void
CameraRenderer::encodeLinearCamera(float noise, std::uint32_t seed, int v0, int v1, const cv::Mat& scene,
                                   cv::Mat& image) const
{
  for (int v = v0; v < v1; ++v) {
    const auto* linear = scene.ptr<cv::Vec3f>(v);
    auto* bgr = image.ptr<cv::Vec3b>(v);
    std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(camera_.width);
    for (int u = 0; u < camera_.width; ++u, ++i) {
      // One output noise for the three channels, as this camera always had.
      const float n = noise * pixelNoise(seed, static_cast<std::uint32_t>(i), 51u);
      for (int c = 0; c < 3; ++c) {
        const float value = std::clamp(linear[u][c] + n, 0.0f, 1.0f);
        bgr[u][2 - c] = static_cast<std::uint8_t>(255.0f * value + 0.5f);
      }
    }
  }
}

void
CameraRenderer::exposeRows(const Exposure& exposure, std::uint32_t seed, int v0, int v1, const cv::Mat& scene,
                           cv::Mat& image) const
{
  const CameraResponse& response = *world_.camera;
  const float total = exposure.total();
  for (int v = v0; v < v1; ++v) {
    const auto* linear = scene.ptr<cv::Vec3f>(v);
    auto* bgr = image.ptr<cv::Vec3b>(v);
    std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(camera_.width);
    for (int u = 0; u < camera_.width; ++u, ++i) {
      // Shot and read noise per channel (a Bayer sensor's photosites are independent); the white
      // balance scales signal and noise after the sensor.
      for (int c = 0; c < 3; ++c) {
        const float e = linear[u][c];
        const float n = response.noiseSigma(exposure, e) * pixelNoise(seed, static_cast<std::uint32_t>(i), 54u + 3u * c);
        bgr[u][2 - c] = response.encode(exposure.white_balance[static_cast<std::size_t>(c)] * (total * e + n));
      }
    }
  }
}

} // namespace pcl_terrain::simulation
