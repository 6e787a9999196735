#include <deal.II/base/exceptions.h>
#include <strata/core/component_names.h>
#include <strata/swarm/property_layout.h>

namespace strata::Swarm
{
  Slot
  PropertyLayout::add(const std::string              &name,
                      const unsigned int              size,
                      const std::vector<std::string> &components)
  {
    Assert(components.empty() || components.size() == size,
           dealii::ExcDimensionMismatch(components.size(), size));
    Slot slot{n, size};
    slots.emplace_back(name, slot);
    for (unsigned int i = 0; i < size; ++i)
      property_names.push_back(size == 1          ? name :
                               components.empty() ? name + "_" + std::to_string(i) :
                                                    name + "_" + components[i]);
    n += size;
    return slot;
  }

  Slot
  PropertyLayout::find(const std::string &name) const
  {
    for (const auto &[n, slot] : slots)
      if (n == name)
        return slot;
    return Slot();
  }

  PropertyLayout
  make_property_layout(const SwarmParameters            &parameters,
                       const unsigned int                dim,
                       const std::vector<PropertyField> &history)
  {
    PropertyLayout layout;
    layout.material         = layout.add("material", 1);
    layout.reference_weight = layout.add("reference_weight", 1);
    layout.weight           = layout.add("weight", 1);
    if (parameters.split_stretch > 0)
      layout.deformation = layout.add("deformation", dim * dim, Core::tensor_components(dim));
    for (const auto &field : history)
      layout.add(field.name, field.size, field.components);
    return layout;
  }
} // namespace strata::Swarm
