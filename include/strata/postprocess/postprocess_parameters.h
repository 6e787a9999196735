#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <string>
#include <vector>

namespace strata::Postprocess
{
  /** Subsection "Postprocess". */
  struct PostprocessParameters
  {
    /** Write nodal_velocity.csv (the velocity at every velocity node) at
     * the first step, to serve as a reference for other runs. */
    bool write_nodal_velocity = false;
    /** A nodal_velocity.csv to compare with at every step. */
    std::string reference_nodal_velocity;
    /** Material points followed through the run (tracers.csv): their names
     * and initial positions (dim coordinates each). */
    std::vector<std::string>         tracer_names;
    std::vector<std::vector<double>> tracer_points;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const Core::PrmReader    &reader,
                     unsigned int              dim);
  };
} // namespace strata::Postprocess
