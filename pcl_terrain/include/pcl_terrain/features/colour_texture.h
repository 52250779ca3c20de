// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Camera descriptors beyond the dissertation's (issue 16): chromaticity, colour texture and
// rotation-invariant patterns at several radii. The dissertation's LBP, LTP and TSURF stay in
// image_cell_features.h with their exact output.

#include <opencv2/core/mat.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace pcl_terrain {

/** \brief Bins per axis of the a*b* histogram of chromaticityStatistics(). */
inline constexpr int chromaticity_bins = 8;
/** \brief The a*b* histogram spans [−chromaticity_range, chromaticity_range) on both axes, in
 * OpenCV's 8-bit Lab units (a* = A − 128); values beyond count in the edge bins. Terrain colours
 * are weakly saturated: grass reaches |a*|, |b*| ≈ 30, asphalt and gravel stay near 0. */
inline constexpr int chromaticity_range = 32;
/** \brief Length of chromaticityStatistics(): mean and standard deviation of a* and b*, then the
 * chromaticity_bins² histogram. */
inline constexpr int chromaticity_length = 4 + chromaticity_bins * chromaticity_bins;

/** \brief Length of opponentLbpHistograms(): a 256-bin LBP histogram per opponent channel. */
inline constexpr int opponent_lbp_length = 3 * 256;

/** \brief The radii of multiRadiusRiu2Histograms(), pixels. */
inline constexpr std::array<int, 3> riu2_radii{1, 2, 3};
/** \brief Bins of one LBP^riu2 histogram with P = 8: the 9 uniform patterns by their number of
 * ones (0…8), then all non-uniform patterns. */
inline constexpr int riu2_bins = 10;
/** \brief Length of multiRadiusRiu2Histograms(). */
inline constexpr int multi_radius_riu2_length = riu2_bins * static_cast<int>(riu2_radii.size());

/** \brief Chromaticity of the masked pixels of a BGR image in CIE Lab: the lighting changes
 * mostly L*, the surface's colour shows in a* and b*.
 * \details OpenCV's 8-bit Lab (cv::COLOR_BGR2Lab), a* = A − 128, b* = B − 128, so a grey pixel
 * has a* = b* = 0. Output: mean a*, standard deviation a* (of the population), mean b*,
 * standard deviation b*, then the histogram of (a*, b*) over chromaticity_bins × chromaticity_bins
 * bins of width 2 · chromaticity_range / chromaticity_bins (row = a* bin, column = b* bin, values
 * outside the range clamped into the edge bins), normalized to sum 1. All 0 when no pixel counts.
 * \param[in] bgr CV_8UC3 image
 * \param[in] bounds region of the image; mask has its size (empty mask = the whole region)
 * \param[out] out chromaticity_length values
 * \throws InvalidInput if bgr is not CV_8UC3 or bounds leaves it
 * \code
 * float colour[pcl_terrain::chromaticity_length];
 * pcl_terrain::chromaticityStatistics(image, patch.bounds, patch.mask, colour);
 * \endcode
 * \ingroup features
 */
void
chromaticityStatistics(const cv::Mat& bgr, const cv::Rect& bounds, const cv::Mat& mask, float* out);

/** \brief LBP histograms (Eq. 2.4, neighbours as lbpHistogram()) of the opponent colour channels
 * O1 = (R − G)/√2, O2 = (R + G − 2B)/√6, O3 = (R + G + B)/√3 of the masked pixels.
 * \details The pattern compares neighbours with the centre only, so each channel is taken without
 * its positive scale (R − G, R + G − 2B, R + G + B, exact integers): O3 is then the grey-level LBP
 * of the channel mean, O1 and O2 the texture of the colour contrast. Each histogram is normalized
 * by the pixels counted (those with 8 neighbours in the image); all 0 when none counts.
 * \param[in] bgr CV_8UC3 image
 * \param[in] bounds region of the image; mask has its size (empty mask = the whole region)
 * \param[out] out opponent_lbp_length values: O1 bins 0–255, O2 256–511, O3 512–767
 * \throws InvalidInput if bgr is not CV_8UC3 or bounds leaves it
 * \ingroup features
 */
void
opponentLbpHistograms(const cv::Mat& bgr, const cv::Rect& bounds, const cv::Mat& mask, float* out);

/** \brief Rotation-invariant uniform LBP (LBP^riu2, P = 8; Ojala, Pietikäinen and Mäenpää 2002) of
 * the masked pixels of a grey image at the radii riu2_radii, concatenated.
 * \details At radius R the 8 neighbours lie on a circle, at angles 2πi/8 from the right going
 * clockwise on screen, and are sampled bilinearly with weights in 1/16 per axis (exact integer
 * arithmetic, so a uniform patch compares equal and a 90° rotation of the image gives the same
 * patterns); bit i = neighbour ≥ centre. A pattern with at most two 0/1 changes around the circle
 * counts in the bin of its number of ones, any other in bin 9. Each radius counts the pixels whose
 * circle lies inside the image and normalizes by them; all 0 when none counts.
 * \param[in] grey CV_8U image
 * \param[in] bounds region of the image; mask has its size (empty mask = the whole region)
 * \param[out] out multi_radius_riu2_length values: radius 1 bins 0–9, radius 2 bins 10–19, …
 * \throws InvalidInput if grey is not CV_8U or bounds leaves it
 * \code
 * float patterns[pcl_terrain::multi_radius_riu2_length];
 * pcl_terrain::multiRadiusRiu2Histograms(grey, patch.bounds, patch.mask, patterns);
 * \endcode
 * \ingroup features
 */
void
multiRadiusRiu2Histograms(const cv::Mat& grey, const cv::Rect& bounds, const cv::Mat& mask, float* out);

/** \brief a*, b* of OpenCV's 8-bit CIE Lab (cv::COLOR_BGR2Lab less 128) of `count` BGR pixels, bit
 * for bit, without L*.
 * \details The fixed-point arithmetic of OpenCV 4's 8-bit conversion (imgproc's RGB2Lab_b): sRGB
 * to linear by a 256-entry table (scaled by 255 · 2^3), the XYZ matrix over the D65 white in
 * 2^-12 steps, f(t) (the cube root above (6/29)^3) by a 3072-entry table in 2^-15 steps, a* =
 * 500 (f(X) − f(Y)), b* = 200 (f(Y) − f(Z)) rounded and saturated to the 8-bit range. The tables
 * are computed with cv::softfloat as OpenCV computes them, so the values equal cv::cvtColor's for
 * every one of the 2^24 colours (a test compares all of them); L* and the interleaved 3-channel
 * image are what it leaves out, and with them half of cv::cvtColor's time.
 * \param[in] bgr `count` pixels, 3 bytes each (B, G, R)
 * \param[out] a_star `count` values a* = A − 128, −128…127
 * \param[out] b_star `count` values b* = B − 128
 * \throws InvalidParameter if count is negative
 * \code
 * std::vector<std::int8_t> a(image.cols), b(image.cols);
 * pcl_terrain::bgrToLabChroma(image.ptr<std::uint8_t>(row), image.cols, a.data(), b.data());
 * \endcode
 * \ingroup features
 */
void
bgrToLabChroma(const std::uint8_t* bgr, int count, std::int8_t* a_star, std::int8_t* b_star);

/** \brief The per-pixel codes of one frame's region from which multiRadiusRiu2Histograms() and
 * chromaticityStatistics() of any patch inside it are counted: the fast path of a frame's grid.
 * \details Neighbouring cells' bounding boxes overlap, and a descriptor per patch evaluated the
 * patterns and the Lab conversion of every box pixel, so most pixels several times. Here each
 * pixel of the region is coded once per frame — one number for its LBP^riu2 bins at the three
 * radii (each bin or "outside" when the circle leaves the image), its a*, b* (bgrToLabChroma())
 * and its a*b* histogram bin —, and each patch only counts the codes under its mask. A pixel's
 * codes depend on the image alone, not on the patch, so the histograms are bit for bit those of
 * the per-patch functions. The buffers are reused by the next compute call: not thread-safe, one
 * object per thread (ImageCellFeatureExtractor keeps one per thread).
 * \code
 * pcl_terrain::PixelCodeMaps codes;
 * codes.computeRiu2(grey, region);        // region: the union of the patches' bounds
 * codes.computeChromaticity(bgr, region);
 * for (const auto& patch : patches) {
 *   codes.riu2Histograms(patch.bounds, patch.mask, row);
 *   codes.chromaticityStatistics(patch.bounds, patch.mask, row + pcl_terrain::multi_radius_riu2_length);
 * }
 * \endcode
 * \ingroup features
 */
class PixelCodeMaps {
public:
  /** \brief Codes the LBP^riu2 bins at riu2_radii of every pixel of region.
   * \param[in] grey CV_8U image (the whole frame: circles may reach beyond region)
   * \param[in] region part of the image the patches will lie in
   * \throws InvalidInput if grey is not CV_8U or region leaves it */
  void
  computeRiu2(const cv::Mat& grey, const cv::Rect& region);

  /** \brief Codes a*, b* (bgrToLabChroma()) and the a*b* histogram bin of every pixel of region.
   * \param[in] bgr CV_8UC3 image
   * \param[in] region part of the image the patches will lie in
   * \throws InvalidInput if bgr is not CV_8UC3 or region leaves it */
  void
  computeChromaticity(const cv::Mat& bgr, const cv::Rect& region);

  /** \brief multiRadiusRiu2Histograms() of a patch, counted from the codes.
   * \param[in] bounds patch in image coordinates; mask has its size (empty mask = the whole box)
   * \param[out] out multi_radius_riu2_length values
   * \throws InvalidInput if bounds leaves the region of the last computeRiu2() or the mask does
   * not match bounds */
  void
  riu2Histograms(const cv::Rect& bounds, const cv::Mat& mask, float* out) const;

  /** \brief chromaticityStatistics() of a patch, counted from the Lab codes.
   * \param[out] out chromaticity_length values
   * \throws InvalidInput if bounds leaves the region of the last computeChromaticity() or the
   * mask does not match bounds */
  void
  chromaticityStatistics(const cv::Rect& bounds, const cv::Mat& mask, float* out) const;

private:
  cv::Rect riu2_region_, lab_region_;
  cv::Mat riu2_;           ///< CV_16U: (bin at radius 1 · 11 + bin at radius 2) · 11 + bin at radius 3; riu2_bins = outside
  cv::Mat a_star_, b_star_; ///< CV_8S a*, b* of lab_region_
  cv::Mat chroma_bin_;     ///< CV_8U a*b* histogram bin of lab_region_
  std::vector<std::uint8_t> radius_bins_; ///< scratch: one row of bins per radius
};

} // namespace pcl_terrain
