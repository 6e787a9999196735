#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <functional>
#include <strata/core/prm_reader.h>
#include <string>
#include <vector>

namespace strata::Mesh
{
  /**
   * The box domain (subsection "Geometry"): origin, extent, coarse cells per
   * direction and global refinement. The last coordinate is vertical.
   *
   * Boundary ids follow deal.II's colorized box: 0 = left (x min),
   * 1 = right (x max), 2 = bottom (2D, y min) / front (3D, y min),
   * 3 = top (2D) / back (3D), 4 = bottom (3D, z min), 5 = top (3D, z max).
   */
  struct BoxParameters
  {
    std::vector<double>       origin;
    std::vector<double>       extent;
    std::vector<unsigned int> cells;
    unsigned int              global_refinement = 4;
    /** Extra refinement of the initial mesh: (levels, muparser condition)
     * pairs, from "Refinement regions". */
    std::vector<std::pair<unsigned int, std::string>> refinement_regions;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse and check the entry counts against @p dim. */
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const Core::PrmReader    &reader,
                     unsigned int              dim);

    /** Number of cells per direction after global refinement. */
    unsigned int
    n_cells(unsigned int direction) const;

    /** The most extra levels any refinement region asks for. */
    unsigned int
    max_extra_levels() const;

    /** The shortest side of the smallest cell, in the first @p dim
     * directions (refinement regions included). */
    double
    smallest_cell_side(unsigned int dim) const;
  };

  /** Name of a box face ("left", "right", "bottom", "top", "front", "back"). */
  std::string
  face_name(unsigned int boundary_id, unsigned int dim);

  /** The prm key of a box face ("Left", ..., as in "Boundary conditions"). */
  std::string
  face_key(unsigned int boundary_id, unsigned int dim);

  /** The coordinate direction normal to a face. */
  inline unsigned int
  face_normal_direction(const unsigned int boundary_id)
  {
    return boundary_id / 2;
  }

  /**
   * The level the refinement regions ask of @p cell: the global refinement
   * plus the most extra levels @p extra_levels gives at any of its vertices
   * or its centre.
   */
  template <int dim>
  unsigned int
  region_level(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
               unsigned int                                                     global_refinement,
               const std::function<unsigned int(const dealii::Point<dim> &)>   &extra_levels);

  /**
   * Create the refined box on a distributed triangulation. With
   * @p extra_levels, a cell is then refined again while it has fewer extra
   * levels than the function gives at any of its vertices or its centre
   * (p4est keeps neighbours within one level of each other).
   */
  template <int dim>
  void
  create_box(const BoxParameters                                           &parameters,
             dealii::parallel::distributed::Triangulation<dim>             &triangulation,
             const std::function<unsigned int(const dealii::Point<dim> &)> &extra_levels = {});

  /**
   * Only the coarse cells of the box, in the initial geometry: what
   * Triangulation::load() needs before it reads back a saved refinement.
   */
  template <int dim>
  void
  create_coarse_box(const BoxParameters                               &parameters,
                    dealii::parallel::distributed::Triangulation<dim> &triangulation);

  /** The lower and upper corners of the box. */
  template <int dim>
  std::pair<dealii::Point<dim>, dealii::Point<dim>>
  box_corners(const BoxParameters &parameters);
} // namespace strata::Mesh
