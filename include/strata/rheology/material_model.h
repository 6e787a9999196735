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
    std::vector<dealii::Point<dim>>                  position;
    std::vector<unsigned int>                        material;
    std::vector<dealii::SymmetricTensor<2, dim>>     strain_rate;
    std::vector<double>                              pressure;
    double                                           time = 0;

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
    /** Density (kg/m^3), the only place where density enters (Boussinesq). */
    std::vector<double> density;
    /** A body force added to density * gravity (N/m^3); empty if none. */
    std::vector<dealii::Tensor<1, dim>> additional_force;

    void
    resize(const unsigned int n)
    {
      viscosity.resize(n);
      density.resize(n);
    }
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

    /** Whether evaluate() reads the strain rate (a nonlinear law). */
    virtual bool
    needs_strain_rate() const
    {
      return false;
    }
  };
} // namespace strata::Rheology
