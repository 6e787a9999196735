#include <array>
#include <deal.II/base/exceptions.h>
#include <limits>
#include <strata/swarm/fill_donor.h>

namespace strata::Swarm
{
  unsigned int
  fill_donor(const std::vector<double> &distance_squared,
             const std::vector<double> &material,
             const unsigned int         fill_voters)
  {
    AssertDimension(distance_squared.size(), material.size());
    Assert(!distance_squared.empty(), dealii::ExcMessage("fill_donor: no candidates"));
    Assert(fill_voters >= 1 && fill_voters <= max_fill_voters,
           dealii::ExcMessage("fill_donor: voters out of range"));
    // The fill_voters nearest, by insertion into a short sorted list (a
    // tie in distance keeps the earlier candidate first).
    std::array<unsigned int, max_fill_voters> voters{};
    unsigned int                              n_voters = 0;
    for (unsigned int i = 0; i < distance_squared.size(); ++i)
    {
      unsigned int at = n_voters;
      while (at > 0 && distance_squared[i] < distance_squared[voters[at - 1]])
        --at;
      if (at >= fill_voters)
        continue;
      for (unsigned int j = std::min(n_voters, fill_voters - 1); j > at; --j)
        voters[j] = voters[j - 1];
      voters[at] = i;
      n_voters   = std::min(n_voters + 1, fill_voters);
    }
    // The material most voters carry; in a tie, the nearest voter's.
    unsigned int best_votes = 0;
    double       winner     = material[voters[0]];
    for (unsigned int a = 0; a < n_voters; ++a)
    {
      unsigned int votes = 0;
      for (unsigned int b = 0; b < n_voters; ++b)
        votes += material[voters[b]] == material[voters[a]];
      if (votes > best_votes)
      {
        best_votes = votes;
        winner     = material[voters[a]];
      }
    }
    // voters is sorted by distance: the first of the winning material.
    for (unsigned int a = 0; a < n_voters; ++a)
      if (material[voters[a]] == winner)
        return voters[a];
    return voters[0];
  }
} // namespace strata::Swarm
