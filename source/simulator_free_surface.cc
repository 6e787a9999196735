// The Simulator's free-surface hooks (doc/free-surface.md): the surface's
// velocity and move in a step, each stopping the run if the surface became
// unstable, the step its stabilisation assumes and the region the mesh
// covers.
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/simulator.h>
#include <string>

namespace strata
{
  namespace
  {
    /** What to change when a free surface became unstable. */
    std::string
    surface_step_advice(const double theta)
    {
      if (theta == 0)
        return "an explicit surface is unstable for steps longer than its relaxation time: "
               "set 'Free surface/Stabilisation theta' (0.5 is the default) or shorten "
               "'Time/Fixed time step'";
      return "shorten 'Time/Fixed time step', 'Time/Maximum time step' or the "
             "'Time/Courant number'";
    }
  } // namespace

  template <int dim>
  void
  Simulator<dim>::free_surface_velocity(const unsigned int step, const double time, const double dt)
  {
    free_surface->compute_velocity(dofs.dof_handler(), ghosted_solution, dt);
    surface_step = dt;
    if (!free_surface->oscillating())
      return;
    std::ostringstream message;
    message << "the free surface became unstable at step " << step
            << " (t = " << Core::format_number(time) << ", dt = " << Core::format_number(dt)
            << "): its velocity reversed direction and grew at each of the last three steps, "
               "the instability of a surface load that lags behind the surface (Kaus et al. "
               "2010)";
    message << "; " << surface_step_advice(parameters.free_surface.theta);
    throw Core::RunError(message.str());
  }

  template <int dim>
  void
  Simulator<dim>::move_free_surface(const unsigned int step, const double time, const double dt)
  {
    // The box's corners from before the move: the vertices moved with the
    // box faces (FreeSurface::set_box_motion) and the surface.
    const auto               corners  = box->next(time, dt);
    const unsigned long long inverted = free_surface->move(dt);
    if (box->moves())
      box->set_corners(corners.first, corners.second);
    if (inverted == 0)
      return;
    std::ostringstream message;
    message << "the free surface's move by the step " << step << " of length dt = " << dt
            << " from t = " << time << " inverted " << inverted
            << " cell(s): the surface was unstable at this step length ("
            << surface_step_advice(parameters.free_surface.theta) << ")";
    throw Core::RunError(message.str());
  }

  template <int dim>
  double
  Simulator<dim>::surface_step_length() const
  {
    return parameters.run.fixed_time_step > 0 ? parameters.run.fixed_time_step : surface_step;
  }

  template <int dim>
  std::pair<dealii::Point<dim>, dealii::Point<dim>>
  Simulator<dim>::mesh_extent() const
  {
    dealii::Point<dim> lower = box->lower(), upper = box->upper();
    if (free_surface)
      upper[dim - 1] = std::max(upper[dim - 1], free_surface->height_range().second);
    return {lower, upper};
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata
