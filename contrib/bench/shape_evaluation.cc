// Shape functions at particles: Strata's FE::VelocityShapes and FE::PressureShapes
// against deal.II's FEPointEvaluation and FEValues, and the cost of
// Mapping::transform_points_real_to_unit_cell (doc/architecture.md, "Choices and
// why", has the numbers and the decision; Strata's own inverse map,
// VelocityShapes::reference_point, was measured here until the particle path moved
// to the library and it was removed).
//
// For 2D and 3D, Q1-P0 and Q2-P1disc, on a mesh of boxes and on the same mesh with
// its interior vertices moved at random (MappingQ1, as the Simulator uses), with
// random points in every cell, it measures
//   unit    the unit-cell coordinates of the particles' positions:
//           transform_points_real_to_unit_cell per cell (library only);
//   eval    from the unit points, u and grad u at every point (particle advection,
//           tracers): VelocityShapes::reinit + sums over its shape functions /
//           FEPointEvaluation<dim, dim>::reinit + evaluate + get_value + get_gradient;
//   shapes  what StokesAssembler needs for a cell matrix at the points: every velocity
//           shape value and physical gradient, det J, and the pressure shape values:
//           VelocityShapes::reinit + PressureShapes::reinit / an FEValues on a
//           Quadrature of the cell's points (a new one per cell, since the points
//           differ from cell to cell; FEPointEvaluation of deal.II 9.4 gives only
//           the values of a field, not of every shape function).
// Before timing, it checks that both give the same numbers (1e-12).
//
// Build and run (the target is not built by default):
//   cmake -S . -B build -DSTRATA_BENCHMARKS=ON
//   cmake --build build --target bench_shape_evaluation
//   build/contrib/bench/bench_shape_evaluation            # best of 5, ns per point
//   valgrind --tool=callgrind --callgrind-out-file=cg.out
//   build/contrib/bench/bench_shape_evaluation --once
// With --once every kernel runs once over the mesh, and under callgrind each pass is
// dumped as a profile part of its own (cg.out.1, cg.out.2, ...) named
// "<dim>D-Q<degree>-<mesh>-<what>-<ours|library> points=<n>": its "summary:" line,
// divided by n, is the instructions per point:
//   grep -h "^desc: Trigger\|^summary" cg.out.*

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_dgp.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/matrix_free/fe_point_evaluation.h>
#include <functional>
#include <random>
#include <strata/fe/pressure_shapes.h>
#include <strata/fe/velocity_shapes.h>
#include <string>
#include <valgrind/callgrind.h>
#include <vector>

using namespace dealii;

namespace
{
  template <int dim>
  using Points = std::vector<std::vector<Point<dim>>>;

  /** The mesh, element, particles and cell DoF values of one case. */
  template <int dim>
  struct Case
  {
    Case(const unsigned int degree,
         const bool         distorted,
         const unsigned int n_cells,
         const unsigned int n_points)
        : fe(FE_Q<dim>(degree), dim, FE_DGP<dim>(degree - 1), 1)
    {
      GridGenerator::subdivided_hyper_cube(tria, n_cells);
      if (distorted)
        GridTools::distort_random(0.25, tria, true, 21);
      std::mt19937                           random(7);
      std::uniform_real_distribution<double> coordinate(0.02, 0.98), value(-1, 1);
      for (const auto &cell : tria.active_cell_iterators())
      {
        cells.push_back(cell);
        std::vector<Point<dim>> xi(n_points), x(n_points);
        for (unsigned int q = 0; q < n_points; ++q)
        {
          for (unsigned int d = 0; d < dim; ++d)
            xi[q][d] = coordinate(random);
          x[q] = mapping.transform_unit_to_real_cell(cell, xi[q]);
        }
        unit.push_back(xi);
        real.push_back(x);
        std::vector<double> v(fe.n_dofs_per_cell());
        for (double &entry : v)
          entry = value(random);
        dof_values.push_back(v);
        total_points += n_points;
      }
    }

    Triangulation<dim>                                      tria;
    FESystem<dim>                                           fe;
    MappingQ1<dim>                                          mapping;
    std::vector<typename Triangulation<dim>::cell_iterator> cells;
    Points<dim>                                             unit, real;
    std::vector<std::vector<double>>                        dof_values;
    unsigned int                                            total_points = 0;
  };

  volatile double sink = 0;

  // The kernels: one pass over the mesh each. The template arguments only make the
  // name of every case distinct in callgrind's output.

  template <int dim, int degree, bool distorted>
  __attribute__((noinline)) double
  kernel_unit_library(const Case<dim> &c, Points<dim> &out)
  {
    double sum = 0;
    for (unsigned int k = 0; k < c.cells.size(); ++k)
    {
      c.mapping.transform_points_real_to_unit_cell(c.cells[k],
                                                   make_array_view(c.real[k]),
                                                   make_array_view(out[k]));
      sum += out[k][0][0];
    }
    return sum;
  }

  template <int dim, int degree, bool distorted>
  __attribute__((noinline)) double
  kernel_eval_ours(const Case<dim>                 &c,
                   strata::FE::VelocityShapes<dim> &shapes,
                   std::vector<Tensor<1, dim>>     *u,
                   std::vector<Tensor<2, dim>>     *grad_u)
  {
    double sum = 0;
    for (unsigned int k = 0; k < c.cells.size(); ++k)
    {
      shapes.reinit(c.cells[k], c.unit[k]);
      for (unsigned int q = 0; q < c.unit[k].size(); ++q)
      {
        Tensor<1, dim> v;
        for (const auto &dof : shapes.dofs())
          v[dof.component] += c.dof_values[k][dof.system_index] * shapes.value(dof.scalar, q);
        const auto g = shapes.velocity_gradient(q, c.dof_values[k]);
        sum += v[0] + g[0][dim - 1];
        if (u)
        {
          u->push_back(v);
          grad_u->push_back(g);
        }
      }
    }
    return sum;
  }

  template <int dim, int degree, bool distorted>
  __attribute__((noinline)) double
  kernel_eval_library(const Case<dim>             &c,
                      FEPointEvaluation<dim, dim> &evaluator,
                      std::vector<Tensor<1, dim>> *u,
                      std::vector<Tensor<2, dim>> *grad_u)
  {
    double sum = 0;
    for (unsigned int k = 0; k < c.cells.size(); ++k)
    {
      evaluator.reinit(c.cells[k], make_array_view(c.unit[k]));
      evaluator.evaluate(make_array_view(c.dof_values[k]),
                         EvaluationFlags::values | EvaluationFlags::gradients);
      for (unsigned int q = 0; q < c.unit[k].size(); ++q)
      {
        const auto v = evaluator.get_value(q);
        const auto g = evaluator.get_gradient(q);
        sum += v[0] + g[0][dim - 1];
        if (u)
        {
          u->push_back(v);
          grad_u->push_back(g);
        }
      }
    }
    return sum;
  }

  /** One cell's shape data as the assembly reads it, for the comparison. */
  template <int dim>
  struct ShapeData
  {
    std::vector<double>         values, det, pressure;
    std::vector<Tensor<1, dim>> gradients;
  };

  template <int dim, int degree, bool distorted>
  __attribute__((noinline)) double
  kernel_shapes_ours(const Case<dim>                 &c,
                     strata::FE::VelocityShapes<dim> &shapes,
                     strata::FE::PressureShapes<dim> &pressure,
                     ShapeData<dim>                  *out)
  {
    double sum = 0;
    for (unsigned int k = 0; k < c.cells.size(); ++k)
    {
      shapes.reinit(c.cells[k], c.unit[k]);
      pressure.reinit(c.unit[k]);
      for (unsigned int q = 0; q < c.unit[k].size(); ++q)
      {
        sum += shapes.jacobian_determinant(q) + pressure.pressure(q, c.dof_values[k]);
        for (const auto &dof : shapes.dofs())
          sum += shapes.value(dof.scalar, q) + shapes.gradient(dof.scalar, q)[dim - 1];
        if (out)
        {
          out->det.push_back(shapes.jacobian_determinant(q));
          out->pressure.push_back(pressure.pressure(q, c.dof_values[k]));
          for (const auto &dof : shapes.dofs())
          {
            out->values.push_back(shapes.value(dof.scalar, q));
            out->gradients.push_back(shapes.gradient(dof.scalar, q));
          }
        }
      }
    }
    return sum;
  }

  template <int dim, int degree, bool distorted>
  __attribute__((noinline)) double
  kernel_shapes_library(const Case<dim>                 &c,
                        const std::vector<unsigned int> &velocity_dofs,
                        const std::vector<unsigned int> &pressure_dofs,
                        ShapeData<dim>                  *out)
  {
    double sum = 0;
    for (unsigned int k = 0; k < c.cells.size(); ++k)
    {
      const unsigned int n = c.unit[k].size();
      FEValues<dim>      fe_values(c.mapping,
                              c.fe,
                              Quadrature<dim>(c.unit[k], std::vector<double>(n, 1.)),
                              update_values | update_gradients | update_JxW_values);
      fe_values.reinit(c.cells[k]);
      for (unsigned int q = 0; q < n; ++q)
      {
        double p = 0;
        for (const unsigned int i : pressure_dofs)
          p += c.dof_values[k][i] * fe_values.shape_value(i, q);
        sum += fe_values.JxW(q) + p;
        for (const unsigned int i : velocity_dofs)
          sum += fe_values.shape_value(i, q) + fe_values.shape_grad(i, q)[dim - 1];
        if (out)
        {
          out->det.push_back(fe_values.JxW(q));
          out->pressure.push_back(p);
          for (const unsigned int i : velocity_dofs)
          {
            out->values.push_back(fe_values.shape_value(i, q));
            out->gradients.push_back(fe_values.shape_grad(i, q));
          }
        }
      }
    }
    return sum;
  }

  template <typename T>
  double
  max_difference(const std::vector<T> &a, const std::vector<T> &b)
  {
    AssertThrow(a.size() == b.size(), ExcInternalError());
    double worst = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      worst = std::max(worst, static_cast<double>((a[i] - b[i]).norm()));
    return worst;
  }

  double
  max_difference(const std::vector<double> &a, const std::vector<double> &b)
  {
    AssertThrow(a.size() == b.size(), ExcInternalError());
    double worst = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
  }

  /** Best of @p repetitions wall-clock times of @p inner passes, per point. */
  double
  best_ns(const std::function<double()> &pass,
          const unsigned int             repetitions,
          const unsigned int             inner,
          const unsigned int             points)
  {
    double best = 1e300;
    for (unsigned int r = 0; r < repetitions; ++r)
    {
      const auto start = std::chrono::steady_clock::now();
      for (unsigned int i = 0; i < inner; ++i)
        sink = sink + pass();
      const std::chrono::duration<double, std::nano> t = std::chrono::steady_clock::now() - start;
      best                                             = std::min(best, t.count() / inner / points);
    }
    return best;
  }

  /**
   * Under callgrind (--once): one pass, its instructions dumped as a profile part named
   * @p label (CALLGRIND_DUMP_STATS_AT; the part's "summary:" line is the count).
   */
  void
  count(const std::string &label, const std::function<double()> &pass)
  {
    CALLGRIND_ZERO_STATS;
    sink = sink + pass();
    CALLGRIND_DUMP_STATS_AT(label.c_str());
  }

  int failures = 0;

  void
  check(const char *what, const double difference, const double scale)
  {
    const bool ok = difference <= 1e-12 * std::max(1., scale);
    std::printf("#   check %-28s max difference %.2e %s\n", what, difference, ok ? "ok" : "FAIL");
    if (!ok)
      ++failures;
  }

  template <int dim, int degree, bool distorted>
  void
  run(const bool once, const unsigned int n_cells, const unsigned int n_points)
  {
    Case<dim> c(degree, distorted, n_cells, n_points);
    std::printf("# %dD Q%d, %s mesh, %u cells, %u points per cell, %u points\n",
                dim,
                degree,
                distorted ? "distorted" : "box",
                static_cast<unsigned int>(c.cells.size()),
                n_points,
                c.total_points);

    strata::FE::VelocityShapes<dim> shapes(c.fe);
    strata::FE::PressureShapes<dim> pressure(c.fe);
    FEPointEvaluation<dim, dim>     evaluator(c.mapping, c.fe, update_values | update_gradients);
    std::vector<unsigned int>       velocity_dofs, pressure_dofs;
    for (const auto &dof : shapes.dofs())
      velocity_dofs.push_back(dof.system_index);
    for (unsigned int i = 0; i < c.fe.n_dofs_per_cell(); ++i)
      if (c.fe.system_to_component_index(i).first == dim)
        pressure_dofs.push_back(i);

    // Same numbers?
    Points<dim> xi_library = c.unit;
    kernel_unit_library<dim, degree, distorted>(c, xi_library);
    std::vector<Point<dim>> b, exact;
    for (unsigned int k = 0; k < c.cells.size(); ++k)
      for (unsigned int q = 0; q < n_points; ++q)
      {
        b.push_back(xi_library[k][q]);
        exact.push_back(c.unit[k][q]);
      }
    check("unit points: library - exact", max_difference(b, exact), 1);
    {
      std::vector<Tensor<1, dim>> u0, u1;
      std::vector<Tensor<2, dim>> g0, g1;
      kernel_eval_ours<dim, degree, distorted>(c, shapes, &u0, &g0);
      kernel_eval_library<dim, degree, distorted>(c, evaluator, &u1, &g1);
      check("u", max_difference(u0, u1), 1);
      check("grad u", max_difference(g0, g1), n_cells);
    }
    {
      ShapeData<dim> s0, s1;
      kernel_shapes_ours<dim, degree, distorted>(c, shapes, pressure, &s0);
      kernel_shapes_library<dim, degree, distorted>(c, velocity_dofs, pressure_dofs, &s1);
      check("shape values", max_difference(s0.values, s1.values), 1);
      check("shape gradients", max_difference(s0.gradients, s1.gradients), n_cells);
      check("det J", max_difference(s0.det, s1.det), std::pow(1. / n_cells, dim));
      check("pressure", max_difference(s0.pressure, s1.pressure), 1);
    }
    const unsigned int repetitions = 5, inner = std::max(1u, 200000u / c.total_points);
    const std::string  name = std::to_string(dim) + "D-Q" + std::to_string(degree) + "-" +
                             (distorted ? "distorted" : "box") + "-";
    const auto time = [&](const std::string &what, const std::function<double()> &pass)
    {
      if (once)
      {
        count(name + what + " points=" + std::to_string(c.total_points), pass);
        return 0.;
      }
      return best_ns(pass, repetitions, inner, c.total_points);
    };
    const double unit_library =
      time("unit-library",
           [&] { return kernel_unit_library<dim, degree, distorted>(c, xi_library); });
    const double eval_ours =
      time("eval-ours",
           [&] { return kernel_eval_ours<dim, degree, distorted>(c, shapes, nullptr, nullptr); });
    const double eval_library =
      time("eval-library",
           [&]
           { return kernel_eval_library<dim, degree, distorted>(c, evaluator, nullptr, nullptr); });
    const double shapes_ours =
      time("shapes-ours",
           [&]
           { return kernel_shapes_ours<dim, degree, distorted>(c, shapes, pressure, nullptr); });
    const double shapes_library =
      time("shapes-library",
           [&]
           {
             return kernel_shapes_library<dim, degree, distorted>(c,
                                                                  velocity_dofs,
                                                                  pressure_dofs,
                                                                  nullptr);
           });
    if (once)
      return;
    const char *mesh = distorted ? "distorted" : "box";
    std::printf("%dD Q%d %-9s unit         - %8.1f      -\n", dim, degree, mesh, unit_library);
    std::printf("%dD Q%d %-9s eval    %8.1f %8.1f %6.2f\n",
                dim,
                degree,
                mesh,
                eval_ours,
                eval_library,
                eval_library / eval_ours);
    std::printf("%dD Q%d %-9s shapes  %8.1f %8.1f %6.2f\n",
                dim,
                degree,
                mesh,
                shapes_ours,
                shapes_library,
                shapes_library / shapes_ours);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool                             once      = false;
  unsigned int                     points_3d = 27;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--once") == 0)
      once = true;
    else if (std::strcmp(argv[i], "--points-3d") == 0 && i + 1 < argc)
      points_3d = std::atoi(argv[++i]);
  std::printf("# ns per point, best of 5: case, what, ours, library, library/ours\n");
  run<2, 1, false>(once, 16, 16);
  run<2, 1, true>(once, 16, 16);
  run<2, 2, false>(once, 16, 16);
  run<2, 2, true>(once, 16, 16);
  run<3, 1, false>(once, 8, points_3d);
  run<3, 1, true>(once, 8, points_3d);
  run<3, 2, false>(once, 8, points_3d);
  run<3, 2, true>(once, 8, points_3d);
  return failures == 0 ? 0 : 1;
}
