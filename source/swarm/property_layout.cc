#include <strata/swarm/property_layout.h>

namespace strata::Swarm
{
  Slot
  PropertyLayout::add(const std::string &name, const unsigned int size)
  {
    Slot slot{n, size};
    for (unsigned int i = 0; i < size; ++i)
      property_names.push_back(size == 1 ? name : name + "_" + std::to_string(i));
    n += size;
    return slot;
  }

  PropertyLayout
  make_property_layout(const SwarmParameters &parameters, const unsigned int dim)
  {
    PropertyLayout layout;
    layout.material         = layout.add("material", 1);
    layout.reference_weight = layout.add("reference_weight", 1);
    layout.weight           = layout.add("weight", 1);
    if (parameters.split_stretch > 0)
      layout.deformation = layout.add("deformation", dim * dim);
    return layout;
  }
} // namespace strata::Swarm
