#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <strata/rheology/material_parameters.h>
#include <string>
#include <vector>

namespace strata::Scenes
{
  /** One change of the materials at a given time. */
  struct TimedChange
  {
    double time = 0;
    /** As written, e.g. "Materials/Density = fluid: 0, crystal: -0.5". */
    std::string text;
    /** The materials from this time on (all earlier changes applied). */
    Rheology::MaterialParameters materials;
  };

  /**
   * Subsection "Timed changes": material parameters that change during a
   * run ("at t = 0.3 set Materials/Density to ..."), for loading histories
   * and for scenes such as the paper's crystals whose density contrast is
   * reversed. Every change is parsed and checked when the run starts, so a
   * mistake in it stops the run before the first step. A change may alter
   * any value in subsection Materials, but not which materials exist, which
   * are elastic or plastic, or their initial layout (the particles' history
   * slots are fixed at the start).
   */
  struct TimedChangesParameters
  {
    std::vector<TimedChange> changes;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse and check against the @p initial materials; @p prm is left as
     * it was. */
    void
    parse_parameters(dealii::ParameterHandler           &prm,
                     const Core::PrmReader              &reader,
                     const Rheology::MaterialParameters &initial);
  };
} // namespace strata::Scenes
