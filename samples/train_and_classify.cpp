// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Example: train a LiDAR forest and its CRF (§4.3, §5.4) on the frames of a labelled drive but
// one, classify that held-out frame cell-wise and with the CRF, and print both rates.
//
//   train_and_classify DRIVE CONFIG.yaml [FRAME]      (FRAME: index of the held-out frame, default the middle one)
//   train_and_classify samples/drives/campus_default samples/config/fx6_dataset2.yaml

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>
#include <pcl_terrain/training/spatial_data.h>

#include <iostream>
#include <stdexcept>
#include <string>

namespace pt = pcl_terrain;

int
main(int argc, char** argv)
{
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: train_and_classify DRIVE CONFIG.yaml [FRAME]\n";
    return 2;
  }
  try {
    const pt::FrameSource drive = pt::io::openFrameSource({argv[1]});
    const pt::SourceFrame held_out = drive.read(argc == 4 ? std::stoul(argv[3]) : drive.size() / 2);

    // Every frame of the drive is one group of cells: leave the held-out frame's group out.
    pt::training::TrainingDataOptions data;
    data.config_file = argv[2];
    const pt::training::SpatialDataOptions spatial;
    pt::training::SpatialSamples samples = pt::training::loadSpatialSamples({argv[1]}, data, spatial);
    std::vector<int> training_rows;
    for (int row = 0; row < samples.lidar.size(); ++row)
      if (samples.lidar.group_names[static_cast<std::size_t>(samples.lidar.groups[row])] != held_out.name)
        training_rows.push_back(row);
    samples.lidar = samples.lidar.subset(training_rows);
    const auto& classes = samples.lidar.schema.class_names;
    std::cout << samples.lidar.size() << " training cells of " << classes.size() << " classes\n";

    pt::TerrainClassifier classifier(
        pt::RandomForest::train(samples.lidar.values, samples.lidar.labels, samples.lidar.schema));
    const auto tiles = pt::training::spatialTiles(samples, data, spatial, spatial.tile_cells);
    const pt::crf::SpatialModel model = pt::crf::learnSpatialModel(tiles, samples.lidar.schema, {});
    std::cout << "CRF lambda " << model.lambda << ", beta " << model.beta << "\n";
    classifier.setSpatialModel(model);

    pt::LidarGridPipeline pipeline(pt::io::loadPipelineConfig(argv[2]));
    const pt::LidarGridFrame frame = pipeline.process(held_out.cloud);
    const pt::TerrainClassification result = classifier.classify(frame);
    const std::vector<int> truth = pt::majorityCellLabels(frame.grid, held_out.labels, held_out.class_names, classes);

    const int k = static_cast<int>(classes.size());
    pt::ConfusionMatrix cellwise(k), crf(k);
    for (std::size_t c = 0; c < truth.size(); ++c)
      if (truth[c] != pt::no_class && result.spatial[c] != pt::no_class) {
        cellwise.add(truth[c], result.cellwise[c]);
        crf.add(truth[c], result.spatial[c]);
      }
    std::cout << "held-out frame " << held_out.name << ": " << result.crf_variables << " CRF cells, "
              << result.lidar_ms + result.crf_ms << " ms\n"
              << pt::ratesMarkdown({{"cell-wise", &cellwise}, {"CRF", &crf}}, classes);
    // A self-check, so that running the sample tests it: the held-out frame must be classified.
    return crf.counts().sum() > 0 && crf.classificationRate() > 0.5 ? 0 : 1;
  }
  catch (const pt::Error& e) {
    std::cerr << "error: " << e.message() << "\n";
    return 1;
  }
  catch (const std::logic_error&) { // std::stoul of a FRAME that is not a number
    std::cerr << "error: FRAME must be a frame index, got '" << argv[3] << "'\n";
    return 2;
  }
}
