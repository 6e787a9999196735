// The donor of a filled particle's properties (Swarm::fill_donor,
// doc/method.md section 4): with one voter the nearest particle; with
// several, the nearest where they carry one material, and of the material
// most of them carry otherwise, so that a stray particle of another
// material is not copied.

#include "check.h"

#include <strata/swarm/fill_donor.h>

using namespace strata;
using namespace strata::test;

int
main()
{
  // One voter (the default): the nearest, whatever the materials.
  check_true("one voter: the nearest",
             Swarm::fill_donor({0.5, 0.2, 0.9, 0.1, 0.4, 0.3}, {0, 0, 1, 1, 0, 0}, 1) == 3);
  check_true("one voter: a stray nearest particle is copied",
             Swarm::fill_donor({0.01, 0.2, 0.3, 0.25, 0.4, 0.5, 0.6}, {1, 0, 0, 0, 0, 0, 0}, 1) ==
               0);
  // One material: the nearest, whatever the order.
  check_true("one material: the nearest",
             Swarm::fill_donor({0.5, 0.2, 0.9, 0.1, 0.4, 0.3}, {1, 1, 1, 1, 1, 1}, 5) == 3);
  // A tie in distance goes to the earlier candidate (as the earlier rule).
  check_true("one material, a tie: the earlier",
             Swarm::fill_donor({0.3, 0.1, 0.1}, {0, 0, 0}, 5) == 1);
  check_true("one voter, a tie: the earlier",
             Swarm::fill_donor({0.3, 0.1, 0.1}, {0, 1, 0}, 1) == 1);
  // A stray particle of material 1, nearest of all, among material 0: the
  // nearest particle of material 0.
  check_true("five voters: a stray nearest particle is not copied",
             Swarm::fill_donor({0.01, 0.2, 0.3, 0.25, 0.4, 0.5, 0.6}, {1, 0, 0, 0, 0, 0, 0}, 5) ==
               1);
  // The vote is over the five nearest only: three of material 1 among
  // them, material 0 farther away.
  check_true("the five nearest vote",
             Swarm::fill_donor({0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8},
                               {0, 1, 1, 0, 1, 0, 0, 0},
                               5) == 1);
  // Three voters see 0, 1, 1: material 1.
  check_true("the three nearest vote",
             Swarm::fill_donor({0.1, 0.2, 0.3, 0.4, 0.5}, {0, 1, 1, 0, 0}, 3) == 1);
  // A tie in votes (two against two, fewer than five candidates): the
  // material of the nearest.
  check_true("a tie in votes: the nearest's material",
             Swarm::fill_donor({0.4, 0.1, 0.3, 0.2}, {1, 2, 1, 2}, 5) == 1);
  // A single candidate.
  check_true("one candidate", Swarm::fill_donor({2.0}, {7}, 5) == 0);
  return summary();
}
