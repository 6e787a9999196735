#pragma once

#include <deal.II/base/numbers.h>
#include <memory>
#include <strata/rheology/material_model.h>
#include <strata/rheology/material_parameters.h>
#include <strata/rheology/property_expression.h>
#include <vector>

namespace strata::Rheology
{
  /** Where a point's history lives in its property array. */
  struct HistorySlots
  {
    /** Deviatoric stress, dim (dim + 1) / 2 components in the order of
     * SymmetricTensor's unrolled index. */
    unsigned int stress = dealii::numbers::invalid_unsigned_int;
    /** Accumulated plastic strain. */
    unsigned int plastic_strain = dealii::numbers::invalid_unsigned_int;
    /** 1 if the point yielded in the last step, else 0. */
    unsigned int yielding = dealii::numbers::invalid_unsigned_int;
  };

  /**
   * The materials of a prm scene, each composed of a viscous law (constant,
   * temperature dependent, power law), optionally Maxwell elasticity and
   * plasticity, and optionally a bulk viscosity (doc/method.md sections 1,
   * 5 and 6):
   *   eta_v   = eta0 exp(-b T) (eps_II / eps_ref)^(1/n - 1), eta0 a number
   *             or an expression of x, t, T, p and edot (so is the density),
   *   eta_eff, S from the Maxwell update over dte (elastic materials),
   *   eta', S' from the yield return (plastic materials),
   * so that tau = 2 eta' D + S' and the solve sees the viscosity eta' and
   * the known stress S'.
   */
  template <int dim>
  class CompositeMaterials : public MaterialModel<dim>
  {
  public:
    CompositeMaterials(const MaterialParameters &parameters, HistorySlots slots);

    void
    evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override;

    bool
    needs_strain_rate() const override;

    bool
    is_nonlinear() const override;

    bool
    is_compressible() const override
    {
      return compressible;
    }

    bool
    has_history() const override;

    /** New stress (averaged over dt/dte, eq. 30), plastic strain, yield flag. */
    void
    update_history(const MaterialInputs<dim>   &in,
                   double                       dt,
                   const std::vector<double *> &history,
                   const AveragedLaw<dim>      *averaged = nullptr) const override;

    /** The yield flag of every point for the strain rate in @p in. */
    void
    record_yield_state(const MaterialInputs<dim>   &in,
                       const std::vector<double *> &history) const override;

    bool
    has_yield_state() const override
    {
      return slots.yielding != dealii::numbers::invalid_unsigned_int && parameters.any_plastic();
    }

  private:
    /** eta', S' and the yield state at point q of @p in. */
    struct PointLaw
    {
      double                          viscosity;
      dealii::SymmetricTensor<2, dim> memory;
      bool                            yielding;
      double                          plastic_strain_rate;
      /** d viscosity / d edot (MaterialOutputs::viscosity_derivative). */
      double derivative = 0;
      /** MaterialOutputs::tangent_shift. */
      dealii::SymmetricTensor<2, dim> shift;
      /** d viscosity / d p (MaterialOutputs::viscosity_pressure_derivative). */
      double pressure_derivative = 0;
    };

    PointLaw
    at_point(const MaterialInputs<dim> &in, unsigned int q) const;

    dealii::SymmetricTensor<2, dim>
    stored_stress(const double *history) const;

    /** The variables of the property expressions at point q of @p in,
     * with edot from the deviatoric strain rate @p D. */
    PropertyPoint
    property_point(const MaterialInputs<dim>             &in,
                   unsigned int                           q,
                   const dealii::SymmetricTensor<2, dim> &D) const;

    const MaterialParameters parameters;
    const HistorySlots       slots;
    bool                     nonlinear = false, compressible = false;
    /** Per material: the compiled Density and Viscosity expressions, or
     * nullptr where a number applies. */
    std::vector<std::unique_ptr<PropertyExpression>> density_expression, viscosity_expression;
  };
} // namespace strata::Rheology
