#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <string>
#include <utility>
#include <vector>

namespace strata::Energy
{
  /** Stabilisation of the advection term of the heat equation. */
  enum class Stabilization
  {
    none,
    supg,
    entropy_viscosity
  };

  /** Time discretisation of the heat equation. */
  enum class TimeScheme
  {
    /** Second-order backward differences with variable step (the first
     * step backward Euler). */
    bdf2,
    /** The theta scheme ('Theta'). */
    theta
  };

  /**
   * Subsection "Temperature": whether the scene has a temperature field and
   * how it is defined and discretised (doc/method.md section 7). Without
   * 'Model temperature' nothing of this exists in a run.
   */
  struct TemperatureParameters
  {
    bool enabled = false;
    /** Polynomial degree of the continuous FE_Q temperature; 0: that of
     * the velocity. */
    unsigned int degree              = 0;
    std::string  initial_temperature = "0";
    /** A temperature.csv of an earlier run to start from instead. */
    std::string initial_file;
    /** Write temperature.csv (nodal values) at the end of the run. */
    bool                                        write_final = false;
    std::vector<std::pair<std::string, double>> constants;
    /** Fixed temperature per face: (boundary id, expression of x, y, (z,) t);
     * the other faces are insulating. */
    std::vector<std::pair<unsigned int, std::string>> fixed;
    double                                            diffusivity           = 1;
    double                                            internal_heating      = 0;
    double                                            thermal_expansion     = 0;
    double                                            reference_density     = 1;
    double                                            reference_temperature = 0;
    Stabilization                                     stabilization         = Stabilization::supg;
    /** The entropy viscosity's beta (of the upper bound beta h |u|) and
     * c_R (of the residual part), doc/method.md section 7. */
    double     entropy_beta = 0.052, entropy_cr = 0.11;
    TimeScheme time_scheme      = TimeScheme::bdf2;
    double     theta            = 0.5;
    double     solver_tolerance = 1e-10;
    /** Most temperature solves per step of the fixed-point coupling of flow
     * and temperature (1: one, with the velocity at the start of the step)
     * and its tolerance on the change of T between two of them, relative to
     * the temperature range (doc/method.md section 7, coupling). */
    unsigned int coupling_iterations = 1;
    double       coupling_tolerance  = 1e-4;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const Core::PrmReader    &reader,
                     unsigned int              dim);
  };
} // namespace strata::Energy
