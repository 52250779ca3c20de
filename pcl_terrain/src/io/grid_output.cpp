// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/grid_output.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/point_tests.h>

#include <cstring>
#include <iomanip>
#include <sstream>

namespace pcl_terrain::io {

std::string
probabilityTableCsv(const TerrainGrid& grid,
                    const std::vector<int>& cellwise,
                    const FeatureMatrix& probabilities,
                    const std::vector<std::string>& classes,
                    const std::vector<int>& spatial,
                    const FeatureMatrix& spatial_probabilities)
{
  constexpr const char* where = "pcl_terrain::io::probabilityTableCsv";
  const auto cells = static_cast<Eigen::Index>(grid.size());
  const auto k = static_cast<Eigen::Index>(classes.size());
  const bool has_spatial = !spatial.empty();
  if (cellwise.size() != static_cast<std::size_t>(cells) || probabilities.rows() != cells || probabilities.cols() != k)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << cellwise.size() << " cell classes and " << probabilities.rows()
                                            << " x " << probabilities.cols() << " probabilities; expected " << cells
                                            << " and " << cells << " x " << k << " (grid cells x classes)");
  if (has_spatial && (spatial.size() != static_cast<std::size_t>(cells) || spatial_probabilities.rows() != cells ||
                      spatial_probabilities.cols() != k))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << spatial.size() << " CRF classes and "
                                            << spatial_probabilities.rows() << " x " << spatial_probabilities.cols()
                                            << " CRF probabilities; expected " << cells << " and " << cells << " x " << k);
  std::ostringstream csv;
  csv << "cell,row,col,x,y,predicted";
  if (has_spatial)
    csv << ",spatial";
  for (const auto& name : classes)
    csv << ",p_" << name;
  if (has_spatial)
    for (const auto& name : classes)
      csv << ",p_crf_" << name;
  csv << "\n" << std::setprecision(6);
  for (int cell = 0; cell < grid.size(); ++cell) {
    const int predicted = cellwise[static_cast<std::size_t>(cell)];
    if (predicted == no_class)
      continue;
    const Eigen::Vector3f centre = grid.cellCentre(cell);
    csv << cell << ',' << cell / grid.cols() << ',' << cell % grid.cols() << ',' << centre.x() << ',' << centre.y() << ','
        << classes[static_cast<std::size_t>(predicted)];
    if (has_spatial)
      csv << ',' << classes[static_cast<std::size_t>(spatial[static_cast<std::size_t>(cell)])];
    for (Eigen::Index c = 0; c < k; ++c)
      csv << ',' << probabilities(cell, c);
    if (has_spatial)
      for (Eigen::Index c = 0; c < k; ++c)
        csv << ',' << spatial_probabilities(cell, c);
    csv << '\n';
  }
  return csv.str();
}

std::string
cellTableCsv(const TerrainGrid& grid,
             const LidarCellFeatures& features,
             const std::vector<int>& cell_labels,
             const std::vector<std::string>& class_names)
{
  std::ostringstream csv;
  csv.precision(7);
  csv << "cell,row,col,x,y";
  for (const char* name : lidar_feature_names)
    csv << ',' << name;
  csv << ",obstacle,classifiable,ground_truth\n";
  for (std::size_t i = 0; i < features.cells.size(); ++i) {
    const int cell = features.cells[i];
    const Eigen::Vector3f centre = grid.cellCentre(cell);
    csv << cell << ',' << cell / grid.cols() << ',' << cell % grid.cols() << ',' << centre.x() << ','
        << centre.y();
    for (int f = 0; f < lidar_feature_count; ++f)
      csv << ',' << features.values(static_cast<Eigen::Index>(i), f);
    csv << ',' << grid.isObstacle(cell) << ',' << grid.isClassifiable(cell) << ',';
    if (!cell_labels.empty() && cell_labels[static_cast<std::size_t>(cell)] != no_class)
      csv << class_names.at(static_cast<std::size_t>(cell_labels[static_cast<std::size_t>(cell)]));
    csv << '\n';
  }
  return csv.str();
}

namespace {
void
addField(pcl::PCLPointCloud2& cloud, const char* name, std::uint8_t datatype, std::uint32_t size)
{
  pcl::PCLPointField field;
  field.name = name;
  field.offset = cloud.point_step;
  field.datatype = datatype;
  field.count = 1;
  cloud.fields.push_back(field);
  cloud.point_step += size;
}

/** A PCLPointCloud2 of the cloud's size with x y z intensity filled in; more fields may follow. */
pcl::PCLPointCloud2
xyziBlob(const pcl::PointCloud<pcl::PointXYZI>& cloud, std::uint32_t extra_bytes)
{
  pcl::PCLPointCloud2 out;
  out.width = cloud.width;
  out.height = cloud.height;
  out.is_dense = cloud.is_dense;
  addField(out, "x", pcl::PCLPointField::FLOAT32, 4);
  addField(out, "y", pcl::PCLPointField::FLOAT32, 4);
  addField(out, "z", pcl::PCLPointField::FLOAT32, 4);
  addField(out, "intensity", pcl::PCLPointField::FLOAT32, 4);
  const std::uint32_t step = out.point_step + extra_bytes;
  out.row_step = step * out.width;
  out.data.resize(static_cast<std::size_t>(step) * cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float xyzi[4] = {cloud[i].x, cloud[i].y, cloud[i].z, cloud[i].intensity};
    std::memcpy(out.data.data() + i * step, xyzi, sizeof(xyzi));
  }
  return out;
}

} // namespace

void
writeGridCloud(const std::string& path,
               const pcl::PointCloud<pcl::PointXYZI>& cloud,
               const pcl::Indices& kept,
               const TerrainGrid& grid,
               const std::vector<int>& point_labels)
{
  std::vector<std::int32_t> cells(cloud.size(), -1);
  std::vector<std::uint8_t> status(cloud.size(), static_cast<std::uint8_t>(PointStatus::invalid));
  for (const auto index : kept)
    status[static_cast<std::size_t>(index)] = static_cast<std::uint8_t>(PointStatus::outside);
  for (int cell = 0; cell < grid.size(); ++cell)
    for (const auto index : grid.pointIndices(cell)) {
      cells[static_cast<std::size_t>(index)] = cell;
      status[static_cast<std::size_t>(index)] = static_cast<std::uint8_t>(PointStatus::in_cell);
    }
  // Points that passed the invalid-return filter but not the outlier filter.
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (status[i] == static_cast<std::uint8_t>(PointStatus::invalid) && pcl::isXYZFinite(cloud[i]) &&
        cloud[i].intensity > 0.0f)
      status[i] = static_cast<std::uint8_t>(PointStatus::outlier);

  pcl::PCLPointCloud2 out = xyziBlob(cloud, 9);
  out.is_dense = false;
  addField(out, "cell", pcl::PCLPointField::INT32, 4);
  addField(out, "label", pcl::PCLPointField::INT32, 4);
  addField(out, "status", pcl::PCLPointField::UINT8, 1);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::uint8_t* p = out.data.data() + i * out.point_step;
    const std::int32_t label = point_labels.empty() ? no_class : point_labels[i];
    std::memcpy(p + 16, &cells[i], 4);
    std::memcpy(p + 20, &label, 4);
    p[24] = status[i];
  }
  writePcdAtomically(path, out);
}

std::string
objectTableCsv(const ClassifiedObjects& objects, const std::vector<std::string>& classes)
{
  const DetectedObjects& detected = objects.detected;
  const std::size_t n = detected.clusters.size();
  if (detected.features.boxes.size() != n || objects.classes.size() != n ||
      objects.probabilities.rows() != static_cast<Eigen::Index>(n) ||
      objects.probabilities.cols() != static_cast<Eigen::Index>(classes.size()))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::objectTableCsv] " << n << " clusters, "
                                            << detected.features.boxes.size() << " boxes, " << objects.classes.size()
                                            << " classes and " << objects.probabilities.rows() << " x "
                                            << objects.probabilities.cols() << " probabilities; expected one each per "
                                            << "cluster over " << classes.size() << " classes");
  std::ostringstream csv;
  csv << "object,points,centre_x,centre_y,yaw_rad,length_m,width_m,height_m,class";
  for (const auto& name : classes)
    csv << ",p_" << name;
  csv << "\n" << std::setprecision(6);
  for (std::size_t o = 0; o < n; ++o) {
    const UprightBox& box = detected.features.boxes[o];
    csv << o << ',' << detected.clusters[o].indices.size() << ',' << box.centre.x() << ',' << box.centre.y() << ','
        << box.yaw_rad << ',' << box.length_m << ',' << box.width_m << ',' << box.height_m << ','
        << classes.at(static_cast<std::size_t>(objects.classes[o]));
    for (Eigen::Index c = 0; c < objects.probabilities.cols(); ++c)
      csv << ',' << objects.probabilities(static_cast<Eigen::Index>(o), c);
    csv << '\n';
  }
  return csv.str();
}

void
writeObjectCloud(const std::string& path,
                 const pcl::PointCloud<pcl::PointXYZI>& cloud,
                 const std::vector<pcl::PointIndices>& clusters)
{
  std::vector<std::int32_t> object(cloud.size(), -1);
  for (std::size_t o = 0; o < clusters.size(); ++o)
    for (const auto index : clusters[o].indices) {
      if (index < 0 || static_cast<std::size_t>(index) >= cloud.size())
        PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::writeObjectCloud] cluster " << o << " has point " << index
                                                << "; expected an index below " << cloud.size());
      object[static_cast<std::size_t>(index)] = static_cast<std::int32_t>(o);
    }
  pcl::PCLPointCloud2 out = xyziBlob(cloud, 4);
  out.is_dense = false;
  addField(out, "object", pcl::PCLPointField::INT32, 4);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    std::memcpy(out.data.data() + i * out.point_step + 16, &object[i], 4);
  writePcdAtomically(path, out);
}

void
writeLabeledPcd(const std::string& path,
                const pcl::PointCloud<pcl::PointXYZI>& cloud,
                const std::vector<std::uint32_t>& raw_labels)
{
  if (!raw_labels.empty() && raw_labels.size() != cloud.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::writeLabeledPcd] " << raw_labels.size()
                                            << " labels for " << cloud.size() << " points");
  pcl::PCLPointCloud2 out = xyziBlob(cloud, raw_labels.empty() ? 0 : 4);
  if (!raw_labels.empty()) {
    addField(out, "label", pcl::PCLPointField::UINT32, 4);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      std::memcpy(out.data.data() + i * out.point_step + 16, &raw_labels[i], 4);
  }
  writePcdAtomically(path, out);
}

} // namespace pcl_terrain::io
