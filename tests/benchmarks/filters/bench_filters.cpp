// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
//
// Filtering (§4.3.1, Tab. 4.5: 6.3 ms per frame in the dissertation): invalid returns, then radius
// outlier removal (r = 0.15 m, m = 3). Ours runs on the organized frame with invalid returns set
// to NaN in place; stock pcl::RadiusOutlierRemoval runs as PCL would be used, on the valid
// points only. Before timing, the kept points of both are checked to be the same.

#include <benchmark_inputs.h>

#include <pcl/filters/radius_outlier_removal.h>

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

namespace {

using pcl_terrain_test::BenchCloud;
using pcl_terrain_test::StagedFrame;

// The valid points of a frame as an unorganized cloud, and the frame index of each.
struct CompactValid {
  BenchCloud::Ptr cloud;
  pcl::Indices frame_index;
};

CompactValid
compactValid(const StagedFrame& frame, bool dense)
{
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> invalid;
  invalid.setRemoveZeroIntensity(frame.remove_zero_intensity);
  invalid.setInputCloud(frame.raw);
  CompactValid compact;
  invalid.filter(compact.frame_index);
  compact.cloud = pcl::make_shared<BenchCloud>();
  invalid.filter(*compact.cloud);
  // PCL's copy keeps the input's is_dense = false; removeNaNFromPointCloud would set it. The
  // flag picks PCL's branch (radius search vs nearest-k), so both are measured.
  compact.cloud->is_dense = dense;
  return compact;
}

pcl::Indices
stockKept(const CompactValid& compact)
{
  pcl::RadiusOutlierRemoval<pcl::PointXYZI> stock;
  stock.setInputCloud(compact.cloud);
  stock.setRadiusSearch(0.15);
  stock.setMinNeighborsInRadius(3);
  pcl::Indices kept;
  stock.filter(kept);
  return kept;
}

// Ours and stock must keep the same points, or the comparison is meaningless.
void
checkSameOutput(const StagedFrame& frame, const CompactValid& compact, const std::string& variant)
{
  const pcl::Indices stock = stockKept(compact);
  pcl::Indices stock_in_frame;
  stock_in_frame.reserve(stock.size());
  for (const auto index : stock)
    stock_in_frame.push_back(compact.frame_index[index]);
  if (stock_in_frame != *frame.kept)
    pcl_terrain_test::benchmarkFailure(frame.name + ", " + variant + ": ours keeps " +
                                       std::to_string(frame.kept->size()) + " points, stock PCL " +
                                       std::to_string(stock_in_frame.size()) + ", or other ones");
}

void
registerFrame(const StagedFrame& frame)
{
  const auto compact = std::make_shared<CompactValid>(compactValid(frame, false));
  const auto compact_dense = std::make_shared<CompactValid>(compactValid(frame, true));
  checkSameOutput(frame, *compact, "radius-search branch");
  checkSameOutput(frame, *compact_dense, "nearest-k branch");
  const auto points = static_cast<std::int64_t>(frame.raw->size());

  // The whole stage as the pipeline runs it: invalid returns, then outliers.
  pcl_terrain_test::registerStage("filters/" + frame.name + "/ours_invalid_and_radius", points, [&frame] {
    pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> invalid;
    invalid.setRemoveZeroIntensity(frame.remove_zero_intensity);
    invalid.setKeepOrganized(true);
    return [&frame, invalid, outliers = pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI>(),
            valid = pcl::make_shared<BenchCloud>(), kept = pcl::Indices()]() mutable {
      invalid.setInputCloud(frame.raw);
      invalid.filter(*valid);
      outliers.setInputCloud(valid);
      outliers.filter(kept);
      return kept.data();
    };
  });

  // Radius outlier removal alone, ours and stock, on the same valid points.
  pcl_terrain_test::registerStage("filters/" + frame.name + "/ours_radius", points, [&frame] {
    return [&frame, outliers = pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI>(), kept = pcl::Indices()]() mutable {
      outliers.setInputCloud(frame.valid);
      outliers.filter(kept);
      return kept.data();
    };
  });
  for (const auto& [variant, input] : {std::pair{"pcl_radius", compact}, std::pair{"pcl_radius_dense", compact_dense}})
    pcl_terrain_test::registerStage("filters/" + frame.name + "/" + variant, points, [input = input] {
      pcl::RadiusOutlierRemoval<pcl::PointXYZI> stock;
      stock.setRadiusSearch(0.15);
      stock.setMinNeighborsInRadius(3);
      return [input, stock, kept = pcl::Indices()]() mutable {
        stock.setInputCloud(input->cloud);
        stock.filter(kept);
        return kept.data();
      };
    });
}

} // namespace

int
main(int argc, char** argv)
{
  return pcl_terrain_test::runStageBenchmarks(argc, argv, registerFrame);
}
