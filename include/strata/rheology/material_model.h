#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <string>
#include <vector>

namespace strata::Rheology
{
  /**
   * What a material model may use at a batch of points (the integration points
   * of one cell). Vectors that the model does not need may be empty.
   */
  template <int dim>
  struct MaterialInputs
  {
    std::vector<dealii::Point<dim>> position;
    std::vector<unsigned int>       material;
    /** Strain rate D = sym grad u (1/s). */
    std::vector<dealii::SymmetricTensor<2, dim>> strain_rate;
    /** Spin W = (grad u - grad u^T) / 2 (1/s). */
    std::vector<dealii::Tensor<2, dim>> spin;
    /** Pressure (Pa), positive in compression. */
    std::vector<double> pressure;
    /** Temperature (K or nondimensional). */
    std::vector<double> temperature;
    /** Each point's history (a particle's properties) or nullptr. */
    std::vector<const double *> history;
    double                      time = 0;
    /** The elastic time step dte (s) of viscoelastic laws. */
    double elastic_time_step = 0;
    /** Whether to fill MaterialOutputs::viscosity_derivative (Newton). */
    bool want_derivative = false;

    unsigned int
    size() const
    {
      return static_cast<unsigned int>(position.size());
    }
  };

  /** What a material model provides at each point of the batch. */
  template <int dim>
  struct MaterialOutputs
  {
    /** Effective shear viscosity (Pa s). */
    std::vector<double> viscosity;
    /** d viscosity / d edot (Pa s^2), edot = sqrt(D:D / 2) of the deviatoric
     * strain rate, at fixed direction of D: the part of the Newton tangent
     * of the law (doc/method.md section 9); filled only if asked
     * (MaterialInputs::want_derivative), else empty. */
    std::vector<double> viscosity_derivative;
    /** d eta / d p (Pa s / Pa), the pressure's part of the tangent (a
     * yielding Drucker-Prager point: sin(phi) / (2 edot)); filled with
     * viscosity_derivative, else empty. */
    std::vector<double> viscosity_pressure_derivative;
    /** Where a yielding point has a memory S: the shift S / (2 eta_eff) of
     * the strain rate whose invariant its viscosity depends on, so that
     * viscosity_derivative is d eta / d |D + shift| and the stress changes
     * along 2 (eps(u) + shift); zero elsewhere. Filled with
     * viscosity_derivative where stress_memory is, else empty. */
    std::vector<dealii::SymmetricTensor<2, dim>> tangent_shift;
    /** Density (kg/m^3), the only place where density enters (Boussinesq). */
    std::vector<double> density;
    /** A body force added to density * gravity (N/m^3); empty if none. */
    std::vector<dealii::Tensor<1, dim>> additional_force;
    /** The known part S of the stress, tau = 2 eta D + S (Pa): the memory
     * of viscoelastic materials; empty if none. */
    std::vector<dealii::SymmetricTensor<2, dim>> stress_memory;
    /** 1 / bulk viscosity (1/(Pa s)) of compressible materials, 0 where
     * incompressible; empty if no material is compressible. */
    std::vector<double> inverse_bulk_viscosity;

    void
    resize(const unsigned int n)
    {
      viscosity.resize(n);
      density.resize(n);
    }
  };

  /**
   * The law tau = 2 eta D + S that the solve used at the points of a cell
   * whose viscosity was averaged (Rheology::average_law_in_place): one
   * viscosity and one memory for all points of the cell.
   */
  template <int dim>
  struct AveragedLaw
  {
    double                          viscosity = 0;
    dealii::SymmetricTensor<2, dim> memory;
  };

  /**
   * The material law evaluated at a batch of points. Implementations are
   * pointwise physics: no mesh, no finite element objects, so that they can
   * be tested on their own.
   */
  template <int dim>
  class MaterialModel
  {
  public:
    virtual ~MaterialModel() = default;

    virtual void
    evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const = 0;

    /** Whether evaluate() reads the strain rate, spin and pressure. */
    virtual bool
    needs_strain_rate() const
    {
      return false;
    }

    /** Whether some material has a bulk viscosity (then the pressure is
     * determined even in a closed box). */
    virtual bool
    is_compressible() const
    {
      return false;
    }

    /** Whether the law depends on the solution (Picard iterations). */
    virtual bool
    is_nonlinear() const
    {
      return false;
    }

    /** Whether points carry a history that update_history() advances. */
    virtual bool
    has_history() const
    {
      return false;
    }

    /**
     * Advance the history of the points after a converged step of length
     * @p dt: the inputs as for evaluate(), @p history the writable property
     * arrays of the points (same order). With @p averaged, the cell's
     * viscosity was averaged for the solve, and the new stress of every
     * point is the stress of that averaged law at the point's strain rate,
     * so that the stored history is the stress the solve used.
     */
    virtual void
    update_history(const MaterialInputs<dim> &,
                   double,
                   const std::vector<double *> &,
                   const AveragedLaw<dim> * = nullptr) const
    {
    }

    /**
     * Record the yield state of the points (whether each yields) for the
     * solution in @p in, without advancing the history: the flags then
     * describe the solve that is written, also in a run of one solve.
     */
    virtual void
    record_yield_state(const MaterialInputs<dim> &, const std::vector<double *> &) const
    {
    }

    /** Whether record_yield_state() records anything. */
    virtual bool
    has_yield_state() const
    {
      return false;
    }
  };
} // namespace strata::Rheology
