// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Object samples from drives and labelled clouds (§6.6, §6.7).

#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/training/training_data.h>
#include <pcl_terrain/objects/object_detector.h>
#include <pcl_terrain/objects/object_samples.h>

#include <string>
#include <vector>

namespace pcl_terrain::training {

/** \brief How loadObjectSamples() detects and labels the objects of its inputs.
 * \ingroup training
 */
struct ObjectDataOptions {
  ObjectDetectorParameters detector; ///< clustering and features (histogram bins B)
  /** \brief Classes, in model order; empty = the six of §6.7 for drives, the label map's classes
   * for labelled clouds (those of the first input decide). Objects of other classes give no sample. */
  std::vector<std::string> classes;
  std::string config_file;           ///< pipeline config (filters, ground plane); empty: defaults
  /** \brief For labelled clouds: label map (default `semantickitti_objects`, ids → object classes)
   * and intensity scale. */
  io::CloudReadOptions read;
  /** \brief For labelled clouds: the true objects of a class without instance ids (SemanticKITTI's
   * trunks, poles, signs) are the connected parts of its points at this radius, metres (0.5). */
  float part_radius_m{0.5f};
};

/** \brief The true objects of a labelled cloud: instance ids where the labels have them (the upper
 * 16 bits of SemanticKITTI labels), and the connected parts (at `part_radius_m`) of the points of
 * each class elsewhere; ids are unique within the cloud.
 * \param[in] cloud the labelled cloud, with labels (object classes) and, optionally, instances
 * \throws InvalidInput if the cloud has no labels, or instances not one per point
 * \ingroup training
 */
ObjectTruth
objectTruthOf(const io::LabeledCloud& cloud, float part_radius_m = 0.5f);

/** \brief Detects, labels and collects the objects of drives and labelled clouds, one sample per
 * object seen in a frame, grouped by true object for cross-validation (ObjectSampleCollector).
 * \details Each input is read through io::openFrameSource() (images not loaded): a drive (a
 * folder with `drive.yaml`, io/drive.h) or a KITTI-style sequence gives its frames in order, a
 * folder its clouds, a file one cloud. Every frame goes through LidarGridPipeline (filters and
 * ground plane, tracked across the frames of a run) and ObjectDetector. The truth of a drive's
 * frame is its SourceFrame::instances and SourceFrame::objects (a drive without instances gives no
 * samples, and says so); of a labelled cloud, objectTruthOf() its labels and instance ids. The
 * source of a sample, and so the name of its object, is the input path. A failing frame is
 * reported through `report` (by its name) and skipped; an input is reported with its sample count
 * when at least one of its frames was read.
 * \throws InvalidParameter for invalid options or an input of another kind
 * \throws InvalidInput if no sample remains
 * \ingroup training
 */
ObjectSampleCollector
loadObjectSamples(const std::vector<std::string>& inputs,
                  const ObjectDataOptions& options,
                  const InputReport& report = InputReport());

} // namespace pcl_terrain::training
