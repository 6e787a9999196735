#pragma once

#include <deal.II/base/numbers.h>
#include <strata/swarm/swarm_parameters.h>
#include <string>
#include <vector>

namespace strata::Swarm
{
  /** A named range of a particle's properties. */
  struct Slot
  {
    unsigned int first = dealii::numbers::invalid_unsigned_int;
    unsigned int size  = 0;

    bool
    present() const
    {
      return size > 0;
    }
  };

  /**
   * Which properties a particle carries, assembled from what the scene's
   * physics needs: always its material, reference weight and last
   * integration weight; its deformation gradient when particles may split. Later physics (stress
   * history, plastic strain) adds its own slots. Nothing is stored that the scene does not use.
   */
  struct PropertyLayout
  {
    Slot material;
    Slot reference_weight;
    /** The integration weight of the last assembly (for output). */
    Slot weight;
    /** Deformation gradient F since the particle was created (splitting). */
    Slot deformation;

    /**
     * Append a slot of @p size numbers called @p name; its properties are
     * named "name" (size 1), "name_c" for the given @p components (e.g.
     * stress_xx, stress_yy, stress_xy), or "name_i" otherwise.
     */
    Slot
    add(const std::string              &name,
        unsigned int                    size,
        const std::vector<std::string> &components = {});

    unsigned int
    n_properties() const
    {
      return n;
    }

    /** The slot called @p name (absent: size 0). */
    Slot
    find(const std::string &name) const;

    /** Name of every property ("name", "name_xy" or "name_i"), for output. */
    const std::vector<std::string> &
    names() const
    {
      return property_names;
    }

  private:
    unsigned int                              n = 0;
    std::vector<std::string>                  property_names;
    std::vector<std::pair<std::string, Slot>> slots;
  };

  /** A field the physics carries on each particle. */
  struct PropertyField
  {
    std::string  name;
    unsigned int size = 1;
    /** Names of the components (empty: numbered). */
    std::vector<std::string> components = {};
  };

  /**
   * The layout a scene needs in dimension @p dim: the swarm's own slots,
   * then @p history (each field the physics carries, e.g. the stress of
   * viscoelastic materials).
   */
  PropertyLayout
  make_property_layout(const SwarmParameters            &parameters,
                       unsigned int                      dim,
                       const std::vector<PropertyField> &history = {});
} // namespace strata::Swarm
