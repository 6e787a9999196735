#pragma once

#include <strata/core/prm_reader.h>
#include <strata/rheology/averaging.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace strata::Rheology
{
  /**
   * Subsection "Materials": the named materials of a scene, their properties
   * as per-material lists, and their initial layout.
   *
   *   set Names     = fluid, block
   *   set Density   = fluid: 3200, block: 3300
   *   set Viscosity = 1e21
   *   set Layout    = block: abs(x - 0.5) < 0.1 && abs(y - 0.7) < 0.1
   */
  struct MaterialParameters
  {
    std::vector<std::string> names{"fluid"};
    std::vector<double>      density{1.};
    std::vector<double>      viscosity{1.};
    /** Regions of the layout: material index and muparser condition. */
    std::vector<std::pair<unsigned int, std::string>> layout;
    /** Constants for the layout expressions: name and value. */
    std::vector<std::pair<std::string, double>> constants;
    Averaging averaging = Averaging::none;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader);
  };
} // namespace strata::Rheology
