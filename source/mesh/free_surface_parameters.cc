#include <strata/core/input_error.h>
#include <strata/mesh/free_surface_parameters.h>

namespace strata::Mesh
{
  void
  FreeSurfaceParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Free surface");
    prm.declare_entry("Surface motion",
                      "vertical",
                      Selection("vertical|normal"),
                      "How the vertices of a face set to 'free surface' follow the flow. "
                      "vertical: each moves vertically with the speed that carries the "
                      "surface's normal flux, u.n / n_z, so that the surface stays a graph "
                      "over the box and the side faces stay vertical; normal: each moves by "
                      "(u.n) n. The interior vertices follow by a Laplace smoothing of the "
                      "surface motion (doc/free-surface.md).");
    prm.declare_entry("Stabilisation theta",
                      "0.5",
                      Double(0, 1),
                      "The free-surface stabilisation of Kaus, Muehlhaus & May (2010): the "
                      "surface load is that of the surface at t + theta dt, which adds "
                      "-theta dt drho (g.n)(u.n)(v.n) on the surface to the viscous block. "
                      "0: off (an explicit surface, stable only for steps shorter than the "
                      "surface's relaxation time); 0.5: second order in the time step for a "
                      "fixed step (doc/free-surface.md).");
    prm.declare_entry("Initial topography",
                      "0",
                      Anything(),
                      "muparser expression of x (2D) or x, y (3D), with the constants of "
                      "'Materials/Constants': the height of the initial surface above the box "
                      "top (m). The vertices below move with it, in proportion to their height "
                      "above the box bottom.");
    prm.declare_entry("Topography diffusivity",
                      "0",
                      Double(0),
                      "kappa (m^2/s) of a diffusion of the surface's height, the usual model "
                      "of hillslope erosion and deposition: each step the surface vertices "
                      "move vertically by dt kappa lap_s h on top of the surface motion, with "
                      "lap_s the surface's own Laplacian of the height h and the new height in "
                      "it (backward Euler: stable at any step, first order in it). A cosine "
                      "of wavenumber k decays at the rate kappa k^2 on top of its viscous "
                      "relaxation (doc/free-surface.md). 0: no diffusion.");
    prm.declare_entry("Surface load",
                      "0",
                      Anything(),
                      "muparser expression of x (2D) or x, y (3D) and t, with the constants of "
                      "'Materials/Constants': a pressure on the free surface (Pa, positive "
                      "pushing down, normal to the surface), such as an ice sheet or a "
                      "volcanic edifice; the surface then sinks until its topography carries "
                      "it (doc/free-surface.md).");
    prm.leave_subsection();
  }

  void
  FreeSurfaceParameters::parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &)
  {
    prm.enter_subsection("Free surface");
    motion =
      prm.get("Surface motion") == "normal" ? SurfaceMotion::normal : SurfaceMotion::vertical;
    theta              = prm.get_double("Stabilisation theta");
    initial_topography = prm.get("Initial topography");
    diffusivity        = prm.get_double("Topography diffusivity");
    surface_load       = prm.get("Surface load");
    prm.leave_subsection();
  }
} // namespace strata::Mesh
