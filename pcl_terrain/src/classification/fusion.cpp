// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/classification/fusion.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>

namespace pcl_terrain {

namespace {
bool
isSeen(const CellProbabilities& p, int cell)
{
  return p.values.rows() > 0 && p.seen[static_cast<std::size_t>(cell)];
}

void
requireShape(const CellProbabilities& p, const char* name, int cells, int classes)
{
  if (p.values.rows() == 0 && p.seen.empty())
    return;
  if (p.values.rows() != cells || p.values.cols() != classes || p.seen.size() != static_cast<std::size_t>(cells))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::fuseCellProbabilities] " << name << " has " << p.values.rows() << " × "
                                                                            << p.values.cols() << " values and "
                                                                            << p.seen.size() << " seen flags; expected "
                                                                            << cells << " × " << classes);
}
} // namespace

CellProbabilities
fuseCellProbabilities(const CellProbabilities& scan,
                      const CellProbabilities& image,
                      FusionMethod method,
                      float k,
                      int cells,
                      int classes)
{
  constexpr const char* where = "pcl_terrain::fuseCellProbabilities";
  check::inRange(where, "k", k, 0.0f, 1.0f);
  check::atLeast(where, "classes", classes, 1);
  requireShape(scan, "scan", cells, classes);
  requireShape(image, "image", cells, classes);
  CellProbabilities fused;
  fused.values.setConstant(cells, classes, 1.0f / static_cast<float>(classes));
  fused.seen.assign(static_cast<std::size_t>(cells), false);
  for (int c = 0; c < cells; ++c) {
    const bool by_scan = isSeen(scan, c), by_image = isSeen(image, c);
    fused.seen[static_cast<std::size_t>(c)] = by_scan || by_image;
    if (by_scan && by_image) {
      if (method == FusionMethod::weighted_sum) {
        fused.values.row(c) = (1.0f - k) * scan.values.row(c) + k * image.values.row(c);
      }
      else {
        fused.values.row(c) = scan.values.row(c).cwiseMax(image.values.row(c));
        fused.values.row(c) /= fused.values.row(c).sum(); // >= 1 for two distributions (§4.5)
      }
    }
    else if (by_scan) {
      fused.values.row(c) = scan.values.row(c);
    }
    else if (by_image) {
      fused.values.row(c) = image.values.row(c);
    }
  }
  return fused;
}

} // namespace pcl_terrain
