#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <string>

namespace strata::Mesh
{
  /** How the vertices of a free surface follow the flow. */
  enum class SurfaceMotion
  {
    /** Vertically, by the vertical velocity that carries the surface's
     * normal flux (u.n / n_z): the surface stays a graph over the box. */
    vertical,
    /** Along the surface normal, by (u.n) n. */
    normal
  };

  /**
   * Subsection "Free surface", read when a face of "Boundary conditions" is
   * `free surface` (doc/free-surface.md): how the surface vertices move, the
   * stabilisation of the surface load and the initial topography.
   */
  struct FreeSurfaceParameters
  {
    SurfaceMotion motion = SurfaceMotion::vertical;
    /** theta of the stabilisation (Kaus et al. 2010): the surface load is
     * that of the surface at t + theta dt; 0 switches it off. */
    double theta = 0.5;
    /** muparser expression of the horizontal coordinates (x, or x and y in
     * 3D): the height of the initial surface above the box top. */
    std::string initial_topography = "0";
    /** kappa (m^2/s) of the diffusion of the surface's height,
     * dh/dt = (surface motion) + kappa lap_s h, implicit in each step;
     * 0: none. */
    double diffusivity = 0;
    /** muparser expression of x, (y,) t: the normal pressure on the
     * surface (Pa, positive pushing down); "0": none. */
    std::string surface_load = "0";

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader);
  };
} // namespace strata::Mesh
