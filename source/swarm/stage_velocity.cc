#include <algorithm>
#include <deal.II/base/exceptions.h>
#include <strata/swarm/stage_velocity.h>

namespace strata::Swarm
{
  StageVelocity::StageVelocity(const Vector &ghosted_now)
      : ghosted_now(ghosted_now)
  {
  }

  StageVelocity::StageVelocity(const Vector &ghosted_now,
                               const Vector &owned_now,
                               const Vector &owned_previous,
                               const double  previous_dt)
      : ghosted_now(ghosted_now)
      , now(&owned_now)
      , previous(&owned_previous)
      , previous_dt(previous_dt)
  {
    Assert(previous_dt > 0, dealii::ExcMessage("The previous step must have a length."));
  }

  void
  StageVelocity::prepare(const std::vector<double> &offsets)
  {
    if (previous == nullptr)
      return;
    stages.clear();
    stages.reserve(offsets.size());
    for (const double h : offsets)
    {
      if (h == 0 ||
          std::any_of(stages.begin(), stages.end(), [h](const auto &s) { return s.first == h; }))
        continue;
      // (1 + theta) u_n - theta u_{n-1}, theta = h / dt_prev, formed on the
      // owned entries and then given its ghosts.
      const double theta = h / previous_dt;
      Vector       owned(*now);
      owned.sadd(1 + theta, -theta, *previous);
      stages.emplace_back(h, Vector());
      Vector &ghosted = stages.back().second;
      ghosted.reinit(ghosted_now, true);
      ghosted = owned;
    }
  }

  const StageVelocity::Vector &
  StageVelocity::at(const double h) const
  {
    if (previous == nullptr || h == 0)
      return ghosted_now;
    for (const auto &[offset, v] : stages)
      if (offset == h)
        return v;
    Assert(false, dealii::ExcMessage("A stage offset that was not prepared."));
    return ghosted_now;
  }
} // namespace strata::Swarm
