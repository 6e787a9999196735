#include <algorithm>
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <strata/core/fingerprint.h>
#include <strata/core/input_error.h>
#include <strata/stokes/stokes_assembler.h>
#include <strata/stokes/velocity_multigrid.h>

namespace strata::Stokes
{
  namespace
  {
    /** Whether @p face is a boundary face whose id @p faces lists (the
     * free surfaces of the stabilisation or of the load). */
    template <typename FaceIterator>
    bool
    on_listed_face(const FaceIterator &face, const std::vector<bool> &faces)
    {
      return face->at_boundary() && face->boundary_id() < faces.size() &&
             faces[face->boundary_id()];
    }
  } // namespace

  template <int dim>
  StokesAssembler<dim>::CellData::CellData(const unsigned int n_dofs,
                                           const unsigned int n_pressure_dofs)
      : matrix(n_dofs, n_dofs)
      , rhs(n_dofs)
      , prescribed(n_dofs)
      , correction(n_dofs)
      , mass(n_pressure_dofs, n_pressure_dofs)
      , compressibility(n_pressure_dofs, n_pressure_dofs)
      , dof_indices(n_dofs)
      , pressure_indices(n_pressure_dofs)
      , solution_values(n_dofs)
  {
  }

  template <int dim>
  StokesAssembler<dim>::StokesAssembler(const FE::StokesDofs<dim>  &dofs,
                                        const dealii::Mapping<dim> &mapping,
                                        const bool                  reuse_matrix)
      : dofs(dofs)
      , mapping(mapping)
      , gauss(FE::velocity_degree(dofs.element()) + 1)
      , shapes(dofs.fe())
      , gauss_shapes(dofs.fe())
      , pressure_shapes(dofs.fe())
      , reuse_matrix(reuse_matrix)
  {
    const auto &fe = dofs.fe();
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      (fe.system_to_component_index(i).first < dim ? u_dofs : p_dofs).push_back(i);
    geometry_changed();
  }

  template <int dim>
  void
  StokesAssembler<dim>::geometry_changed()
  {
    cell_inputs.clear();
    gauss_values_storage =
      std::make_unique<dealii::FEValues<dim>>(mapping,
                                              dofs.fe(),
                                              gauss,
                                              dealii::update_values | dealii::update_gradients |
                                                dealii::update_JxW_values);
    gauss_geometry = std::make_unique<dealii::FEValues<dim>>(mapping,
                                                             dofs.fe(),
                                                             gauss,
                                                             dealii::update_quadrature_points |
                                                               dealii::update_JxW_values);
    face_values =
      std::make_unique<dealii::FEFaceValues<dim>>(mapping,
                                                  dofs.fe(),
                                                  dealii::QGauss<dim - 1>(dofs.fe().degree + 1),
                                                  dealii::update_values |
                                                    dealii::update_normal_vectors |
                                                    dealii::update_quadrature_points |
                                                    dealii::update_JxW_values);
  }

  template <int dim>
  void
  StokesAssembler<dim>::assemble(const AssemblyInputs<dim> &in,
                                 StokesSystem<dim>         &system,
                                 CellMaterialFields        *fields)
  {
    const MPI_Comm comm = dofs.dof_handler().get_communicator();
    // Every rank takes the same branch: the passes end in collective calls.
    // Newton's matrix depends on more than the viscosities, the surface
    // stabilisation's on the densities and the step: never kept, and the
    // next assembly does not keep it either.
    const bool may_keep = reuse_matrix && !in.newton && !in.surface.active() &&
                          !cell_inputs.empty() && global_inputs(system) == assembled_for;
    kept = dealii::Utilities::MPI::min(may_keep ? 1u : 0u, comm) == 1;
    if (kept)
      kept =
        dealii::Utilities::MPI::min(assemble_rhs_only(in, system, fields) ? 1u : 0u, comm) == 1;
    if (!kept)
      assemble_all(in, system, fields);
    if (in.newton || in.surface.active())
      cell_inputs.clear();
  }

  template <int dim>
  void
  StokesAssembler<dim>::assemble_all(const AssemblyInputs<dim> &in,
                                     StokesSystem<dim>         &system,
                                     CellMaterialFields        *fields)
  {
    const auto &handler = dofs.dof_handler();
    system.matrix       = 0;
    system.rhs          = 0;
    system.schur_inverse.reinit(dofs.owned_partitioning()[1]);
    ++system.matrix_version;
    if (system.multigrid)
      system.multigrid->begin_assembly();
    if (fields)
      fields->reinit(handler.get_triangulation().n_active_cells());
    if (reuse_matrix)
      cell_inputs.assign(handler.get_triangulation().n_active_cells(), 0);

    CellData     data(dofs.fe().n_dofs_per_cell(), p_dofs.size());
    unsigned int empty_cells = 0;
    for (const auto &cell : handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      if (!prepare_cell(cell, in, data))
      {
        ++empty_cells;
        continue;
      }
      if (reuse_matrix)
        cell_inputs[cell->active_cell_index()] = matrix_inputs(data);
      local_matrix(cell, system, data);
      const bool cell_schur = system.cell_schur_complement && cell_schur_complement(data);
      if (in.surface.active())
        surface_stabilisation(cell, in, data);
      body_force(in, data);
      if (in.load.active())
        surface_load(cell, in, data);
      if (in.newton)
        newton_block(system.pressure_scaling, in.newton_pressure_derivative, data);
      if (system.multigrid)
        system.multigrid->add_cell(cell, data.matrix);

      dofs.constraints().distribute_local_to_global(data.matrix,
                                                    data.rhs,
                                                    data.dof_indices,
                                                    system.matrix,
                                                    system.rhs);
      for (unsigned int a = 0; a < p_dofs.size(); ++a)
        data.pressure_indices[a] = data.dof_indices[p_dofs[a]] - dofs.n_velocity_dofs();
      // With augmentation, S^{-1} ~ W^{-1} + gamma W^{-1} (the cell's own
      // Schur complement has the augmentation in it).
      if (!cell_schur)
        data.mass *= 1. / (1. + system.augmentation);
      system.schur_inverse.add_inverse_of(data.pressure_indices, data.mass);
      if (fields)
        record_fields(cell, data, *fields);
    }

    system.matrix.compress(dealii::VectorOperation::add);
    system.rhs.compress(dealii::VectorOperation::add);
    assembled_for = global_inputs(system);

    const unsigned int total_empty =
      dealii::Utilities::MPI::sum(empty_cells, handler.get_communicator());
    if (total_empty > 0)
    {
      cell_inputs.clear();
      throw Core::RunError(std::to_string(total_empty) +
                           " cells have no integration points; the viscous "
                           "block cannot be assembled there");
    }
  }

  template <int dim>
  bool
  StokesAssembler<dim>::assemble_rhs_only(const AssemblyInputs<dim> &in,
                                          StokesSystem<dim>         &system,
                                          CellMaterialFields        *fields)
  {
    const auto &handler     = dofs.dof_handler();
    const auto &constraints = dofs.constraints();
    system.rhs              = 0;
    if (fields)
      fields->reinit(handler.get_triangulation().n_active_cells());

    CellData data(dofs.fe().n_dofs_per_cell(), p_dofs.size());
    bool     same = true;
    for (const auto &cell : handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      if (!prepare_cell(cell, in, data) ||
          matrix_inputs(data) != cell_inputs[cell->active_cell_index()])
      {
        same = false;
        break;
      }
      body_force(in, data);
      if (in.load.active())
        surface_load(cell, in, data);
      // Prescribed velocities g enter the right-hand side through the
      // cell's matrix columns, f - A g: rebuild the matrix where they act.
      if (constraints.has_inhomogeneities())
      {
        bool inhomogeneous = false;
        for (unsigned int j = 0; j < data.dof_indices.size(); ++j)
        {
          const auto i = data.dof_indices[j];
          data.prescribed[j] =
            constraints.is_inhomogeneously_constrained(i) ? constraints.get_inhomogeneity(i) : 0.;
          inhomogeneous = inhomogeneous || data.prescribed[j] != 0;
        }
        if (inhomogeneous)
        {
          local_matrix(cell, system, data);
          data.matrix.vmult(data.correction, data.prescribed);
          data.rhs -= data.correction;
        }
      }
      constraints.distribute_local_to_global(data.rhs, data.dof_indices, system.rhs);
      if (fields)
        record_fields(cell, data, *fields);
    }
    system.rhs.compress(dealii::VectorOperation::add);
    return same;
  }

  template <int dim>
  bool
  StokesAssembler<dim>::prepare_cell(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const AssemblyInputs<dim>                                    &in,
    CellData                                                     &data)
  {
    cell->get_dof_indices(data.dof_indices);
    in.points->fill(cell, data.points);
    if (data.points.size() == 0)
      return false;
    shapes.reinit(cell, data.points.reference);
    evaluate_material(cell, in, data);
    viscous_coefficients(cell, data);
    return true;
  }

  template <int dim>
  void
  StokesAssembler<dim>::viscous_coefficients(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    CellData                                                     &data)
  {
    const auto &points = data.points;
    const auto &eta    = data.material_out.viscosity;
    data.split_ready   = false;
    data.gauss_coefficient.clear();
    if (points.reconstruction_degree > 0)
    {
      auto &values = *gauss_geometry;
      values.reinit(cell);
      data.gauss_positions = values.get_quadrature_points();
      data.gauss_weights   = values.get_JxW_values();
      // The local frame of the weight fit (doc/method.md section 3.2).
      const double scale = cell->diameter() / (2 * std::sqrt(static_cast<double>(dim)));
      data.split_ready   = data.split.reinit(points.position,
                                           data.gauss_positions,
                                           cell->center(),
                                           scale,
                                           points.reconstruction_degree);
    }
    if (data.split_ready)
    {
      gauss_shapes.reinit(cell, gauss.get_points());
      data.split.split_viscosity(eta,
                                 points.JxW,
                                 data.gauss_weights,
                                 data.point_coefficient,
                                 data.gauss_coefficient);
      return;
    }
    data.point_coefficient.resize(points.size());
    for (unsigned int q = 0; q < points.size(); ++q)
      data.point_coefficient[q] = eta[q] * points.JxW[q];
  }

  template <int dim>
  void
  StokesAssembler<dim>::local_matrix(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const StokesSystem<dim>                                      &system,
    CellData                                                     &data)
  {
    viscous_block(data);
    geometric_blocks(cell, system.pressure_scaling, data);
    if (system.augmentation > 0 && data.inverse_bulk == 0)
      augment(system.augmentation, data);
    if (data.inverse_bulk > 0)
      add_compressibility(data);
  }

  template <int dim>
  void
  StokesAssembler<dim>::surface_stabilisation(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const AssemblyInputs<dim>                                    &in,
    CellData                                                     &data)
  {
    const SurfaceStabilisation &surface = in.surface;
    if (!cell->at_boundary())
      return;
    double rho = 0, volume = 0;
    for (unsigned int q = 0; q < data.points.size(); ++q)
    {
      rho += data.points.JxW[q] * data.material_out.density[q];
      volume += data.points.JxW[q];
    }
    rho /= volume;
    const dealii::FEValuesExtractors::Vector velocities(0);
    const unsigned int                       n = data.dof_indices.size();
    std::vector<double>                      normal_part(n);
    for (const unsigned int f : cell->face_indices())
    {
      if (!on_listed_face(cell->face(f), surface.faces))
        continue;
      face_values->reinit(cell, f);
      const auto &fv = *face_values;
      for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
      {
        const auto  &normal = fv.normal_vector(q);
        const double factor = -surface.theta_dt * rho * (in.gravity * normal) * fv.JxW(q);
        for (unsigned int i = 0; i < n; ++i)
          normal_part[i] = fv[velocities].value(i, q) * normal;
        for (const unsigned int i : u_dofs)
          for (const unsigned int j : u_dofs)
            data.matrix(i, j) += factor * normal_part[i] * normal_part[j];
      }
    }
  }

  template <int dim>
  void
  StokesAssembler<dim>::surface_load(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const AssemblyInputs<dim>                                    &in,
    CellData                                                     &data) const
  {
    if (!cell->at_boundary())
      return;
    const dealii::FEValuesExtractors::Vector velocities(0);
    for (const unsigned int f : cell->face_indices())
    {
      if (!on_listed_face(cell->face(f), in.load.faces))
        continue;
      face_values->reinit(cell, f);
      const auto &fv = *face_values;
      for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
      {
        const double p = in.load.pressure(fv.quadrature_point(q));
        for (const unsigned int i : u_dofs)
          data.rhs(i) -= p * (fv[velocities].value(i, q) * fv.normal_vector(q)) * fv.JxW(q);
      }
    }
  }

  template <int dim>
  std::uint64_t
  StokesAssembler<dim>::matrix_inputs(const CellData &data) const
  {
    Core::Fingerprint fingerprint;
    const auto       &points = data.points;
    const auto       &out    = data.material_out;
    fingerprint.add(static_cast<std::uint64_t>(points.size()));
    for (unsigned int q = 0; q < points.size(); ++q)
    {
      for (unsigned int d = 0; d < dim; ++d)
        fingerprint.add(points.reference[q][d]);
      fingerprint.add(points.JxW[q]);
      fingerprint.add(out.viscosity[q]);
      if (!out.inverse_bulk_viscosity.empty())
        fingerprint.add(out.inverse_bulk_viscosity[q]);
    }
    return fingerprint.value();
  }

  template <int dim>
  std::uint64_t
  StokesAssembler<dim>::global_inputs(const StokesSystem<dim> &system) const
  {
    Core::Fingerprint fingerprint;
    fingerprint.add(system.matrix_version);
    fingerprint.add(system.pressure_scaling);
    fingerprint.add(system.augmentation);
    fingerprint.add(dofs.constraint_structure());
    return fingerprint.value();
  }

  template <int dim>
  void
  StokesAssembler<dim>::evaluate_material(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const AssemblyInputs<dim>                                    &in,
    CellData                                                     &data)
  {
    const auto        &points = data.points;
    auto              &m_in   = data.material_in;
    const unsigned int n_q    = points.size();
    m_in.position             = points.position;
    m_in.material             = points.material;
    m_in.history              = points.properties;
    m_in.time                 = in.time;
    m_in.elastic_time_step    = in.elastic_time_step;
    m_in.want_derivative      = in.newton;
    if (in.material->needs_strain_rate() && in.current_solution)
    {
      cell->get_dof_values(*in.current_solution,
                           data.solution_values.begin(),
                           data.solution_values.end());
      pressure_shapes.reinit(points.reference);
      m_in.strain_rate.resize(n_q);
      m_in.spin.resize(n_q);
      m_in.pressure.resize(n_q);
      for (unsigned int q = 0; q < n_q; ++q)
      {
        const auto G        = shapes.velocity_gradient(q, data.solution_values);
        m_in.strain_rate[q] = dealii::symmetrize(G);
        m_in.spin[q]        = 0.5 * (G - dealii::transpose(G));
        m_in.pressure[q]    = pressure_shapes.pressure(q, data.solution_values);
      }
    }
    if (in.temperature)
      in.temperature(cell, points.reference, m_in.temperature);
    in.material->evaluate(m_in, data.material_out);
    // Viscosity and stress memory averaged together, as the history update
    // does (Rheology::average_law_in_place).
    auto &out = data.material_out;
    if (!out.viscosity.empty())
    {
      const auto [lo, hi]     = std::minmax_element(out.viscosity.begin(), out.viscosity.end());
      data.viscosity_contrast = std::log10(*hi / *lo);
    }
    Rheology::average_law_in_place(in.averaging, points.JxW, out.viscosity, out.stress_memory);
    data.eta_cell =
      Rheology::weighted_mean(Rheology::Averaging::harmonic, points.JxW, out.viscosity);
    data.inverse_bulk = out.inverse_bulk_viscosity.empty() ?
                          0. :
                          Rheology::weighted_mean(Rheology::Averaging::arithmetic,
                                                  points.JxW,
                                                  out.inverse_bulk_viscosity);
  }

  template <int dim>
  void
  StokesAssembler<dim>::record_fields(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const CellData                                               &data,
    CellMaterialFields                                           &fields) const
  {
    const auto  &points = data.points;
    const auto   c      = cell->active_cell_index();
    double       rho = 0, w_sum = 0, w_best = -1;
    unsigned int best = 0;
    for (unsigned int q = 0; q < points.size(); ++q)
    {
      rho += points.JxW[q] * data.material_out.density[q];
      w_sum += points.JxW[q];
      if (points.JxW[q] > w_best)
      {
        w_best = points.JxW[q];
        best   = points.material[q];
      }
    }
    fields.viscosity[c]          = data.eta_cell;
    fields.density[c]            = rho / w_sum;
    fields.material[c]           = best;
    fields.viscosity_contrast[c] = data.viscosity_contrast;
  }

  template class StokesAssembler<2>;
  template class StokesAssembler<3>;
} // namespace strata::Stokes
