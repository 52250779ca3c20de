// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/visualization/scene.h>

#include <opencv2/core/mat.hpp>

#include <memory>
#include <string>

namespace pcl_terrain {

/** \brief Parameters of SceneRenderer; lengths in metres, angles in degrees. */
struct SceneRendererParameters {
  int width{960};                      ///< view width, pixels (>= 64)
  int height{720};                     ///< view height, pixels (>= 64)
  float point_size_px{3.0f};           ///< side of a drawn cloud point, pixels (> 0)
  double follow_distance_m{4.0};       ///< follow: camera this far behind the robot
  double follow_height_m{3.0};         ///< follow: and this high above its ground
  double look_ahead_m{4.0};            ///< follow and top_down: look at this point ahead of the robot (the grid's middle)
  double follow_view_angle_deg{50.0};  ///< follow: vertical field of view, in [1, 179]
  double top_down_half_height_m{5.0};  ///< top_down: half the world height the image shows (> 0)
  double sensor_view_angle_deg{60.0};  ///< sensor: vertical field of view (the FX6's 60°), in [1, 179]
  std::string xvfb_executable{"Xvfb"}; ///< the X server started when there is no display (HeadlessDisplay)

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief Renders scenes — a cloud coloured by class, height or filter status, the terrain grid,
 * the terrain map with its elevation, object boxes, particles and poses — off-screen with VTK into
 * images, with a title line, a legend and an optional camera panel (§4.3, §6.3–6.6).
 * \details Headless by design: one off-screen render window, no interactor, on the display of
 * HeadlessDisplay::acquire() (a private Xvfb when `DISPLAY` is unset). Colours are exact where
 * it matters for reading the view: cloud points, the legend and the title are unlit; grid cells,
 * map and poses are lit by a headlight, so surfaces facing the camera show their class colour
 * (classColour()) and sides darker. The top_down view is orthographic: the pixel (u, v) of the
 * world point p is u = W/2 − (p − c)·left · k, v = H/2 − (p − c)·forward · k with
 * k = H / (2 · top_down_half_height_m), c the point look_ahead_m ahead of the robot.
 * \code
 * pcl_terrain::SceneRenderer renderer;
 * pcl_terrain::Scene scene;
 * scene.class_names = class_names;
 * scene.cloud = pcl_terrain::scene::cloudByClass(*cloud, world_T_sensor, labels, class_names);
 * scene.grid = pcl_terrain::SceneGrid{frame.grid, world_T_ground, cell_classes};
 * scene.legend = pcl_terrain::scene::classLegend(class_names);
 * scene.title = "frame 12  t = 1.50 s";
 * const cv::Mat bgr = renderer.render(scene, pcl_terrain::Viewpoint::follow);
 * pcl_terrain::grid_image::writePng("view.png", bgr);
 * \endcode
 * \note Not thread-safe: one renderer per thread, and VTK wants that thread to be the one that
 * created it. A render of the FX6 frame with its grid takes milliseconds (docs/performance.md);
 * a large map's surface is built once per map (Scene::map).
 * \ingroup visualization
 */
class SceneRenderer {
public:
  /** \brief Opens the off-screen render window.
   * \throws InvalidParameter for invalid parameters
   * \throws DeviceError when there is no X display and none can be started (HeadlessDisplay)
   */
  explicit SceneRenderer(const SceneRendererParameters& parameters = SceneRendererParameters());
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer&
  operator=(const SceneRenderer&) = delete;

  /** \brief Renders one view of the scene.
   * \return a CV_8UC3 BGR image, width × height, widened by the camera panel when the scene has one
   * \throws InvalidParameter for a scene whose parts disagree: colours not one per point, cell
   * classes neither empty nor one per cell, a class index out of range, an elevation raster of
   * another size than the class raster, a non-positive map resolution, a camera panel not BGR
   */
  cv::Mat
  render(const Scene& scene, Viewpoint viewpoint);

  /** \brief The parameters. */
  const SceneRendererParameters&
  parameters() const noexcept
  {
    return parameters_;
  }

private:
  struct Vtk;
  SceneRendererParameters parameters_;
  std::unique_ptr<Vtk> vtk_;
};

/** \brief `parameters` with the distances of every viewpoint set to show the whole of `map` in a
 * view of parameters.width × parameters.height: the top view's half height 0.55 × the map's
 * longer side (in view proportions), the follow camera 0.6 × that side back and up, no look-ahead
 * (the robot of scene::wholeMap() stands at the map's centre).
 * \ingroup visualization */
SceneRendererParameters
wholeMapFraming(const TerrainMap& map, SceneRendererParameters parameters);

} // namespace pcl_terrain
