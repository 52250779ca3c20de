// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/objects/object_detector.h>

#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief The histogram bins B of an object model's schema (feature set `object b=B`, 10 + B
 * features, Eq. 6.11).
 * \param[in] schema the model's schema
 * \param[in] source the model file, for the message
 * \throws InvalidInput "SOURCE: feature set 'lidar'; expected an object model (train --objects)"
 * for a schema of other features
 * \ingroup objects
 */
int
objectHistogramBinsOf(const ModelSchema& schema, const std::string& source);

/** \brief The classified objects of one frame. \ingroup objects */
struct ClassifiedObjects {
  DetectedObjects detected;      ///< candidates, clusters, boxes (ground frame) and features
  FeatureMatrix probabilities;   ///< p(y | x_object), one row per cluster, one column per object class
  std::vector<int> classes;      ///< the most probable class per cluster (ties: the lowest index)
  double detect_ms{0.0};         ///< candidates, clustering, boxes and features, milliseconds
  double classify_ms{0.0};       ///< the object forest, milliseconds
};

/** \brief Detects the objects of a frame and classifies each with an object forest (§6.6):
 * ObjectDetector, then RandomForest::probabilities() on the Eq. 6.11 features.
 * \details The detector's histogram bins are the model's (objectHistogramBinsOf()), so the
 * features always match the forest; the other detector parameters are the caller's.
 * \code
 * pcl_terrain::ObjectClassifier objects(pcl_terrain::io::readForest("objects.forest"));
 * const auto frame = lidar_pipeline.process(cloud);
 * const pcl_terrain::ClassifiedObjects found =
 *     objects.classify(frame.valid, all_valid_points, frame.ground.ground_T_sensor);
 * for (std::size_t o = 0; o < found.classes.size(); ++o)
 *   use(found.detected.features.boxes[o], objects.classNames()[found.classes[o]]);
 * \endcode
 * \note Not thread-safe (the detector's scratch space): one per stream.
 * \ingroup objects
 */
class ObjectClassifier {
public:
  /** \brief \param[in] forest an object model (`train --objects`)
   * \param[in] parameters clustering and candidate height; histogram_bins is taken from the model
   * \param[in] source the model's file, for messages
   * \throws InvalidInput for a model of other features
   * \throws InvalidParameter for invalid detector parameters */
  explicit ObjectClassifier(RandomForest forest,
                            ObjectDetectorParameters parameters = ObjectDetectorParameters(),
                            const std::string& source = "object model");

  /** \brief Detects and classifies the objects among the points `indices` of `cloud`.
   * \param[in] cloud the frame (sensor frame; NaN points are skipped)
   * \param[in] indices the points to consider
   * \param[in] ground_T_sensor the frame's sensor → ground transform
   * \return the objects, empty when nothing stands above the ground */
  ClassifiedObjects
  classify(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
           const pcl::Indices& indices,
           const Eigen::Isometry3f& ground_T_sensor);

  /** \brief The object classes, in the model's order (the columns of the probabilities). */
  const std::vector<std::string>&
  classNames() const
  {
    return forest_.schema().class_names;
  }

  /** \brief The forest. */
  const RandomForest&
  forest() const
  {
    return forest_;
  }

private:
  RandomForest forest_;
  ObjectDetector detector_;
};

} // namespace pcl_terrain
