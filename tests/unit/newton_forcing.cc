// The Eisenstat-Walker forcing of the Newton solves (choice 2, capped at
// 0.1): 0.1 for the first Newton step, 0.9 (|R_k| / |R_k-1|)^2 after it.

#include "check.h"

#include <strata/stokes/nonlinear_solver.h>

using namespace strata;
using namespace strata::test;

int
main()
{
  check_near("first Newton step: 0.1", Stokes::newton_forcing(1e-3, 0., 0.), 0.1, 0.);
  check_relative("0.9 (|R_k| / |R_k-1|)^2", Stokes::newton_forcing(1e-4, 1e-3, 0.1), 0.9e-2, 1e-14);
  check_near("slow progress is capped at 0.1", Stokes::newton_forcing(9e-4, 1e-3, 0.1), 0.1, 0.);
  check_relative("quadratic progress tightens it",
                 Stokes::newton_forcing(1e-8, 1e-5, 1e-3),
                 0.9e-6,
                 1e-14);
  return failures == 0 ? 0 : 1;
}
