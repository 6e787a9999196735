#pragma once

#include <deal.II/base/parameter_handler.h>

namespace strata::Output
{
  /** Subsection "Output". */
  struct OutputParameters
  {
    /** Write fields every this many steps (and always at the last step). */
    unsigned int interval = 1;
    /** Whether to write VTU fields at all. */
    bool write_fields = true;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace strata::Output
