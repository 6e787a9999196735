#include <deal.II/matrix_free/fe_point_evaluation.h>
#include <strata/fe/point_velocity.h>

namespace strata::FE
{
  template <int dim>
  PointVelocity<dim>::PointVelocity(const dealii::Mapping<dim>       &mapping,
                                    const dealii::FiniteElement<dim> &fe)
      : with_gradients(
          std::make_unique<Evaluator>(mapping,
                                      fe,
                                      dealii::update_values | dealii::update_gradients))
      , values_only(std::make_unique<Evaluator>(mapping, fe, dealii::update_values))
      , values(fe.n_dofs_per_cell())
  {
  }

  template <int dim>
  PointVelocity<dim>::~PointVelocity() = default;

  template <int dim>
  void
  PointVelocity<dim>::evaluate(const cell_iterator                              &cell,
                               const dealii::ArrayView<const dealii::Point<dim>> unit,
                               const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                               const bool                                        gradients)
  {
    cell->get_dof_values(solution, values.begin(), values.end());
    last = gradients ? with_gradients.get() : values_only.get();
    last->reinit(cell, unit);
    last->evaluate(dealii::make_array_view(values),
                   gradients ?
                     dealii::EvaluationFlags::values | dealii::EvaluationFlags::gradients :
                     dealii::EvaluationFlags::values);
  }

  template <int dim>
  dealii::Tensor<1, dim>
  PointVelocity<dim>::value(const unsigned int q) const
  {
    return last->get_value(q);
  }

  template <int dim>
  dealii::Tensor<2, dim>
  PointVelocity<dim>::gradient(const unsigned int q) const
  {
    Assert(last == with_gradients.get(),
           dealii::ExcMessage("PointVelocity: gradients were not evaluated"));
    return last->get_gradient(q);
  }

  template class PointVelocity<2>;
  template class PointVelocity<3>;
} // namespace strata::FE
