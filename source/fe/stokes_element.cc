#include <deal.II/fe/fe_dgp.h>
#include <deal.II/fe/fe_q.h>
#include <strata/fe/stokes_element.h>

namespace strata::FE
{
  std::string
  to_string(const StokesElement element)
  {
    return element == StokesElement::q1_p0 ? "Q1-P0" : "Q2-P1disc";
  }

  unsigned int
  velocity_degree(const StokesElement element)
  {
    return element == StokesElement::q1_p0 ? 1 : 2;
  }

  void
  ElementParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Discretization");
    prm.declare_entry("Stokes element",
                      "Q2-P1disc",
                      dealii::Patterns::Selection("Q1-P0|Q2-P1disc"),
                      "Mixed element for velocity and pressure. Q1-P0: bilinear/trilinear "
                      "velocity with a constant pressure per cell, the element of Moresi et "
                      "al. (2003); cheap, but not inf-sup stable. Q2-P1disc: quadratic "
                      "velocity with a discontinuous linear pressure; stable, third-order "
                      "velocity and second-order pressure for smooth solutions.");
    prm.leave_subsection();
  }

  void
  ElementParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Discretization");
    element =
      prm.get("Stokes element") == "Q1-P0" ? StokesElement::q1_p0 : StokesElement::q2_p1disc;
    prm.leave_subsection();
  }

  template <int dim>
  std::unique_ptr<dealii::FESystem<dim>>
  make_stokes_fe(const StokesElement element)
  {
    const unsigned int k = velocity_degree(element);
    return std::make_unique<dealii::FESystem<dim>>(dealii::FE_Q<dim>(k),
                                                   dim,
                                                   dealii::FE_DGP<dim>(k - 1),
                                                   1);
  }

  template std::unique_ptr<dealii::FESystem<2>> make_stokes_fe<2>(StokesElement);
  template std::unique_ptr<dealii::FESystem<3>> make_stokes_fe<3>(StokesElement);
} // namespace strata::FE
