// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/mapping/terrain_map.h>
#include <pcl_terrain/visualization/grid_image.h>
#include <pcl_terrain/visualization/headless_display.h>
#include <pcl_terrain/visualization/scene_renderer.h>

#include <opencv2/imgproc.hpp>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkAutoInit.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProp.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <vector>

// The object factories of the OpenGL render window and of text rendering.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);

namespace pcl_terrain {

namespace {

constexpr const char* where = "pcl_terrain::SceneRenderer";
constexpr double pi = 3.14159265358979323846;
// The map surface sinks this far below its elevation, so that grid cells on the same ground show.
constexpr float map_drop_m = 0.03f;
// Quads a side of the map's mesh: a 64 m × 44 m drive map at 5 cm would otherwise be 1.1 million
// quads, seconds per view in Mesa's software renderer.
constexpr int max_map_mesh_side = 256;
constexpr int title_font_px = 16;
constexpr int legend_row_px = 20;
constexpr int legend_square_px = 14;

double
degrees(double radians)
{
  return radians * 180.0 / pi;
}

template <typename T>
vtkSmartPointer<T>
make()
{
  return vtkSmartPointer<T>::New();
}

void
setColour(vtkProperty* property, const Rgb& colour)
{
  property->SetColor(colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0);
}

/** An actor drawing `data` in its own RGB colours: per cell or per point. */
vtkSmartPointer<vtkActor>
directColourActor(vtkPolyData* data, bool per_cell)
{
  auto mapper = make<vtkPolyDataMapper>();
  mapper->SetInputData(data);
  if (per_cell)
    mapper->SetScalarModeToUseCellData();
  else
    mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  auto actor = make<vtkActor>();
  actor->SetMapper(mapper);
  return actor;
}

/** Polygons with one colour each, collected into one actor (one draw call for the whole grid). */
class ColouredPolygons {
public:
  ColouredPolygons()
  {
    colours_->SetNumberOfComponents(3);
  }

  template <std::size_t N>
  void
  add(const std::array<Eigen::Vector3f, N>& corners, const Rgb& colour)
  {
    vtkIdType ids[N];
    for (std::size_t i = 0; i < N; ++i)
      ids[i] = points_->InsertNextPoint(corners[i].x(), corners[i].y(), corners[i].z());
    polygons_->InsertNextCell(static_cast<vtkIdType>(N), ids);
    colours_->InsertNextTypedTuple(colour.data());
  }

  /** \param[in] outlined dark cell outlines, which set the cells apart from a map of the same
   * colours below (they cost about a fifth of a full-screen view in Mesa's software renderer) */
  vtkSmartPointer<vtkActor>
  actor(bool outlined) const
  {
    auto data = make<vtkPolyData>();
    data->SetPoints(points_);
    data->SetPolys(polygons_);
    data->GetCellData()->SetScalars(colours_);
    auto actor = directColourActor(data, true);
    actor->GetProperty()->SetEdgeVisibility(outlined);
    actor->GetProperty()->SetEdgeColor(0.15, 0.15, 0.15);
    // Faces towards the headlight keep their exact colour (ambient + diffuse = 1), sides darken.
    actor->GetProperty()->SetAmbient(0.35);
    actor->GetProperty()->SetDiffuse(0.65);
    actor->GetProperty()->SetSpecular(0.0);
    return actor;
  }

private:
  vtkSmartPointer<vtkPoints> points_{make<vtkPoints>()};
  vtkSmartPointer<vtkCellArray> polygons_{make<vtkCellArray>()};
  vtkSmartPointer<vtkUnsignedCharArray> colours_{make<vtkUnsignedCharArray>()};
};

/** Unlit points of one colour each. */
vtkSmartPointer<vtkActor>
pointsActor(const std::vector<Eigen::Vector3f>& positions, const std::vector<Rgb>& colours, float size_px)
{
  auto points = make<vtkPoints>();
  points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
  auto vertices = make<vtkCellArray>();
  auto rgb = make<vtkUnsignedCharArray>();
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(positions.size()));
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, positions[i].x(), positions[i].y(), positions[i].z());
    vertices->InsertNextCell(1, &id);
    rgb->SetTypedTuple(id, colours[i].data());
  }
  auto data = make<vtkPolyData>();
  data->SetPoints(points);
  data->SetVerts(vertices);
  data->GetPointData()->SetScalars(rgb);
  auto actor = directColourActor(data, false);
  actor->GetProperty()->SetPointSize(size_px);
  actor->GetProperty()->LightingOff();
  return actor;
}

void
checkClass(int c, std::size_t class_count, const std::string& what)
{
  if (c != no_class && (c < 0 || static_cast<std::size_t>(c) >= class_count))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "::render] " << what << " has class " << c << "; expected 0 … "
                                            << static_cast<int>(class_count) - 1 << " or no_class");
}

Rgb
classOrUnclassified(int c, const std::vector<std::string>& class_names)
{
  return c == no_class ? unclassified_colour : classColour(class_names[static_cast<std::size_t>(c)], c);
}

vtkSmartPointer<vtkActor>
gridActor(const SceneGrid& layer, const std::vector<std::string>& class_names, bool outlined)
{
  const TerrainGrid& grid = layer.grid;
  if (!layer.cell_classes.empty() && layer.cell_classes.size() != static_cast<std::size_t>(grid.size()))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "::render] " << layer.cell_classes.size()
                                            << " cell classes for a grid of " << grid.size()
                                            << " cells; expected one per cell or none");
  const Rgb obstacle = classColour(obstacle_class_name, 0);
  const Eigen::Vector3f up = layer.world_T_ground.linear().col(2);
  ColouredPolygons polygons;
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (grid.pointCount(cell) == 0)
      continue;
    const int c = layer.cell_classes.empty() ? no_class : layer.cell_classes[static_cast<std::size_t>(cell)];
    checkClass(c, class_names.size(), "cell " + std::to_string(cell));
    std::array<Eigen::Vector3f, 4> base;
    const auto corners = grid.cellPolygon(cell);
    for (std::size_t i = 0; i < 4; ++i)
      base[i] = layer.world_T_ground * corners[i];
    if (!grid.isObstacle(cell)) {
      polygons.add(base, classOrUnclassified(c, class_names));
      continue;
    }
    // An obstacle cell is a column up to the cell's height: its top and four sides.
    std::array<Eigen::Vector3f, 4> top;
    for (std::size_t i = 0; i < 4; ++i)
      top[i] = base[i] + grid.height(cell) * up;
    polygons.add(top, obstacle);
    for (std::size_t i = 0; i < 4; ++i) {
      const std::size_t j = (i + 1) % 4;
      polygons.add(std::array<Eigen::Vector3f, 4>{base[i], base[j], top[j], top[i]}, obstacle);
    }
  }
  return polygons.actor(outlined);
}

/** The map as one surface through the cell corners, at the mean elevation of the cells around
 * each corner, textured with one texel per cell so that every cell shows its class colour. */
vtkSmartPointer<vtkActor>
mapActor(const SceneMap& map, const std::vector<std::string>& class_names)
{
  const auto rows = static_cast<int>(map.classes.rows()), cols = static_cast<int>(map.classes.cols());
  check::greater(where, "map.resolution_m", map.resolution_m, 0.0);
  const bool has_elevation = map.elevation_m.size() > 0;
  if (has_elevation && (map.elevation_m.rows() != rows || map.elevation_m.cols() != cols))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "::render] the elevation raster is " << map.elevation_m.rows()
                                            << " × " << map.elevation_m.cols() << ", the class raster " << rows
                                            << " × " << cols << "; expected the same size or no elevation");
  auto texture_image = make<vtkImageData>();
  texture_image->SetDimensions(std::max(cols, 1), std::max(rows, 1), 1);
  texture_image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) {
      const int c = map.classes(row, col);
      checkClass(c, class_names.size(), "map cell (" + std::to_string(row) + ", " + std::to_string(col) + ")");
      const Rgb colour = classOrUnclassified(c, class_names);
      // Image data rows run upwards (south to north), map rows downwards.
      auto* texel = static_cast<unsigned char*>(texture_image->GetScalarPointer(col, rows - 1 - row, 0));
      std::copy(colour.begin(), colour.end(), texel);
    }

  const auto elevation = [&](int row, int col) {
    return has_elevation ? map.elevation_m(row, col) : 0.0f;
  };
  // The mesh has at most max_map_mesh_side quads a side, each spanning block × block cells; the
  // texture keeps one texel per cell, so the classes stay exact and only the relief is coarser.
  const int block = std::max(1, (std::max(rows, cols) + max_map_mesh_side - 1) / max_map_mesh_side);
  std::vector<int> corner_rows, corner_cols;
  for (int r = 0; r < rows; r += block)
    corner_rows.push_back(r);
  corner_rows.push_back(rows);
  for (int c = 0; c < cols; c += block)
    corner_cols.push_back(c);
  corner_cols.push_back(cols);

  auto points = make<vtkPoints>();
  auto texture_coordinates = make<vtkFloatArray>();
  texture_coordinates->SetNumberOfComponents(2);
  const double x0 = map.origin_m.x(), y1 = map.origin_m.y() + rows * map.resolution_m;
  for (const int corner_row : corner_rows)
    for (const int corner_col : corner_cols) {
      float sum = 0.0f;
      int count = 0;
      for (int row = corner_row - 1; row <= corner_row; ++row)
        for (int col = corner_col - 1; col <= corner_col; ++col)
          if (row >= 0 && row < rows && col >= 0 && col < cols && std::isfinite(elevation(row, col))) {
            sum += elevation(row, col);
            ++count;
          }
      points->InsertNextPoint(x0 + corner_col * map.resolution_m, y1 - corner_row * map.resolution_m,
                              (count > 0 ? sum / static_cast<float>(count) : 0.0f) - map_drop_m);
      const float uv[2] = {static_cast<float>(corner_col) / static_cast<float>(std::max(cols, 1)),
                           1.0f - static_cast<float>(corner_row) / static_cast<float>(std::max(rows, 1))};
      texture_coordinates->InsertNextTypedTuple(uv);
    }
  const auto known = [&](int row, int col) {
    return map.classes(row, col) != no_class || std::isfinite(elevation(row, col));
  };
  const auto stride = static_cast<vtkIdType>(corner_cols.size());
  auto quads = make<vtkCellArray>();
  for (std::size_t k = 0; k + 1 < corner_rows.size(); ++k)
    for (std::size_t l = 0; l + 1 < corner_cols.size(); ++l) {
      bool any_known = false;
      for (int row = corner_rows[k]; row < corner_rows[k + 1] && !any_known; ++row)
        for (int col = corner_cols[l]; col < corner_cols[l + 1] && !any_known; ++col)
          any_known = known(row, col);
      if (!any_known)
        continue;
      const vtkIdType top_left = static_cast<vtkIdType>(k) * stride + static_cast<vtkIdType>(l);
      const vtkIdType bottom_left = top_left + stride;
      const vtkIdType ids[4] = {bottom_left, bottom_left + 1, top_left + 1, top_left};
      quads->InsertNextCell(4, ids);
    }
  auto data = make<vtkPolyData>();
  data->SetPoints(points);
  data->SetPolys(quads);
  data->GetPointData()->SetTCoords(texture_coordinates);
  auto texture = make<vtkTexture>();
  texture->SetInputData(texture_image);
  texture->InterpolateOff();
  texture->SetColorModeToDirectScalars();
  auto mapper = make<vtkPolyDataMapper>();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = make<vtkActor>();
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  actor->GetProperty()->SetAmbient(0.35);
  actor->GetProperty()->SetDiffuse(0.65);
  return actor;
}

/** The props drawn for one frame; removed again before the next (VTK then frees their GPU copies). */
using FrameProps = std::vector<vtkSmartPointer<vtkProp>>;

/** The edges of all boxes as one actor of coloured lines: one mesh and one draw call however many
 * boxes a scene has (an actor per box made the drive's 19 boxes cost more than its map). */
vtkSmartPointer<vtkActor>
boxesActor(const std::vector<SceneBox>& boxes)
{
  auto points = make<vtkPoints>();
  auto lines = make<vtkCellArray>();
  auto colours = make<vtkUnsignedCharArray>();
  colours->SetNumberOfComponents(3);
  // Corner k has the signs of bits 0, 1, 2 along length, width and height; an edge joins corners
  // that differ in one bit.
  constexpr int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const SceneBox& box : boxes) {
    const Eigen::Matrix3f rotation = Eigen::AngleAxisf(box.yaw_rad, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    const vtkIdType first = points->GetNumberOfPoints();
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3f sign((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f, (k & 4) ? 0.5f : -0.5f);
      const Eigen::Vector3f corner = box.centre + rotation * sign.cwiseProduct(box.size);
      points->InsertNextPoint(corner.x(), corner.y(), corner.z());
    }
    for (const auto& edge : edges) {
      const vtkIdType ids[2] = {first + edge[0], first + edge[1]};
      lines->InsertNextCell(2, ids);
      colours->InsertNextTypedTuple(box.colour.data());
    }
  }
  auto data = make<vtkPolyData>();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->SetScalars(colours);
  auto actor = directColourActor(data, true);
  actor->GetProperty()->SetLineWidth(2.0f);
  actor->GetProperty()->LightingOff();
  return actor;
}

/** The boxes' labels, kept in the renderer from frame to frame like the Overlay: label i of one
 * frame is reused for box i of the next, and its text is rasterized again only if it changed. */
class BoxLabels {
public:
  explicit BoxLabels(vtkRenderer* renderer) : renderer_(renderer) {}

  void
  update(const std::vector<SceneBox>& boxes)
  {
    while (labels_.size() < boxes.size()) {
      auto label = make<vtkBillboardTextActor3D>();
      label->GetTextProperty()->SetFontSize(14);
      label->GetTextProperty()->SetJustificationToCentered();
      renderer_->AddViewProp(label);
      labels_.push_back(label);
    }
    for (std::size_t i = 0; i < labels_.size(); ++i) {
      vtkBillboardTextActor3D* label = labels_[i];
      label->SetVisibility(i < boxes.size() && !boxes[i].label.empty());
      if (!label->GetVisibility())
        continue;
      const SceneBox& box = boxes[i];
      label->SetInput(box.label.c_str());
      label->SetPosition(box.centre.x(), box.centre.y(), box.centre.z() + 0.5 * box.size.z() + 0.15);
      label->GetTextProperty()->SetColor(box.colour[0] / 255.0, box.colour[1] / 255.0, box.colour[2] / 255.0);
    }
  }

private:
  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels_;
};

void
addPose(FrameProps& props, const Eigen::Vector3d& pose, const Rgb& colour)
{
  auto arrow = make<vtkArrowSource>();
  auto mapper = make<vtkPolyDataMapper>();
  mapper->SetInputConnection(arrow->GetOutputPort());
  auto actor = make<vtkActor>();
  actor->SetMapper(mapper);
  actor->SetPosition(pose.x(), pose.y(), 0.3);
  actor->RotateZ(degrees(pose.z()));
  actor->SetScale(1.2);
  actor->GetProperty()->LightingOff();
  setColour(actor->GetProperty(), colour);
  props.push_back(actor);
}

/** A filled rectangle in pixels, unlit, in exactly its colour. */
class Rectangle2D {
public:
  Rectangle2D(const Rgb& colour, double opacity)
  {
    corners_->SetNumberOfPoints(4);
    auto polygon = make<vtkCellArray>();
    const vtkIdType ids[4] = {0, 1, 2, 3};
    polygon->InsertNextCell(4, ids);
    auto data = make<vtkPolyData>();
    data->SetPoints(corners_);
    data->SetPolys(polygon);
    auto mapper = make<vtkPolyDataMapper2D>();
    mapper->SetInputData(data);
    actor_->SetMapper(mapper);
    setColour(colour);
    actor_->GetProperty()->SetOpacity(opacity);
  }

  void
  place(double x, double y, double width, double height)
  {
    corners_->SetPoint(0, x, y, 0.0);
    corners_->SetPoint(1, x + width, y, 0.0);
    corners_->SetPoint(2, x + width, y + height, 0.0);
    corners_->SetPoint(3, x, y + height, 0.0);
    corners_->Modified();
  }

  void
  setColour(const Rgb& colour)
  {
    actor_->GetProperty()->SetColor(colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0);
  }

  vtkActor2D*
  actor() const
  {
    return actor_;
  }

private:
  vtkSmartPointer<vtkPoints> corners_{make<vtkPoints>()};
  vtkSmartPointer<vtkActor2D> actor_{make<vtkActor2D>()};
};

vtkSmartPointer<vtkTextActor>
textActor(int font_px)
{
  auto actor = make<vtkTextActor>();
  actor->GetTextProperty()->SetFontSize(font_px);
  actor->GetTextProperty()->SetColor(0.92, 0.92, 0.92);
  return actor;
}

void
setText(vtkTextActor* actor, const std::string& content)
{
  // A changed text is rasterized and uploaded again; an unchanged one is not.
  if (actor->GetInput() == nullptr || content != actor->GetInput())
    actor->SetInput(content.c_str());
}

/** The title line at the top and the legend below it, on a darkened band so that both stay
 * readable over the scene; the legend squares are opaque, in exactly the entries' colours.
 * Its actors stay in the renderer from frame to frame: a text actor made anew rasterizes its
 * text again, which cost more than the rest of the FX6 view (measured, docs/performance.md). */
class Overlay {
public:
  explicit Overlay(vtkRenderer* renderer) : renderer_(renderer)
  {
    renderer_->AddViewProp(shade_.actor());
    renderer_->AddViewProp(title_);
  }

  void
  update(const Scene& scene, int width, int height)
  {
    const int rows = static_cast<int>(scene.legend.size());
    const bool visible = rows > 0 || !scene.title.empty();
    const int band = title_font_px + 12 + rows * legend_row_px;
    shade_.place(0.0, height - band, width, band);
    shade_.actor()->SetVisibility(visible);
    setText(title_, scene.title);
    title_->SetDisplayPosition(8, height - title_font_px - 6);
    title_->SetVisibility(!scene.title.empty());
    while (static_cast<int>(legend_.size()) < rows) {
      legend_.push_back({Rectangle2D({{0, 0, 0}}, 1.0), textActor(13)});
      renderer_->AddViewProp(legend_.back().square.actor());
      renderer_->AddViewProp(legend_.back().text);
    }
    for (int i = 0; i < static_cast<int>(legend_.size()); ++i) {
      LegendRow& row = legend_[static_cast<std::size_t>(i)];
      row.square.actor()->SetVisibility(i < rows);
      row.text->SetVisibility(i < rows);
      if (i >= rows)
        continue;
      const LegendEntry& entry = scene.legend[static_cast<std::size_t>(i)];
      const int y = height - title_font_px - 12 - (i + 1) * legend_row_px + 3;
      row.square.place(8, y, legend_square_px, legend_square_px);
      row.square.setColour(entry.colour);
      setText(row.text, entry.text);
      row.text->SetDisplayPosition(8 + legend_square_px + 8, y);
    }
  }

private:
  struct LegendRow {
    Rectangle2D square;
    vtkSmartPointer<vtkTextActor> text;
  };
  vtkRenderer* renderer_;
  Rectangle2D shade_{{{0, 0, 0}}, 0.55};
  vtkSmartPointer<vtkTextActor> title_{textActor(title_font_px)};
  std::vector<LegendRow> legend_;
};

void
placeCamera(vtkCamera* camera, const Scene& scene, Viewpoint viewpoint, const SceneRendererParameters& p)
{
  const Eigen::Vector3d robot = scene.world_T_robot.translation();
  // The heading alone: the body's roll and pitch would shake a following camera.
  const Eigen::Vector3d x_axis = scene.world_T_robot.linear().col(0);
  const double yaw = std::atan2(x_axis.y(), x_axis.x());
  const Eigen::Vector3d forward(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d ahead = robot + p.look_ahead_m * forward;
  switch (viewpoint) {
  case Viewpoint::follow: {
    const Eigen::Vector3d eye = robot - p.follow_distance_m * forward + Eigen::Vector3d(0.0, 0.0, p.follow_height_m);
    camera->ParallelProjectionOff();
    camera->SetViewAngle(p.follow_view_angle_deg);
    camera->SetPosition(eye.data());
    camera->SetFocalPoint(ahead.data());
    camera->SetViewUp(0.0, 0.0, 1.0);
    break;
  }
  case Viewpoint::top_down: {
    const Eigen::Vector3d eye = ahead + Eigen::Vector3d(0.0, 0.0, 100.0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(p.top_down_half_height_m);
    camera->SetPosition(eye.data());
    camera->SetFocalPoint(ahead.data());
    camera->SetViewUp(forward.data());
    break;
  }
  case Viewpoint::sensor: {
    const Eigen::Vector3d eye = scene.world_T_sensor.translation();
    const Eigen::Vector3d focus = scene.world_T_sensor * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d up = scene.world_T_sensor.linear().col(2);
    camera->ParallelProjectionOff();
    camera->SetViewAngle(p.sensor_view_angle_deg);
    camera->SetPosition(eye.data());
    camera->SetFocalPoint(focus.data());
    camera->SetViewUp(up.data());
    break;
  }
  }
}

} // namespace

void
SceneRendererParameters::validate(const std::string& prefix) const
{
  check::atLeast(where, prefix + "width", width, 64);
  check::atLeast(where, prefix + "height", height, 64);
  check::greater(where, prefix + "point_size_px", point_size_px, 0.0f);
  check::atLeast(where, prefix + "follow_distance_m", follow_distance_m, 0.0);
  check::atLeast(where, prefix + "follow_height_m", follow_height_m, 0.0);
  check::atLeast(where, prefix + "look_ahead_m", look_ahead_m, 0.0);
  check::inRange(where, prefix + "follow_view_angle_deg", follow_view_angle_deg, 1.0, 179.0);
  check::greater(where, prefix + "top_down_half_height_m", top_down_half_height_m, 0.0);
  check::inRange(where, prefix + "sensor_view_angle_deg", sensor_view_angle_deg, 1.0, 179.0);
}

struct SceneRenderer::Vtk {
  HeadlessDisplay::Ptr display; // first, so that it outlives the window
  vtkSmartPointer<vtkRenderWindow> window{make<vtkRenderWindow>()};
  vtkSmartPointer<vtkRenderer> renderer{make<vtkRenderer>()};
  vtkSmartPointer<vtkWindowToImageFilter> grabber{make<vtkWindowToImageFilter>()};
  /** \brief The map that map_actor shows (held, so that its address stays unique). */
  std::shared_ptr<const SceneMap> map;
  /** \brief Stays in the renderer across frames (hidden when a scene has no map): removing it
   * would free its texture and mesh on the GPU. */
  vtkSmartPointer<vtkActor> map_actor;
  FrameProps frame_props;
  std::unique_ptr<Overlay> overlay;
  std::unique_ptr<BoxLabels> box_labels;
};

SceneRenderer::SceneRenderer(const SceneRendererParameters& parameters) : parameters_(parameters)
{
  parameters_.validate();
  // The display before any VTK object: the render window connects to it when it is created.
  HeadlessDisplay::Ptr display = HeadlessDisplay::acquire(parameters_.xvfb_executable);
  vtk_ = std::make_unique<Vtk>();
  vtk_->display = std::move(display);
  vtk_->window->SetOffScreenRendering(1);
  vtk_->window->SetMultiSamples(0); // exact colours at edges, and faster
  vtk_->window->SetSize(parameters_.width, parameters_.height);
  vtk_->window->AddRenderer(vtk_->renderer);
  vtk_->renderer->SetBackground(0.10, 0.10, 0.12);
  vtk_->overlay = std::make_unique<Overlay>(vtk_->renderer);
  vtk_->box_labels = std::make_unique<BoxLabels>(vtk_->renderer);
  vtk_->grabber->SetInput(vtk_->window);
  vtk_->grabber->SetInputBufferTypeToRGB();
  vtk_->grabber->ReadFrontBufferOff();
  vtk_->grabber->ShouldRerenderOff(); // render() has just rendered
}

SceneRenderer::~SceneRenderer() = default;

cv::Mat
SceneRenderer::render(const Scene& scene, Viewpoint viewpoint)
{
  if (scene.cloud.colours.size() != scene.cloud.positions.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "::render] " << scene.cloud.colours.size()
                                            << " colours for " << scene.cloud.positions.size()
                                            << " cloud points; expected one per point");
  if (!scene.camera_panel.empty() && scene.camera_panel.type() != CV_8UC3)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "::render] the camera panel is not an 8-bit BGR image");
  vtkRenderer* renderer = vtk_->renderer;
  for (const auto& prop : vtk_->frame_props)
    renderer->RemoveViewProp(prop);
  FrameProps& props = vtk_->frame_props;
  props.clear();
  if (scene.map && scene.map != vtk_->map) {
    if (vtk_->map_actor)
      renderer->RemoveViewProp(vtk_->map_actor);
    vtk_->map_actor = mapActor(*scene.map, scene.class_names);
    vtk_->map = scene.map;
    renderer->AddViewProp(vtk_->map_actor);
  }
  if (vtk_->map_actor)
    vtk_->map_actor->SetVisibility(scene.map != nullptr);
  if (scene.grid)
    props.push_back(gridActor(*scene.grid, scene.class_names, scene.map != nullptr));
  if (!scene.cloud.positions.empty())
    props.push_back(pointsActor(scene.cloud.positions, scene.cloud.colours, parameters_.point_size_px));
  if (!scene.boxes.empty())
    props.push_back(boxesActor(scene.boxes));
  vtk_->box_labels->update(scene.boxes);
  const SceneLocalization& localization = scene.localization;
  if (!localization.particles.empty()) {
    std::vector<Eigen::Vector3f> positions;
    for (const auto& particle : localization.particles)
      positions.emplace_back(static_cast<float>(particle.x()), static_cast<float>(particle.y()), 0.1f);
    props.push_back(pointsActor(positions, std::vector<Rgb>(positions.size(), particle_colour), 2.0f));
  }
  if (localization.estimate)
    addPose(props, *localization.estimate, estimated_pose_colour);
  if (localization.truth)
    addPose(props, *localization.truth, true_pose_colour);
  vtk_->overlay->update(scene, parameters_.width, parameters_.height);
  for (const auto& prop : props)
    renderer->AddViewProp(prop);

  placeCamera(renderer->GetActiveCamera(), scene, viewpoint, parameters_);
  renderer->ResetCameraClippingRange();
  vtk_->window->Render();
  vtk_->grabber->Modified();
  vtk_->grabber->Update();

  vtkImageData* frame = vtk_->grabber->GetOutput();
  int dimensions[3];
  frame->GetDimensions(dimensions);
  const cv::Mat rgb(dimensions[1], dimensions[0], CV_8UC3, frame->GetScalarPointer());
  cv::Mat upright, bgr;
  cv::flip(rgb, upright, 0); // VTK's rows run upwards
  cv::cvtColor(upright, bgr, cv::COLOR_RGB2BGR);
  if (scene.camera_panel.empty())
    return bgr;
  return grid_image::composePanels({bgr, scene.camera_panel});
}

SceneRendererParameters
wholeMapFraming(const TerrainMap& map, SceneRendererParameters parameters)
{
  const double width_m = map.length().x(), height_m = map.length().y();
  const double aspect = static_cast<double>(parameters.width) / parameters.height;
  parameters.look_ahead_m = 0.0;
  parameters.top_down_half_height_m = 0.55 * std::max(height_m, width_m / aspect);
  parameters.follow_distance_m = parameters.follow_height_m = 0.6 * std::max(width_m, height_m);
  return parameters;
}

} // namespace pcl_terrain
