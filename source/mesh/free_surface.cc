#include <algorithm>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <limits>
#include <strata/mesh/free_surface.h>
#include <strata/mesh/mesh_velocity.h>

namespace strata::Mesh
{
  template <int dim>
  FreeSurface<dim>::FreeSurface(dealii::parallel::distributed::Triangulation<dim> &triangulation,
                                const FreeSurfaceParameters                       &parameters,
                                std::vector<bool>                                  free_faces)
      : triangulation(triangulation)
      , prm(parameters)
      , free(std::move(free_faces))
      , fe(dealii::FE_Q<dim>(1), dim)
      , dof_handler(triangulation)
  {
  }

  template <int dim>
  FreeSurface<dim>::~FreeSurface() = default;

  template <int dim>
  template <typename FaceIterator>
  bool
  FreeSurface<dim>::on_free_face(const FaceIterator &face) const
  {
    if (!face->at_boundary())
      return false;
    const auto id = face->boundary_id();
    return id < free.size() && free[id];
  }

  template <int dim>
  void
  FreeSurface<dim>::raise_initial_topography(
    const std::function<double(const dealii::Point<dim> &)> &height,
    const double                                             bottom,
    const double                                             top)
  {
    // Every vertex once, those of the coarse cells included (they are
    // vertices of active cells too).
    std::vector<bool> moved(triangulation.n_vertices(), false);
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
      {
        const unsigned int index = cell->vertex_index(v);
        if (moved[index])
          continue;
        dealii::Point<dim> &x       = cell->vertex(v);
        dealii::Point<dim>  surface = x;
        surface[dim - 1]            = top;
        x[dim - 1] += height(surface) * (x[dim - 1] - bottom) / (top - bottom);
        moved[index] = true;
      }
    triangulation.signals.mesh_movement();
  }

  template <int dim>
  void
  FreeSurface<dim>::distribute()
  {
    dof_handler.distribute_dofs(fe);
    owned    = dof_handler.locally_owned_dofs();
    relevant = dealii::DoFTools::extract_locally_relevant_dofs(dof_handler);
    hanging.clear();
    hanging.reinit(relevant);
    dealii::DoFTools::make_hanging_node_constraints(dof_handler, hanging);
    hanging.close();
    const MPI_Comm comm = triangulation.get_communicator();
    positions.reinit(owned, comm);
    ghosted_positions.reinit(owned, relevant, comm);
    velocity.reinit(owned, relevant, comm);
    last_surface_velocity.clear();
    reversals.reset();
  }

  template <int dim>
  void
  FreeSurface<dim>::setup()
  {
    distribute();
    read_vertices();
  }

  template <int dim>
  void
  FreeSurface<dim>::read_vertices()
  {
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int c = 0; c < dim; ++c)
          {
            const auto dof = cell->vertex_dof_index(v, c);
            if (owned.is_element(dof))
              positions[dof] = cell->vertex(v)[c];
          }
    positions.compress(dealii::VectorOperation::insert);
    ghosted_positions = positions;
  }

  template <int dim>
  void
  FreeSurface<dim>::write_vertices()
  {
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() || cell->is_ghost())
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int c = 0; c < dim; ++c)
            cell->vertex(v)[c] = ghosted_positions[cell->vertex_dof_index(v, c)];
  }

  template <int dim>
  dealii::TrilinosWrappers::MPI::Vector
  FreeSurface<dim>::surface_velocity(
    const dealii::DoFHandler<dim>                    &stokes_dofs,
    const dealii::TrilinosWrappers::MPI::BlockVector &solution) const
  {
    // The lumped L2 projection onto the surface's Q1 functions phi_i:
    // vertical: w_i = int phi_i (u.n) / int phi_i n_z, the vertical speed
    // whose normal flux is that of the flow; normal: the component c of
    // int phi_i (u.n) n / int phi_i. With moving box faces the vertices
    // move horizontally with the box, and the vertical speed carries the
    // flux relative to them, u - w_box.
    const MPI_Comm                               comm = triangulation.get_communicator();
    dealii::TrilinosWrappers::MPI::Vector        flux(owned, comm), measure(owned, comm);
    const dealii::QGauss<dim - 1>                quadrature(stokes_dofs.get_fe().degree + 1);
    dealii::FEFaceValues<dim>                    stokes_values(stokes_dofs.get_fe(),
                                            quadrature,
                                            dealii::update_values | dealii::update_normal_vectors |
                                              dealii::update_JxW_values |
                                              dealii::update_quadrature_points);
    dealii::FEFaceValues<dim>                    mesh_values(fe, quadrature, dealii::update_values);
    const dealii::FEValuesExtractors::Vector     velocities(0);
    std::vector<dealii::Tensor<1, dim>>          u(quadrature.size());
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    dealii::Vector<double> local_flux(fe.n_dofs_per_cell()), local_measure(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      const typename dealii::DoFHandler<dim>::active_cell_iterator stokes_cell(&triangulation,
                                                                               cell->level(),
                                                                               cell->index(),
                                                                               &stokes_dofs);
      local_flux    = 0;
      local_measure = 0;
      bool any      = false;
      for (const unsigned int f : cell->face_indices())
      {
        if (!on_free_face(cell->face(f)))
          continue;
        any = true;
        stokes_values.reinit(stokes_cell, f);
        mesh_values.reinit(cell, f);
        stokes_values[velocities].get_function_values(solution, u);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const auto  &n = stokes_values.normal_vector(q);
          const double un =
            (box_motion ? u[q] - box_motion(stokes_values.quadrature_point(q)) : u[q]) * n;
          const double JxW = stokes_values.JxW(q);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          {
            const unsigned int c   = fe.system_to_component_index(i).first;
            const double       phi = mesh_values.shape_value_component(i, q, c);
            if (prm.motion == SurfaceMotion::vertical)
            {
              if (c != dim - 1)
                continue;
              local_flux(i) += phi * un * JxW;
              local_measure(i) += phi * n[dim - 1] * JxW;
            }
            else
            {
              local_flux(i) += phi * un * n[c] * JxW;
              local_measure(i) += phi * JxW;
            }
          }
        }
      }
      if (any)
      {
        cell->get_dof_indices(dofs);
        flux.add(dofs, local_flux);
        measure.add(dofs, local_measure);
      }
    }
    flux.compress(dealii::VectorOperation::add);
    measure.compress(dealii::VectorOperation::add);
    for (const auto dof : owned)
      if (measure[dof] != 0)
        flux[dof] /= measure[dof];
    flux.compress(dealii::VectorOperation::insert);
    dealii::TrilinosWrappers::MPI::Vector ghosted(owned, relevant, comm);
    ghosted = flux;
    return ghosted;
  }

  template <int dim>
  void
  FreeSurface<dim>::compute_velocity(const dealii::DoFHandler<dim>                    &stokes_dofs,
                                     const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                                     const double                                      dt,
                                     const bool                                        observe)
  {
    const MPI_Comm comm     = triangulation.get_communicator();
    auto           boundary = surface_velocity(stokes_dofs, solution);
    if (observe)
    {
      dealii::TrilinosWrappers::MPI::Vector surface(owned, comm);
      surface = boundary;
      if (last_surface_velocity.size() == surface.size() && surface.size() > 0)
        reversals.observe(surface * last_surface_velocity,
                          surface.l2_norm(),
                          last_surface_velocity.l2_norm());
      last_surface_velocity = surface;
    }
    if (prm.diffusivity > 0 && dt > 0)
      boundary = diffuse(boundary, dt);

    // Constraints of the Laplace problem, the first one a DoF gets wins:
    // hanging nodes; the horizontal components with vertical motion
    // (zero, or the moving box's); the normal component on the other
    // faces (zero, or the moving face's); the surface motion on the free
    // faces.
    dealii::AffineConstraints<double> constraints(relevant);
    dealii::DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    const auto constrain = [&](const dealii::types::global_dof_index dof, const double value)
    {
      if (constraints.is_constrained(dof))
        return;
      constraints.add_line(dof);
      constraints.set_inhomogeneity(dof, value);
    };
    const unsigned int vertical = dim - 1;
    if (prm.motion == SurfaceMotion::vertical)
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() || cell->is_ghost())
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int c = 0; c < vertical; ++c)
              constrain(cell->vertex_dof_index(v, c),
                        box_motion ? box_motion(cell->vertex(v))[c] : 0.);
    for (const bool surface : {false, true})
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() || cell->is_ghost())
          for (const unsigned int f : cell->face_indices())
          {
            const auto face = cell->face(f);
            if (!face->at_boundary() || on_free_face(face) != surface)
              continue;
            for (const unsigned int v : face->vertex_indices())
              for (unsigned int c = 0; c < dim; ++c)
                if (surface)
                  constrain(face->vertex_dof_index(v, c),
                            boundary[face->vertex_dof_index(v, c)] +
                              (box_motion ? box_motion(face->vertex(v))[c] : 0.));
                else if (c == face->boundary_id() / 2)
                  constrain(face->vertex_dof_index(v, c),
                            box_motion ? box_motion(face->vertex(v))[c] : 0.);
          }
    constraints.close();

    const dealii::QGauss<dim> quadrature(2);
    dealii::FEValues<dim>     values(fe,
                                 quadrature,
                                 dealii::update_gradients | dealii::update_JxW_values);
    // Into the ghosted vector (a move assignment would take the owned
    // layout of the solution, without the ghost values that
    // mesh_velocity() reads).
    const dealii::TrilinosWrappers::MPI::Vector solved =
      solve(constraints,
            [&](const auto &cell, dealii::FullMatrix<double> &local, dealii::Vector<double> &)
            {
              values.reinit(cell);
              const unsigned int n = fe.n_dofs_per_cell();
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                for (unsigned int i = 0; i < n; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  for (unsigned int j = 0; j < n; ++j)
                    if (fe.system_to_component_index(j).first == ci)
                      local(i, j) += values.shape_grad_component(i, q, ci) *
                                     values.shape_grad_component(j, q, ci) * values.JxW(q);
                }
            });
    velocity = solved;
  }

  template <int dim>
  dealii::TrilinosWrappers::MPI::Vector
  FreeSurface<dim>::solve(
    const dealii::AffineConstraints<double>             &constraints,
    const std::function<void(const typename dealii::DoFHandler<dim>::active_cell_iterator &,
                             dealii::FullMatrix<double> &,
                             dealii::Vector<double> &)> &assemble_cell) const
  {
    const MPI_Comm                 comm = triangulation.get_communicator();
    dealii::DynamicSparsityPattern pattern(relevant);
    dealii::DoFTools::make_sparsity_pattern(dof_handler, pattern, constraints, false);
    dealii::SparsityTools::distribute_sparsity_pattern(pattern, owned, comm, relevant);
    dealii::TrilinosWrappers::SparseMatrix matrix;
    matrix.reinit(owned, owned, pattern, comm);
    dealii::TrilinosWrappers::MPI::Vector rhs(owned, comm), x(owned, comm);

    const unsigned int                           n = fe.n_dofs_per_cell();
    dealii::FullMatrix<double>                   local(n, n);
    dealii::Vector<double>                       local_rhs(n);
    std::vector<dealii::types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      local     = 0;
      local_rhs = 0;
      assemble_cell(cell, local, local_rhs);
      cell->get_dof_indices(dofs);
      constraints.distribute_local_to_global(local, local_rhs, dofs, matrix, rhs);
    }
    matrix.compress(dealii::VectorOperation::add);
    rhs.compress(dealii::VectorOperation::add);

    const double norm = rhs.l2_norm();
    if (norm > 0)
    {
      dealii::TrilinosWrappers::PreconditionAMG                 amg;
      dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic = true;
      amg.initialize(matrix, data);
      dealii::SolverControl                                   control(1000, 1e-12 * norm);
      dealii::SolverCG<dealii::TrilinosWrappers::MPI::Vector> cg(control);
      cg.solve(matrix, x, rhs, amg);
    }
    constraints.distribute(x);
    return x;
  }

  template <int dim>
  dealii::TrilinosWrappers::MPI::Vector
  FreeSurface<dim>::diffuse(const dealii::TrilinosWrappers::MPI::Vector &motion,
                            const double                                 dt) const
  {
    // The unknowns: the vertical components of the free faces' vertices;
    // every other DoF is held at 0 (after the hanging-node constraints,
    // so that hanging surface vertices follow their edges).
    const unsigned int vertical = dim - 1;
    const MPI_Comm     comm     = triangulation.get_communicator();
    dealii::IndexSet   surface(dof_handler.n_dofs());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() || cell->is_ghost())
        for (const unsigned int f : cell->face_indices())
          if (on_free_face(cell->face(f)))
            for (const unsigned int v : cell->face(f)->vertex_indices())
              surface.add_index(cell->face(f)->vertex_dof_index(v, vertical));
    surface.compress();
    dealii::AffineConstraints<double> constraints(relevant);
    dealii::DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    for (const auto dof : relevant)
      if (!surface.is_element(dof) && !constraints.is_constrained(dof))
        constraints.add_line(dof);
    constraints.close();

    const double                                 kappa_dt = prm.diffusivity * dt;
    const dealii::QGauss<dim - 1>                quadrature(2);
    dealii::FEFaceValues<dim>                    values(fe,
                                     quadrature,
                                     dealii::update_values | dealii::update_gradients |
                                       dealii::update_normal_vectors | dealii::update_JxW_values);
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<dealii::Tensor<1, dim>>          tangential(fe.n_dofs_per_cell());
    const auto                                   height = solve(
      constraints,
      [&](const auto &cell, dealii::FullMatrix<double> &local, dealii::Vector<double> &local_rhs)
      {
        cell->get_dof_indices(dofs);
        for (const unsigned int f : cell->face_indices())
        {
          if (!on_free_face(cell->face(f)))
            continue;
          values.reinit(cell, f);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            const auto &n = values.normal_vector(q);
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              if (fe.system_to_component_index(i).first == vertical)
              {
                const auto g = values.shape_grad_component(i, q, vertical);
                tangential[i] = g - (g * n) * n;
              }
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              if (fe.system_to_component_index(i).first != vertical)
                continue;
              // Lumped mass: the row's integral on the diagonal, and on
              // the right the nodal h + dt w.
              const double m = values.shape_value_component(i, q, vertical) * values.JxW(q);
              local(i, i) += m;
              local_rhs(i) += m * (ghosted_positions[dofs[i]] + dt * motion[dofs[i]]);
              for (unsigned int j = 0; j < fe.n_dofs_per_cell(); ++j)
                if (fe.system_to_component_index(j).first == vertical)
                  local(i, j) += kappa_dt * tangential[i] * tangential[j] * values.JxW(q);
            }
          }
        }
      });

    dealii::TrilinosWrappers::MPI::Vector result(owned, comm);
    result = motion;
    for (const auto dof : owned)
      if (surface.is_element(dof))
        result[dof] = (height[dof] - positions[dof]) / dt;
    result.compress(dealii::VectorOperation::insert);
    dealii::TrilinosWrappers::MPI::Vector ghosted(owned, relevant, comm);
    ghosted = result;
    return ghosted;
  }

  template <int dim>
  VelocityAt<dim>
  FreeSurface<dim>::mesh_velocity() const
  {
    return [this](const auto &cell, const auto &unit, auto &w)
    {
      const typename dealii::DoFHandler<dim>::active_cell_iterator motion(&triangulation,
                                                                          cell->level(),
                                                                          cell->index(),
                                                                          &dof_handler);
      std::vector<dealii::Tensor<1, dim>> at_vertices(motion->n_vertices());
      for (unsigned int v = 0; v < motion->n_vertices(); ++v)
        for (unsigned int d = 0; d < dim; ++d)
          at_vertices[v][d] = velocity[motion->vertex_dof_index(v, d)];
      interpolate_vertex_values(at_vertices, unit, w);
    };
  }

  template <int dim>
  unsigned long long
  FreeSurface<dim>::move(const double dt)
  {
    dealii::TrilinosWrappers::MPI::Vector step(owned, triangulation.get_communicator());
    step = velocity;
    positions.add(dt, step);
    // Hanging vertices exactly at their edges' midpoints.
    hanging.distribute(positions);
    ghosted_positions = positions;
    write_vertices();
    triangulation.signals.mesh_movement();
    return inverted_cells();
  }

  template <int dim>
  unsigned long long
  FreeSurface<dim>::inverted_cells() const
  {
    // At each corner v of a cell, the edges to the corners that differ
    // from it in one unit-cell direction d, oriented along +d: their
    // determinant is the Jacobian's there (not positive: the cell is
    // inverted or degenerate, or its vertices are not finite).
    unsigned long long bad = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      for (const unsigned int v : cell->vertex_indices())
      {
        dealii::Tensor<2, dim> edges;
        for (unsigned int d = 0; d < dim; ++d)
        {
          const unsigned int     other = v ^ (1u << d);
          dealii::Tensor<1, dim> e     = cell->vertex(other) - cell->vertex(v);
          if (v & (1u << d))
            e = -e;
          for (unsigned int c = 0; c < dim; ++c)
            edges[c][d] = e[c];
        }
        if (!(dealii::determinant(edges) > 0))
        {
          ++bad;
          break;
        }
      }
    }
    return dealii::Utilities::MPI::sum(bad, triangulation.get_communicator());
  }

  template <int dim>
  void
  FreeSurface<dim>::start_transfer()
  {
    transfer =
      std::make_unique<dealii::parallel::distributed::
                         SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector, dim>>(
        dof_handler);
  }

  template <int dim>
  void
  FreeSurface<dim>::adopt_transferred_positions()
  {
    transfer.reset();
    hanging.distribute(positions);
    ghosted_positions = positions;
    write_vertices();
  }

  template <int dim>
  void
  FreeSurface<dim>::prepare_for_change()
  {
    start_transfer();
    transfer->prepare_for_coarsening_and_refinement(ghosted_positions);
  }

  template <int dim>
  void
  FreeSurface<dim>::finish_change()
  {
    distribute();
    transfer->interpolate(positions);
    adopt_transferred_positions();
  }

  template <int dim>
  void
  FreeSurface<dim>::prepare_for_serialization()
  {
    start_transfer();
    transfer->prepare_for_serialization(ghosted_positions);
  }

  template <int dim>
  void
  FreeSurface<dim>::deserialize()
  {
    dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector, dim>
      reader(dof_handler);
    reader.deserialize(positions);
    adopt_transferred_positions();
    triangulation.signals.mesh_movement();
  }

  template <int dim>
  std::pair<double, double>
  FreeSurface<dim>::height_range() const
  {
    double low = std::numeric_limits<double>::max(), high = -low;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (on_free_face(cell->face(f)))
            for (const unsigned int v : cell->face(f)->vertex_indices())
            {
              const double z = cell->face(f)->vertex(v)[dim - 1];
              low            = std::min(low, z);
              high           = std::max(high, z);
            }
    const MPI_Comm comm = triangulation.get_communicator();
    return {dealii::Utilities::MPI::min(low, comm), dealii::Utilities::MPI::max(high, comm)};
  }

  template class FreeSurface<2>;
  template class FreeSurface<3>;
} // namespace strata::Mesh
