// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Parameters of a TerrainMap; defaults from §4.6 and §6.3. */
struct TerrainMapParameters {
  /** \brief Terrain classes, in the order of the probability rows (the model's class names). */
  std::vector<std::string> class_names;
  /** \brief Object classes of the object layer (§6.6); empty: no object layer. */
  std::vector<std::string> object_class_names;
  /** \brief Side of a map cell, metres (20 cm, as the grid's cells, §4.6). */
  double resolution{0.2};
  /** \brief Cells along x and y of the initial map (§6.3 starts from one cell). */
  int min_cells_x{1};
  int min_cells_y{1};
  /** \brief Most cells the map may grow to: 2^26 cells at 20 cm are 2.7 km², about 2.7 GB with
   * five classes (TerrainMap::bytesPerCell()). */
  std::size_t max_cells{std::size_t{1} << 26};
  /** \brief Name of the map's frame (the odometry or world frame the poses are in). */
  std::string frame_id{"odom"};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief A growing 2-D map of terrain class probabilities, object class probabilities and
 * elevation in the odometry (world) frame (§6.3, §6.4, Fig. 6.2b).
 * \details Square cells of `resolution` metres; cell (ix, iy) covers
 * x ∈ [origin.x + ix·s, origin.x + (ix+1)·s), y ∈ [origin.y + iy·s, origin.y + (iy+1)·s), and its
 * linear index is iy · size_x + ix (docs/conventions.md, "Terrain map"). Every layer is one 1-D
 * array in that order. The map starts from `min_cells_x × min_cells_y` cells centred on a position
 * and, each time a region to be covered reaches past a border, doubles its size in that direction
 * (as often as needed) and reorders the arrays (§6.3); cells keep their content and position.
 * shrinkToFit() crops a finished map to the cells with data.
 *
 * Layers (one column / entry per cell; NaN means "no data"):
 * - classProbabilities(): K × cells, p(y | x_1:t) of Eq. 6.4–6.6, NaN until observed;
 * - objectProbabilities(): M × cells, object classes (§6.6), NaN until observed;
 * - heights() h and heightVariances() σ_h² (§6.4), metres and m², NaN until observed;
 * - observations(): number of terrain updates of the cell (0: none);
 * - stamps(): time of the last update of any layer, seconds, NaN: never.
 *
 * The map holds data only: CellProjector, TemporalFusion and ElevationFilter write it.
 * \code
 * pcl_terrain::TerrainMapParameters parameters;
 * parameters.class_names = forest.schema().class_names;
 * pcl_terrain::TerrainMap map(parameters, TerrainMap::Position(0.0, 0.0));
 * map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(-1, -1), Eigen::Vector2d(9, 5)));
 * TerrainMap::Index index;
 * if (map.index(TerrainMap::Position(3.0, 2.0), index))
 *   use(map.classProbabilities().col(map.linearIndex(index)));
 * for (const TerrainMap::Index& cell : map) { ... }
 * \endcode
 * \note Growth invalidates linear indices held by the caller; Index values shift by the cells
 * added below (grow() returns the shift). Not thread-safe for writing.
 * \ingroup mapping
 */
class TerrainMap {
public:
  using Position = Eigen::Vector2d; ///< map frame (x, y), metres
  using Index = Eigen::Array2i;     ///< cell (ix, iy)
  using Size = Eigen::Array2i;      ///< cells along x and y
  using Length = Eigen::Array2d;    ///< metres along x and y

  /** \brief Forward iterator over the Index of every cell in storage order (iy outer, ix inner).
   */
  class const_iterator {
  public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Index;
    using difference_type = std::ptrdiff_t;
    using pointer = const Index*;
    using reference = const Index&;

    const_iterator(int size_x, int linear) : size_x_(size_x), linear_(linear), index_(indexOf(linear)) {}
    reference
    operator*() const
    {
      return index_;
    }
    pointer
    operator->() const
    {
      return &index_;
    }
    /** \brief The linear index of the current cell. */
    int
    linearIndex() const
    {
      return linear_;
    }
    const_iterator&
    operator++()
    {
      ++linear_;
      if (++index_.x() == size_x_) {
        index_.x() = 0;
        ++index_.y();
      }
      return *this;
    }
    const_iterator
    operator++(int)
    {
      const_iterator before = *this;
      ++*this;
      return before;
    }
    bool
    operator==(const const_iterator& other) const
    {
      return linear_ == other.linear_;
    }
    bool
    operator!=(const const_iterator& other) const
    {
      return linear_ != other.linear_;
    }

  private:
    Index
    indexOf(int linear) const
    {
      return size_x_ > 0 ? Index(linear % size_x_, linear / size_x_) : Index(0, 0);
    }
    int size_x_;
    int linear_;
    Index index_;
  };

  /** \brief An empty map of min_cells_x × min_cells_y cells centred on `centre`.
   * \throws InvalidParameter as TerrainMapParameters::validate() */
  explicit TerrainMap(const TerrainMapParameters& parameters, const Position& centre = Position::Zero());

  /** \brief An empty map of `size` cells whose cell (0, 0) has its lower-left corner at `origin`
   * (for readers of saved maps).
   * \throws InvalidParameter as TerrainMapParameters::validate(), for a size < 1 or above
   * max_cells, or a non-finite origin */
  TerrainMap(const TerrainMapParameters& parameters, const Position& origin, const Size& size);

  /** \brief Grows the map by doubling towards each side that `region` (map frame) reaches past,
   * until it covers the region.
   * \return the number of cells added below (in −x, −y): an Index held before moves by it
   * \throws InvalidParameter for a non-finite or empty region
   * \throws InvalidInput if the grown map would exceed max_cells (a pose far from the others?);
   * the map is then unchanged */
  Index
  grow(const Eigen::AlignedBox2d& region);

  /** \brief Crops the map to the smallest rectangle holding every cell with data (one cell if
   * none has); positions of the kept cells do not change. */
  void
  shrinkToFit();

  /** \brief Makes the map the cells that overlap `window` (map frame, metres), e.g. to show a
   * class border at a readable scale (Fig. 6.6d); positions of the kept cells do not change.
   * \details A cell overlaps when its square shares area with the window. Where the window
   * reaches past the map, the cells there have no data, so that maps of one grid cropped to one
   * window have the same size and origin.
   * \throws InvalidParameter for a non-finite or empty window (min not below max on each axis)
   * \throws InvalidInput if the window overlaps no cell of the map, or needs more than max_cells;
   * the map is then unchanged */
  void
  crop(const Eigen::AlignedBox2d& window);

  /** \brief Number of growths so far (each may double in several directions). */
  int
  growthCount() const
  {
    return growth_count_;
  }

  /** \brief The cell containing `position`. \return false (and `index` unchanged) outside */
  bool
  index(const Position& position, Index& index) const;
  /** \brief The cell containing `position`, or the nearest border cell outside the map (for
   * ranges of cells whose ends may round across a border). */
  Index
  clampedIndex(const Position& position) const;
  /** \brief The centre of a cell, map frame (it need not lie inside the map). */
  Position
  position(const Index& index) const;
  /** \brief The square a cell covers, map frame. */
  Eigen::AlignedBox2d
  cellBox(const Index& index) const;
  /** \brief Whether a position lies inside the map. */
  bool
  isInside(const Position& position) const;
  /** \brief Whether a cell index lies inside the map. */
  bool
  isValid(const Index& index) const
  {
    return (index >= 0).all() && (index < size_).all();
  }
  /** \brief iy · size_x + ix. */
  int
  linearIndex(const Index& index) const
  {
    return index.y() * size_.x() + index.x();
  }
  /** \brief The Index of a linear index. */
  Index
  indexOf(int linear_index) const
  {
    return Index(linear_index % size_.x(), linear_index / size_.x());
  }

  /** \brief Cells along x and y. */
  const Size&
  size() const
  {
    return size_;
  }
  /** \brief size_x · size_y. */
  int
  cellCount() const
  {
    return size_.prod();
  }
  /** \brief Side length along x and y, metres. */
  Length
  length() const
  {
    return size_.cast<double>() * resolution();
  }
  /** \brief The lower-left corner (min x, min y) of cell (0, 0), map frame. */
  const Position&
  origin() const
  {
    return origin_;
  }
  /** \brief Side of a cell, metres. */
  double
  resolution() const
  {
    return parameters_.resolution;
  }
  /** \brief Number of terrain classes K. */
  int
  classCount() const
  {
    return static_cast<int>(parameters_.class_names.size());
  }
  /** \brief Number of object classes M (0: no object layer). */
  int
  objectClassCount() const
  {
    return static_cast<int>(parameters_.object_class_names.size());
  }
  /** \brief The parameters (class names, resolution, limits, frame). */
  const TerrainMapParameters&
  parameters() const
  {
    return parameters_;
  }

  /** \brief Whether a cell holds any data (terrain, objects or height). */
  bool
  hasData(int cell) const;

  /** \brief K × cells terrain probabilities; a column is NaN where observations() is 0. */
  const Eigen::MatrixXf&
  classProbabilities() const
  {
    return class_probabilities_;
  }
  Eigen::Ref<Eigen::MatrixXf>
  classProbabilities()
  {
    return class_probabilities_;
  }
  /** \brief M × cells object probabilities; NaN where never observed. */
  const Eigen::MatrixXf&
  objectProbabilities() const
  {
    return object_probabilities_;
  }
  Eigen::Ref<Eigen::MatrixXf>
  objectProbabilities()
  {
    return object_probabilities_;
  }
  /** \brief Height h per cell, metres above the ground plane (§6.4); NaN: no data. */
  const Eigen::VectorXf&
  heights() const
  {
    return heights_;
  }
  Eigen::Ref<Eigen::VectorXf>
  heights()
  {
    return heights_;
  }
  /** \brief Variance σ_h² of the height per cell, m²; NaN: no data. */
  const Eigen::VectorXf&
  heightVariances() const
  {
    return height_variances_;
  }
  Eigen::Ref<Eigen::VectorXf>
  heightVariances()
  {
    return height_variances_;
  }
  /** \brief Terrain updates per cell. */
  using Counts = Eigen::Matrix<std::uint32_t, Eigen::Dynamic, 1>;
  const Counts&
  observations() const
  {
    return observations_;
  }
  Eigen::Ref<Counts>
  observations()
  {
    return observations_;
  }
  /** \brief Time of the last update of a cell, seconds; NaN: never updated. */
  const Eigen::VectorXd&
  stamps() const
  {
    return stamps_;
  }
  Eigen::Ref<Eigen::VectorXd>
  stamps()
  {
    return stamps_;
  }

  /** \brief The most probable terrain class of a cell, or pcl_terrain::no_class without data. */
  int
  mostProbableClass(int cell) const;

  /** \brief Memory a cell takes over all layers, bytes. */
  std::size_t
  bytesPerCell() const;

  /** \brief Iterates over the Index of every cell. */
  const_iterator
  begin() const
  {
    return const_iterator(size_.x(), 0);
  }
  const_iterator
  end() const
  {
    return const_iterator(size_.x(), cellCount());
  }

private:
  /** Moves every layer into a map of `size` cells whose cell `offset` is the old cell (0, 0). */
  void
  resize(const Size& size, const Index& offset);

  TerrainMapParameters parameters_;
  Position origin_{Position::Zero()};
  Size size_{Size::Zero()};
  int growth_count_{0};
  Eigen::MatrixXf class_probabilities_;
  Eigen::MatrixXf object_probabilities_;
  Eigen::VectorXf heights_;
  Eigen::VectorXf height_variances_;
  Counts observations_;
  Eigen::VectorXd stamps_;
};

} // namespace pcl_terrain
