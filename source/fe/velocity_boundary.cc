#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/numerics/vector_tools_boundary.h>
#include <strata/fe/velocity_boundary.h>

namespace strata::FE
{
  namespace
  {
    /**
     * A function with the components of the whole Stokes system that returns
     * @p inner (times @p sign) in the components starting at @p first and
     * zero elsewhere.
     */
    template <int dim>
    class Embedded : public dealii::Function<dim>
    {
    public:
      Embedded(const dealii::Function<dim> &inner, const unsigned int first, const double sign)
          : dealii::Function<dim>(dim + 1)
          , inner(inner)
          , first(first)
          , sign(sign)
      {
      }

      double
      value(const dealii::Point<dim> &p, const unsigned int component) const override
      {
        if (component < first || component >= first + inner.n_components)
          return 0.;
        return sign * inner.value(p, component - first);
      }

    private:
      const dealii::Function<dim> &inner;
      const unsigned int           first;
      const double                 sign;
    };
  } // namespace

  template <int dim>
  std::map<dealii::types::global_dof_index, dealii::Point<dim>>
  velocity_support_points(const dealii::DoFHandler<dim> &dof_handler,
                          const dealii::Mapping<dim>    &mapping)
  {
    const auto &fe   = dof_handler.get_fe();
    const auto &unit = fe.base_element(0).get_unit_support_points();
    std::vector<dealii::types::global_dof_index>                  local(fe.n_dofs_per_cell());
    std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
      {
        cell->get_dof_indices(local);
        for (unsigned int i = 0; i < local.size(); ++i)
        {
          const auto base = fe.system_to_base_index(i);
          if (base.first.first == 0 && support.count(local[i]) == 0)
            support[local[i]] = mapping.transform_unit_to_real_cell(cell, unit[base.second]);
        }
      }
    return support;
  }

  template std::map<dealii::types::global_dof_index, dealii::Point<2>>
  velocity_support_points<2>(const dealii::DoFHandler<2> &, const dealii::Mapping<2> &);
  template std::map<dealii::types::global_dof_index, dealii::Point<3>>
  velocity_support_points<3>(const dealii::DoFHandler<3> &, const dealii::Mapping<3> &);

  std::string
  to_string(const BoundaryKind kind)
  {
    switch (kind)
    {
      case BoundaryKind::free_slip:
        return "free slip";
      case BoundaryKind::no_slip:
        return "no slip";
      case BoundaryKind::velocity:
        return "velocity";
      case BoundaryKind::normal_velocity:
        return "normal velocity";
      case BoundaryKind::open:
        return "open";
      case BoundaryKind::free_surface:
        return "free surface";
    }
    return "";
  }

  template <int dim>
  VelocityBoundary<dim>::VelocityBoundary()
      : kind(2 * dim, BoundaryKind::free_slip)
      , function(2 * dim)
      , region(2 * dim)
  {
  }

  template <int dim>
  bool
  VelocityBoundary<dim>::has_open_boundary() const
  {
    for (const auto k : kind)
      if (k == BoundaryKind::open || k == BoundaryKind::free_surface)
        return true;
    return false;
  }

  template <int dim>
  void
  VelocityBoundary<dim>::add_constraints(const dealii::DoFHandler<dim>     &dof_handler,
                                         const dealii::Mapping<dim>        &mapping,
                                         const double                       time,
                                         dealii::AffineConstraints<double> &constraints) const
  {
    const dealii::Functions::ZeroFunction<dim> zero(dim + 1);
    const BoundaryKind                         order[] = {BoundaryKind::velocity,
                                                          BoundaryKind::normal_velocity,
                                                          BoundaryKind::no_slip,
                                                          BoundaryKind::free_slip};

    for (const BoundaryKind k : order)
      for (unsigned int id = 0; id < kind.size(); ++id)
      {
        if (kind[id] != k)
          continue;
        const unsigned int normal = id / 2;
        std::vector<bool>  mask(dim + 1, false);
        switch (k)
        {
          case BoundaryKind::velocity:
          {
            function[id]->set_time(time);
            const Embedded<dim> f(*function[id], 0, 1.);
            if (region[id])
            {
              add_region_constraints(dof_handler, mapping, time, id, f, constraints);
              break;
            }
            std::fill(mask.begin(), mask.begin() + dim, true);
            dealii::VectorTools::interpolate_boundary_values(mapping,
                                                             dof_handler,
                                                             id,
                                                             f,
                                                             constraints,
                                                             mask);
            break;
          }
          case BoundaryKind::normal_velocity:
          {
            function[id]->set_time(time);
            const double        outward = (id % 2 == 0) ? -1. : 1.;
            const Embedded<dim> f(*function[id], normal, outward);
            mask[normal] = true;
            dealii::VectorTools::interpolate_boundary_values(mapping,
                                                             dof_handler,
                                                             id,
                                                             f,
                                                             constraints,
                                                             mask);
            break;
          }
          case BoundaryKind::no_slip:
            std::fill(mask.begin(), mask.begin() + dim, true);
            dealii::VectorTools::interpolate_boundary_values(mapping,
                                                             dof_handler,
                                                             id,
                                                             zero,
                                                             constraints,
                                                             mask);
            break;
          case BoundaryKind::free_slip:
            mask[normal] = true;
            dealii::VectorTools::interpolate_boundary_values(mapping,
                                                             dof_handler,
                                                             id,
                                                             zero,
                                                             constraints,
                                                             mask);
            break;
          case BoundaryKind::open:
          case BoundaryKind::free_surface:
            break;
        }
      }
  }

  template <int dim>
  void
  VelocityBoundary<dim>::add_region_constraints(
    const dealii::DoFHandler<dim>     &dof_handler,
    const dealii::Mapping<dim>        &mapping,
    const double                       time,
    const unsigned int                 id,
    const dealii::Function<dim>       &velocity,
    dealii::AffineConstraints<double> &constraints) const
  {
    region[id]->set_time(time);
    const auto         support = velocity_support_points(dof_handler, mapping);
    const unsigned int normal  = id / 2;
    for (unsigned int c = 0; c < dim; ++c)
    {
      std::vector<bool> mask(dim + 1, false);
      mask[c] = true;
      std::map<dealii::types::global_dof_index, double> values;
      dealii::VectorTools::interpolate_boundary_values(mapping,
                                                       dof_handler,
                                                       id,
                                                       velocity,
                                                       values,
                                                       mask);
      for (const auto &[dof, value] : values)
      {
        if (!constraints.can_store_line(dof) || constraints.is_constrained(dof))
          continue;
        const bool inside = region[id]->value(support.at(dof)) != 0.;
        if (inside || c == normal)
        {
          constraints.add_line(dof);
          constraints.set_inhomogeneity(dof, inside ? value : 0.);
        }
      }
    }
  }

  template struct VelocityBoundary<2>;
  template struct VelocityBoundary<3>;
} // namespace strata::FE
