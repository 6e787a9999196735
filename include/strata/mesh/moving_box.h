#pragma once

#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <functional>
#include <strata/mesh/box.h>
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
