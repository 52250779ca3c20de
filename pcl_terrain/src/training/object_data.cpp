// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/label_map.h>
#include <pcl_terrain/training/object_data.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/objects/euclidean_clusterer.h>
#include <pcl_terrain/pipeline/frame_objects.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

#include <algorithm>
#include <map>

namespace pcl_terrain::training {

namespace {

constexpr const char* default_object_label_map = "semantickitti_objects";


/** Runs one frame through the pipeline and the detector and adds its objects. */
int
addFrame(const std::string& source, const pcl::PointCloud<pcl::PointXYZI>::Ptr& cloud, const ObjectTruth& truth,
         LidarGridPipeline& pipeline, ObjectDetector& detector, ObjectSampleCollector& collector)
{
  const LidarGridFrame frame = pipeline.process(cloud);
  const DetectedObjects objects = detectObjects(frame, detector);
  return collector.add(source, objects.clusters, objects.features, truth, objects.candidates);
}

} // namespace

ObjectTruth
objectTruthOf(const io::LabeledCloud& cloud, float part_radius_m)
{
  const std::size_t n = cloud.cloud->size();
  if (cloud.labels.size() != n)
    PCL_TERRAIN_THROW(InvalidInput, cloud.source << ": no labels; expected a labelled cloud for object samples");
  if (!cloud.instances.empty() && cloud.instances.size() != n)
    PCL_TERRAIN_THROW(InvalidInput, cloud.source << ": " << cloud.instances.size() << " instance ids for " << n
                                                 << " points; expected one per point");
  ObjectTruth truth;
  truth.class_names = cloud.class_names;
  truth.object_class = cloud.labels;
  truth.instance.assign(n, -1);
  // Labelled instances: (class, instance) pairs numbered in order of appearance.
  std::map<std::pair<int, int>, int> numbered;
  std::vector<pcl::Indices> without_instance(cloud.class_names.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int k = cloud.labels[i];
    if (k < 0)
      continue;
    const int instance = cloud.instances.empty() ? 0 : cloud.instances[i];
    if (instance > 0)
      truth.instance[i] = numbered.emplace(std::make_pair(k, instance), static_cast<int>(numbered.size())).first->second;
    else
      without_instance[static_cast<std::size_t>(k)].push_back(static_cast<int>(i));
  }
  // The other points of each class: their connected parts.
  int next = static_cast<int>(numbered.size());
  EuclideanClusterer<pcl::PointXYZI> parts;
  parts.setInputCloud(cloud.cloud);
  parts.setClusterTolerance(part_radius_m);
  parts.setMinClusterSize(1);
  for (const pcl::Indices& points : without_instance) {
    if (points.empty())
      continue;
    parts.setIndices(pcl::make_shared<pcl::Indices>(points));
    std::vector<pcl::PointIndices> found;
    parts.extract(found);
    for (const auto& part : found) {
      for (const auto index : part.indices)
        truth.instance[static_cast<std::size_t>(index)] = next;
      ++next;
    }
  }
  return truth;
}

ObjectSampleCollector
loadObjectSamples(const std::vector<std::string>& inputs, const ObjectDataOptions& options, const InputReport& report)
{
  if (inputs.empty())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::training::loadObjectSamples] no inputs; expected drives or labelled clouds");
  const PipelineConfig config = options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  io::FrameSourceOptions source_options;
  source_options.read = options.read;
  source_options.load_images = false;
  if (source_options.read.label_map.empty())
    source_options.read.label_map = default_object_label_map;

  std::vector<std::string> classes = options.classes;
  if (classes.empty())
    classes = io::isDriveDirectory(inputs.front()) ? objectClassNames()
                                                   : io::LabelMap::resolve(source_options.read.label_map).classNames();
  ObjectSampleCollector collector(options.detector.histogram_bins, classes);
  ObjectDetector detector(options.detector);
  LidarGridPipeline pipeline(config);

  // One source per input, so that each input is reported (and a drive without true objects
  // refused) on its own; its frames run through the pipeline in order, tracked across a run.
  for (const std::string& input : inputs) {
    const auto failed = [&](const std::string& what, const Error& error) {
      if (report)
        report(what, 0, error.message());
    };
    try {
      const FrameSource source = io::openFrameSource({input}, source_options);
      const bool drive = io::isDriveDirectory(input);
      int samples = 0;
      bool any_read = false;
      bool any_instance = false;
      for (std::size_t f = 0; f < source.size(); ++f) {
        try {
          const SourceFrame frame = source.read(f);
          if (!frame.continues_previous)
            pipeline.reset();
          ObjectTruth truth;
          if (drive)
            truth = ObjectTruth{frame.instances, frame.objects, frame.object_class_names};
          else
            truth = objectTruthOf({frame.cloud, frame.labels, frame.instances, frame.class_names, frame.name},
                                  options.part_radius_m);
          any_instance = any_instance || std::any_of(truth.instance.begin(), truth.instance.end(),
                                                     [](int instance) { return instance >= 0; });
          samples += addFrame(input, frame.cloud, truth, pipeline, detector, collector);
          any_read = true;
        }
        catch (const Error& error) {
          failed(source.name(f), error); // and on with the next frame
        }
      }
      if (!any_read)
        continue; // each frame was reported
      if (drive && !any_instance)
        PCL_TERRAIN_THROW(InvalidInput, input << ": no frame has true objects (the `instance` field of its PCDs); "
                                                 "expected a drive simulated with instance ids");
      if (report)
        report(input, samples, std::string());
    }
    catch (const Error& error) {
      failed(input, error);
    }
  }
  if (collector.samples().size() == 0)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::training::loadObjectSamples] no object samples in the inputs "
                                    "(empty training set)");
  return collector;
}

} // namespace pcl_terrain::training
