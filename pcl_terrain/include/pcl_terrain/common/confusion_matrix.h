// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

#include <vector>

namespace pcl_terrain {

/** \brief Counts of (true class, predicted class) pairs, and the classification rate of §4.6.
 * \ingroup common
 */
class ConfusionMatrix {
public:
  /** \brief An empty K × K matrix. \throws InvalidParameter unless classes >= 1 */
  explicit ConfusionMatrix(int classes);

  /** \brief Counts one sample; a truth of no_class is skipped.
   * \throws InvalidParameter if a class is out of range */
  void
  add(int truth, int predicted);

  /** \brief Counts every pair of two equally long label lists. */
  void
  add(const std::vector<int>& truth, const std::vector<int>& predicted);

  /** \brief Adds another matrix of the same size (e.g. the folds of a cross-validation). */
  ConfusionMatrix&
  operator+=(const ConfusionMatrix& other);

  /** \brief counts()(t, p): samples of true class t predicted as p. */
  const Eigen::MatrixXd&
  counts() const
  {
    return counts_;
  }

  /** \brief True-positive rate of class k (recall); NaN for a class without samples. */
  double
  truePositiveRate(int k) const;

  /** \brief The classification rate: the mean true-positive rate over the classes that have
   * samples (§4.6); NaN when there is no sample at all. */
  double
  classificationRate() const;

  /** \brief Fraction of all samples classified correctly. */
  double
  accuracy() const;

private:
  Eigen::MatrixXd counts_;
};

} // namespace pcl_terrain
