#pragma once

#include <deal.II/base/array_view.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <memory>
#include <vector>

namespace dealii
{
  template <int n_components, int dim, int spacedim, typename Number>
  class FEPointEvaluation;
}

namespace strata::FE
{
  /**
   * The finite element velocity (the first dim components of the Stokes
   * system) and its gradient at arbitrary unit-cell points of one cell, with
   * any mapping: deal.II's FEPointEvaluation, which is what the particle
   * path uses (advection, tracers, the history update). The assembly keeps
   * its own VelocityShapes, which give every shape function rather than a
   * field (doc/architecture.md, "Choices and why", has the measurements).
   */
  template <int dim>
  class PointVelocity
  {
  public:
    using cell_iterator = typename dealii::DoFHandler<dim>::active_cell_iterator;

    PointVelocity(const dealii::Mapping<dim> &mapping, const dealii::FiniteElement<dim> &fe);
    ~PointVelocity();

    /**
     * u (and grad u if @p gradients) of @p solution (ghosted) at the
     * @p unit points of @p cell; read them with value() and gradient().
     */
    void
    evaluate(const cell_iterator                              &cell,
             dealii::ArrayView<const dealii::Point<dim>>       unit,
             const dealii::TrilinosWrappers::MPI::BlockVector &solution,
             bool                                              gradients);

    dealii::Tensor<1, dim>
    value(unsigned int q) const;

    /** Entry [i][j] = d u_i / d x_j. */
    dealii::Tensor<2, dim>
    gradient(unsigned int q) const;

  private:
    using Evaluator = dealii::FEPointEvaluation<dim, dim, dim, double>;
    // The mapping computes Jacobians at reinit only if gradients are asked
    // for, so values alone have their own evaluator.
    std::unique_ptr<Evaluator> with_gradients, values_only;
    Evaluator                 *last = nullptr;
    std::vector<double>        values;
  };
} // namespace strata::FE
