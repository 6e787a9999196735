// The particles' stage velocity in time (Swarm::StageVelocity, doc/method.md
// section 4): held fixed, every stage sees the step's solution; extrapolated,
// a stage h into the step sees u_n + h (u_n - u_{n-1}) / dt_prev, for every
// offset prepared, each distinct offset once.

#include "check.h"

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <strata/swarm/stage_velocity.h>

using namespace strata;
using namespace strata::test;
using Vector = dealii::TrilinosWrappers::MPI::BlockVector;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  // Two blocks (velocity and pressure, as in the Stokes solution).
  const unsigned int            n[2] = {6, 3};
  std::vector<dealii::IndexSet> owned;
  for (const unsigned int m : n)
    owned.push_back(dealii::complete_index_set(m));
  Vector now(owned, comm), previous(owned, comm);
  for (unsigned int b = 0; b < 2; ++b)
    for (unsigned int i = 0; i < n[b]; ++i)
    {
      now.block(b)[i]      = 1.0 + i + 10 * b;
      previous.block(b)[i] = 0.5 * i - b;
    }
  now.compress(dealii::VectorOperation::insert);
  previous.compress(dealii::VectorOperation::insert);
  Vector ghosted(owned, owned, comm);
  ghosted = now;

  Swarm::StageVelocity frozen(ghosted);
  frozen.prepare({0.5, 1.0});
  check_true("start of step: no extrapolation", !frozen.extrapolates());
  check_true("start of step: h = 0.5 sees the step's solution", &frozen.at(0.5) == &ghosted);

  const double         dt_prev = 2.0;
  Swarm::StageVelocity extrapolated(ghosted, now, previous, dt_prev);
  // RK4's offsets (h = dt/2 twice, h = dt) for dt = 1.
  extrapolated.prepare({0.5, 0.5, 1.0});
  check_true("extrapolated: h = 0 sees the step's solution", &extrapolated.at(0) == &ghosted);
  for (const double h : {0.5, 1.0})
  {
    const Vector &v     = extrapolated.at(h);
    const double  theta = h / dt_prev;
    double        worst = 0;
    for (unsigned int b = 0; b < 2; ++b)
      for (unsigned int i = 0; i < n[b]; ++i)
        worst = std::max(worst,
                         std::abs(v.block(b)[i] -
                                  ((1 + theta) * now.block(b)[i] - theta * previous.block(b)[i])));
    check_near("extrapolated: largest difference at h = " + std::to_string(h), worst, 0, 1e-14);
  }
  check_true("extrapolated: h = dt/2 is one vector for both RK4 stages",
             &extrapolated.at(0.5) == &extrapolated.at(0.5) &&
               &extrapolated.at(0.5) != &extrapolated.at(1.0));
  return summary();
}
