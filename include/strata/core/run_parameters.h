#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <string>

namespace strata::Core
{
  /**
   * Top-level parameters of a run and the time loop (subsection "Time").
   */
  struct RunParameters
  {
    /** Space dimension, 2 or 3. */
    unsigned int dimension = 2;
    /** Folder for every file the run writes. */
    std::string output_directory = "output";

    /** The run stops once this time is reached (scene time units). */
    double end_time = 0;
    /** The run stops after this many time steps (the solve at t = 0 is step 0). */
    unsigned int max_steps = 0;
    /** Courant number for the time step: dt = C min(h / |u|). */
    double courant_number = 0.5;
    /** A fixed time step instead of the Courant condition (0: use Courant). */
    double fixed_time_step = 0;
    /** Upper bound on the time step (0: none). */
    double max_time_step = 0;
    /** Stop when |d ln vrms/dt| (and of Nu) stays below this for 10 steps;
     * 0: off. */
    double steady_tolerance = 0;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const PrmReader &reader);
  };
} // namespace strata::Core
