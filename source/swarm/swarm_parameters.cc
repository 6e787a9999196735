#include <algorithm>
#include <cmath>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/fe/cell_polynomial_fit.h>
#include <strata/swarm/fill_donor.h>
#include <strata/swarm/swarm_parameters.h>

namespace strata::Swarm
{
  void
  SwarmParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Particles");
    prm.declare_entry("Particles per cell",
                      "0",
                      Integer(0, 10000),
                      "Particles generated in each cell at the start. They carry the "
                      "material and its history and are the integration points of the "
                      "viscous block and the body force. 0: no particles; the material is "
                      "evaluated at Gauss points from the layout and does not move. A "
                      "regular layout needs n^dim (4, 9, 16, 25, ... in 2D; 8, 27, 64 in 3D).");
    prm.declare_entry("Initial layout",
                      "regular",
                      Selection("regular|random"),
                      "regular: an n^dim grid in each cell; random: uniform "
                      "in each cell, reproducible from 'Random seed' and "
                      "independent of the number of MPI ranks.");
    prm.declare_entry("Random seed", "1", Integer(0), "Seed of the random layout.");
    prm.declare_entry(
      "Weights",
      "automatic",
      Selection("automatic|fixed|constant|linear|quadratic|bilinear|bicubic|reduced-bicubic|gauss"),
      "Integration weights of the particles of a cell, all w >= 0. fixed: "
      "the initial local volume, kept (mass conserving); constant: rescaled "
      "to sum to the cell volume; linear: volume and first moments exact "
      "(the paper's scheme); quadratic: also the second moments; bilinear: "
      "every monomial of Q1 exact (1, x, y, xy; 8 in 3D); bicubic: every "
      "monomial of Q3 exact (16 in 2D, 64 in 3D); reduced-bicubic: the "
      "monomials of Q3 that Q2 elements need (13 in 2D, 51 in 3D); gauss: "
      "Gauss points with the material of the nearest particle. automatic: "
      "bilinear for Q1-P0; for Q2-P1disc bilinear with the coefficient "
      "reconstruction (and reduced-bicubic in cells of more than one "
      "material), reduced-bicubic without it: the cheapest schemes that keep "
      "the elements' optimal rates and an exact hydrostatic balance "
      "(doc/particles.md).");
    prm.declare_entry("Coefficient reconstruction",
                      "automatic",
                      Selection("automatic|none|linear|quadratic"),
                      "automatic: quadratic for Q2-P1disc when 'Weights' is automatic too "
                      "and the nonlinear scheme is picard (Newton's tangent is assembled at "
                      "the particles alone), none otherwise. "
                      "none: the particles integrate the viscous block and the body force "
                      "alone. linear, quadratic: in each cell the viscosity (its logarithm), "
                      "the body force and the stored stress at the particles are fitted by a "
                      "polynomial of that total degree in the least-squares sense; the fit is "
                      "integrated at the Gauss points and the particles, with their weights, "
                      "integrate only what the fit misses (doc/method.md section 3.6). The "
                      "moments the weights need then no longer depend on the element: with "
                      "quadratic and bilinear weights, Q2-P1disc keeps its optimal rates with "
                      "far fewer particles. In a cell whose viscosity the fit misses by more "
                      "than 10% at some particle (a material interface), the viscous block "
                      "is integrated by the particles alone, and cells whose particles "
                      "carry more than one material fit the element's moments "
                      "(reduced-bicubic for Q2-P1disc).");
    prm.declare_entry("Minimum particles per cell",
                      "0",
                      Integer(0),
                      "After every move, cells with fewer particles are "
                      "filled at well-spread positions; cells whose "
                      "particles the weights cannot integrate get more. 0: "
                      "automatic, half of 'Particles per cell' but at least "
                      "the number of moments of the weight scheme (dim + 1 "
                      "for linear, 2^dim for bilinear, 13 or 51 for "
                      "reduced-bicubic, 4^dim for bicubic).");
    prm.declare_entry("Maximum particles per cell",
                      "0",
                      Integer(0),
                      "Cells with more particles lose the most crowded ones "
                      "(their weight goes to the nearest neighbour). 0: "
                      "automatic: for bicubic and reduced-bicubic weights 1.5 "
                      "times 'Particles per cell' (rounded up), which bounds "
                      "the particles added to cells those weights cannot "
                      "integrate; for the other schemes four times; with a "
                      "coefficient reconstruction 1.5 times for cells of one "
                      "material and, for cells of mixed materials, the larger of that "
                      "and twice the moments they fit.");
    prm.declare_entry("Fill voters",
                      "1",
                      Integer(1, max_fill_voters),
                      "A particle added by the population control copies the "
                      "properties of a particle near it: with 1 the nearest (the "
                      "material field the particles describe is kept, features one "
                      "particle thin included); with k > 1, of the material most of "
                      "the k nearest carry, the nearest (a stray particle is not "
                      "copied, and cells of mixed materials stay fewer, but a feature "
                      "thinner than the particles' spacing is eroded: doc/particles.md, "
                      "section 3D).");
    prm.declare_entry("Split stretch",
                      "0",
                      Double(0),
                      "Split a particle in two along its direction of largest stretch when "
                      "the principal stretch of its local volume exceeds this value "
                      "(e.g. 2), copying its history and sharing its weight. Needs the "
                      "deformation gradient on every particle (dim^2 numbers). 0: off.");
    prm.declare_entry("Advection scheme",
                      "RK2",
                      Selection("Euler|RK2|RK4"),
                      "Time integration of particle paths; the velocity is "
                      "evaluated from the finite element solution at every "
                      "stage, wherever the stage point lies. RK2 is the "
                      "midpoint rule.");
    prm.declare_entry("Advection velocity",
                      "start of step",
                      Selection("start of step|extrapolated"),
                      "The velocity the stages of a step see. 'start of step': the "
                      "step's solution, held fixed (the paper's explicit coupling, "
                      "first order in time however high the scheme). 'extrapolated': "
                      "a stage at time t_n + h sees u_n + h (u_n - u_(n-1)) / dt_(n-1), "
                      "from the last two solves, which makes RK2 and RK4 second order "
                      "in time at no extra solve (doc/method.md section 4). The first "
                      "step uses the start of step.");
    prm.declare_entry("Repartition interval",
                      "10",
                      Integer(0),
                      "Every this many steps the mesh is repartitioned so "
                      "that every rank has a similar share of cells and "
                      "particles. 0: never.");
    prm.declare_entry("Particle cost",
                      "0.05",
                      Double(0),
                      "The work of one particle relative to one cell, for "
                      "load balancing (dimensionless).");
    prm.declare_entry("Measure floor",
                      "false",
                      Bool(),
                      "A benchmark aid: before every move, time on a copy of the "
                      "particles a plain forward Euler step with deal.II's "
                      "FEPointEvaluation and deal.II's sort into cells, the least "
                      "a code on deal.II spends per particle (statistics columns "
                      "particle_floor_euler_seconds and particle_floor_sort_seconds; "
                      "contrib/benchmark_particles.py). It costs about a step's "
                      "particle work and a copy of the particles; the run itself is "
                      "unchanged.");
    prm.leave_subsection();
  }

  void
  SwarmParameters::parse_parameters(dealii::ParameterHandler &prm,
                                    const Core::PrmReader    &reader,
                                    const FE::StokesElement   element,
                                    const unsigned int        dim,
                                    const bool                newton)
  {
    prm.enter_subsection("Particles");
    particles_per_cell = prm.get_integer("Particles per cell");
    layout = prm.get("Initial layout") == "random" ? InitialLayout::random : InitialLayout::regular;
    seed   = prm.get_integer("Random seed");
    const std::string w  = prm.get("Weights");
    const std::string cr = prm.get("Coefficient reconstruction");
    min_per_cell         = prm.get_integer("Minimum particles per cell");
    max_per_cell         = prm.get_integer("Maximum particles per cell");
    split_stretch        = prm.get_double("Split stretch");
    fill_voters          = prm.get_integer("Fill voters");
    const std::string a  = prm.get("Advection scheme");
    advection_velocity   = prm.get("Advection velocity") == "extrapolated" ?
                             AdvectionVelocity::extrapolated :
                             AdvectionVelocity::start_of_step;
    repartition_interval = prm.get_integer("Repartition interval");
    particle_cost        = prm.get_double("Particle cost");
    measure_floor        = prm.get_bool("Measure floor");
    prm.leave_subsection();

    // The reconstruction lets Q2-P1disc keep its optimal rates with
    // bilinear weights and few particles (doc/particles.md, coefficient
    // reconstruction); a weight scheme chosen by hand integrates alone.
    const bool automatic_fit =
      cr == "automatic" && w == "automatic" && element == FE::StokesElement::q2_p1disc && !newton;
    reconstruction_degree = cr == "quadratic" || automatic_fit ? 2 : cr == "linear" ? 1 : 0;
    advection             = a == "Euler" ? AdvectionScheme::euler :
                            a == "RK4"   ? AdvectionScheme::rk4 :
                                           AdvectionScheme::rk2;
    // The moments that Q_k elements need for their optimal rates and for
    // a hydrostatic balance to round-off (doc/method.md section 3;
    // doc/particles.md has the measurements).
    const WeightScheme element_weights =
      element == FE::StokesElement::q1_p0 ? WeightScheme::bilinear : WeightScheme::reduced_bicubic;
    weights = w != "automatic"          ? parse_weight_scheme(w) :
              reconstruction_degree > 0 ? WeightScheme::bilinear :
                                          element_weights;
    // With the reconstruction, cells with more than one material (where
    // the particles carry the interface alone) keep the element's moments.
    mixed_weights =
      reconstruction_degree > 0 && weights != WeightScheme::gauss &&
          required_particles(element_weights, dim) > required_particles(weights, dim) ?
        element_weights :
        weights;
    if (!enabled())
    {
      // Every other parameter of the subsection acts on particles only.
      std::vector<std::string> unused;
      for (const auto &path : reader.set_paths_under("Particles/"))
        if (path != "Particles/Particles per cell")
          unused.push_back(path);
      if (unused.empty())
        return;
      const std::string list = Core::quoted_list(unused);
      // 'Particles per cell = 0' written out (in a file, a resolved
      // parameters.prm or with --set) switches the particles off on
      // purpose, e.g. for a Gauss-point run to compare with: say what it
      // leaves unused. Left out, the options would silently do nothing.
      if (reader.is_set("Particles/Particles per cell"))
        reader.warn("Particles/Particles per cell",
                    "is 0: no particles, so " + list + " " + (unused.size() == 1 ? "has" : "have") +
                      " no effect");
      else
        Core::throw_input_error(reader,
                                unused.front(),
                                "acts on particles, but 'Particles/Particles per cell' is not "
                                "set (0: no particles), so " +
                                  list +
                                  " would have no effect; set 'Particles per cell' (e.g. 16) "
                                  "or remove " +
                                  (unused.size() == 1 ? "it" : "them"));
      return;
    }

    if (reconstruction_degree > 0 && weights == WeightScheme::gauss)
      Core::throw_input_error(reader,
                              "Particles/Coefficient reconstruction",
                              "is '" + cr +
                                "', but 'Weights = gauss' integrates at Gauss points "
                                "already; choose a particle weight scheme (e.g. bilinear) or "
                                "'Coefficient reconstruction = none'");

    if (layout == InitialLayout::regular)
    {
      const auto n = static_cast<unsigned int>(std::round(std::pow(particles_per_cell, 1. / dim)));
      if (std::pow(n, dim) != particles_per_cell)
      {
        const auto lo = static_cast<unsigned int>(std::pow(n, dim));
        const auto hi = static_cast<unsigned int>(std::pow(n + 1, dim));
        Core::throw_input_error(reader,
                                "Particles/Particles per cell",
                                "is " + std::to_string(particles_per_cell) +
                                  ", but a regular layout in " + std::to_string(dim) +
                                  "D needs n^" + std::to_string(dim) + " particles (e.g. " +
                                  std::to_string(lo == particles_per_cell ? hi : lo) + " or " +
                                  std::to_string(hi) + "); or set 'Initial layout = random'");
      }
    }

    // The reconstruction's least-squares fit needs two more particles than
    // coefficients (FE::CellPolynomialFit::reinit).
    const unsigned int fit_needed =
      reconstruction_degree == 0 ?
        0 :
        (dim == 2 ? FE::CellPolynomialFit<2>::n_coefficients(reconstruction_degree) :
                    FE::CellPolynomialFit<3>::n_coefficients(reconstruction_degree)) +
          2;
    const unsigned int needed = std::max(required_particles(weights, dim), fit_needed);
    if (min_per_cell == 0)
      min_per_cell = std::max(needed, (particles_per_cell + 1) / 2);
    else if (min_per_cell < needed)
      Core::throw_input_error(reader,
                              "Particles/Minimum particles per cell",
                              "is " + std::to_string(min_per_cell) + ", but '" +
                                to_string(weights) + "' weights" +
                                (fit_needed > 0 ? " and the coefficient reconstruction" : "") +
                                " need at least " + std::to_string(needed) +
                                " particles per cell in " + std::to_string(dim) + "D");
    if (particles_per_cell < needed)
      Core::throw_input_error(reader,
                              "Particles/Particles per cell",
                              "is " + std::to_string(particles_per_cell) + ", but '" +
                                to_string(weights) + "' weights" +
                                (fit_needed > 0 ? " and the coefficient reconstruction" : "") +
                                " need at least " + std::to_string(needed) + " in " +
                                std::to_string(dim) + "D");
    // The Q3 schemes' cells often need particles added before their
    // weights are feasible; a bound close to the initial count keeps those
    // from accumulating (doc/particles.md, population control). The other
    // schemes rarely add and keep a wide band, so less is thinned.
    const bool q3_moments =
      weights == WeightScheme::bicubic || weights == WeightScheme::reduced_bicubic;
    // With the reconstruction, the cells of one material need few
    // particles, those of mixed materials the element's moments: the
    // former keep a band like the Q3 schemes', so that particles added
    // while a cell was mixed are thinned once it is not; the latter keep
    // up to twice the element's moments (random points are feasible for M
    // moments from about 1.5 M in 2D, 1.85 M in 3D; doc/particles.md,
    // coefficient reconstruction), at least the band of the others.
    const bool mixed_differ = mixed_weights != weights;
    max_per_mixed_cell      = max_per_cell != 0 ? max_per_cell :
                                                  std::max({min_per_cell + 1,
                                                            (3 * particles_per_cell + 1) / 2,
                                                            2 * required_particles(mixed_weights, dim)});
    if (max_per_cell == 0)
      max_per_cell = q3_moments || mixed_differ ?
                       std::max(min_per_cell + 1, (3 * particles_per_cell + 1) / 2) :
                       4 * particles_per_cell;
    if (max_per_cell < min_per_cell + 1)
      Core::throw_input_error(reader,
                              "Particles/Maximum particles per cell",
                              "must exceed the minimum (" + std::to_string(min_per_cell) + ")");
    if (split_stretch != 0 && split_stretch <= 1)
      Core::throw_input_error(reader,
                              "Particles/Split stretch",
                              "must be larger than 1 (a stretch), or 0 for no "
                              "splitting");
  }
} // namespace strata::Swarm
