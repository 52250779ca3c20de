// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::simulation {

/** \brief Alpha at and above which a pixel of a photograph is surface (deep-pavements masks are 0 or 255).
 * \ingroup simulation */
constexpr int ground_photo_opaque_alpha = 128;

/** \brief A photograph prepared for the ground: linear RGB of the opaque part.
 * \details fromImage() crops the image to the bounding box of its opaque pixels and gives every
 * transparent pixel inside the box the colour of the nearest opaque one, so that sampling
 * (bilinear, mirrored beyond the edges) never shows a masked-out pixel. The 8-bit sRGB values
 * are decoded to linear light (IEC 61966-2-1) for the renderer's lighting model.
 * \ingroup simulation
 */
struct GroundPhoto {
  cv::Mat linear_rgb; ///< CV_32FC3, channels R, G, B in [0, 1]

  /** \brief Prepares a decoded image (CV_8UC1, CV_8UC3 BGR or CV_8UC4 BGRA).
   * \param[in] image the decoded photograph
   * \param[in] name the file, for messages
   * \throws InvalidInput naming `name` for another pixel type or an image without an opaque pixel
   */
  static GroundPhoto
  fromImage(const cv::Mat& image, const std::string& name);

  /** \brief The linear colour at photo pixel coordinates (u right, v down; pixel centres at
   * integers), bilinear, mirrored beyond the edges so that tiling shows no seam. */
  Eigen::Vector3f
  sample(float u, float v) const;
};

/** \brief sRGB 8-bit value → linear light in [0, 1] (IEC 61966-2-1).
 * \ingroup simulation */
float
srgbToLinear(std::uint8_t value);

/** \brief Where a ground tile shows its photograph: which one, turned, shifted and scaled how.
 * \ingroup simulation */
struct PhotoPlacement {
  int photo{0};                       ///< index into the class's photos
  float cos_yaw{1.0f};                ///< rotation of the photo on the ground
  float sin_yaw{0.0f};
  float pixels_per_metre{250.0f};     ///< 1 / metres_per_pixel, with the tile's scale jitter
  Eigen::Vector2f offset_px{0.0f, 0.0f}; ///< photo pixel at the tile's centre
  Eigen::Vector2f tile_centre{0.0f, 0.0f}; ///< world (x, y) of the tile's centre, metres
};

/** \brief Real photographs per terrain class, mapped onto the simulated ground (a harder camera
 * than the procedural textures, issue 16).
 * \details The ground is cut into square tiles of `tile_m` (world-aligned); each (region, tile)
 * draws from the seed one photo of its class, a rotation in [0, 2π), an offset anywhere in the
 * photo and a scale of metres_per_pixel · (1 ± scale_jitter). Inside the tile the photo repeats,
 * mirrored. Deterministic for (seed, region, tile); the photos are decoded once (io::readWorld()),
 * and the library is immutable afterwards, so one may be shared by threads and World copies.
 * \code
 * simulation::GroundPhotoLibrary photos(7);
 * photos.addClass(0, {simulation::GroundPhoto::fromImage(cv::imread("asphalt.png", cv::IMREAD_UNCHANGED), "asphalt.png")}, 0.004f);
 * const Eigen::Vector3f linear = photos.colour(0, 3, 1.0f, 2.0f);
 * \endcode
 * \ingroup simulation
 */
class GroundPhotoLibrary {
public:
  /** \brief How the photos are laid. */
  struct Parameters {
    float tile_m{2.0f};         ///< side of a ground tile with one photo, metres
    float scale_jitter{0.1f};   ///< relative spread of the scale between tiles, [0, 0.5]
  };

  /** \brief An empty library drawing its placements from `seed`.
   * \throws InvalidParameter for tile_m ≤ 0 or scale_jitter outside [0, 0.5] */
  GroundPhotoLibrary(std::uint32_t seed, const Parameters& parameters);

  /** \brief An empty library with the default Parameters. */
  explicit GroundPhotoLibrary(std::uint32_t seed) : GroundPhotoLibrary(seed, Parameters{}) {}

  /** \brief Gives class `class_index` its photographs at `metres_per_pixel` of ground per pixel.
   * \throws InvalidParameter for a negative class, no photos, or metres_per_pixel ≤ 0 */
  void
  addClass(int class_index, std::vector<GroundPhoto> photos, float metres_per_pixel);

  /** \brief Whether class `class_index` has photographs (else the renderer keeps its procedural texture). */
  bool
  hasPhotos(int class_index) const noexcept;

  /** \brief The photos of a class (empty for none). */
  const std::vector<GroundPhoto>&
  photos(int class_index) const;

  /** \brief The placement of the tile holding (x, y) of region `region` (-1: the default ground).
   * \throws InvalidParameter if the class has no photos */
  PhotoPlacement
  placement(int class_index, int region, float x, float y) const;

  /** \brief The photo pixel (u, v) that world (x, y) shows under `placement`. */
  static Eigen::Vector2f
  photoPixel(const PhotoPlacement& placement, float x, float y);

  /** \brief The linear colour that world (x, y) shows under `placement`, a placement of class `class_index`. */
  Eigen::Vector3f
  colourUnder(const PhotoPlacement& placement, int class_index, float x, float y) const;

  /** \brief The linear colour of class `class_index` of region `region` at world (x, y).
   * \throws InvalidParameter if the class has no photos */
  Eigen::Vector3f
  colour(int class_index, int region, float x, float y) const;

  /** \brief The parameters. */
  const Parameters&
  parameters() const noexcept
  {
    return parameters_;
  }

private:
  struct ClassPhotos {
    std::vector<GroundPhoto> photos;
    float metres_per_pixel{0.004f};
  };

  const ClassPhotos&
  classPhotos(int class_index) const;

  std::uint32_t seed_;
  Parameters parameters_;
  std::vector<ClassPhotos> classes_; // by class index; empty photos = procedural
};

/** \brief GroundPhotoLibrary::colour() for a run of nearby points: keeps the placement of the last
 * tile, since a camera row's ground pixels fall on one tile dozens of pixels at a time.
 * \details The colours are those of GroundPhotoLibrary::colour() (a placement depends on its tile
 * alone); only the placement's hashes and sine are not recomputed per point.
 * \note Not thread-safe: one per thread (CameraRenderer keeps one per band of rows). The library
 * must outlive the sampler.
 * \code
 * simulation::GroundPhotoSampler sampler(photos);
 * for (int u = 0; u < 640; ++u)
 *   row[u] = sampler.colour(0, 3, 1.0f + 0.001f * u, 2.0f);
 * \endcode
 * \ingroup simulation
 */
class GroundPhotoSampler {
public:
  /** \brief Samples `library`. */
  explicit GroundPhotoSampler(const GroundPhotoLibrary& library) : library_(library) {}

  /** \brief GroundPhotoLibrary::colour(class_index, region, x, y).
   * \throws InvalidParameter if the class has no photos */
  Eigen::Vector3f
  colour(int class_index, int region, float x, float y);

private:
  const GroundPhotoLibrary& library_;
  int class_index_{-1}; // the tile whose placement_ is kept; class -1: none yet
  int region_{-1};
  float tile_x_{0.0f};
  float tile_y_{0.0f};
  PhotoPlacement placement_;
};

} // namespace pcl_terrain::simulation
