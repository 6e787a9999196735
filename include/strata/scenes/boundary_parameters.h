#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <strata/fe/velocity_boundary.h>
#include <string>
#include <vector>

namespace strata::Scenes
{
  /**
   * Subsection "Boundary conditions": one kind per box face (Left, Right,
   * Bottom, Top, and Front, Back in 3D) and, for the kinds that prescribe a
   * velocity, its expression of x, y, (z,) t:
   *
   *   set Top          = velocity
   *   set Top velocity = if(abs(x-0.5) < 0.1, 1, 0); 0
   *   set Right        = normal velocity
   *   set Right velocity = 5          # outward normal velocity
   */
  struct BoundaryParameters
  {
    /** Kind and expression text by boundary id (2 * dim entries). */
    std::vector<FE::BoundaryKind> kind;
    std::vector<std::string>      expression;
    /** Optional region of a `velocity` face (free slip outside it). */
    std::vector<std::string> region;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const Core::PrmReader    &reader,
                     unsigned int              dim);
  };

  /** Subsection "Gravity". */
  struct GravityParameters
  {
    /** Magnitude (m/s^2) along the negative vertical (last) coordinate. */
    double magnitude = 1;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace strata::Scenes
