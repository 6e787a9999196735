#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <functional>
#include <strata/mesh/box.h>
#include <strata/mesh/mesh_velocity.h>
#include <vector>

namespace strata::Mesh
{
  /**
   * The box whose faces move with a prescribed normal velocity (extension,
   * shortening): the mesh follows by scaling in the moving directions
   * (doc/method.md section 4, as in the paper), so that it stays a box of
   * box cells. The corners advance with the midpoint rule in time, the same
   * order as the particles' RK2.
   *
   * Every vertex moves, those of the coarse cells included (they are
   * vertices of active cells too), so the cells that p4est rebuilds after a
   * repartitioning come back in the moved geometry.
   */
  template <int dim>
  class MovingBox
  {
  public:
    /**
     * @p outward_velocity: by boundary id, the outward normal velocity of
     * the face as a function of time, or empty for a face that stays.
     */
    MovingBox(const BoxParameters                       &box,
              std::vector<std::function<double(double)>> outward_velocity);

    /** Whether any face moves. */
    bool
    moves() const;

    const dealii::Point<dim> &
    lower() const
    {
      return current_lower;
    }

    const dealii::Point<dim> &
    upper() const
    {
      return current_upper;
    }

    /** The corners after a step from @p time by @p dt (nothing moves yet). */
    std::pair<dealii::Point<dim>, dealii::Point<dim>>
    next(double time, double dt) const;

    /** The velocity of a point of the box over the step from @p time by
     * @p dt, from the corners now to next()'s (with @p dt 0: at @p time):
     * affine in space; empty if no face moves. */
    std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)>
    point_velocity(double time, double dt) const;

    /** point_velocity() as a field on the cells of the mesh (d-linear on
     * each, from the vertices); empty if no face moves. */
    VelocityAt<dim>
    mesh_velocity(double time, double dt) const;

    /** The corners become @p lower, @p upper, the vertices having been
     * moved by another motion of the mesh (a free surface's, which
     * includes point_velocity()). */
    void
    set_corners(const dealii::Point<dim> &lower, const dealii::Point<dim> &upper)
    {
      current_lower = lower;
      current_upper = upper;
    }

    /** Move the mesh to the corners @p lower, @p upper. */
    void
    move_to(dealii::parallel::distributed::Triangulation<dim> &triangulation,
            const dealii::Point<dim>                          &lower,
            const dealii::Point<dim>                          &upper);

  private:
    static void
    map_vertices(dealii::parallel::distributed::Triangulation<dim> &triangulation,
                 const dealii::Point<dim>                          &from_lower,
                 const dealii::Point<dim>                          &from_upper,
                 const dealii::Point<dim>                          &to_lower,
                 const dealii::Point<dim>                          &to_upper);

    std::vector<std::function<double(double)>> velocity;
    dealii::Point<dim> original_lower, original_upper, current_lower, current_upper;
  };
} // namespace strata::Mesh
