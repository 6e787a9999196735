#pragma once

#include <deal.II/base/parameter_handler.h>
#include <functional>
#include <map>
#include <strata/core/prm_reader.h>
#include <strata/rheology/averaging.h>
#include <strata/rheology/creep.h>
#include <strata/rheology/plasticity.h>
#include <strata/rheology/viscoelasticity.h>
#include <string>
#include <vector>

namespace strata::Rheology
{
  /**
   * Subsection "Materials": the named materials of a scene, their properties
   * as per-material lists, and their initial layout.
   *
   *   set Names     = fluid, block
   *   set Density   = fluid: 3200, block: 3300
   *   set Viscosity = 1e21
   *   set Layout    = block: abs(x - 0.5) < 0.1 && abs(y - 0.7) < 0.1
   */
  struct MaterialParameters
  {
    std::vector<std::string> names{"fluid"};
    /** Per material: the density and viscosity where they are numbers (NaN
     * where an expression gives them). */
    std::vector<double> density{1.};
    std::vector<double> viscosity{1.};
    /** Per material: the muparser expression of x, y, (z,) t, T, p, edot and
     * the Constants that gives the density or viscosity (PropertyExpression);
     * empty where the number above applies. */
    std::vector<std::string> density_expression{""}, viscosity_expression{""};
    /** The dimension the expressions were checked for. */
    unsigned int dim = 2;
    /** Regions of the layout: material index and muparser condition. */
    std::vector<std::pair<unsigned int, std::string>> layout;
    /** Constants for the layout expressions: name and value. */
    std::vector<std::pair<std::string, double>> constants;
    Averaging                                   averaging = Averaging::none;

    /** Per material: the parts of the law. At least one creep mechanism
     * (viscous, diffusion, dislocation); several act in parallel
     * (harmonic sum, creep_viscosity()). */
    std::vector<bool> viscous{true}, diffusion{false}, dislocation{false}, elastic{false},
      plastic{false};
    /** Per material: the diffusion and dislocation creep laws of the
     * materials that have them (doc/rheology.md, creep laws). */
    std::vector<CreepParameters> diffusion_law{1}, dislocation_law{1};
    /** Per material: grain size d (m) of the diffusion creep laws. */
    std::vector<double> grain_size{1.};
    /** R (J/(mol K)) of the creep laws. */
    double gas_constant = 8.31446261815324;
    /** The temperature at which a creep law counts in the pressure scale
     * (Temperature/Reference temperature). */
    double scale_temperature = 0;
    /** Per material: mu (Pa) of elastic materials. */
    std::vector<double> shear_modulus;
    /** Per material: yield parameters of plastic materials. */
    std::vector<YieldParameters> yield;
    /** Per material: power-law exponent n and reference strain rate (1/s):
     * eta = eta0 (eps_II / eps_ref)^(1/n - 1). */
    std::vector<double> stress_exponent, reference_strain_rate;
    /** Per material: b in eta = eta0 exp(-b T) (1/K). */
    std::vector<double> temperature_factor;
    /** Per material: bulk viscosity zeta (Pa s) of compressible materials,
     * 0 for incompressible ones. */
    std::vector<double> bulk_viscosity;
    /** Per material: bounds on the effective viscosity (Pa s); 0: none. */
    std::vector<double> minimum_viscosity{0.}, maximum_viscosity{0.};
    BoundsForm          bounds_form   = BoundsForm::clip;
    StressUpdate        stress_update = StressUpdate::exponential;
    /** The elastic time step dte (s); 0: the advection time step. */
    double elastic_time_step = 0;
    /** Expressions of the initial deviatoric stress components (xx; yy; xy
     * in 2D, xx; yy; zz; xy; xz; yz in 3D); empty: zero. */
    std::string initial_stress;

    bool
    any_elastic() const;

    /** Whether material @p m has a diffusion or dislocation creep law. */
    bool
    has_creep_law(unsigned int m) const
    {
      return diffusion[m] || dislocation[m];
    }

    /** Whether the creep laws of material @p m depend on the solution (a
     * stress exponent other than 1, or an activation volume). */
    bool
    creep_is_nonlinear(unsigned int m) const;

    /** The first creep parameter that needs a temperature (a nonzero
     * activation energy or volume), as "Materials/...", or "". */
    std::string
    creep_parameter_using_temperature() const;

    /**
     * The creep viscosity of material @p m at @p state: the harmonic sum of
     * its viscous part @p viscous (ignored without 'viscous') and its
     * diffusion and dislocation creep laws, unbounded. Where the strain
     * rate is 0, the 'Reference strain rate' stands in.
     */
    ViscosityWithDerivative
    creep_viscosity(unsigned int m, const ViscosityWithDerivative &viscous, CreepState state) const;

    bool
    any_plastic() const;

    /** The parameter ("Materials/Density" or "Materials/Viscosity") of the
     * first expression that reads @p variable (x, T, p, edot...), or "". */
    std::string
    expression_using(const std::string &variable) const;

    /** Whether some property expression reads @p variable. */
    bool
    expressions_use(const std::string &variable) const
    {
      return !expression_using(variable).empty();
    }

    /** Whether the expressions make the law depend on the solution (p, edot). */
    bool
    expressions_depend_on_solution() const
    {
      return expressions_use("p") || expressions_use("edot");
    }

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** For a scene of dimension @p dim (which the expressions' variables
     * depend on). */
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const Core::PrmReader    &reader,
                     unsigned int              dim);

  private:
    /** Density or Viscosity: numbers, or expressions checked here. */
    void
    parse_property(const std::string        &key,
                   const std::string        &text,
                   const Core::PrmReader    &reader,
                   std::vector<double>      &values,
                   std::vector<std::string> &expressions) const;

    /** The Diffusion and Dislocation parameters and the grain size, with
     * parse_rheology()'s readers of per-material lists. */
    void
    parse_creep_laws(const std::function<std::vector<double>(const std::string &,
                                                             const std::vector<bool> &,
                                                             const std::string &)> &required,
                     const std::function<std::vector<double>(const std::string &, double)> &values,
                     const Core::PrmReader                                                 &reader);

    void
    parse_rheology(const std::string                        &rheology_text,
                   const std::map<std::string, std::string> &text,
                   const Core::PrmReader                    &reader);
  };
} // namespace strata::Rheology
