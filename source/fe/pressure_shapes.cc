#include <strata/fe/pressure_shapes.h>

namespace strata::FE
{
  template <int dim>
  PressureShapes<dim>::PressureShapes(const dealii::FiniteElement<dim> &fe)
      : base(fe.base_element(1))
  {
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
    {
      const auto b = fe.system_to_base_index(i);
      if (b.first.first == 1)
        dofs.emplace_back(i, b.second);
    }
  }

  template <int dim>
  void
  PressureShapes<dim>::reinit(const std::vector<dealii::Point<dim>> &reference)
  {
    values.resize(reference.size() * dofs.size());
    for (unsigned int q = 0; q < reference.size(); ++q)
      for (unsigned int k = 0; k < dofs.size(); ++k)
        values[q * dofs.size() + k] = base.shape_value(dofs[k].second, reference[q]);
  }

  template <int dim>
  double
  PressureShapes<dim>::pressure(const unsigned int q, const std::vector<double> &cell_values) const
  {
    double p = 0;
    for (unsigned int k = 0; k < dofs.size(); ++k)
      p += cell_values[dofs[k].first] * values[q * dofs.size() + k];
    return p;
  }

  template class PressureShapes<2>;
  template class PressureShapes<3>;
} // namespace strata::FE
