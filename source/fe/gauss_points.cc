#include <strata/fe/gauss_points.h>

namespace strata::FE
{
  template <int dim>
  GaussPoints<dim>::GaussPoints(const dealii::Mapping<dim>                             &mapping,
                                const unsigned int                                      n_points_1d,
                                std::function<unsigned int(const dealii::Point<dim> &)> material_at)
      : mapping(mapping)
      , quadrature(n_points_1d)
      , geometry_fe(1)
      , material_at(std::move(material_at))
  {
    geometry_changed();
  }

  template <int dim>
  void
  GaussPoints<dim>::geometry_changed()
  {
    geometry = std::make_unique<dealii::FEValues<dim>>(mapping,
                                                       geometry_fe,
                                                       quadrature,
                                                       dealii::update_quadrature_points |
                                                         dealii::update_JxW_values);
  }

  template <int dim>
  void
  GaussPoints<dim>::fill(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
                         CellIntegrationPoints<dim> &points) const
  {
    geometry->reinit(cell);
    const unsigned int n = quadrature.size();
    points.resize(n);
    for (unsigned int q = 0; q < n; ++q)
    {
      points.reference[q] = quadrature.point(q);
      points.position[q]  = geometry->quadrature_point(q);
      points.JxW[q]       = geometry->JxW(q);
      points.material[q]  = material_at(points.position[q]);
    }
  }

  template class GaussPoints<2>;
  template class GaussPoints<3>;
} // namespace strata::FE
