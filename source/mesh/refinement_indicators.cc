#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/numerics/error_estimator.h>
#include <deal.II/particles/particle_handler.h>
#include <strata/mesh/refinement_indicators.h>

namespace strata::Mesh
{
  namespace
  {
    /** Kelly's estimator of the components @p mask of the ghosted
     * @p vector on the locally owned cells. */
    template <int dim, typename VectorType>
    dealii::Vector<float>
    kelly(const dealii::DoFHandler<dim, dim> &dofs,
          const dealii::Mapping<dim, dim>    &mapping,
          const VectorType                   &vector,
          const dealii::ComponentMask        &mask)
    {
      dealii::Vector<float> indicator(dofs.get_triangulation().n_active_cells());
      dealii::KellyErrorEstimator<dim>::estimate(
        mapping,
        dofs,
        dealii::QGauss<dim - 1>(dofs.get_fe().degree + 1),
        {},
        vector,
        indicator,
        mask,
        nullptr,
        dealii::numbers::invalid_unsigned_int,
        dofs.get_triangulation().locally_owned_subdomain());
      return indicator;
    }
  } // namespace

  template <int dim>
  std::vector<bool>
  mixed_cells(const dealii::Particles::ParticleHandler<dim, dim> &particles,
              const dealii::Triangulation<dim>                   &triangulation,
              const unsigned int                                  material_slot)
  {
    std::vector<bool> mixed(triangulation.n_active_cells(), false);
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      if (cell->is_artificial())
        continue;
      bool   first = true, differ = false;
      double m0 = 0;
      for (const auto &p : particles.particles_in_cell(cell))
      {
        const double m = p.get_properties()[material_slot];
        if (first)
          m0 = m;
        differ = differ || m != m0;
        first  = false;
      }
      mixed[cell->active_cell_index()] = differ;
    }
    return mixed;
  }

  template <int dim>
  std::vector<bool>
  mixed_cells(const dealii::Triangulation<dim>                              &triangulation,
              const std::function<unsigned int(const dealii::Point<dim> &)> &material_at)
  {
    std::vector<bool> mixed(triangulation.n_active_cells(), false);
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      if (cell->is_artificial())
        continue;
      const unsigned int m0     = material_at(cell->center());
      bool               differ = false;
      for (const unsigned int v : cell->vertex_indices())
        differ = differ || material_at(cell->vertex(v)) != m0;
      mixed[cell->active_cell_index()] = differ;
    }
    return mixed;
  }

  template <int dim>
  dealii::Vector<float>
  interface_indicator(const dealii::Triangulation<dim> &triangulation,
                      const std::vector<bool>          &mixed)
  {
    dealii::Vector<float> indicator(triangulation.n_active_cells());
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      bool near = mixed[cell->active_cell_index()];
      for (const unsigned int f : cell->face_indices())
      {
        if (near || cell->at_boundary(f))
          continue;
        const auto neighbour = cell->neighbor(f);
        if (neighbour->has_children())
        {
          for (unsigned int c = 0; c < cell->face(f)->n_children(); ++c)
          {
            const auto child = cell->neighbor_child_on_subface(f, c);
            near = near || (!child->is_artificial() && mixed[child->active_cell_index()]);
          }
        }
        else if (!neighbour->is_artificial())
          near = near || mixed[neighbour->active_cell_index()];
      }
      indicator[cell->active_cell_index()] = near ? 1.f : 0.f;
    }
    return indicator;
  }

  template <int dim>
  dealii::Vector<float>
  strain_rate_indicator(const dealii::DoFHandler<dim, dim>               &stokes_dofs,
                        const dealii::Mapping<dim, dim>                  &mapping,
                        const dealii::TrilinosWrappers::MPI::BlockVector &solution)
  {
    const auto                  &triangulation = stokes_dofs.get_triangulation();
    dealii::Vector<float>        indicator(triangulation.n_active_cells());
    const dealii::QMidpoint<dim> centre;
    dealii::FEValues<dim> values(mapping, stokes_dofs.get_fe(), centre, dealii::update_gradients);
    const dealii::FEValuesExtractors::Vector     velocity(0);
    std::vector<dealii::SymmetricTensor<2, dim>> strain_rate(1);
    for (const auto &cell : stokes_dofs.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      values.reinit(cell);
      values[velocity].get_function_symmetric_gradients(solution, strain_rate);
      const auto   e                       = dealii::deviator(strain_rate[0]);
      const double invariant               = std::sqrt(0.5 * (e * e));
      indicator[cell->active_cell_index()] = static_cast<float>(cell->diameter() * invariant);
    }
    return indicator;
  }

  template <int dim>
  dealii::Vector<float>
  velocity_indicator(const dealii::DoFHandler<dim, dim>               &stokes_dofs,
                     const dealii::Mapping<dim, dim>                  &mapping,
                     const dealii::TrilinosWrappers::MPI::BlockVector &solution)
  {
    return kelly(stokes_dofs,
                 mapping,
                 solution,
                 stokes_dofs.get_fe().component_mask(dealii::FEValuesExtractors::Vector(0)));
  }

  template <int dim>
  dealii::Vector<float>
  temperature_indicator(const dealii::DoFHandler<dim, dim>          &temperature_dofs,
                        const dealii::Mapping<dim, dim>             &mapping,
                        const dealii::TrilinosWrappers::MPI::Vector &T)
  {
    return kelly(temperature_dofs, mapping, T, dealii::ComponentMask());
  }

  dealii::Vector<float>
  combine_indicators(const std::vector<dealii::Vector<float>> &indicators,
                     const std::vector<double>                &weights,
                     const MPI_Comm                            comm)
  {
    AssertDimension(indicators.size(), weights.size());
    dealii::Vector<float> sum(indicators.empty() ? 0 : indicators[0].size());
    for (unsigned int i = 0; i < indicators.size(); ++i)
    {
      const double largest =
        dealii::Utilities::MPI::max(static_cast<double>(indicators[i].linfty_norm()), comm);
      if (largest > 0)
        sum.add(static_cast<float>(weights[i] / largest), indicators[i]);
    }
    return sum;
  }

  template std::vector<bool>
  mixed_cells<2>(const dealii::Particles::ParticleHandler<2, 2> &,
                 const dealii::Triangulation<2> &,
                 unsigned int);
  template std::vector<bool>
  mixed_cells<2>(const dealii::Triangulation<2> &,
                 const std::function<unsigned int(const dealii::Point<2> &)> &);
  template dealii::Vector<float>
  interface_indicator<2>(const dealii::Triangulation<2> &, const std::vector<bool> &);
  template dealii::Vector<float>
  strain_rate_indicator<2>(const dealii::DoFHandler<2, 2> &,
                           const dealii::Mapping<2, 2> &,
                           const dealii::TrilinosWrappers::MPI::BlockVector &);
  template dealii::Vector<float>
  velocity_indicator<2>(const dealii::DoFHandler<2, 2> &,
                        const dealii::Mapping<2, 2> &,
                        const dealii::TrilinosWrappers::MPI::BlockVector &);
  template dealii::Vector<float>
  temperature_indicator<2>(const dealii::DoFHandler<2, 2> &,
                           const dealii::Mapping<2, 2> &,
                           const dealii::TrilinosWrappers::MPI::Vector &);
  template std::vector<bool>
  mixed_cells<3>(const dealii::Particles::ParticleHandler<3, 3> &,
                 const dealii::Triangulation<3> &,
                 unsigned int);
  template std::vector<bool>
  mixed_cells<3>(const dealii::Triangulation<3> &,
                 const std::function<unsigned int(const dealii::Point<3> &)> &);
  template dealii::Vector<float>
  interface_indicator<3>(const dealii::Triangulation<3> &, const std::vector<bool> &);
  template dealii::Vector<float>
  strain_rate_indicator<3>(const dealii::DoFHandler<3, 3> &,
                           const dealii::Mapping<3, 3> &,
                           const dealii::TrilinosWrappers::MPI::BlockVector &);
  template dealii::Vector<float>
  velocity_indicator<3>(const dealii::DoFHandler<3, 3> &,
                        const dealii::Mapping<3, 3> &,
                        const dealii::TrilinosWrappers::MPI::BlockVector &);
  template dealii::Vector<float>
  temperature_indicator<3>(const dealii::DoFHandler<3, 3> &,
                           const dealii::Mapping<3, 3> &,
                           const dealii::TrilinosWrappers::MPI::Vector &);
} // namespace strata::Mesh
