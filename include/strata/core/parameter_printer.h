#pragma once

#include <deal.II/base/parameter_handler.h>
#include <ostream>

namespace strata::Core
{
  /**
   * Print every parameter as a valid prm file: above each `set` line its
   * documentation (with units), its pattern, and its default when the current
   * value differs. Used by `strata --print-parameters` (values are then the
   * defaults) and for the resolved parameters.prm written into every output
   * folder.
   */
  void
  print_documented_parameters(const dealii::ParameterHandler &prm, std::ostream &out);
} // namespace strata::Core
