// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/objects/object_features.h>

#include <pcl/PointIndices.h>

#include <map>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief The true objects of one frame, per point of its cloud.
 * \ingroup objects
 */
struct ObjectTruth {
  /** \brief True object per point: an id unique within the source (a simulated obstacle, a
   * SemanticKITTI instance), or -1 for a point of no object (ground, unlabelled). */
  std::vector<int> instance;
  /** \brief Object class per point (index into class_names), no_class for none. */
  std::vector<int> object_class;
  /** \brief The classes object_class indexes. */
  std::vector<std::string> class_names;
};

/** \brief How well a clustering matches the true objects, as counts that add over frames.
 * \details Over the points that were clustered (those of kept clusters), purity is the fraction
 * that belong to the true object most of their cluster's points belong to (points of no object
 * count as one more "object", so a cluster of ground returns is pure but no object). Over the
 * points of true objects among the candidates (the points above the ground that clustering was
 * given), completeness is the fraction in the cluster that holds most of their object, so an
 * object split in two or dropped for its size loses completeness.
 * \ingroup objects
 */
struct ClusteringScores {
  long clustered_points{0}; ///< points in kept clusters
  long pure_points{0};      ///< of those, points of their cluster's majority object
  long object_points{0};    ///< candidate points of true objects
  long complete_points{0};  ///< of those, points in their object's majority cluster

  /** \brief pure_points / clustered_points; NaN without clustered points. */
  double
  purity() const;
  /** \brief complete_points / object_points; NaN without object points. */
  double
  completeness() const;
  /** \brief Adds the counts of another frame. */
  ClusteringScores&
  operator+=(const ClusteringScores& other);
};

/** \brief Scores a clustering against the true objects (see ClusteringScores).
 * \param[in] clusters the kept clusters, indices into the cloud
 * \param[in] instance true object per cloud point (ObjectTruth::instance)
 * \param[in] candidates the points clustering was given (e.g. AboveGroundFilter's output)
 * \throws InvalidInput for an index outside `instance`
 * \ingroup objects
 */
ClusteringScores
scoreClustering(const std::vector<pcl::PointIndices>& clusters,
                const std::vector<int>& instance,
                const pcl::Indices& candidates);

/** \brief Assembles labelled object samples from clustered frames for training and
 * cross-validation, one sample per cluster that is mostly one true object (§6.6, §6.7).
 * \details A cluster is labelled with the class of the true object that most of its points
 * belong to; a cluster mostly of no object, or of a class outside the collector's classes, gives
 * no sample (it still counts in the scores). The sample's group is its true object
 * (`source#instance`), so that crossValidate() splits whole objects and never puts views of one
 * object from two frames into different folds.
 * \code
 * pcl_terrain::ObjectSampleCollector collector(14);
 * for (each frame)  // clusters, features of EuclideanClusterer and ObjectFeatureExtractor
 *   collector.add("drive_a", clusters, features, truth, above_ground);
 * const auto confusion = pcl_terrain::crossValidate(collector.samples(), 10,
 *                                                   pcl_terrain::forestTrainPredict({}));
 * \endcode
 * \ingroup objects
 */
class ObjectSampleCollector {
public:
  /** \brief An empty collection.
   * \param[in] bins the histogram bins B of the features that will be added
   * \param[in] class_names the classes of the samples, in label order (default: the six of §6.7)
   * \throws InvalidParameter unless bins >= 1 and there is at least one class
   */
  explicit ObjectSampleCollector(int bins, const std::vector<std::string>& class_names = objectClassNames());

  /** \brief Adds the clusters of one frame.
   * \param[in] source names the frame's sequence (drive, scan): instances of one source are one
   * object across its frames
   * \param[in] clusters the frame's kept clusters
   * \param[in] features their features (rows as clusters, 10 + bins columns)
   * \param[in] truth the frame's true objects (one entry per cloud point)
   * \param[in] candidates the points the clustering was given
   * \return the number of samples added
   * \throws InvalidInput if features and clusters differ in number, the feature columns are not
   * 10 + bins, or the truth is not one entry per point of the clusters' cloud
   */
  int
  add(const std::string& source,
      const std::vector<pcl::PointIndices>& clusters,
      const ObjectFeatures& features,
      const ObjectTruth& truth,
      const pcl::Indices& candidates);

  /** \brief The samples so far (schema: objectModelSchema(bins, class_names)). */
  const SampleSet&
  samples() const
  {
    return samples_;
  }
  /** \brief The clustering scores summed over the frames added. */
  const ClusteringScores&
  scores() const
  {
    return scores_;
  }

private:
  SampleSet samples_;
  ClusteringScores scores_;
  std::map<std::string, int> group_of_object_;
};

} // namespace pcl_terrain
