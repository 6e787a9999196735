// Particle integration weights: sums, exactness for polynomials on a
// distorted (non-affine) cell, w >= 0, the infeasible cases, and the cost.

#include "check.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <random>
#include <strata/swarm/particle_points.h>
#include <strata/swarm/particle_set.h>
#include <strata/swarm/weight_fitting.h>

using namespace strata;
using namespace strata::test;

namespace
{
  /** Exact integral of f over the cell (Gauss, exact for these degrees). */
  template <typename F>
  double
  integral(const dealii::Triangulation<2>::active_cell_iterator &cell,
           const dealii::Mapping<2>                             &mapping,
           const F                                              &f)
  {
    const dealii::QGauss<2> q(6);
    double                  sum = 0;
    for (unsigned int i = 0; i < q.size(); ++i)
    {
      const auto x = mapping.transform_unit_to_real_cell(cell, q.point(i));
      // det J of the bilinear map from the vertices.
      const auto   v = [&](unsigned int k) { return cell->vertex(k); };
      const double s = q.point(i)[0], t = q.point(i)[1];
      const auto   dx = (1 - t) * (v(1) - v(0)) + t * (v(3) - v(2));
      const auto   dy = (1 - s) * (v(2) - v(0)) + s * (v(3) - v(1));
      sum += q.weight(i) * std::abs(dx[0] * dy[1] - dx[1] * dy[0]) * f(x);
    }
    return sum;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  // A single distorted quadrilateral.
  dealii::parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
  dealii::GridGenerator::general_cell(tria,
                                      {dealii::Point<2>(0, 0),
                                       dealii::Point<2>(1, 0.1),
                                       dealii::Point<2>(0.2, 1.1),
                                       dealii::Point<2>(1.3, 1.4)});
  const dealii::MappingQ1<2> mapping;
  const auto                 cell = tria.begin_active();

  // The moments Q2 needs (doc/method.md section 3): in 2D x^a y^b with
  // a, b <= 3 and a + b <= 4; in 3D Q2 and, with one exponent 3, the other
  // two not both 2.
  {
    const auto two      = Swarm::moment_exponents<2>(Swarm::WeightScheme::reduced_bicubic);
    bool       as_in_2d = two.size() == 13;
    for (const auto &a : two)
      as_in_2d = as_in_2d && a[0] <= 3 && a[1] <= 3 && a[0] + a[1] <= 4;
    check_true("reduced-bicubic: the 13 monomials of Q3 with total degree <= 4 in 2D", as_in_2d);
    const auto three    = Swarm::moment_exponents<3>(Swarm::WeightScheme::reduced_bicubic);
    bool       as_in_3d = three.size() == 51;
    for (const auto &a : three)
    {
      const unsigned int n3 = (a[0] == 3) + (a[1] == 3) + (a[2] == 3);
      const unsigned int n2 = (a[0] == 2) + (a[1] == 2) + (a[2] == 2);
      as_in_3d =
        as_in_3d && a[0] <= 3 && a[1] <= 3 && a[2] <= 3 && n3 <= 1 && !(n3 == 1 && n2 == 2);
    }
    check_true("reduced-bicubic: 51 monomials in 3D", as_in_3d);
    check_near("reduced-bicubic needs 13 particles in 2D",
               Swarm::required_particles(Swarm::WeightScheme::reduced_bicubic, 2),
               13,
               0);
  }

  for (const auto scheme : {Swarm::WeightScheme::linear,
                            Swarm::WeightScheme::quadratic,
                            Swarm::WeightScheme::bicubic,
                            Swarm::WeightScheme::reduced_bicubic})
  {
    const std::string tag = " (" + Swarm::to_string(scheme) + ")";
    const bool        tensor3 =
      scheme == Swarm::WeightScheme::bicubic || scheme == Swarm::WeightScheme::reduced_bicubic;
    Swarm::SwarmParameters parameters;
    parameters.particles_per_cell = tensor3 ? 36 : 16;
    // Random for the low-order schemes; the moments of Q3 need the
    // particles spread over the whole cell, as population control ensures
    // in a run.
    parameters.layout    = tensor3 ? Swarm::InitialLayout::regular : Swarm::InitialLayout::random;
    parameters.weights   = scheme;
    parameters.advection = Swarm::AdvectionScheme::euler;
    Swarm::ParticleSet<2> swarm(tria,
                                mapping,
                                parameters,
                                Swarm::make_property_layout(parameters, 2));
    swarm.generate([](const dealii::Point<2> &) { return 0u; });
    // Uneven reference weights, as after some deformation.
    std::mt19937 random(3);
    for (auto &p : swarm.handler())
      p.get_properties()[swarm.layout().reference_weight.first] *=
        0.5 + std::uniform_real_distribution<double>(0, 1)(random);

    Swarm::ParticlePoints<2> points(
      swarm,
      scheme,
      2,
      [](const auto &) { return 0u; },
      scheme);
    FE::CellIntegrationPoints<2> cell_points;
    // Reading before fitting is refused (fitting and reading are separate).
    bool refused = false;
    try
    {
      points.fill(cell, cell_points);
    }
    catch (const dealii::ExceptionBase &)
    {
      refused = true;
    }
    check_true("fill() before fit_all() is refused" + tag, refused);
    points.fit_all();
    points.fill(cell, cell_points);

    const auto sum = [&](const auto &f)
    {
      double s = 0;
      for (unsigned int q = 0; q < cell_points.size(); ++q)
        s += cell_points.JxW[q] * f(cell_points.position[q]);
      return s;
    };
    const auto one    = [](const dealii::Point<2> &) { return 1.; };
    const auto linear = [](const dealii::Point<2> &x) { return 0.7 - 1.3 * x[0] + 2.1 * x[1]; };
    const auto quad   = [](const dealii::Point<2> &x)
    { return 0.4 + x[0] * x[0] - 0.8 * x[0] * x[1] + 1.7 * x[1] * x[1]; };
    check_relative("sum of weights = cell volume" + tag, sum(one), cell->measure(), 1e-13);
    check_relative("a linear function is integrated exactly" + tag,
                   sum(linear),
                   integral(cell, mapping, linear),
                   1e-12);
    if (scheme != Swarm::WeightScheme::linear)
      check_relative("a quadratic function is integrated exactly" + tag,
                     sum(quad),
                     integral(cell, mapping, quad),
                     1e-12);
    // Q3 tensor monomials on the distorted cell: degree 7 per direction
    // in reference coordinates with det J.
    const auto cubic = [](const dealii::Point<2> &x)
    {
      return 0.3 + x[0] * x[0] * x[0] * x[1] * x[1] * x[1] - 0.6 * x[0] * x[1] * x[1] * x[1] +
             0.9 * x[0] * x[0] * x[0];
    };
    if (scheme == Swarm::WeightScheme::bicubic)
      check_relative("a Q3 function is integrated exactly" + tag,
                     sum(cubic),
                     integral(cell, mapping, cubic),
                     1e-11);
    // What Q2 needs: Q2 and x^3 y, x y^3 (total degree <= 4).
    const auto needed = [](const dealii::Point<2> &x)
    {
      return 0.3 + x[0] * x[0] * x[1] * x[1] - 0.6 * x[0] * x[1] * x[1] * x[1] +
             0.9 * x[0] * x[0] * x[0] * x[1] + 0.2 * x[1] * x[1] * x[1];
    };
    if (tensor3)
      check_relative("x^a y^b with a, b <= 3, a + b <= 4 is integrated exactly" + tag,
                     sum(needed),
                     integral(cell, mapping, needed),
                     1e-11);
    double min_w = 1;
    for (const double w : cell_points.JxW)
      min_w = std::min(min_w, w);
    check_true("all weights non-negative" + tag, min_w >= 0);
    check_near("no inexact cell" + tag, points.n_inexact_cells(), 0, 0);
  }

  // A cell without particles is integrated with Gauss points and reported.
  {
    Swarm::SwarmParameters parameters;
    parameters.particles_per_cell = 4;
    parameters.advection          = Swarm::AdvectionScheme::euler;
    Swarm::ParticleSet<2> swarm(tria,
                                mapping,
                                parameters,
                                Swarm::make_property_layout(parameters, 2));
    swarm.generate([](const dealii::Point<2> &) { return 1u; });
    swarm.handler().clear_particles();
    Swarm::ParticlePoints<2> points(
      swarm,
      Swarm::WeightScheme::bilinear,
      2,
      [](const auto &) { return 0u; },
      Swarm::WeightScheme::bilinear);
    FE::CellIntegrationPoints<2> cell_points;
    points.fit_all();
    points.fill(cell, cell_points);
    double sum = 0;
    for (const double w : cell_points.JxW)
      sum += w;
    check_near("empty cell: reported", points.fallback_cells().size(), 1, 0);
    check_near("empty cell: 2 x 2 Gauss points", cell_points.size(), 4, 0);
    check_relative("empty cell: Gauss weights sum to the volume", sum, cell->measure(), 1e-13);
    check_near("empty cell: material from the layout", cell_points.material[0], 0, 0);
  }

  // Infeasible constraints: particles in one corner, or too few of them.
  {
    const auto                exponents = Swarm::moment_exponents<2>(Swarm::WeightScheme::linear);
    const std::vector<double> targets{1., 0., 0.}; // centred unit cell
    std::vector<dealii::Point<2>> corner;
    for (unsigned int i = 0; i < 9; ++i)
      corner.emplace_back(-0.5 + 0.05 * (i % 3), -0.5 + 0.05 * (i / 3));
    std::vector<double> w0(corner.size(), 1. / corner.size()), w;
    const bool          exact = Swarm::fit_weights<2>(corner, w0, exponents, targets, w);
    double              sum = 0, min_w = 1;
    for (const double v : w)
    {
      sum += v;
      min_w = std::min(min_w, v);
    }
    check_true("clustered particles: reported as inexact", !exact);
    check_relative("clustered particles: the volume is still exact", sum, 1., 1e-14);
    check_true("clustered particles: weights non-negative", min_w >= 0);

    std::vector<dealii::Point<2>> two{dealii::Point<2>(-0.2, 0.1), dealii::Point<2>(0.3, 0.2)};
    std::vector<double>           w2(2, 0.5);
    check_true("two particles cannot meet three moments",
               !Swarm::fit_weights<2>(two, w2, exponents, targets, w));
    check_relative("two particles: volume exact", w[0] + w[1], 1., 1e-14);
  }

  // Cost of one fit: 25 particles, quadratic (printed, not asserted).
  {
    const auto exponents = Swarm::moment_exponents<2>(Swarm::WeightScheme::quadratic);
    std::vector<dealii::Point<2>> x;
    for (unsigned int i = 0; i < 25; ++i)
      x.emplace_back(-0.4 + 0.2 * (i % 5) + 0.01 * (i % 3), -0.4 + 0.2 * (i / 5));
    std::vector<double> w0(25, 1. / 25), w;
    // Means of 1, x, y, P2(x), xy, P2(y) over the centred unit square.
    const std::vector<double> targets{1., 0., 0., -0.375, 0., -0.375};
    dealii::Timer             timer;
    const unsigned int        n = 20000;
    for (unsigned int i = 0; i < n; ++i)
      Swarm::fit_weights<2>(x, w0, exponents, targets, w);
    std::printf("cost: %.2f microseconds per quadratic fit of 25 particles\n",
                1e6 * timer.wall_time() / n);
  }
  return summary();
}
