#pragma once

#include <array>
#include <deal.II/base/point.h>
#include <string>
#include <vector>

namespace strata::Swarm
{
  /**
   * How the weights of the particles of a cell are chosen (doc/method.md
   * section 3; doc/particles.md).
   */
  enum class WeightScheme
  {
    /** The particle's reference weight (its initial local volume), kept
     * through time: mass conserving, like the material point method. */
    fixed,
    /** Reference weights rescaled so that they sum to the cell volume. */
    constant,
    /** Volume and first moments exact, w >= 0, closest to the reference
     * weights (the paper's scheme). */
    linear,
    /** Volume, first and second moments exact, w >= 0 (total degree 2). */
    quadratic,
    /** Every monomial of the tensor-product space Q1 exact (1, x, y, xy in
     * 2D; 8 in 3D), w >= 0: what Q1 elements need. */
    bilinear,
    /** Every monomial of the tensor-product space Q3 exact (16 in 2D, 64 in
     * 3D), w >= 0: the exactness of a 2-point Gauss rule per direction, which
     * Q2 elements need for their optimal rates with irregular particles. */
    bicubic,
    /** The monomials of Q3 that Q2 elements need, exact, w >= 0: Q2 itself
     * (body force, hydrostatic balance) and x_j times a monomial of a
     * derivative of Q2 (viscous and pressure blocks); 13 in 2D (x^a y^b,
     * a, b <= 3, a + b <= 4), 51 in 3D. The same rates as bicubic with
     * fewer particles (doc/particles.md). */
    reduced_bicubic,
    /** Not particle weights: Gauss points carrying the material of the
     * nearest particle of the cell. */
    gauss
  };

  WeightScheme
  parse_weight_scheme(const std::string &name);

  std::string
  to_string(WeightScheme scheme);

  /** Exponents of the monomials whose integrals a scheme makes exact
   * (each set contains, with an exponent, every smaller one). */
  template <int dim>
  std::vector<std::array<unsigned int, dim>>
  moment_exponents(WeightScheme scheme);

  /** Particles a cell needs at least: the number of its moments. */
  unsigned int
  required_particles(WeightScheme scheme, unsigned int dim);

  /**
   * prod_d P_{alpha_d}(x_d), with P_j the Legendre polynomial of degree j.
   * For an exponent set that contains every smaller exponent with each
   * one, these span the same space as the monomials x^alpha, and on
   * [-1, 1]^dim they are far better conditioned (doc/method.md section 3).
   */
  template <int dim>
  double
  basis_function(const dealii::Point<dim> &x, const std::array<unsigned int, dim> &alpha);

  /**
   * Fit weights to moment constraints: minimise sum_p (w_p - w0_p)^2
   * subject to sum_p w_p m_k(x_p) = b_k for every basis function
   * m_k = basis_function(., exponents[k]), and w_p >= 0. Positions should be
   * local coordinates in about [-1, 1]^dim, with the targets
   * b_k = int_K m_k over the cell in the same coordinates.
   *
   * Solved through the dual: w = max(0, w0 + A^T lambda), with lambda from a
   * semismooth Newton iteration on the convex dual function. If the constraints
   * cannot be met with w >= 0 (too few particles, or all on one side of the
   * cell), the weights that match the moments best in the least-squares
   * sense with w >= 0 are returned instead, rescaled so that the volume
   * (the first target) is still exact, and the function returns false.
   * With @p best_effort false, it returns false as soon as the constraints
   * look infeasible, without computing those weights (a cheap test).
   */
  template <int dim>
  bool
  fit_weights(const std::vector<dealii::Point<dim>>            &positions,
              const std::vector<double>                        &reference_weights,
              const std::vector<std::array<unsigned int, dim>> &exponents,
              const std::vector<double>                        &targets,
              std::vector<double>                              &weights,
              bool                                              best_effort = true);
} // namespace strata::Swarm
