// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/simulation/world.h>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::simulation {

/** \brief The four lighting settings of §4.6.
 * \ingroup simulation
 */
enum class Lighting : std::uint8_t {
  morning, ///< cloudy morning: no direct sunlight, soft light, no cast shadows
  midday,  ///< sunny midday: high sun, hard cast shadows
  dusk,    ///< dusk: low orange sun, long shadows, brightness falling over the drive
  night    ///< night: dim diffuse light of street lamps, strong sensor noise
};

/** \brief `morning`, `midday`, `dusk` or `night`.
 * \ingroup simulation */
std::string
lightingName(Lighting lighting);

/** \brief Parses a lighting name.
 * \throws InvalidParameter for another name, listing the four
 * \ingroup simulation */
Lighting
parseLighting(const std::string& name);

/** \brief A rendered frame: the colour image and the true class per pixel.
 * \ingroup simulation
 */
struct CameraImage {
  cv::Mat image;  ///< CV_8UC3, BGR (OpenCV's order)
  cv::Mat labels; ///< CV_8UC1, World label per pixel, 255 for the sky
  /// what World::camera chose for this frame (shutter 1, gain 1, white balance 1 for the linear camera)
  Exposure exposure;
};

/** \brief Renders the world through a CameraModel (pinhole + distortion) by ray casting each pixel.
 * \details Ground pixels show a procedural texture per class (Relief decides the pattern: joints
 * of cobblestones and tiles, gravel speckle, grass streaks, asphalt grain), varied per region in
 * brightness and hue, or, for a class with photographs in World::ground_photos, a real photo
 * per ground tile (GroundPhotoLibrary, decoded to linear light); obstacles are flat-coloured, boards show a checkerboard. Lighting: ambient
 * plus, for midday and dusk, a sun with shadow rays against the obstacles; the covered passage's
 * roof therefore darkens the ground beneath it. Pixel rays are undistorted once at construction.
 * \note Deterministic for (pose, stamp, seed). Thread safety: render() is const.
 * \code
 * simulation::CameraRenderer renderer(world, camera_model, simulation::Lighting::midday);
 * const simulation::CameraImage frame = renderer.render(world_T_camera, 0.0, 7);
 * \endcode
 * \ingroup simulation
 */
class CameraRenderer {
public:
  /** \brief Keeps a reference to `world`.
   * \throws InvalidParameter if the camera model is invalid */
  CameraRenderer(const World& world, const CameraModel& camera, Lighting lighting);

  /** \brief Renders one frame.
   * \param[in] world_T_camera pose of the OpenCV camera frame in the world
   * \param[in] stamp_s time since the start of the drive (dusk darkens with it)
   * \param[in] seed image noise seed
   */
  CameraImage
  render(const Eigen::Isometry3d& world_T_camera, double stamp_s, std::uint32_t seed) const;

  /** \brief Renders with `threads` threads, each a band of rows (default 1: the caller's thread).
   * \details The image is the same for any number of threads (the noise is per pixel). On a
   * shared machine more threads than free cores gain nothing.
   * \throws InvalidParameter for 0 */
  void
  setThreads(unsigned threads);

  /** \brief Threads render() uses. */
  unsigned
  getThreads() const noexcept
  {
    return threads_;
  }

private:
  /** The texture colour (linear RGB in [0, 1]) of class `class_index` of region `region` at world
   * (x, y), before lighting: the class's photo (through `photos`) where World::ground_photos has one. */
  Eigen::Vector3f
  groundColour(int class_index, int region, float x, float y, GroundPhotoSampler* photos) const;

  /** Cells of the map (0.5 m) where a ground point's ray toward a light may meet an obstacle. */
  struct OcclusionMask {
    Eigen::Vector2f origin{0.0f, 0.0f};
    int cols{0};
    int rows{0};
    std::vector<std::uint8_t> cells;

    bool
    mayBeOccluded(float x, float y) const;
  };

  OcclusionMask
  occlusionMask(const Eigen::Vector3f& toward_light) const;

  /** The scene's linear light and labels of rows [v0, v1). */
  void
  renderRows(const Eigen::Isometry3d& world_T_camera, double stamp_s, int v0, int v1, cv::Mat& scene,
             cv::Mat& labels) const;

  /** Without World::camera: the linear value plus the lighting's output noise, as 8 bits. */
  void
  encodeLinearCamera(float noise, std::uint32_t seed, int v0, int v1, const cv::Mat& scene, cv::Mat& image) const;

  /** With World::camera: the frame's white balance (if any) and auto exposure from its scene. */
  Exposure
  meter(const cv::Mat& scene) const;

  /** With World::camera: exposure, sensor noise, white balance and encoding of CameraResponse. */
  void
  exposeRows(const Exposure& exposure, std::uint32_t seed, int v0, int v1, const cv::Mat& scene, cv::Mat& image) const;

  const World& world_;
  CameraModel camera_;
  Lighting lighting_;
  unsigned threads_{1};
  std::vector<Eigen::Vector3f> rays_camera_;
  std::vector<Eigen::Vector3f> patch_colours_; // per region + 1 (0 = the default ground), before texture
  OcclusionMask sky_mask_;
  OcclusionMask sun_mask_;
};

} // namespace pcl_terrain::simulation
