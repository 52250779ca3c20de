// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The camera half of the cell-wise classification of one FX6 frame (issue 16: the recommended
// camera set for the whole grid ≤ 2 ms): every camera descriptor for the usable cell patches of a
// 640 × 480 image, the recommended set also over a real photograph, patch by patch (what the
// extractor did before the per-frame pixel codes) and stage by stage, and OpenCV's own Lab
// conversion and calcHist over the same pixels as the stock counterpart of its colour half, beside
// the library's a*, b* conversion of them.

#include "campus_camera_frame.h"

#include <benchmark_inputs.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/colour_texture.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/io/image_io.h>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using pcl_terrain::ImageFeatureType;
using pcl_terrain_test::benchmarkFailure;

/** The campus camera frame and its usable cell patches. */
struct ImageInput : pcl_terrain_test::CampusCameraFrame {
  std::vector<pcl_terrain::CellPatch> usable;
  cv::Rect region; // union of the usable patches' bounds
  int pixels{0};   // masked pixels of the usable patches
};

/** The extractor of one descriptor with its default parameters. */
pcl_terrain::ImageCellFeatureExtractor
extractorOf(ImageFeatureType type)
{
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = type;
  return pcl_terrain::ImageCellFeatureExtractor(parameters);
}

/** The recommended set patch by patch with the public per-patch functions. */
void
perPatchColourTexture(const ImageInput& in, pcl_terrain::FeatureMatrix& values)
{
  cv::Mat grey;
  cv::cvtColor(in.image, grey, cv::COLOR_BGR2GRAY); // as the extractor converts each frame
  for (std::size_t i = 0; i < in.usable.size(); ++i) {
    const auto& patch = in.usable[i];
    float* row = values.row(static_cast<Eigen::Index>(i)).data();
    pcl_terrain::multiRadiusRiu2Histograms(grey, patch.bounds, patch.mask, row);
    pcl_terrain::chromaticityStatistics(in.image, patch.bounds, patch.mask, row + pcl_terrain::multi_radius_riu2_length);
  }
}

/** Checked once, outside timing: the extractor's per-frame codes give the per-patch output bit for bit. */
void
checkFrameCodes(const ImageInput& in)
{
  const auto fast = extractorOf(ImageFeatureType::colour_texture).computePatches(in.image, in.usable);
  pcl_terrain::FeatureMatrix reference(fast.rows(), fast.cols());
  perPatchColourTexture(in, reference);
  if (std::memcmp(fast.data(), reference.data(), sizeof(float) * static_cast<std::size_t>(fast.size())) != 0)
    benchmarkFailure("colour_texture from the frame's codes differs from the per-patch functions");
}

const ImageInput&
imageInput()
{
  static const ImageInput input = [] {
    ImageInput in;
    pcl_terrain_test::loadCampusCameraFrame(in);
    for (auto& patch : pcl_terrain::projectCellPatches(in.grid, in.camera))
      if (patch.usable) {
        in.region = in.usable.empty() ? patch.bounds : in.region | patch.bounds;
        in.pixels += patch.pixel_count;
        in.usable.push_back(std::move(patch));
      }
    if (in.usable.size() < 50)
      benchmarkFailure("fewer than 50 usable cell patches: the camera does not see the grid");
    checkFrameCodes(in);
    return in;
  }();
  return input;
}

/** The same patches over a real photograph, RELLIS-3D frame 104 (1920 × 1200, resized to 640 ×
 * 480): grass, mud and puddles, smooth and weakly saturated, so that many pixels share a code where
 * noise's rarely do. Its image is empty when the shared data is missing. */
const ImageInput&
photoInput()
{
  static const ImageInput input = [] {
    ImageInput in = imageInput();
    const std::string path = std::string(PCL_TERRAIN_SHARED_DATA_DIR) + "/rellis3d-000104/frame000104-1581624663_149.jpg";
    try {
      cv::resize(pcl_terrain::io::readImage(path), in.image, in.image.size(), 0, 0, cv::INTER_AREA);
    }
    catch (const pcl_terrain::IoError&) {
      in.image.release();
      return in;
    }
    checkFrameCodes(in);
    return in;
  }();
  return input;
}

void
setCounters(benchmark::State& state, const ImageInput& in)
{
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(in.usable.size()));
  state.counters["cells"] = static_cast<double>(in.usable.size());
  state.counters["pixels"] = in.pixels;
  state.counters["region_pixels"] = in.region.area();
}

/** One descriptor for the usable patches of the frame, as TerrainClassifier's camera step computes it. */
void
BM_ImageFeaturesWholeGrid(benchmark::State& state, ImageFeatureType type)
{
  const auto& in = imageInput();
  const auto extractor = extractorOf(type);
  for (auto _ : state) {
    const pcl_terrain::FeatureMatrix values = extractor.computePatches(in.image, in.usable);
    benchmark::DoNotOptimize(values.data());
  }
  setCounters(state, in);
  state.SetLabel(pcl_terrain::imageFeatureSetName(extractor.parameters()));
}
// The dissertation's descriptors beside those of issue 16 and the recommended set.
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, lbp, ImageFeatureType::lbp)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, ltp, ImageFeatureType::ltp)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, tsurf, ImageFeatureType::tsurf)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, colour, ImageFeatureType::colour)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, opponent_lbp, ImageFeatureType::opponent_lbp)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, lbp_riu2, ImageFeatureType::lbp_riu2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, colour_texture, ImageFeatureType::colour_texture)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, colour_texture_tsurf, ImageFeatureType::colour_texture_tsurf)
    ->Unit(benchmark::kMicrosecond);

/** The recommended set for the same patches of the real photograph (photoInput()). */
void
BM_ColourTextureOfPhoto(benchmark::State& state)
{
  const auto& in = photoInput();
  if (in.image.empty()) {
    state.SkipWithError("rellis3d-000104 not found under PCL_TERRAIN_SHARED_DATA_DIR");
    return;
  }
  const auto extractor = extractorOf(ImageFeatureType::colour_texture);
  for (auto _ : state) {
    const pcl_terrain::FeatureMatrix values = extractor.computePatches(in.image, in.usable);
    benchmark::DoNotOptimize(values.data());
  }
  setCounters(state, in);
}
BENCHMARK(BM_ColourTextureOfPhoto)->Unit(benchmark::kMicrosecond);

/** The recommended set patch by patch: each box's patterns and Lab conversion evaluated anew. */
void
BM_ColourTexturePerPatch(benchmark::State& state)
{
  const auto& in = imageInput();
  pcl_terrain::FeatureMatrix values(static_cast<Eigen::Index>(in.usable.size()),
                                    pcl_terrain::imageFeatureLength(ImageFeatureType::colour_texture));
  for (auto _ : state) {
    perPatchColourTexture(in, values);
    benchmark::DoNotOptimize(values.data());
  }
  setCounters(state, in);
}
BENCHMARK(BM_ColourTexturePerPatch)->Unit(benchmark::kMicrosecond);

/** Stock OpenCV over the same pixels: one cv::cvtColor(BGR2Lab) of the patches' union, then per
 * patch cv::calcHist of (a*, b*) in 8 × 8 bins under its mask — the colour half's histogram
 * without its clamped edge bins and statistics. */
void
BM_OpenCvLabCalcHist(benchmark::State& state)
{
  const auto& in = imageInput();
  const int channels[] = {1, 2};
  const int sizes[] = {pcl_terrain::chromaticity_bins, pcl_terrain::chromaticity_bins};
  const float range[] = {128.0f - pcl_terrain::chromaticity_range, 128.0f + pcl_terrain::chromaticity_range};
  const float* ranges[] = {range, range};
  cv::Mat lab, histogram;
  for (auto _ : state) {
    cv::cvtColor(in.image(in.region), lab, cv::COLOR_BGR2Lab);
    for (const auto& patch : in.usable) {
      const cv::Mat box = lab(patch.bounds - in.region.tl());
      cv::calcHist(&box, 1, channels, patch.mask, histogram, 2, sizes, ranges);
      benchmark::DoNotOptimize(histogram.data);
    }
  }
  setCounters(state, in);
}
BENCHMARK(BM_OpenCvLabCalcHist)->Unit(benchmark::kMicrosecond);

/** Stock OpenCV's Lab conversion alone, of the patches' union. */
void
BM_OpenCvLabOfRegion(benchmark::State& state)
{
  const auto& in = imageInput();
  cv::Mat lab;
  for (auto _ : state) {
    cv::cvtColor(in.image(in.region), lab, cv::COLOR_BGR2Lab);
    benchmark::DoNotOptimize(lab.data);
  }
  setCounters(state, in);
}
BENCHMARK(BM_OpenCvLabOfRegion)->Unit(benchmark::kMicrosecond);

/** The same pixels by bgrToLabChroma() (what PixelCodeMaps converts them with): OpenCV's 8-bit
 * a*, b* bit for bit, without L* and the interleaved Lab image. */
void
BM_LabChromaOfRegion(benchmark::State& state)
{
  const auto& in = imageInput();
  std::vector<std::int8_t> a(static_cast<std::size_t>(in.region.width)), b(a.size());
  for (auto _ : state)
    for (int y = in.region.y; y < in.region.y + in.region.height; ++y) {
      pcl_terrain::bgrToLabChroma(in.image.ptr<std::uint8_t>(y) + 3 * in.region.x, in.region.width, a.data(), b.data());
      benchmark::DoNotOptimize(a.data());
      benchmark::DoNotOptimize(b.data());
    }
  setCounters(state, in);
}
BENCHMARK(BM_LabChromaOfRegion)->Unit(benchmark::kMicrosecond);

/** The stages of colour_texture's frame path, each alone: where its time goes. */
enum class FrameStage { grey_image, riu2_codes, lab_codes, patch_counts };

void
BM_ColourTextureStage(benchmark::State& state, FrameStage stage)
{
  const auto& in = imageInput();
  cv::Mat grey;
  cv::cvtColor(in.image, grey, cv::COLOR_BGR2GRAY);
  pcl_terrain::PixelCodeMaps codes;
  codes.computeRiu2(grey, in.region);
  codes.computeChromaticity(in.image, in.region);
  float out[pcl_terrain::multi_radius_riu2_length + pcl_terrain::chromaticity_length];
  for (auto _ : state) {
    switch (stage) {
    case FrameStage::grey_image:
      cv::cvtColor(in.image, grey, cv::COLOR_BGR2GRAY);
      break;
    case FrameStage::riu2_codes:
      codes.computeRiu2(grey, in.region);
      break;
    case FrameStage::lab_codes:
      codes.computeChromaticity(in.image, in.region);
      break;
    case FrameStage::patch_counts:
      for (const auto& patch : in.usable) {
        codes.riu2Histograms(patch.bounds, patch.mask, out);
        codes.chromaticityStatistics(patch.bounds, patch.mask, out + pcl_terrain::multi_radius_riu2_length);
        benchmark::DoNotOptimize(out);
      }
      break;
    }
    benchmark::ClobberMemory();
  }
  setCounters(state, in);
}
BENCHMARK_CAPTURE(BM_ColourTextureStage, grey_image, FrameStage::grey_image)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ColourTextureStage, riu2_codes, FrameStage::riu2_codes)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ColourTextureStage, lab_codes, FrameStage::lab_codes)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ColourTextureStage, patch_counts, FrameStage::patch_counts)->Unit(benchmark::kMicrosecond);

/** A descriptor with the projection of the grid's cells (ImageCellFeatureExtractor::compute). */
void
BM_ImageFeaturesWithProjection(benchmark::State& state, ImageFeatureType type)
{
  const auto& in = imageInput();
  const auto extractor = extractorOf(type);
  for (auto _ : state) {
    const auto features = extractor.compute(in.image, in.grid, in.camera);
    benchmark::DoNotOptimize(features.values.data());
  }
  state.counters["grid_cells"] = in.grid.size();
}
BENCHMARK_CAPTURE(BM_ImageFeaturesWithProjection, ltp, ImageFeatureType::ltp)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWithProjection, colour_texture, ImageFeatureType::colour_texture)
    ->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
