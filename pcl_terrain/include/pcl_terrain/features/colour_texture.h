// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Camera descriptors beyond the dissertation's (issue 16): chromaticity, colour texture and
// rotation-invariant patterns at several radii. The dissertation's LBP, LTP and TSURF stay in
// image_cell_features.h with their exact output.

#include <opencv2/core/mat.hpp>

#include <array>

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

} // namespace pcl_terrain
