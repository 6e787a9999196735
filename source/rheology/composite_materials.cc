#include <algorithm>
#include <cmath>
#include <limits>
#include <strata/rheology/composite_materials.h>
#include <strata/rheology/plasticity.h>
#include <strata/rheology/viscoelasticity.h>

namespace strata::Rheology
{
  template <int dim>
  CompositeMaterials<dim>::CompositeMaterials(const MaterialParameters &parameters,
                                              const HistorySlots        slots)
      : parameters(parameters)
      , slots(slots)
  {
    const auto compile = [&](const std::string &text)
    {
      return text.empty() ? nullptr :
                            std::make_unique<PropertyExpression>(text, dim, parameters.constants);
    };
    for (unsigned int m = 0; m < parameters.names.size(); ++m)
    {
      nonlinear |= parameters.plastic[m] ||
                   (parameters.viscous[m] && parameters.stress_exponent[m] != 1.) ||
                   parameters.creep_is_nonlinear(m);
      compressible |= parameters.bulk_viscosity[m] > 0;
      density_expression.push_back(compile(parameters.density_expression[m]));
      viscosity_expression.push_back(compile(parameters.viscosity_expression[m]));
    }
    nonlinear |= parameters.expressions_depend_on_solution();
  }

  template <int dim>
  PropertyPoint
  CompositeMaterials<dim>::property_point(const MaterialInputs<dim>             &in,
                                          const unsigned int                     q,
                                          const dealii::SymmetricTensor<2, dim> &D) const
  {
    PropertyPoint point;
    point.x = in.position[q][0];
    point.y = in.position[q][1];
    if constexpr (dim == 3)
      point.z = in.position[q][2];
    point.t    = in.time;
    point.T    = in.temperature.empty() ? 0. : in.temperature[q];
    point.p    = in.pressure.empty() ? 0. : in.pressure[q];
    point.edot = std::sqrt(0.5 * (D * D));
    return point;
  }

  template <int dim>
  bool
  CompositeMaterials<dim>::needs_strain_rate() const
  {
    return nonlinear || parameters.any_elastic();
  }

  template <int dim>
  bool
  CompositeMaterials<dim>::is_nonlinear() const
  {
    return nonlinear;
  }

  template <int dim>
  bool
  CompositeMaterials<dim>::has_history() const
  {
    return parameters.any_elastic() || parameters.any_plastic();
  }

  template <int dim>
  dealii::SymmetricTensor<2, dim>
  CompositeMaterials<dim>::stored_stress(const double *history) const
  {
    dealii::SymmetricTensor<2, dim> tau;
    if (history == nullptr || slots.stress == dealii::numbers::invalid_unsigned_int)
      return tau;
    for (unsigned int k = 0; k < tau.n_independent_components; ++k)
      tau[tau.unrolled_to_component_indices(k)] = history[slots.stress + k];
    return tau;
  }

  template <int dim>
  typename CompositeMaterials<dim>::PointLaw
  CompositeMaterials<dim>::at_point(const MaterialInputs<dim> &in, const unsigned int q) const
  {
    const unsigned int m = in.material[q];
    const auto        &p = parameters;
    // A viscosity that is infinite (a creep law at a tiny strain rate,
    // unbounded) or not positive becomes NaN, for the NaN check.
    const auto finite = [](PointLaw law)
    {
      if (!(law.viscosity > 0) || !std::isfinite(law.viscosity))
        law.viscosity = std::numeric_limits<double>::quiet_NaN();
      return law;
    };
    const dealii::SymmetricTensor<2, dim> D = in.strain_rate.empty() ?
                                                dealii::SymmetricTensor<2, dim>() :
                                                dealii::deviator(in.strain_rate[q]);

    // Creep: the viscous law and the creep laws in parallel. A viscosity
    // that is not positive or not finite gives NaN: the solution's NaN check
    // then stops the run (collectively) and names the expressions. Beside
    // the viscosity, its derivative d eta / d edot (Newton's tangent; a
    // viscosity expression counts as independent of edot there).
    const double eps_II = std::sqrt(0.5 * (D * D));
    double       eta = 0, d_eta = 0;
    if (p.viscous[m])
    {
      eta = viscosity_expression[m] ? viscosity_expression[m]->value(property_point(in, q, D)) :
                                      p.viscosity[m];
      if (!(eta > 0))
        eta = std::numeric_limits<double>::quiet_NaN();
      if (p.temperature_factor[m] != 0 && !in.temperature.empty())
        eta *= std::exp(-p.temperature_factor[m] * in.temperature[q]);
      if (p.stress_exponent[m] != 1.)
      {
        const double ratio = eps_II > 0 ? eps_II / p.reference_strain_rate[m] : 1.;
        const double power = 1. / p.stress_exponent[m] - 1.;
        eta *= std::pow(ratio, power);
        d_eta = eps_II > 0 ? eta * power / eps_II : 0.;
      }
    }
    if (p.has_creep_law(m))
    {
      CreepState state;
      state.strain_rate = eps_II;
      state.pressure    = in.pressure.empty() ? 0. : in.pressure[q];
      state.temperature = in.temperature.empty() ? 0. : in.temperature[q];
      const auto creep  = p.creep_viscosity(m, {eta, d_eta}, state);
      eta               = creep.value;
      d_eta             = eps_II > 0 ? creep.derivative : 0.;
    }
    const bool smooth = p.bounds_form == BoundsForm::smooth;
    // The bounded viscosity, the derivatives carried through the bound.
    const auto bound =
      [&](const double v, double &derivative, double *pressure_derivative = nullptr)
    {
      const auto b =
        bound_viscosity(v, p.minimum_viscosity[m], p.maximum_viscosity[m], p.bounds_form);
      derivative *= b.derivative;
      if (pressure_derivative)
        *pressure_derivative *= b.derivative;
      return b.value;
    };
    // Clipped bounds act on the creep viscosity and on the yield viscosity,
    // smooth ones once on the effective viscosity of the whole law (below).
    if (!smooth)
      eta = bound(eta, d_eta);

    // Maxwell elasticity (the tangent through eta_eff only: the memory's
    // dependence on eta is left out).
    double                          eta_eff = eta, d_eta_eff = d_eta;
    dealii::SymmetricTensor<2, dim> S;
    if (p.elastic[m] && in.elastic_time_step > 0)
    {
      const double                 mu  = p.shear_modulus[m];
      const double                 dte = in.elastic_time_step;
      const dealii::Tensor<2, dim> W   = in.spin.empty() ? dealii::Tensor<2, dim>() : in.spin[q];
      eta_eff                          = maxwell_effective_viscosity(eta, mu, dte, p.stress_update);
      d_eta_eff = d_eta * maxwell_effective_viscosity_derivative(eta, mu, dte, p.stress_update);
      S = maxwell_memory<dim>(stored_stress(in.history[q]), W, eta, mu, dte, p.stress_update);
    }

    // Plasticity. At a yielding point tau = 2 eta' (D + S / (2 eta_eff)):
    // eta' depends on the invariant of that shifted strain rate.
    if (p.plastic[m])
    {
      const double plastic_strain =
        (in.history[q] && slots.plastic_strain != dealii::numbers::invalid_unsigned_int) ?
          in.history[q][slots.plastic_strain] :
          0.;
      const double pressure = in.pressure.empty() ? 0. : in.pressure[q];
      const double floor    = 1e-6 * p.yield[m].cohesion;
      const double tau_y    = yield_stress(p.yield[m], pressure, plastic_strain, floor);
      const auto   r        = yield_return<dim>(eta_eff, D, S, tau_y);
      // Yielding: eta' = tau_y / (2 |D_eff|), so d eta' / d edot = -eta' /
      // |D_eff| (exact without memory) and d eta' / d p = (d tau_y / d p) /
      // (2 |D_eff|) (Drucker-Prager).
      double                          d_plastic = d_eta_eff, d_pressure = 0;
      dealii::SymmetricTensor<2, dim> shift;
      if (r.yielding)
      {
        shift                 = S / (2. * eta_eff);
        const double edot_eff = second_invariant<dim>(D + shift);
        d_plastic             = edot_eff > 0 ? -r.viscosity / edot_eff : 0.;
        d_pressure =
          in.want_derivative && edot_eff > 0 ?
            yield_stress_pressure_derivative(p.yield[m], pressure, plastic_strain, floor) /
              (2. * edot_eff) :
            0.;
      }
      const double bounded = bound(r.viscosity, d_plastic, &d_pressure);
      // Smooth bounds scale the memory with the viscosity, so that the
      // stress keeps the direction of 2 eta' D_eff.
      return finite({bounded,
                     smooth ? (bounded / r.viscosity) * r.memory : r.memory,
                     r.yielding,
                     r.plastic_strain_rate,
                     d_plastic,
                     shift,
                     d_pressure});
    }
    if (smooth)
    {
      const double bounded = bound(eta_eff, d_eta_eff);
      return finite({bounded, (bounded / eta_eff) * S, false, 0., d_eta_eff, {}, 0.});
    }
    return finite({eta_eff, S, false, 0., d_eta_eff, {}, 0.});
  }

  template <int dim>
  void
  CompositeMaterials<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
  {
    const unsigned int n = in.size();
    out.resize(n);
    const bool memory = parameters.any_elastic();
    out.stress_memory.resize(memory ? n : 0);
    out.viscosity_derivative.resize(in.want_derivative ? n : 0);
    out.viscosity_pressure_derivative.resize(in.want_derivative ? n : 0);
    out.tangent_shift.resize(in.want_derivative && memory ? n : 0);
    out.inverse_bulk_viscosity.resize(compressible ? n : 0);
    for (unsigned int q = 0; q < n; ++q)
    {
      const unsigned int m = in.material[q];
      out.density[q] =
        density_expression[m] ?
          density_expression[m]->value(property_point(in,
                                                      q,
                                                      in.strain_rate.empty() ?
                                                        dealii::SymmetricTensor<2, dim>() :
                                                        dealii::deviator(in.strain_rate[q]))) :
          parameters.density[m];
      const PointLaw law = at_point(in, q);
      out.viscosity[q]   = law.viscosity;
      if (in.want_derivative)
      {
        out.viscosity_derivative[q]          = law.derivative;
        out.viscosity_pressure_derivative[q] = law.pressure_derivative;
      }
      if (in.want_derivative && memory)
        out.tangent_shift[q] = law.shift;
      if (memory)
        out.stress_memory[q] = law.memory;
      if (compressible)
        out.inverse_bulk_viscosity[q] =
          parameters.bulk_viscosity[m] > 0 ? 1. / parameters.bulk_viscosity[m] : 0.;
    }
  }

  template <int dim>
  void
  CompositeMaterials<dim>::update_history(const MaterialInputs<dim>   &in,
                                          const double                 dt,
                                          const std::vector<double *> &history,
                                          const AveragedLaw<dim>      *averaged) const
  {
    const double dte = in.elastic_time_step;
    for (unsigned int q = 0; q < in.size(); ++q)
    {
      if (history[q] == nullptr)
        continue;
      const unsigned int m   = in.material[q];
      const PointLaw     law = at_point(in, q);
      if (slots.stress != dealii::numbers::invalid_unsigned_int && parameters.elastic[m])
      {
        const dealii::SymmetricTensor<2, dim> D   = dealii::deviator(in.strain_rate[q]);
        const dealii::SymmetricTensor<2, dim> old = stored_stress(history[q]);
        // The stress the solve used: the point's own law, or the law
        // averaged over the cell (doc/rheology.md).
        dealii::SymmetricTensor<2, dim> tau = averaged ?
                                                2. * averaged->viscosity * D + averaged->memory :
                                                2. * law.viscosity * D + law.memory;
        if (dt < dte)
          tau = old + (dt / dte) * (tau - old); // eq. (30)
        for (unsigned int k = 0; k < tau.n_independent_components; ++k)
          history[q][slots.stress + k] = tau[tau.unrolled_to_component_indices(k)];
      }
      if (slots.plastic_strain != dealii::numbers::invalid_unsigned_int)
        history[q][slots.plastic_strain] += dt * law.plastic_strain_rate;
      if (slots.yielding != dealii::numbers::invalid_unsigned_int)
        history[q][slots.yielding] = law.yielding ? 1. : 0.;
    }
  }

  template <int dim>
  void
  CompositeMaterials<dim>::record_yield_state(const MaterialInputs<dim>   &in,
                                              const std::vector<double *> &history) const
  {
    if (!has_yield_state())
      return;
    for (unsigned int q = 0; q < in.size(); ++q)
      if (history[q] != nullptr)
        history[q][slots.yielding] =
          parameters.plastic[in.material[q]] && at_point(in, q).yielding ? 1. : 0.;
  }

  template class CompositeMaterials<2>;
  template class CompositeMaterials<3>;
} // namespace strata::Rheology
