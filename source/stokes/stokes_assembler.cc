#include <strata/core/input_error.h>
#include <strata/stokes/stokes_assembler.h>

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/lac/full_matrix.h>

namespace strata::Stokes
{
  template <int dim>
  StokesAssembler<dim>::StokesAssembler(const FE::StokesDofs<dim>  &dofs,
                                        const dealii::Mapping<dim> &mapping)
    : dofs(dofs)
    , mapping(mapping)
    , gauss(FE::velocity_degree(dofs.element()) + 1)
    , shapes(dofs.fe())
    , pressure_shapes(dofs.fe())
  {
    geometry_changed();
  }

  template <int dim>
  void
  StokesAssembler<dim>::geometry_changed()
  {
    gauss_values_storage = std::make_unique<dealii::FEValues<dim>>(
      mapping,
      dofs.fe(),
      gauss,
      dealii::update_values | dealii::update_gradients | dealii::update_JxW_values);
  }

  template <int dim>
  void
  StokesAssembler<dim>::assemble(const AssemblyInputs<dim> &in,
                                 StokesSystem<dim>         &system,
                                 CellMaterialFields        *fields)
  {
    const auto &fe           = dofs.fe();
    const auto &handler      = dofs.dof_handler();
    auto       &gauss_values = *gauss_values_storage;
    const double s       = system.pressure_scaling;
    const unsigned int n = fe.n_dofs_per_cell();

    const dealii::FEValuesExtractors::Vector velocities(0);
    const dealii::FEValuesExtractors::Scalar pressure(dim);

    // Local DoFs split by field.
    std::vector<unsigned int> u_dofs, p_dofs;
    for (unsigned int i = 0; i < n; ++i)
      (fe.system_to_component_index(i).first < dim ? u_dofs : p_dofs)
        .push_back(i);

    system.matrix = 0;
    system.rhs    = 0;
    system.schur_inverse.reinit(dofs.owned_partitioning()[1]);
    if (fields)
      {
        const auto n_cells = handler.get_triangulation().n_active_cells();
        fields->viscosity.reinit(n_cells);
        fields->density.reinit(n_cells);
        fields->material.reinit(n_cells);
      }

    const auto                                  &u_shape = shapes.dofs();
    FE::CellIntegrationPoints<dim>               points;
    Rheology::MaterialInputs<dim>                material_in;
    Rheology::MaterialOutputs<dim>               material_out;
    dealii::FullMatrix<double>                   local_matrix(n, n);
    dealii::Vector<double>                       local_rhs(n);
    dealii::FullMatrix<double>                   local_mass(p_dofs.size(),
                                               p_dofs.size());
    std::vector<dealii::types::global_dof_index> local_dofs(n);
    std::vector<dealii::types::global_dof_index> pressure_dofs(p_dofs.size());
    std::vector<double>                          cell_values(n);
    unsigned int                                 empty_cells = 0;

    for (const auto &cell : handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        cell->get_dof_indices(local_dofs);
        in.points->fill(cell, points);
        const unsigned int n_q = points.size();
        if (n_q == 0)
          {
            ++empty_cells;
            continue;
          }

        // Velocity shape functions at the integration points.
        shapes.reinit(cell, points.reference);

        // Material at the points.
        material_in.position          = points.position;
        material_in.material          = points.material;
        material_in.history           = points.properties;
        material_in.time              = in.time;
        material_in.elastic_time_step = in.elastic_time_step;
        if (in.material->needs_strain_rate() && in.current_solution)
          {
            cell->get_dof_values(*in.current_solution,
                                 cell_values.begin(),
                                 cell_values.end());
            pressure_shapes.reinit(points.reference);
            material_in.strain_rate.resize(n_q);
            material_in.spin.resize(n_q);
            material_in.pressure.resize(n_q);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const auto G               = shapes.velocity_gradient(q, cell_values);
                material_in.strain_rate[q] = dealii::symmetrize(G);
                material_in.spin[q]        = 0.5 * (G - dealii::transpose(G));
                material_in.pressure[q]    = pressure_shapes.pressure(q, cell_values);
              }
          }
        if (in.temperature)
          in.temperature(cell, points.reference, material_in.temperature);
        in.material->evaluate(material_in, material_out);
        // Viscosity and stress memory averaged together, as the history
        // update does (Rheology::average_law_in_place).
        Rheology::average_law_in_place(in.averaging,
                                       points.JxW,
                                       material_out.viscosity,
                                       material_out.stress_memory);
        const double eta_cell =
          Rheology::weighted_mean(Rheology::Averaging::harmonic,
                                  points.JxW,
                                  material_out.viscosity);

        // A_ij = sum_q w 2 eta eps(phi_i) : eps(phi_j) with phi = psi e_c:
        // eps_i : eps_j = (delta_cd grad psi_a . grad psi_b
        //                  + d_d psi_a d_c psi_b) / 2.
        local_matrix = 0;
        local_rhs    = 0;
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const double eta_w = material_out.viscosity[q] * points.JxW[q];
            dealii::Tensor<1, dim> force = material_out.density[q] * in.gravity;
            if (in.temperature)
              force -= in.buoyancy.reference_density * in.buoyancy.expansion *
                       (material_in.temperature[q] - in.buoyancy.reference_temperature) *
                       in.gravity;
            if (!material_out.additional_force.empty())
              force += material_out.additional_force[q];
            for (unsigned int a = 0; a < u_shape.size(); ++a)
              {
                const auto  &ia = u_shape[a];
                const auto  &ga = shapes.gradient(ia.scalar, q);
                for (unsigned int b = 0; b <= a; ++b)
                  {
                    const auto &ib = u_shape[b];
                    const auto &gb = shapes.gradient(ib.scalar, q);
                    double      v  = ga[ib.component] * gb[ia.component];
                    if (ia.component == ib.component)
                      v += ga * gb;
                    local_matrix(ia.system_index, ib.system_index) += eta_w * v;
                  }
                local_rhs(ia.system_index) += points.JxW[q] * force[ia.component] *
                                              shapes.value(ia.scalar, q);
                if (!material_out.stress_memory.empty())
                  {
                    // - S : eps(phi) = - sum_j S_cj d_j psi.
                    double s_eps = 0;
                    for (unsigned int j = 0; j < dim; ++j)
                      s_eps += material_out.stress_memory[q][ia.component][j] * ga[j];
                    local_rhs(ia.system_index) -= points.JxW[q] * s_eps;
                  }
              }
          }
        for (unsigned int a = 0; a < u_shape.size(); ++a)
          for (unsigned int b = 0; b < a; ++b)
            local_matrix(u_shape[b].system_index, u_shape[a].system_index) =
              local_matrix(u_shape[a].system_index, u_shape[b].system_index);

        // 1 / bulk viscosity of the cell (0 where incompressible).
        double inverse_bulk = 0;
        if (!material_out.inverse_bulk_viscosity.empty())
          inverse_bulk = Rheology::weighted_mean(Rheology::Averaging::arithmetic,
                                                 points.JxW,
                                                 material_out.inverse_bulk_viscosity);

        // Geometric blocks on Gauss points.
        gauss_values.reinit(cell);
        local_mass = 0;
        dealii::FullMatrix<double> compressibility(p_dofs.size(), p_dofs.size());
        for (unsigned int q = 0; q < gauss.size(); ++q)
          {
            const double w = gauss_values.JxW(q);
            for (unsigned int a = 0; a < p_dofs.size(); ++a)
              {
                const double psi_a =
                  gauss_values[pressure].value(p_dofs[a], q);
                for (const unsigned int j : u_dofs)
                  {
                    const double b =
                      -s * psi_a *
                      gauss_values[velocities].divergence(j, q) * w;
                    local_matrix(p_dofs[a], j) += b;
                    local_matrix(j, p_dofs[a]) += b;
                  }
                for (unsigned int c = 0; c < p_dofs.size(); ++c)
                  {
                    const double m = s * s * psi_a *
                                     gauss_values[pressure].value(p_dofs[c], q) * w;
                    local_mass(a, c) += m / eta_cell;
                    compressibility(a, c) += m * inverse_bulk;
                  }
              }
          }

        // Augmented Lagrangian: A += gamma B_K^T W_K^{-1} B_K, cell by cell
        // because the pressure is discontinuous. The solution is unchanged
        // (B u = g); the Schur complement becomes better conditioned.
        if (system.augmentation > 0 && inverse_bulk == 0)
          {
            dealii::FullMatrix<double> W_inverse(local_mass);
            W_inverse.gauss_jordan();
            for (const unsigned int i : u_dofs)
              for (const unsigned int j : u_dofs)
                {
                  double sum = 0;
                  for (unsigned int a = 0; a < p_dofs.size(); ++a)
                    for (unsigned int c = 0; c < p_dofs.size(); ++c)
                      sum += local_matrix(p_dofs[a], i) * W_inverse(a, c) *
                             local_matrix(p_dofs[c], j);
                  local_matrix(i, j) += system.augmentation * sum;
                }
          }

        // Compressible cells: the pressure block -C and S ~ B A^-1 B^T + C.
        if (inverse_bulk > 0)
          for (unsigned int a = 0; a < p_dofs.size(); ++a)
            for (unsigned int c = 0; c < p_dofs.size(); ++c)
              {
                local_matrix(p_dofs[a], p_dofs[c]) -= compressibility(a, c);
                local_mass(a, c) += compressibility(a, c);
              }

        dofs.constraints().distribute_local_to_global(
          local_matrix, local_rhs, local_dofs, system.matrix, system.rhs);
        for (unsigned int a = 0; a < p_dofs.size(); ++a)
          pressure_dofs[a] = local_dofs[p_dofs[a]] - dofs.n_velocity_dofs();
        // With augmentation, S^{-1} ~ W^{-1} + gamma W^{-1}.
        local_mass *= 1. / (1. + system.augmentation);
        system.schur_inverse.add_inverse_of(pressure_dofs, local_mass);

        if (fields)
          {
            const auto   c   = cell->active_cell_index();
            double       rho = 0, w_sum = 0, w_best = -1;
            unsigned int best = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                rho += points.JxW[q] * material_out.density[q];
                w_sum += points.JxW[q];
                if (points.JxW[q] > w_best)
                  {
                    w_best = points.JxW[q];
                    best   = points.material[q];
                  }
              }
            fields->viscosity[c] = eta_cell;
            fields->density[c]   = rho / w_sum;
            fields->material[c]  = best;
          }
      }

    system.matrix.compress(dealii::VectorOperation::add);
    system.rhs.compress(dealii::VectorOperation::add);

    const unsigned int total_empty =
      dealii::Utilities::MPI::sum(empty_cells, handler.get_communicator());
    if (total_empty > 0)
      throw Core::RunError(std::to_string(total_empty) +
                           " cells have no integration points; the viscous "
                           "block cannot be assembled there");
  }

  template class StokesAssembler<2>;
  template class StokesAssembler<3>;
} // namespace strata::Stokes
