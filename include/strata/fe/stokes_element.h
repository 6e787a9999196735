#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/fe/fe_system.h>
#include <memory>
#include <strata/core/prm_reader.h>
#include <string>

namespace strata::FE
{
  /** The mixed velocity-pressure element. */
  enum class StokesElement
  {
    /** FE_Q(1)^dim x FE_DGP(0): bilinear velocity, constant pressure (the
     * paper's element; not inf-sup stable, but robust in practice). */
    q1_p0,
    /** FE_Q(2)^dim x FE_DGP(1): the stable higher-order element with a
     * discontinuous linear pressure. */
    q2_p1disc
  };

  /** Name as used in the prm ("Q1-P0", "Q2-P1disc"). */
  std::string
  to_string(StokesElement element);

  /** Polynomial degree of the velocity. */
  unsigned int
  velocity_degree(StokesElement element);

  /** Parameters of subsection "Discretization" that concern the element. */
  struct ElementParameters
  {
    StokesElement element = StokesElement::q2_p1disc;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * The FESystem: velocity components 0..dim-1, pressure component dim. The
   * pressure space is discontinuous, so every pressure degree of freedom
   * belongs to one cell.
   */
  template <int dim>
  std::unique_ptr<dealii::FESystem<dim>>
  make_stokes_fe(StokesElement element);
} // namespace strata::FE
