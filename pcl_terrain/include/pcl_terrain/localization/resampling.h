// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <random>
#include <vector>

namespace pcl_terrain {

/** \brief Draws `count` indices with replacement, each in proportion to its weight, by
 * low-variance (systematic) resampling (Thrun et al. 2005, Tab. 4.4): one random offset
 * r ∈ [0, W/count) and the indices under r + m W/count, m = 0…count−1, on the cumulative
 * weights (W their sum). O(N + count).
 * \details Unlike independent (multinomial) draws, index i is drawn ⌊count w_i / W⌋ or
 * ⌈count w_i / W⌉ times, so that resampling adds no variance of its own beyond that rounding;
 * drawn indices come out ascending.
 * \param[in] weights non-negative, not all zero (unnormalized is fine)
 * \param[in] count the number of draws, ≥ 0
 * \param[in,out] rng the random generator (one draw)
 * \param[out] drawn the `count` drawn indices (its storage is reused)
 * \throws InvalidInput for an empty weight vector, a negative or non-finite weight, a zero sum,
 * or a negative count
 * \ingroup localization
 */
void
lowVarianceResample(const std::vector<double>& weights, int count, std::mt19937& rng, std::vector<int>& drawn);

/** \brief The effective sample size (Σ w)² / Σ w² of weighted particles (Liu 1996): N for equal
 * weights, 1 when one particle holds all the weight; 0 for no weight. */
double
effectiveSampleSize(const std::vector<double>& weights);

/** \brief The KLD bound of Fox (2003): the particles needed so that, with probability 1 − δ,
 * the Kullback–Leibler distance between the sampled and the true posterior, over `bins`
 * occupied histogram bins, stays below ε:
 * n = (k − 1)/(2ε) · (1 − 2/(9(k − 1)) + √(2/(9(k − 1))) z_{1−δ})³, with k = bins.
 * \param[in] bins occupied bins k (≤ 1 gives 1)
 * \param[in] epsilon ε > 0
 * \param[in] z_quantile z_{1−δ}, the upper 1 − δ quantile of the standard normal
 * \ingroup localization
 */
int
kldSampleSize(int bins, double epsilon, double z_quantile);

} // namespace pcl_terrain
