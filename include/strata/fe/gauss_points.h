#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <functional>
#include <memory>
#include <strata/fe/integration_points.h>

namespace strata::FE
{
  /**
   * Gauss points with the material given by a function of position (the
   * scene's material layout, or a benchmark's coefficient). The reference
   * against which particle integration is measured.
   *
   * Not thread-safe: it reuses one FEValues object for the geometry.
   */
  template <int dim>
  class GaussPoints : public IntegrationPointSource<dim>
  {
  public:
    /**
     * @p n_points_1d Gauss points per direction; @p material_at gives the
     * material index at a physical point.
     */
    GaussPoints(const dealii::Mapping<dim>                             &mapping,
                unsigned int                                            n_points_1d,
                std::function<unsigned int(const dealii::Point<dim> &)> material_at);

    void
    fill(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
         CellIntegrationPoints<dim>                                      &points) const override;

    /** The mesh moved: rebuild the geometry FEValues (see
     * StokesAssembler::geometry_changed()). */
    void
    geometry_changed();

  private:
    const dealii::Mapping<dim>                             &mapping;
    const dealii::QGauss<dim>                               quadrature;
    const dealii::FE_Q<dim>                                 geometry_fe;
    mutable std::unique_ptr<dealii::FEValues<dim>>          geometry;
    std::function<unsigned int(const dealii::Point<dim> &)> material_at;
  };
} // namespace strata::FE
