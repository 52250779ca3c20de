// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>

#include <limits>

namespace pcl_terrain {

ConfusionMatrix::ConfusionMatrix(int classes)
{
  check::atLeast("pcl_terrain::ConfusionMatrix", "classes", classes, 1);
  counts_ = Eigen::MatrixXd::Zero(classes, classes);
}

void
ConfusionMatrix::add(int truth, int predicted)
{
  if (truth == no_class)
    return;
  const int k = static_cast<int>(counts_.rows());
  if (truth < 0 || truth >= k || predicted < 0 || predicted >= k)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::ConfusionMatrix::add] truth " << truth << ", prediction "
                                                                                      << predicted << "; expected classes in [0, "
                                                                                      << k << ")");
  counts_(truth, predicted) += 1.0;
}

void
ConfusionMatrix::add(const std::vector<int>& truth, const std::vector<int>& predicted)
{
  if (truth.size() != predicted.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::ConfusionMatrix::add] " << truth.size() << " true labels but "
                                                                               << predicted.size() << " predictions");
  for (std::size_t i = 0; i < truth.size(); ++i)
    add(truth[i], predicted[i]);
}

ConfusionMatrix&
ConfusionMatrix::operator+=(const ConfusionMatrix& other)
{
  if (other.counts_.rows() != counts_.rows())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::ConfusionMatrix] adding a " << other.counts_.rows()
                                                                                   << "-class matrix to a "
                                                                                   << counts_.rows() << "-class one");
  counts_ += other.counts_;
  return *this;
}

double
ConfusionMatrix::truePositiveRate(int k) const
{
  const double total = counts_.row(k).sum();
  return total > 0.0 ? counts_(k, k) / total : std::numeric_limits<double>::quiet_NaN();
}

double
ConfusionMatrix::classificationRate() const
{
  double sum = 0.0;
  int present = 0;
  for (int k = 0; k < counts_.rows(); ++k)
    if (counts_.row(k).sum() > 0.0) {
      sum += truePositiveRate(k);
      ++present;
    }
  return present > 0 ? sum / present : std::numeric_limits<double>::quiet_NaN();
}

double
ConfusionMatrix::accuracy() const
{
  const double total = counts_.sum();
  return total > 0.0 ? counts_.trace() / total : std::numeric_limits<double>::quiet_NaN();
}

} // namespace pcl_terrain
