#include <cmath>
#include <strata/core/named_list.h>
#include <strata/stokes/solver_parameters.h>

namespace strata::Stokes
{
  void
  SolverParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Stokes solver");
    prm.declare_entry("Method",
                      "FGMRES",
                      Selection("FGMRES|Uzawa"),
                      "FGMRES: flexible GMRES right-preconditioned by a block upper-"
                      "triangular preconditioner (AMG on the velocity block, the cell-wise "
                      "exact inverse of the 'Schur complement approximation' for the Schur "
                      "complement). Uzawa: the paper's scheme, conjugate gradients "
                      "on the pressure Schur complement with an inner velocity solve per "
                      "iteration; offered for comparison.");
    prm.declare_entry("Relative tolerance",
                      "1e-8",
                      Double(1e-16, 1),
                      "Stop when the residual norm of the whole system has "
                      "dropped by this factor from the norm of the right-hand "
                      "side (dimensionless).");
    prm.declare_entry("Maximum iterations",
                      "1000",
                      Integer(1),
                      "Outer iterations allowed before the solve counts as "
                      "not converged.");
    prm.declare_entry("Velocity block solve",
                      "automatic",
                      Selection("automatic|V-cycle|CG|V-cycle then CG"),
                      "How the preconditioner applies the inverse of the "
                      "velocity block. V-cycle: one AMG V-cycle (cheap outer "
                      "iterations, more of them). CG: CG preconditioned by AMG "
                      "to the inner tolerance (few, costly outer iterations). "
                      "V-cycle then CG: V-cycles; if that solve stops without "
                      "converging (maximum iterations or stagnation), CG from "
                      "the same initial guess, with the iteration limits "
                      "counted afresh. automatic: V-cycle then CG for Q2-P1disc, CG for "
                      "Q1-P0 (whose augmented velocity block a single V-cycle "
                      "approximates poorly); measured in "
                      "doc/benchmarks/stokes-solver-3d.md. Uzawa always uses CG.");
    prm.declare_entry("Velocity preconditioner",
                      "geometric multigrid",
                      Selection("AMG|geometric multigrid"),
                      "The V-cycle that approximates the inverse of the velocity "
                      "block (in 'Velocity block solve'). geometric multigrid: a V-cycle "
                      "on the levels of the mesh, whose finest level is the assembled "
                      "velocity block itself (particles included) and whose coarser "
                      "cells carry the arithmetic mean of the viscosity below them, "
                      "with a Chebyshev smoother and one AMG V-cycle on the coarse mesh. "
                      "AMG: Trilinos ML's algebraic multigrid on the velocity block (the "
                      "default before 2026-12-25). Measured: 3D sinking sphere 16^3 44 "
                      "outer iterations against 119, SolCx 256^2 19 against 79 (doc/"
                      "benchmarks/stokes-solver-3d.md; doc/method.md section 9).");
    prm.declare_entry("Multigrid smoother degree",
                      "4",
                      Integer(1, 20),
                      "With 'Velocity preconditioner = geometric multigrid': the degree "
                      "of the Chebyshev smoother before and after each coarse "
                      "correction (matrix products per level and sweep).");
    prm.declare_entry("Maximum V-cycle iterations",
                      "500",
                      Integer(1),
                      "With 'V-cycle then CG': outer V-cycle iterations after "
                      "which, not converged, CG inner solves take over (at most "
                      "'Maximum iterations').");
    prm.declare_entry("Restart length",
                      "100",
                      Integer(5, 1000),
                      "FGMRES search directions kept before it restarts. Each "
                      "costs two vectors of the whole system; with fewer, "
                      "FGMRES restarts before it has converged more often "
                      "(3D sinking sphere on 16^3 cells, CG inner solves: 93 "
                      "outer iterations with 50, 69 with 100; V-cycles: 215 "
                      "and 201).");
    prm.declare_entry("Inner tolerance",
                      "1e-2",
                      Double(1e-16, 1),
                      "Relative tolerance of inner CG velocity solves in the "
                      "FGMRES preconditioner. Uzawa uses a hundredth of the "
                      "outer tolerance, as CG needs a fixed operator.");
    prm.declare_entry("Maximum inner iterations",
                      "automatic",
                      Anything(),
                      "Inner iterations (AMG V-cycles and inner CG steps) "
                      "allowed in one solve, summed over all applications of "
                      "the velocity block inverse: a number >= 1, or "
                      "'automatic' (20 times 'Maximum iterations'). A solve "
                      "that uses them up stops as not converged, so that a "
                      "hopeless solve ends in seconds rather than hours. One "
                      "inner CG solve takes at most 5000 of them.");
    prm.declare_entry("Stagnation iterations",
                      "100",
                      Integer(0),
                      "A solve whose residual has fallen by less than 1% over "
                      "this many outer iterations stops as not converged "
                      "(stagnated); 0 never stops for stagnation.");
    prm.declare_entry("On nonconvergence",
                      "stop",
                      Selection("stop|warn"),
                      "What happens when a solve does not reach its tolerance "
                      "within the maximum iterations: stop the run with a "
                      "message (output written so far is kept), or print a "
                      "warning, flag the step in statistics.csv and go on.");
    prm.declare_entry("AMG smoother sweeps",
                      "2",
                      Integer(1, 10),
                      "Chebyshev smoother sweeps per level of the ML AMG "
                      "preconditioner of the velocity block.");
    prm.declare_entry("AMG aggregation threshold",
                      "0.001",
                      Double(0, 1),
                      "Strength-of-connection threshold of the ML AMG "
                      "aggregation (dimensionless).");
    prm.declare_entry("Schur complement approximation",
                      "cell Schur complement",
                      Selection("cell Schur complement|viscosity-weighted mass"),
                      "What the preconditioner inverts, cell by cell (the pressure is "
                      "discontinuous), in place of the Schur complement B A^-1 B^T. cell "
                      "Schur complement: B_K A_K^+ B_K^T from the cell's own viscous block "
                      "at its integration points, so that a viscosity varying inside the "
                      "cell is seen (3D sinking sphere, jump 1e3 inside cells: 71 and 119 "
                      "outer iterations on 8^3 and 16^3 cells against 117 and 201); equal "
                      "to the other where the viscosity is constant in the cell. "
                      "viscosity-weighted mass: the pressure mass matrix weighted by 1 / "
                      "eta_K (eta_K: the harmonic mean of the cell's viscosities). "
                      "doc/benchmarks/stokes-solver-3d.md.");
    prm.declare_entry("Augmented Lagrangian",
                      "automatic",
                      Anything(),
                      "gamma >= 0, or 'automatic' (10 for Q1-P0, 0 for Q2-P1disc): solve "
                      "the equivalent system with the velocity block "
                      "A + gamma B^T W^{-1} B (W: the 1/viscosity-weighted pressure mass "
                      "matrix, block diagonal for the discontinuous pressure). The solution "
                      "is the same; larger gamma makes the Schur complement better "
                      "conditioned (fewer outer iterations, notably for the unstable Q1-P0 "
                      "element) and the velocity block harder for AMG (dimensionless).");
    prm.declare_entry("Reuse unchanged matrix",
                      "true",
                      Bool(),
                      "Keep the matrix and its AMG preconditioner from the previous "
                      "solve when everything the matrix is built from (integration "
                      "points and weights, viscosities, compressibility, constraints, "
                      "mesh) is bit-for-bit the same, and assemble the right-hand side "
                      "only (a constant viscosity on Gauss points, as in isoviscous "
                      "convection). 'false' assembles and sets up everything every "
                      "time; the solution is the same to round-off.");
    prm.leave_subsection();
  }

  void
  SolverParameters::resolve(const FE::StokesElement element, const Core::PrmReader &reader)
  {
    if (inner_budget_text == "automatic")
      max_inner_iterations = 20 * max_iterations;
    else
    {
      const double n =
        Core::parse_number(inner_budget_text, reader, "Stokes solver/Maximum inner iterations");
      if (!(n >= 1) || n != std::floor(n) || n > 4e9)
        Core::throw_input_error(reader,
                                "Stokes solver/Maximum inner iterations",
                                "must be 'automatic' or a whole number >= 1");
      max_inner_iterations = static_cast<unsigned int>(n);
    }
    if (velocity_solve_text == "automatic")
      velocity_solve =
        element == FE::StokesElement::q1_p0 ? VelocitySolve::cg : VelocitySolve::v_cycle_then_cg;
    else
      velocity_solve = velocity_solve_text == "CG"      ? VelocitySolve::cg :
                       velocity_solve_text == "V-cycle" ? VelocitySolve::v_cycle :
                                                          VelocitySolve::v_cycle_then_cg;
    if (augmentation_text == "automatic")
      augmentation = element == FE::StokesElement::q1_p0 ? 10. : 0.;
    else
    {
      augmentation =
        Core::parse_number(augmentation_text, reader, "Stokes solver/Augmented Lagrangian");
      if (augmentation < 0)
        Core::throw_input_error(reader,
                                "Stokes solver/Augmented Lagrangian",
                                "must be 'automatic' or a number >= 0");
    }
  }

  void
  SolverParameters::parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &)
  {
    prm.enter_subsection("Stokes solver");
    method                    = prm.get("Method") == "Uzawa" ? Method::uzawa : Method::fgmres;
    tolerance                 = prm.get_double("Relative tolerance");
    max_iterations            = prm.get_integer("Maximum iterations");
    velocity_solve_text       = prm.get("Velocity block solve");
    restart_length            = prm.get_integer("Restart length");
    velocity_preconditioner   = prm.get("Velocity preconditioner") == "AMG" ?
                                  VelocityPreconditioner::amg :
                                  VelocityPreconditioner::geometric_multigrid;
    multigrid_smoother_degree = prm.get_integer("Multigrid smoother degree");
    max_v_cycle_iterations    = prm.get_integer("Maximum V-cycle iterations");
    inner_tolerance           = prm.get_double("Inner tolerance");
    stop_on_failure           = prm.get("On nonconvergence") == "stop";
    schur_approximation = prm.get("Schur complement approximation") == "cell Schur complement" ?
                            SchurApproximation::cell_schur_complement :
                            SchurApproximation::weighted_mass;
    amg_smoother_sweeps = prm.get_integer("AMG smoother sweeps");
    amg_threshold       = prm.get_double("AMG aggregation threshold");
    augmentation_text   = prm.get("Augmented Lagrangian");
    inner_budget_text   = prm.get("Maximum inner iterations");
    stagnation_window   = prm.get_integer("Stagnation iterations");
    reuse_matrix        = prm.get_bool("Reuse unchanged matrix");
    prm.leave_subsection();
  }
} // namespace strata::Stokes
