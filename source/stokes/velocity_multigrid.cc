#include <cmath>
#include <cstdlib>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgp.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/diagonal_matrix.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/multigrid/mg_coarse.h>
#include <deal.II/multigrid/mg_constrained_dofs.h>
#include <deal.II/multigrid/mg_matrix.h>
#include <deal.II/multigrid/mg_smoother.h>
#include <deal.II/multigrid/mg_tools.h>
#include <deal.II/multigrid/mg_transfer.h>
#include <deal.II/multigrid/mg_transfer_internal.h>
#include <deal.II/multigrid/mg_transfer_matrix_free.h>
#include <deal.II/multigrid/multigrid.h>
#include <set>
#include <strata/core/input_error.h>
#include <strata/fe/stokes_element.h>
#include <strata/stokes/velocity_multigrid.h>
#include <string>

namespace strata::Stokes
{
  namespace
  {
    using Vector = dealii::TrilinosWrappers::MPI::Vector;
    using Matrix = dealii::TrilinosWrappers::SparseMatrix;

    /** The Chebyshev smoother's preconditioner: the inverse diagonal. */
    class InverseDiagonal
    {
    public:
      Vector inverse;

      void
      vmult(Vector &dst, const Vector &src) const
      {
        const double *s = src.begin();
        const double *w = inverse.begin();
        double       *d = dst.begin();
        for (unsigned int i = 0; i < inverse.locally_owned_size(); ++i)
          d[i] = w[i] * s[i];
      }
    };

    using Diagonal   = InverseDiagonal;
    using Smoother   = dealii::PreconditionChebyshev<Matrix, Vector, Diagonal>;
    using Transfer   = dealii::MGTransferPrebuilt<Vector>;
    using CellMatrix = dealii::FullMatrix<double>;

    /**
     * The coarse level: one AMG V-cycle, with the constant modes of each
     * velocity component. On a coarse mesh of a few cells ML's coarsest
     * level is the whole matrix, solved directly; on a large coarse mesh
     * (a box of many cells refined little) it is the AMG preconditioner
     * of before.
     */
    class CoarseSolve : public dealii::MGCoarseGridBase<Vector>
    {
    public:
      CoarseSolve(const Matrix                         &matrix,
                  const std::vector<std::vector<bool>> &constant_modes,
                  const bool                            higher_order,
                  const unsigned int                    smoother_sweeps,
                  const double                          threshold)
      {
        dealii::TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
        amg_data.elliptic              = true;
        amg_data.higher_order_elements = higher_order;
        amg_data.constant_modes        = constant_modes;
        amg_data.smoother_sweeps       = smoother_sweeps;
        amg_data.aggregation_threshold = threshold;
        amg.initialize(matrix, amg_data);
      }

      void
      operator()(const unsigned int, Vector &dst, const Vector &src) const override
      {
        amg.vmult(dst, src);
      }

    private:
      dealii::TrilinosWrappers::PreconditionAMG amg;
    };
  } // namespace

  template <int dim>
  struct VelocityMultigrid<dim>::Data
  {
    Data(const dealii::Mapping<dim>      &mapping,
         const FE::VelocityBoundary<dim> &boundary,
         const SolverParameters          &parameters)
        : mapping(mapping)
        , kinds(boundary.kind)
        , smoother_degree(parameters.multigrid_smoother_degree)
        , amg_smoother_sweeps(parameters.amg_smoother_sweeps)
        , amg_threshold(parameters.amg_threshold)
        , dg0(0)
    {
      for (const auto &region : boundary.region)
        regions.push_back(region != nullptr);
    }

    const dealii::Mapping<dim>         &mapping;
    const std::vector<FE::BoundaryKind> kinds;
    /** By face: whether a velocity is prescribed on a region of it only. */
    std::vector<bool>                                        regions;
    const unsigned int                                       smoother_degree, amg_smoother_sweeps;
    const double                                             amg_threshold;
    const FE::StokesDofs<dim>                               *dofs = nullptr;
    std::unique_ptr<dealii::FESystem<dim>>                   fe;
    std::unique_ptr<dealii::FE_DGP<dim>>                     pressure_fe;
    dealii::DoFHandler<dim>                                  handler;
    dealii::MGConstrainedDoFs                                constrained;
    dealii::MGLevelObject<dealii::AffineConstraints<double>> level_constraints;
    std::vector<bool>                                        level_has_edges;
    dealii::MGLevelObject<Matrix>                            matrices, interface;
    std::unique_ptr<Transfer>                                transfer;
    /** Pairs (Stokes element's local DoF, velocity element's local DoF). */
    std::vector<std::pair<unsigned int, unsigned int>> velocity_of_system;
    /** For each owned DoF of handler (in order), the local position of the
     * same DoF in the system's velocity block. */
    std::vector<unsigned int> to_system;
    /** By local position in the system's velocity block: constrained in
     * the system; and the constrained ones' positions with 1 / A_ii. */
    std::vector<char>                            system_constrained;
    std::vector<std::pair<unsigned int, double>> constrained_inverse_diagonal;
    /** The trace of the active cells' velocity blocks (by active cell
     * index) and the piecewise constant field that averages their
     * viscosities onto the levels. */
    std::vector<double>                       trace;
    dealii::FE_DGQ<dim>                       dg0;
    dealii::DoFHandler<dim>                   dg_handler;
    dealii::MGConstrainedDoFs                 dg_constrained;
    dealii::MGTransferMatrixFree<dim, double> dg_transfer;

    std::unique_ptr<CoarseSolve>                             coarse;
    dealii::MGSmootherPrecondition<Matrix, Smoother, Vector> smoother;
    dealii::mg::Matrix<Vector>                               level_operator, edge_in, edge_out;
    std::unique_ptr<dealii::Multigrid<Vector>>               multigrid;
    mutable Vector                                           v_src, v_dst;
    /**
     * Where the active DoFs are on the levels (deal.II's copy indices of
     * its multigrid transfer, converted to local positions): both owned
     * here (active position, level position); the active one owned here
     * (active position, level index); the level one owned here (active
     * index, level position). vmult() copies through them into level
     * vectors that persist (deal.II's PreconditionMG builds them afresh at
     * every cycle: some 5% of a 2D Q1-P0 run's profile, measured).
     */
    std::vector<std::vector<std::pair<unsigned int, unsigned int>>> copy_local;
    std::vector<std::vector<std::pair<unsigned int, dealii::types::global_dof_index>>>
      copy_active_mine;
    std::vector<std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>>
      copy_level_mine;
    /** add_cell's work space. */
    CellMatrix                                   cell_matrix;
    std::vector<dealii::types::global_dof_index> indices;

    void
    add_to_level(unsigned int                                        level,
                 const std::vector<dealii::types::global_dof_index> &indices,
                 const CellMatrix                                   &cell_matrix)
    {
      level_constraints[level].distribute_local_to_global(cell_matrix, indices, matrices[level]);
      if (!level_has_edges[level])
        return;
      for (unsigned int i = 0; i < indices.size(); ++i)
        for (unsigned int j = 0; j < indices.size(); ++j)
          if (constrained.is_interface_matrix_entry(level, indices[i], indices[j]))
            interface[level].add(indices[i], indices[j], cell_matrix(i, j));
    }

    /**
     * The cell's divergence block B_ai = -int psi_a div phi_i and its
     * inverse pressure mass matrix, on Gauss points, for the augmentation
     * gamma eta B^T M^{-1} B (@p values reinit on the cell).
     */
    void
    augmentation_blocks(const typename dealii::DoFHandler<dim>::level_cell_iterator &cell,
                        const dealii::FEValues<dim>                                 &values,
                        dealii::FEValues<dim>                                       &p_values,
                        CellMatrix                                                  &B,
                        CellMatrix &M_inverse) const
    {
      const unsigned int                       n  = fe->n_dofs_per_cell();
      const unsigned int                       np = pressure_fe->n_dofs_per_cell();
      const dealii::FEValuesExtractors::Vector u(0);
      p_values.reinit(typename dealii::Triangulation<dim>::cell_iterator(cell));
      B.reinit(np, n);
      M_inverse.reinit(np, np);
      for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
        for (unsigned int a = 0; a < np; ++a)
        {
          const double w_psi = values.JxW(q) * p_values.shape_value(a, q);
          for (unsigned int i = 0; i < n; ++i)
            B(a, i) -= w_psi * values[u].divergence(i, q);
          for (unsigned int b = 0; b < np; ++b)
            M_inverse(a, b) += w_psi * p_values.shape_value(b, q);
        }
      M_inverse.gauss_jordan();
    }

    /** The trace of coarse_cell_matrix() for eta = 1. */
    double
    unit_trace(const typename dealii::DoFHandler<dim>::level_cell_iterator &cell,
               double                                                       gamma,
               dealii::FEValues<dim>                                       &values,
               dealii::FEValues<dim>                                       &p_values) const
    {
      values.reinit(cell);
      const unsigned int                       n = fe->n_dofs_per_cell();
      const dealii::FEValuesExtractors::Vector u(0);
      double                                   trace = 0;
      for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
        for (unsigned int i = 0; i < n; ++i)
        {
          const auto eps = values[u].symmetric_gradient(i, q);
          trace += 2 * values.JxW(q) * (eps * eps);
        }
      if (gamma > 0)
      {
        CellMatrix B, M_inverse;
        augmentation_blocks(cell, values, p_values, B, M_inverse);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int a = 0; a < B.m(); ++a)
            for (unsigned int b = 0; b < B.m(); ++b)
              trace += gamma * B(a, i) * M_inverse(a, b) * B(b, i);
      }
      return trace;
    }

    /** The viscous block (and augmentation) of a coarse cell of constant
     * viscosity @p eta, on Gauss points. */
    void
    coarse_cell_matrix(const typename dealii::DoFHandler<dim>::level_cell_iterator &cell,
                       double                                                       eta,
                       double                                                       gamma,
                       dealii::FEValues<dim>                                       &values,
                       dealii::FEValues<dim>                                       &p_values,
                       CellMatrix                                                  &matrix) const
    {
      values.reinit(cell);
      const unsigned int                           n = fe->n_dofs_per_cell();
      const dealii::FEValuesExtractors::Vector     u(0);
      std::vector<dealii::SymmetricTensor<2, dim>> eps(n);
      matrix = 0;
      for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
      {
        const double w = values.JxW(q);
        for (unsigned int i = 0; i < n; ++i)
          eps[i] = values[u].symmetric_gradient(i, q);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j <= i; ++j)
            matrix(i, j) += 2 * eta * w * (eps[i] * eps[j]);
      }
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < i; ++j)
          matrix(j, i) = matrix(i, j);
      if (gamma > 0)
      {
        // gamma eta B^T M^{-1} B: the fine level's gamma B^T W^{-1} B with
        // W = M(1/eta) for one viscosity per cell.
        CellMatrix B, M_inverse;
        augmentation_blocks(cell, values, p_values, B, M_inverse);
        CellMatrix MB(B.m(), n);
        M_inverse.mmult(MB, B);
        CellMatrix BMB(n, n);
        B.Tmmult(BMB, MB);
        matrix.add(gamma * eta, BMB);
      }
    }
  };

  template <int dim>
  VelocityMultigrid<dim>::VelocityMultigrid(const dealii::Mapping<dim>      &mapping,
                                            const FE::VelocityBoundary<dim> &boundary,
                                            const SolverParameters          &parameters)
      : data(std::make_unique<Data>(mapping, boundary, parameters))
  {
  }

  template <int dim>
  VelocityMultigrid<dim>::~VelocityMultigrid() = default;

  template <int dim>
  void
  VelocityMultigrid<dim>::reinit(const FE::StokesDofs<dim> &dofs)
  {
    Data &d = *data;
    d.multigrid.reset();
    d.coarse.reset();
    d.dofs                    = &dofs;
    const auto        &sys    = dofs.dof_handler();
    const auto        &sys_fe = dofs.fe();
    const auto        &tria   = sys.get_triangulation();
    const MPI_Comm     comm   = sys.get_communicator();
    const unsigned int degree = FE::velocity_degree(dofs.element());
    if (!d.fe)
    {
      d.fe          = std::make_unique<dealii::FESystem<dim>>(dealii::FE_Q<dim>(degree), dim);
      d.pressure_fe = std::make_unique<dealii::FE_DGP<dim>>(degree - 1);
      for (unsigned int i = 0; i < sys_fe.n_dofs_per_cell(); ++i)
      {
        const auto [component, index] = sys_fe.system_to_component_index(i);
        if (component < dim)
          d.velocity_of_system.emplace_back(i, d.fe->component_to_system_index(component, index));
      }
    }

    d.handler.reinit(tria);
    d.handler.distribute_dofs(*d.fe);
    d.handler.distribute_mg_dofs();
    d.constrained.clear();
    d.constrained.initialize(d.handler);
    for (unsigned int id = 0; id < d.kinds.size(); ++id)
    {
      std::vector<bool> mask(dim, false);
      switch (d.kinds[id])
      {
        case FE::BoundaryKind::free_slip:
        case FE::BoundaryKind::normal_velocity:
          mask[id / 2] = true;
          break;
        case FE::BoundaryKind::no_slip:
        case FE::BoundaryKind::velocity:
          if (d.regions[id])
            mask[id / 2] = true;
          else
            mask.assign(dim, true);
          break;
        default:
          continue;
      }
      d.constrained.make_zero_boundary_constraints(d.handler,
                                                   std::set<dealii::types::boundary_id>{
                                                     static_cast<dealii::types::boundary_id>(id)},
                                                   dealii::ComponentMask(mask));
    }

    const unsigned int n_levels = tria.n_global_levels();
    d.level_constraints.resize(0, n_levels - 1);
    d.level_has_edges.assign(n_levels, false);
    d.matrices.resize(0, n_levels - 1);
    d.interface.resize(0, n_levels - 1);
    for (unsigned int level = 0; level < n_levels; ++level)
    {
      const dealii::IndexSet relevant =
        dealii::DoFTools::extract_locally_relevant_level_dofs(d.handler, level);
      const dealii::IndexSet &owned = d.handler.locally_owned_mg_dofs(level);
      auto                   &lc    = d.level_constraints[level];
      lc.reinit(relevant);
      lc.add_lines(d.constrained.get_refinement_edge_indices(level));
      lc.add_lines(d.constrained.get_boundary_indices(level));
      lc.close();
      d.level_has_edges[level] =
        dealii::Utilities::MPI::max(d.constrained.get_refinement_edge_indices(level).n_elements(),
                                    comm) > 0;
      {
        dealii::TrilinosWrappers::SparsityPattern sp(owned, owned, relevant, comm);
        dealii::MGTools::make_sparsity_pattern(d.handler, sp, level);
        sp.compress();
        d.matrices[level].reinit(sp);
      }
      {
        dealii::TrilinosWrappers::SparsityPattern sp(owned, owned, relevant, comm);
        dealii::MGTools::make_interface_sparsity_pattern(d.handler, d.constrained, sp, level);
        sp.compress();
        d.interface[level].reinit(sp);
      }
    }
    d.transfer = std::make_unique<Transfer>(d.constrained);
    d.transfer->build(d.handler);

    // The same DoF in both numberings: both handlers give a DoF to the
    // owner of the same cells, so the map is local.
    const dealii::IndexSet &owned        = d.handler.locally_owned_dofs();
    const dealii::IndexSet &system_owned = dofs.owned_partitioning()[0];
    if (owned.n_elements() != system_owned.n_elements())
      throw Core::RunError("geometric multigrid: the velocity DoFs owned by a rank differ "
                           "between the Stokes and the multigrid numbering");
    constexpr unsigned int invalid = static_cast<unsigned int>(-1);
    d.to_system.assign(owned.n_elements(), invalid);
    std::vector<dealii::types::global_dof_index> system_indices(sys_fe.n_dofs_per_cell()),
      indices(d.fe->n_dofs_per_cell());
    for (const auto &cell : sys.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      cell->get_dof_indices(system_indices);
      const typename dealii::DoFHandler<dim>::active_cell_iterator vcell(&tria,
                                                                         cell->level(),
                                                                         cell->index(),
                                                                         &d.handler);
      vcell->get_dof_indices(indices);
      for (const auto &[i, j] : d.velocity_of_system)
        if (owned.is_element(indices[j]))
          d.to_system[owned.index_within_set(indices[j])] =
            system_owned.index_within_set(system_indices[i]);
    }
    for (const unsigned int position : d.to_system)
      if (position == invalid)
        throw Core::RunError("geometric multigrid: a velocity DoF has no counterpart in the "
                             "Stokes numbering");
    d.v_src.reinit(owned, comm);
    d.v_dst.reinit(owned, comm);
    {
      using Pairs = std::vector<
        std::vector<std::pair<dealii::types::global_dof_index, dealii::types::global_dof_index>>>;
      Pairs both, active_mine, level_mine;
      dealii::internal::MGTransfer::fill_copy_indices(d.handler,
                                                      &d.constrained,
                                                      both,
                                                      active_mine,
                                                      level_mine);
      d.copy_local.assign(n_levels, {});
      d.copy_active_mine.assign(n_levels, {});
      d.copy_level_mine.assign(n_levels, {});
      for (unsigned int level = 0; level < n_levels; ++level)
      {
        const dealii::IndexSet &level_owned = d.handler.locally_owned_mg_dofs(level);
        for (const auto &[active, level_index] : both[level])
          d.copy_local[level].emplace_back(owned.index_within_set(active),
                                           level_owned.index_within_set(level_index));
        for (const auto &[active, level_index] : active_mine[level])
          d.copy_active_mine[level].emplace_back(owned.index_within_set(active), level_index);
        for (const auto &[active, level_index] : level_mine[level])
          d.copy_level_mine[level].emplace_back(active, level_owned.index_within_set(level_index));
      }
    }

    d.dg_handler.reinit(tria);
    d.dg_handler.distribute_dofs(d.dg0);
    d.dg_handler.distribute_mg_dofs();
    d.dg_constrained.clear();
    d.dg_constrained.initialize(d.dg_handler);
    d.dg_transfer.initialize_constraints(d.dg_constrained);
    d.dg_transfer.build(d.dg_handler);
    d.trace.assign(tria.n_active_cells(), 0.);
  }

  template <int dim>
  void
  VelocityMultigrid<dim>::begin_assembly()
  {
    Data &d = *data;
    d.multigrid.reset();
    d.coarse.reset();
    for (unsigned int level = d.matrices.min_level(); level <= d.matrices.max_level(); ++level)
    {
      d.matrices[level]  = 0;
      d.interface[level] = 0;
    }
  }

  template <int dim>
  void
  VelocityMultigrid<dim>::add_cell(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const dealii::FullMatrix<double>                             &local)
  {
    Data                                         &d           = *data;
    const unsigned int                            n           = d.fe->n_dofs_per_cell();
    CellMatrix                                   &cell_matrix = d.cell_matrix;
    std::vector<dealii::types::global_dof_index> &indices     = d.indices;
    cell_matrix.reinit(n, n);
    indices.resize(n);
    for (const auto &[i, a] : d.velocity_of_system)
      for (const auto &[j, b] : d.velocity_of_system)
        cell_matrix(a, b) = local(i, j);
    const typename dealii::DoFHandler<dim>::level_cell_iterator lcell(&cell->get_triangulation(),
                                                                      cell->level(),
                                                                      cell->index(),
                                                                      &d.handler);
    lcell->get_mg_dof_indices(indices);
    d.add_to_level(cell->level(), indices, cell_matrix);
    double trace = 0;
    for (unsigned int i = 0; i < n; ++i)
      trace += cell_matrix(i, i);
    d.trace[cell->active_cell_index()] = trace;
  }

  template <int dim>
  void
  VelocityMultigrid<dim>::build(const dealii::TrilinosWrappers::SparseMatrix &A,
                                const double                                  augmentation)
  {
    Data              &d        = *data;
    const auto        &tria     = d.handler.get_triangulation();
    const MPI_Comm     comm     = d.handler.get_communicator();
    const unsigned int n_levels = d.matrices.max_level() + 1;

    const unsigned int    degree = d.fe->degree;
    dealii::QGauss<dim>   quadrature(degree + 1);
    dealii::FEValues<dim> values(d.mapping,
                                 *d.fe,
                                 quadrature,
                                 dealii::update_gradients | dealii::update_JxW_values);
    dealii::FEValues<dim> p_values(d.mapping, *d.pressure_fe, quadrature, dealii::update_values);
    CellMatrix            cell_matrix(d.fe->n_dofs_per_cell(), d.fe->n_dofs_per_cell());
    std::vector<dealii::types::global_dof_index> indices(d.fe->n_dofs_per_cell());

    // Each active cell's viscosity as its matrix sees it: the trace of its
    // velocity block over the trace of the same block for viscosity 1 on
    // Gauss points (a mean of the points' viscosities weighted by the
    // shape functions' strain rates). The coarser cells carry the
    // arithmetic mean of the active cells below them (the transfer of a
    // piecewise constant field), so that a stiff part of a coarse cell
    // stays stiff on it (doc/method.md section 9).
    dealii::IndexSet dg_relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(d.dg_handler, dg_relevant);
    dealii::LinearAlgebra::distributed::Vector<double> fine(d.dg_handler.locally_owned_dofs(),
                                                            dg_relevant,
                                                            comm);
    std::vector<dealii::types::global_dof_index>       dg_index(1);
    for (const auto &cell : d.dg_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const typename dealii::DoFHandler<dim>::level_cell_iterator vcell(&tria,
                                                                          cell->level(),
                                                                          cell->index(),
                                                                          &d.handler);
        cell->get_dof_indices(dg_index);
        fine(dg_index[0]) =
          d.trace[cell->active_cell_index()] / d.unit_trace(vcell, augmentation, values, p_values);
      }
    fine.update_ghost_values();
    dealii::MGLevelObject<dealii::LinearAlgebra::distributed::Vector<double>> level_viscosity(
      0,
      n_levels - 1);
    d.dg_transfer.interpolate_to_mg(d.dg_handler, level_viscosity, fine);

    for (unsigned int level = 0; level < n_levels; ++level)
      for (const auto &cell : d.handler.mg_cell_iterators_on_level(level))
      {
        if (cell->level_subdomain_id() != tria.locally_owned_subdomain() || !cell->has_children())
          continue;
        const typename dealii::DoFHandler<dim>::level_cell_iterator dg_cell(&tria,
                                                                            cell->level(),
                                                                            cell->index(),
                                                                            &d.dg_handler);
        dg_cell->get_mg_dof_indices(dg_index);
        const double eta = level_viscosity[level](dg_index[0]);
        d.coarse_cell_matrix(cell, eta, augmentation, values, p_values, cell_matrix);
        cell->get_mg_dof_indices(indices);
        d.add_to_level(level, indices, cell_matrix);
      }
    for (unsigned int level = 0; level < n_levels; ++level)
    {
      d.matrices[level].compress(dealii::VectorOperation::add);
      d.interface[level].compress(dealii::VectorOperation::add);
    }

    dealii::MGLevelObject<typename Smoother::AdditionalData> smoother_data(0, n_levels - 1);
    for (unsigned int level = 0; level < n_levels; ++level)
    {
      auto  diagonal = std::make_shared<Diagonal>();
      auto &vector   = diagonal->inverse;
      vector.reinit(d.handler.locally_owned_mg_dofs(level), comm);
      for (const auto i : d.handler.locally_owned_mg_dofs(level))
      {
        const double a = d.matrices[level].diag_element(i);
        vector(i)      = a != 0 ? 1. / a : 1.;
      }
      vector.compress(dealii::VectorOperation::insert);
      auto &sd               = smoother_data[level];
      sd.preconditioner      = diagonal;
      sd.degree              = d.smoother_degree;
      sd.smoothing_range     = 20;
      sd.eig_cg_n_iterations = 12;
    }
    d.smoother.initialize(d.matrices, smoother_data);
    {
      // The constant modes of each component on the coarse level.
      const dealii::IndexSet        &owned0 = d.handler.locally_owned_mg_dofs(0);
      std::vector<std::vector<bool>> modes(dim, std::vector<bool>(owned0.n_elements(), false));
      std::vector<dealii::types::global_dof_index> level_indices(d.fe->n_dofs_per_cell());
      for (const auto &cell : d.handler.mg_cell_iterators_on_level(0))
        if (cell->level_subdomain_id() == tria.locally_owned_subdomain())
        {
          cell->get_mg_dof_indices(level_indices);
          for (unsigned int i = 0; i < level_indices.size(); ++i)
            if (owned0.is_element(level_indices[i]))
              modes[d.fe->system_to_component_index(i).first]
                   [owned0.index_within_set(level_indices[i])] = true;
        }
      d.coarse = std::make_unique<CoarseSolve>(d.matrices[0],
                                               modes,
                                               degree > 1,
                                               d.amg_smoother_sweeps,
                                               d.amg_threshold);
    }
    d.level_operator.initialize(d.matrices);
    d.edge_in.initialize(d.interface);
    d.edge_out.initialize(d.interface);
    d.multigrid = std::make_unique<dealii::Multigrid<Vector>>(d.level_operator,
                                                              *d.coarse,
                                                              *d.transfer,
                                                              d.smoother,
                                                              d.smoother);
    d.multigrid->set_edge_matrices(d.edge_out, d.edge_in);
    for (unsigned int level = 0; level < n_levels; ++level)
      d.multigrid->defect[level].reinit(d.handler.locally_owned_mg_dofs(level), comm);

    // The system's constrained rows (hanging nodes, prescribed values) hold
    // their diagonal only: their inverse is exact.
    const dealii::IndexSet &system_owned = d.dofs->owned_partitioning()[0];
    const auto             &constraints  = d.dofs->constraints();
    d.system_constrained.assign(system_owned.n_elements(), 0);
    d.constrained_inverse_diagonal.clear();
    unsigned int k = 0;
    for (const auto i : system_owned)
    {
      if (constraints.is_constrained(i))
      {
        d.system_constrained[k] = 1;
        const double a          = A.diag_element(i);
        d.constrained_inverse_diagonal.emplace_back(k, a != 0 ? 1. / a : 0.);
      }
      ++k;
    }
  }

  template <int dim>
  void
  VelocityMultigrid<dim>::vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
                                const dealii::TrilinosWrappers::MPI::Vector &src) const
  {
    const Data   &d = *data;
    const double *s = src.begin();
    double       *v = d.v_src.begin();
    for (unsigned int k = 0; k < d.to_system.size(); ++k)
      v[k] = d.system_constrained[d.to_system[k]] ? 0. : s[d.to_system[k]];

    // What deal.II's PreconditionMG does, into the persistent level vectors.
    auto &defect = d.multigrid->defect;
    for (unsigned int level = defect.min_level(); level <= defect.max_level(); ++level)
    {
      Vector &level_vector = defect[level];
      level_vector         = 0;
      double *l            = level_vector.begin();
      for (const auto &[k, m] : d.copy_local[level])
        l[m] = v[k];
      for (const auto &[k, index] : d.copy_active_mine[level])
        level_vector(index) = v[k];
      level_vector.compress(dealii::VectorOperation::insert);
    }
    d.multigrid->cycle();
    d.v_dst       = 0;
    double *w_out = d.v_dst.begin();
    for (unsigned int level = defect.min_level(); level <= defect.max_level(); ++level)
    {
      const double *l = d.multigrid->solution[level].begin();
      for (const auto &[k, m] : d.copy_local[level])
        w_out[k] = l[m];
      for (const auto &[index, m] : d.copy_level_mine[level])
        d.v_dst(index) = l[m];
    }
    d.v_dst.compress(dealii::VectorOperation::insert);
    double       *out = dst.begin();
    const double *w   = d.v_dst.begin();
    for (unsigned int k = 0; k < d.to_system.size(); ++k)
      out[d.to_system[k]] = w[k];
    for (const auto &[k, inverse] : d.constrained_inverse_diagonal)
      out[k] = s[k] * inverse;
  }

  template class VelocityMultigrid<2>;
  template class VelocityMultigrid<3>;
} // namespace strata::Stokes
