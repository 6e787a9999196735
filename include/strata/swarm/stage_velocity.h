#pragma once

#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <utility>
#include <vector>

namespace strata::Swarm
{
  /**
   * The velocity that the stages of a particle step see, as a function of
   * the time since the start of the step (doc/method.md section 4):
   * either the step's solution held fixed ("start of step", the paper's
   * explicit coupling, first order in time), or the solution extrapolated
   * linearly from the last two solves,
   *
   *     u(t_n + h) = u_n + (h / dt_prev) (u_n - u_{n-1}),
   *
   * which makes the coupling of the particles to the Stokes flow second
   * order in time for RK2 and RK4. The extrapolated vectors are built once
   * per distinct stage offset and step (two for RK4, one for RK2).
   */
  class StageVelocity
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::BlockVector;

    /** Every stage sees @p ghosted_now. */
    explicit StageVelocity(const Vector &ghosted_now);

    /** Stages at h > 0 see the extrapolation from @p owned_previous (the
     * solve @p previous_dt before) through @p owned_now; @p ghosted_now is
     * @p owned_now with ghost entries. */
    StageVelocity(const Vector &ghosted_now,
                  const Vector &owned_now,
                  const Vector &owned_previous,
                  double        previous_dt);

    /** Build the ghosted velocities of the stage offsets @p offsets
     * (collective: every rank calls it with the same offsets, also one
     * without particles). */
    void
    prepare(const std::vector<double> &offsets);

    /** The ghosted velocity at time offset @p h into the step, one of
     * those prepared (or 0). */
    const Vector &
    at(double h) const;

    bool
    extrapolates() const
    {
      return previous != nullptr;
    }

  private:
    const Vector                          &ghosted_now;
    const Vector                          *now         = nullptr;
    const Vector                          *previous    = nullptr;
    double                                 previous_dt = 0;
    std::vector<std::pair<double, Vector>> stages;
  };
} // namespace strata::Swarm
