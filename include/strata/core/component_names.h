#pragma once

#include <string>
#include <vector>

namespace strata::Core
{
  /**
   * The names of the independent components of a symmetric tensor in
   * dimension @p dim, in the order deal.II's SymmetricTensor unrolls them
   * (and Strata stores a stress): xx, yy, xy in 2D; xx, yy, zz, xy, xz, yz
   * in 3D. One list for every place that shows them (particle output,
   * statistics.csv, tracers.csv, the 'Initial stress' parameter), so that
   * the same component has the same name everywhere.
   */
  inline std::vector<std::string>
  symmetric_tensor_components(const unsigned int dim)
  {
    if (dim == 2)
      return {"xx", "yy", "xy"};
    return {"xx", "yy", "zz", "xy", "xz", "yz"};
  }

  /**
   * The components of a general tensor (e.g. a deformation gradient F) in
   * row-major order: xx, xy, yx, yy in 2D, xx, xy, xz, yx, ... in 3D.
   */
  inline std::vector<std::string>
  tensor_components(const unsigned int dim)
  {
    const std::string        axes = "xyz";
    std::vector<std::string> names;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        names.push_back(std::string(1, axes[i]) + axes[j]);
    return names;
  }
} // namespace strata::Core
