#pragma once

#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <functional>
#include <vector>

namespace strata::Energy
{
  /**
   * The temperature at unit-cell points of one cell, as the integration
   * points of the Stokes assembly and the history update need it; empty
   * when the scene has no temperature.
   */
  template <int dim>
  using TemperatureAt =
    std::function<void(const typename dealii::Triangulation<dim>::active_cell_iterator &,
                       const std::vector<dealii::Point<dim>> &,
                       std::vector<double> &)>;

  /** Boussinesq buoyancy: body force -rho_ref alpha (T - T_ref) g. */
  struct ThermalBuoyancy
  {
    double expansion             = 0;
    double reference_density     = 1;
    double reference_temperature = 0;
  };
} // namespace strata::Energy
