// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/objects/object_classifier.h>
#include <pcl_terrain/objects/object_detector.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

namespace pcl_terrain {

/** \brief The objects of a processed LiDAR frame (§6.6), in its ground plane.
 * \details Every valid return is a candidate, not only the radius-outlier inliers: at the FX6's
 * 1.7° column spacing an object 5 m away has its points 15 cm apart, and r = 0.15 m, m = 3
 * (§4.3.1) would strip them from its outline; lone outliers make clusters below the minimum size
 * instead. Training (training::loadObjectSamples()), `classify --objects` and the map's object
 * layer all take the points this way.
 * \ingroup pipeline
 */
DetectedObjects
detectObjects(const LidarGridFrame& frame, ObjectDetector& detector);

/** \brief As detectObjects(), classified by the object forest. \ingroup pipeline */
ClassifiedObjects
classifyObjects(const LidarGridFrame& frame, ObjectClassifier& classifier);

/** \brief The object class of each cell of a frame's grid (§6.6, §6.7): the most probable class
 * of the object whose footprint (its upright box, ground frame) holds the cell's centre, the
 * more certain object's where footprints overlap, no_class elsewhere.
 * \details The map's object layer takes an object's cells by the same rule (map cells whose
 * centre lies in the footprint, TemporalFusion::updateObjects()), so that a frame's object
 * cells compare with the layer like for like in the localization weight w_o.
 * \param[in] grid the frame's grid (LidarGridFrame::grid)
 * \param[in] objects the frame's objects, as classifyObjects() gives them
 * \ingroup pipeline
 */
std::vector<int>
objectLabelsOfCells(const TerrainGrid& grid, const ClassifiedObjects& objects);

} // namespace pcl_terrain
