// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/common/feature_matrix.h>
#include <pcl_terrain/grid/terrain_grid.h>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <array>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Rules for a projected cell to count for the camera (§4.6). */
struct CellPatchParameters {
  int min_pixels{200};  ///< minimum pixels of a usable patch (200, §4.6)
  int min_side{10};     ///< minimum width and height of its bounding box, pixels (10, §4.6)
  int edge_samples{4};  ///< points per cell edge projected, so that lens distortion bends the edges

  /** \brief Throws InvalidParameter naming the first invalid field (prefix + name). */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief The image region of one grid cell: its ground polygon projected into the image (§4.5).
 * \ingroup features
 */
struct CellPatch {
  int cell{-1};             ///< linear cell index
  cv::Rect bounds;          ///< bounding box of the mask, inside the image
  cv::Mat mask;             ///< CV_8U, bounds.size(); 255 = pixel of the cell
  int pixel_count{0};       ///< non-zero pixels of mask
  Eigen::Vector2f centre{0.0f, 0.0f}; ///< projected cell centre, pixels (may lie outside the image)
  bool usable{false};       ///< pixel_count >= min_pixels and both sides of bounds >= min_side
};

/** \brief Rasterizes a polygon given in pixels (vertices in order) clipped to a width × height
 * image; pixel (u, v) is inside when its centre (u + 0.5, v + 0.5) is, as cv::fillPoly decides
 * with sub-pixel vertices.
 * \return the patch (cell = -1, centre = vertex mean); pixel_count 0 if it misses the image
 * \ingroup features
 */
CellPatch
rasterizePolygon(const std::vector<Eigen::Vector2d>& polygon,
                 int width,
                 int height,
                 const CellPatchParameters& parameters = CellPatchParameters());

/** \brief Projects the ground polygon of every grid cell into the camera image (§4.5).
 * \details A cell is projected only if all its (subdivided) edge points lie in front of the
 * camera; cells whose patch misses the image are left out, so the result lists only cells with at
 * least one pixel, ascending by cell; `usable` tells which count for the camera (§4.6).
 * \param[in] grid the grid; its groundFromSensor() takes LiDAR-frame points into the ground frame
 * \param[in] camera intrinsics, distortion and camera_T_lidar
 * \throws InvalidParameter for invalid camera or patch parameters
 * \ingroup features
 */
std::vector<CellPatch>
projectCellPatches(const TerrainGrid& grid,
                   const CameraModel& camera,
                   const CellPatchParameters& parameters = CellPatchParameters());

/** \brief The image descriptors of §2.2 and §4.4, and those added beyond the dissertation
 * (features/colour_texture.h; docs/results-cellwise.md, "Camera descriptors beyond the dissertation"). */
enum class ImageFeatureType {
  lbp,          ///< local binary pattern histogram, 256 bins (Eq. 4.6)
  ltp,          ///< local ternary pattern histograms, 2 × 256 bins (Eq. 4.7)
  tsurf,        ///< upright SURF at the patch centre with a fixed scale, 64 values (Eq. 4.8)
  mean_rgb,     ///< mean red, green, blue of the patch, 0–255 (for the CRF)
  colour,       ///< Lab chromaticity: mean and deviation of a*, b* and their histogram, 68 values
  opponent_lbp, ///< LBP histogram per opponent colour channel, 3 × 256 bins
  lbp_riu2,     ///< rotation-invariant uniform LBP at radii 1, 2, 3, 3 × 10 bins
  colour_texture, ///< the combined descriptor: the parts of imageFeatureParts(), concatenated
  colour_texture_tsurf, ///< colour_texture then TSURF (σ = tsurf_scale): the ablation's candidate with shape
  /** colour_texture measured on the ground-rectified view (features/ground_view.h) at
   * ground_resolution_mm, so that texture has the same metric scale in every cell */
  colour_texture_rectified
};

/** \brief The names of the image descriptors in ImageFeatureType's order, the dissertation's
 * first: what imageFeatureType() parses and imageFeatureTypeName() gives. */
inline constexpr std::array<const char*, 10> image_feature_set_names{
    "lbp", "ltp", "tsurf", "mean_rgb", "colour", "opponent_lbp",
    "lbp_riu2", "colour_texture", "colour_texture_tsurf", "colour_texture_rectified"};
static_assert(static_cast<std::size_t>(ImageFeatureType::colour_texture_rectified) + 1 == image_feature_set_names.size(),
              "one name per ImageFeatureType");

/** \brief The feature set `pcl_terrain train` uses for images when no `-f` is given: the best of
 * the camera ablation (docs/results-cellwise.md). */
inline constexpr const char* recommended_image_feature_set = "colour_texture";

/** \brief Parameters of the image descriptors. */
struct ImageFeatureParameters {
  ImageFeatureType type{ImageFeatureType::ltp};
  int ltp_threshold{9};      ///< k of Eq. 2.5 (9 was best in §4.6), grey levels
  float tsurf_scale{30.0f};  ///< σ of TSURF (30 was best in §4.6), pixels: the window is 20σ
  bool tsurf_gaussian{true}; ///< weight wavelet responses by a Gaussian (σ = 3.3 s) as SURF does
  /** TSURF of the cell patch alone, without the image around it (Tab. 4.4, "TSURF (isolated
   * patches)"): before the integral image, every pixel outside the patch's mask is set to the
   * patch's mean grey (isolatedPatchImage()), so the cut edge adds no response and wavelets that
   * see only the fill give 0. Costs one full-image integral per patch instead of one per image. */
  bool tsurf_isolated{false};
  /** Ground sampling of colour_texture_rectified's view, millimetres per view pixel: radii 1–3 px
   * of its patterns are then 4–12 mm on the ground in every cell. 4 mm: the coarsest of the
   * resolutions whose 5-fold rate on the training drive was within noise of the best (2–4 mm,
   * docs/results-cellwise.md, "Texture at a fixed metric scale"); it is also about the ground
   * sampling along the view of the nearest usable cells of the FX6 camera, so that near cells are
   * hardly subsampled. */
  float ground_resolution_mm{4.0f};

  /** \brief Throws InvalidParameter naming the first invalid field (prefix + name). */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief Parses one of image_feature_set_names. \throws InvalidParameter for another name, listing them */
ImageFeatureType
imageFeatureType(const std::string& name);
/** \brief The name imageFeatureType() parses. */
std::string
imageFeatureTypeName(ImageFeatureType type);
/** \brief The single descriptors a descriptor concatenates: `{type}`, or for the combined sets their parts. */
std::vector<ImageFeatureType>
imageFeatureParts(ImageFeatureType type);
/** \brief Length of the descriptor: 256, 512, 64, 3, 68, 768, 30, or the sum of its parts. */
int
imageFeatureLength(ImageFeatureType type);
/** \brief Column names: `lbp_000`…, `ltp_upper_000`… `ltp_lower_255`, `tsurf_00_sum_dx`…, `mean_r`…,
 * `colour_a_mean`, `colour_a_std`, `colour_b_mean`, `colour_b_std`, `colour_ab_0_0`…,
 * `opponent_lbp_o1_000`…, `lbp_riu2_r1_0`…; the combined sets: those of their parts. */
std::vector<std::string>
imageFeatureNames(ImageFeatureType type);
/** \brief The feature-set name a model records, with the parameters that change the features:
 * `lbp`, `ltp k=9`, `tsurf sigma=30`, `tsurf sigma=30 flat` (no Gaussian), `tsurf sigma=30
 * isolated` (tsurf_isolated), `tsurf sigma=30 flat isolated`, `mean_rgb`, `colour`,
 * `opponent_lbp`, `lbp_riu2`; a combined set adds the parameters of its parts (`colour_texture_tsurf sigma=30`),
 * the rectified set its ground resolution (`colour_texture_rectified mm=4`). */
std::string
imageFeatureSetName(const ImageFeatureParameters& parameters);

/** \brief The image feature parameters a feature-set name says (the inverse of imageFeatureSetName()).
 * \param[in] feature_set a model's feature set, e.g. `ltp k=9`, `tsurf sigma=30 flat isolated`
 * \param[in] source where the name came from (a model file), for messages
 * \throws InvalidInput naming `source` if the set is not an image feature set or has an unknown word
 * \code
 * const auto parameters = pcl_terrain::imageFeatureSetParameters(forest.schema().feature_set, "ltp.forest");
 * \endcode
 */
ImageFeatureParameters
imageFeatureSetParameters(const std::string& feature_set, const std::string& source);

/** \brief The first word of a feature-set name: `lidar` or an image descriptor's name. */
std::string
featureSetKind(const std::string& feature_set);

/** \brief LBP histogram (Eq. 2.4) of the masked pixels of a grey image, normalized to sum 1.
 * \details Bit i of a pixel's pattern is s(c, p_i) for the neighbours p_0 … p_7 starting at the
 * right one and going clockwise on screen (right, below right, below, …, above right). Pixels on
 * the image border (without 8 neighbours) are skipped. All bins are 0 when no pixel counts.
 * \param[in] grey CV_8U image
 * \param[in] bounds region of the image; mask has its size (empty mask = the whole region)
 * \param[out] histogram 256 values
 * \ingroup features
 */
void
lbpHistogram(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask, float* histogram);

/** \brief LTP histograms (Eq. 2.5 with the second case p − c < −k): the upper pattern (p − c > k)
 * in bins 0–255, the lower pattern (p − c < −k) in bins 256–511, each normalized by the number of
 * pixels, as lbpHistogram(). \param[out] histogram 512 values
 * \ingroup features
 */
void
ltpHistogram(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask, int k, float* histogram);

/** \brief The TSURF descriptor (§4.4): upright SURF at a fixed point and scale from box-filter Haar
 * wavelets on an integral image.
 * \details Window 20s × 20s (s = round(σ), at least 1) centred at `centre`, 4 × 4 subregions of
 * 5 × 5 samples spaced s; at each sample the Haar wavelets of side 2s give dx (right half minus
 * left half) and dy (lower half minus upper half), optionally weighted by a Gaussian of σ = 3.3 s
 * around the centre; each subregion gives (Σdx, Σdy, Σ|dx|, Σ|dy|) (Eq. 4.5), subregions in
 * row-major order; the 64 values are scaled to unit length (all 0 for a flat window). Samples
 * whose wavelet leaves the image contribute nothing.
 * \param[in] integral CV_32S integral image of the grey image ((rows + 1) × (cols + 1))
 * \param[out] descriptor 64 values
 * \ingroup features
 */
void
tsurfDescriptor(const cv::Mat& integral, const Eigen::Vector2f& centre, float sigma, bool gaussian, float* descriptor);

/** \brief The grey image with everything but one patch replaced by the patch's mean grey: the
 * input of TSURF on isolated patches (ImageFeatureParameters::tsurf_isolated).
 * \details The fill is the rounded mean of the masked pixels of `bounds`, so a flat patch gives a
 * flat image and hence a zero TSURF descriptor whatever surrounds it.
 * \param[in] grey CV_8U image
 * \param[in] bounds the patch, inside the image; mask has its size (empty mask = the whole region)
 * \return a CV_8U image of grey's size
 * \ingroup features
 */
cv::Mat
isolatedPatchImage(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask);

/** \brief Mean R, G, B (0–255) of the masked pixels of a BGR image; 0 when no pixel counts.
 * \param[out] rgb 3 values \ingroup features */
void
meanRgb(const cv::Mat& bgr, const cv::Rect& bounds, const cv::Mat& mask, float* rgb);

/** \brief Image features of the usable cell patches of one frame. */
struct ImageCellFeatures {
  std::vector<int> cells;          ///< cells with a usable patch, ascending
  FeatureMatrix values;            ///< one row per entry of cells
  std::vector<CellPatch> patches;  ///< every projected patch, usable or not
};

/** \brief Computes one image descriptor (ImageFeatureType) for the grid cells seen by the camera (§4.4, §4.5).
 * \code
 * pcl_terrain::ImageFeatureParameters parameters;     // LTP, k = 9
 * pcl_terrain::ImageCellFeatureExtractor extractor(parameters);
 * const auto features = extractor.compute(image, grid, camera);
 * const auto p_image = model.probabilities(features.values);   // rows ↔ features.cells
 * \endcode
 * \note Stateless apart from its parameters; const methods are thread-safe.
 * \ingroup features
 */
class ImageCellFeatureExtractor {
public:
  /** \brief \throws InvalidParameter for invalid parameters */
  explicit ImageCellFeatureExtractor(const ImageFeatureParameters& parameters = ImageFeatureParameters(),
                                     const CellPatchParameters& patch_parameters = CellPatchParameters());

  /** \brief Features of the usable patches of the grid's cells.
   * \param[in] image CV_8UC3 (BGR) or CV_8UC1 image of camera's size
   * \throws InvalidInput if the image is empty, of another type, or of another size than the
   * camera calibration (the message names both sizes)
   */
  ImageCellFeatures
  compute(const cv::Mat& image, const TerrainGrid& grid, const CameraModel& camera) const;

  /** \brief Features of given patches (e.g. from projectCellPatches()).
   * \throws InvalidInput if a patch lies (partly) outside the image or its mask does not match
   * its bounds, or for colour_texture_rectified, which needs the grid and camera of compute() */
  FeatureMatrix
  computePatches(const cv::Mat& image, const std::vector<CellPatch>& patches) const;

  /** \brief The descriptor of a whole image (a texture crop): every pixel, or those whose alpha is
   * non-zero for a 4-channel image; TSURF at the image centre. A crop has no ground geometry:
   * colour_texture_rectified describes it as it is, as colour_texture does.
   * \throws InvalidInput for an empty image or an unsupported type */
  Eigen::VectorXf
  computeImage(const cv::Mat& image) const;

  /** \brief The parameters. */
  const ImageFeatureParameters&
  parameters() const
  {
    return parameters_;
  }

private:
  void
  describe(const cv::Mat& bgr, const cv::Mat& grey, const cv::Mat& integral, const CellPatch& patch, float* out) const;
  void
  describePart(ImageFeatureType part,
               const cv::Mat& bgr,
               const cv::Mat& grey,
               const cv::Mat& integral,
               const CellPatch& patch,
               float* out) const;
  /** colour_texture of the given cells on their ground-rectified view. */
  FeatureMatrix
  computeGroundView(const cv::Mat& image, const TerrainGrid& grid, const CameraModel& camera, const std::vector<int>& cells) const;
  /** TSURF with context: one integral image of the whole frame. */
  bool
  needsImageIntegral() const;

  ImageFeatureParameters parameters_;
  CellPatchParameters patch_parameters_;
};

} // namespace pcl_terrain
