# Unit tests: small programs that check numbers against analytic values and
# return non-zero on failure.
file(GLOB STRATA_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cc)
foreach(_source ${STRATA_UNIT_TESTS})
  get_filename_component(_name ${_source} NAME_WE)
  add_executable(unit_${_name} ${_source})
  target_link_libraries(unit_${_name} strata_lib)
  deal_ii_setup_target(unit_${_name})
  add_test(NAME unit/${_name} COMMAND unit_${_name})
  set_tests_properties(unit/${_name} PROPERTIES LABELS "unit;fast")
endforeach()

# Script tests. Debian's python3-vtk9 and python3-numpy are seen by the
# system interpreter only, so prefer it over whatever python3 is on PATH.
if(EXISTS /usr/bin/python3)
  set(STRATA_PYTHON /usr/bin/python3)
else()
  find_program(STRATA_PYTHON python3 REQUIRED)
endif()
set(STRATA_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set(STRATA_PRM ${CMAKE_SOURCE_DIR}/prm)
set(STRATA_REFERENCE ${CMAKE_CURRENT_SOURCE_DIR}/reference)
set(STRATA_MPIEXEC ${DEAL_II_MPIEXEC})
# Ranks that wait yield the core (Open MPI otherwise polls): with ctest -j2
# two 2-rank tests share 2 cores, and polling ranks took the time of the
# working ones (measured on two free-surface tests side by side: 96 s CPU and
# 49 s wall polling, 64 s and 33 s yielding). When a rank exits with a
# non-zero status (every test of an error or a stop), mpiexec otherwise
# sends the job SIGCONT, SIGTERM and SIGKILL one second apart although the
# ranks have ended: 2 s of idle wall time per such run (measured: a bad
# input on 2 ranks 2.4 s, 1.25 s with the timeout 0).
set(STRATA_TEST_ENVIRONMENT
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
  OMPI_MCA_odls_base_sigkill_timeout=0)

# strata_script_test(NAME LABELS "a;b" NP n SCRIPT file ARGS ...)
function(strata_script_test name)
  cmake_parse_arguments(T "" "NP;SCRIPT" "LABELS;ARGS" ${ARGN})
  if(NOT T_NP)
    set(T_NP 1)
  endif()
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  add_test(NAME ${name}
    COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/${T_SCRIPT}
            --strata $<TARGET_FILE:strata> --np ${T_NP} --mpiexec ${STRATA_MPIEXEC}
            ${T_ARGS})
  set(_labels ${T_LABELS})
  if(T_NP GREATER 1)
    list(APPEND _labels mpi)
  endif()
  file(MAKE_DIRECTORY ${_work})
  set_tests_properties(${name} PROPERTIES LABELS "${_labels}"
    WORKING_DIRECTORY ${_work} ENVIRONMENT "${STRATA_TEST_ENVIRONMENT}"
    PROCESSORS ${T_NP})
endfunction()

foreach(_np 1 2)
  strata_script_test(stokes/solcx_q2_p1disc_np${_np} NP ${_np} LABELS "stokes;fast"
    SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
    --refinements 4 5 6 7
    --rate u_L1=3 --rate u_L2=3 --rate p_L1=2 --rate p_L2=2 --rate-tolerance 0.15
    --reference ${STRATA_REFERENCE}/solcx-q2-p1disc.csv --reference-tolerance 1e-3)
  # Q1-P0 and the 3D manufactured solution have no published values: the
  # independent reference is the error of the exact solution's own
  # interpolant (velocity) and cellwise L2 projection (pressure) in the same
  # space, from the formula (columns u_L2_interpolant, p_L2_projection). The
  # FE error stays within a measured factor of it (ratios below; bounds
  # about 1.2 times the largest measured ratio), with the rates. The
  # pressure error can never be below its projection's (the best
  # approximation in L2): asserted as a ratio of at least 0.999.
  # Measured (SolCx Q1-P0, refinements 4-7): u_L2 / interpolant 1.037-1.042,
  # p_L2 / projection 1.000-1.001.
  strata_script_test(stokes/solcx_q1_p0_np${_np} NP ${_np} LABELS "stokes;fast"
    SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
    --set "Discretization/Stokes element=Q1-P0" --set "Stokes solver/Relative tolerance=1e-12"
    --refinements 4 5 6 7
    --rate u_L1=2 --rate u_L2=2 --rate p_L1=1 --rate p_L2=1 --rate-tolerance 0.15
    --max-ratio u_L2/u_L2_interpolant=1.25 --max-ratio p_L2/p_L2_projection=1.2
    --min-ratio p_L2/p_L2_projection=0.999)
  # Measured (manufactured 3D Q2-P1disc, refinements 1-3): u_L2 /
  # interpolant 0.86-0.99, p_L2 / projection 3.8-6.8.
  strata_script_test(stokes/manufactured_3d_q2_p1disc_np${_np} NP ${_np} LABELS "stokes;fast"
    SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
    --set "Stokes solver/Relative tolerance=1e-12"
    --refinements 1 2 3 --min-rate u_L2=3 --min-rate p_L2=2 --rate-tolerance 0.15
    --max-ratio u_L2/u_L2_interpolant=1.2 --max-ratio p_L2/p_L2_projection=8.2
    --min-ratio p_L2/p_L2_projection=0.999)
  # Every error case on 1 rank; every third one on 2, where what is
  # checked is that rank 0 alone prints the same message (for the suite's
  # time: a case takes 1.6-2.8 s on 2 ranks, mostly the start-up of MPI
  # and of the shared libraries, about 0.5 s of CPU per rank).
  if(_np EQUAL 1)
    set(_stride 1)
  else()
    set(_stride 3)
  endif()
  strata_script_test(input/bad_input_np${_np} NP ${_np} LABELS "input;fast"
    SCRIPT bad_input.py ARGS --stride ${_stride})
endforeach()
# Iteration ceilings of the 3D solver benchmark (prm/benchmarks/
# sinking-sphere-3d.prm, 8^3 cells, viscosity 1e3 inside cells; issue 16,
# doc/benchmarks/stokes-solver-3d.md): the measured value + 20%. Measured
# with the defaults (geometric multigrid, the cell Schur complement):
# V-cycles (restart 100) 33 outer iterations, CG inner solves 17 (144
# inner), on 1 rank and on 2 alike (its smoother and coarse levels do not
# depend on the partition). With AMG's V-cycles: 71 and 21 (309 inner) on 1
# rank; 80 and 21 on 2.
foreach(_np 1 2)
  strata_script_test(stokes/sphere_3d_iterations_np${_np} NP ${_np} LABELS "stokes;fast"
    SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/sinking-sphere-3d.prm
    --set "Output/Write fields=false" --timeout 120
    --check "last['converged'] == 1" "last['cg_fallbacks'] == 0"
            "last['outer_iterations'] <= 40" "abs(last['vrms'] / 3.3891e-05 - 1) < 1e-4")
  strata_script_test(stokes/sphere_3d_iterations_cg_np${_np} NP ${_np} LABELS "stokes;fast"
    SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/sinking-sphere-3d.prm
    --set "Output/Write fields=false" --set "Stokes solver/Velocity block solve=CG" --timeout 120
    --check "last['converged'] == 1" "last['outer_iterations'] <= 21")
endforeach()
strata_script_test(stokes/sphere_3d_iterations_amg LABELS "stokes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/sinking-sphere-3d.prm
  --set "Output/Write fields=false" --set "Stokes solver/Velocity preconditioner=AMG" --timeout 120
  --check "last['converged'] == 1" "last['cg_fallbacks'] == 0"
          "last['outer_iterations'] <= 85" "abs(last['vrms'] / 3.3891e-05 - 1) < 1e-4")
strata_script_test(stokes/sphere_3d_iterations_amg_cg LABELS "stokes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/sinking-sphere-3d.prm
  --set "Output/Write fields=false" --set "Stokes solver/Velocity preconditioner=AMG"
  --set "Stokes solver/Velocity block solve=CG" --timeout 120
  --check "last['converged'] == 1" "last['outer_iterations'] <= 25")
# The viscosity-weighted mass matrix, kept as an option: the same sphere
# in 35 V-cycle iterations (117 with AMG; ceiling + 20%), the same vrms as
# the default to the solver tolerance (3.3891e-05 either way).
strata_script_test(stokes/sphere_3d_iterations_weighted_mass LABELS "stokes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/sinking-sphere-3d.prm
  --set "Output/Write fields=false" --timeout 120
  --set "Stokes solver/Schur complement approximation=viscosity-weighted mass"
  --check "last['converged'] == 1" "last['outer_iterations'] <= 42"
          "abs(last['vrms'] / 3.3891e-05 - 1) < 1e-4")
# SolCx with the jump inside cells (x = 1/3), contrast 1e4, no averaging,
# 64^2 cells: 27 V-cycle iterations (AMG's V-cycles: 67; with the
# viscosity-weighted mass matrix and AMG: 315); ceiling + 20%, and the
# errors of either (u_L2 1.9173e-05, p_L2 8.8965e-04).
strata_script_test(stokes/solcx_jump_inside_cells_iterations LABELS "stokes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
  --set "Geometry/Global refinement=6" --set "Benchmark/SolCx/Jump position=0.33333333333333331"
  --set "Benchmark/SolCx/Viscosity right=1e4" --set "Materials/Viscosity averaging=none"
  --set "Output/Write fields=false"
  --check "last['converged'] == 1" "last['outer_iterations'] <= 33"
          "abs(last['u_L2'] / 1.9173e-05 - 1) < 1e-3" "abs(last['p_L2'] / 8.8965e-04 - 1) < 1e-3")
# Q1-P0 with the same jump (CG inner solves, augmentation 10): 17 / 25 /
# 15 / 22 outer iterations on 32^2 ... 256^2 (AMG: 23 / 33 / 62 / 65);
# 128^2 asserted (+ 20%) with its errors (u_L2 1.9520e-05, p_L2
# 1.6731e-03).
strata_script_test(stokes/solcx_q1_p0_jump_inside_cells_iterations LABELS "stokes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
  --set "Discretization/Stokes element=Q1-P0"
  --set "Geometry/Global refinement=7" --set "Benchmark/SolCx/Jump position=0.33333333333333331"
  --set "Benchmark/SolCx/Viscosity right=1e4" --set "Materials/Viscosity averaging=none"
  --set "Output/Write fields=false"
  --check "last['converged'] == 1" "last['outer_iterations'] <= 18"
          "abs(last['u_L2'] / 1.9520e-05 - 1) < 1e-3" "abs(last['p_L2'] / 1.6731e-03 - 1) < 1e-3")
# 'V-cycle then CG' when the V-cycles do not converge: SolCx on 32^2 cells
# needs about 50 V-cycle iterations; allowed 10, CG inner solves take over
# (from the initial guess) and reach the published errors (ASPECT's, in
# tests/reference/solcx-q2-p1disc.csv) to 1e-3.
# With AMG's V-cycles, whose 10 iterations do not converge SolCx; CG inner
# solves then take over (geometric multigrid's V-cycles need 19, its CG
# inner solves one or two steps each).
strata_script_test(stokes/v_cycle_then_cg LABELS "stokes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
  --set "Stokes solver/Velocity preconditioner=AMG"
  --set "Stokes solver/Maximum V-cycle iterations=10" --set "Output/Write fields=false"
  --check "last['converged'] == 1" "last['cg_fallbacks'] == 1"
          "last['inner_iterations'] > 2 * last['outer_iterations']"
          "abs(last['u_L2'] / 2.083e-07 - 1) < 1e-3" "abs(last['p_L2'] / 9.224e-05 - 1) < 1e-3")
# SolKz as an ordinary scene (issue 15): its viscosity and density as
# material expressions give the built-in benchmark's errors to 1e-10
# (measured: the same to the 10 digits printed then), on Gauss points and
# on particles (the expressions evaluated at each particle). The solver's
# tolerance 1e-11: these are errors of the discretisation, and at the
# default 1e-8 the two solves (whose viscosities differ in round-off) part
# by 1.1e-7 in u_L2 with geometric multigrid (identical at 1e-11).
strata_script_test(rheology/solkz_expression LABELS "rheology;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/benchmarks/solkz-expression.prm
  --reference-prm ${STRATA_PRM}/benchmarks/solkz.prm --set "Geometry/Global refinement=4"
  --set "Stokes solver/Relative tolerance=1e-11"
  --close u_L2 p_L2 u_L1 p_L1 --tolerance 1e-10)
strata_script_test(rheology/solkz_expression_particles LABELS "rheology;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/benchmarks/solkz-expression.prm
  --reference-prm ${STRATA_PRM}/benchmarks/solkz.prm --set "Geometry/Global refinement=4"
  --set "Particles/Particles per cell=16" --close u_L2 p_L2 u_L1 p_L1 --tolerance 1e-10)
# A viscosity expression of the strain rate invariant edot is a nonlinear
# law: the power law n = 3 of 'Stress exponent' written as an expression
# gives the same Picard iterations and the same flow (measured: identical
# to 12 digits, 18 iterations in step 0 on 16^2 cells).
strata_script_test(rheology/power_law_expression LABELS "rheology;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Time/Maximum number of steps=2"
  --reference-set "Materials/Stress exponent=fluid: 3, block: 1"
  --scene-set "Materials/Viscosity=fluid: if(edot > 0, edot^(1/3 - 1), 1), block: 100"
  --close vrms max_velocity nonlinear_iterations nonlinear_residual --tolerance 1e-10)
# Power-law channel flow (prm/benchmarks/power-law-channel.prm, issue 15):
# the closed-form profile against 'Benchmark/Exact solution'. n = 1 is
# quadratic, in the Q2 space (measured u_L2 1.4e-14, p_L2 6.1e-13 on 4x8
# cells); n = 3 and 5 converge at the element's rates through the Picard
# iterations (measured on 2x4 to 8x16 cells: u_L2 rates 3.12/3.09 and
# 2.32/2.90, p_L2 3.18/2.46 and 0.38/2.84, u_L2 / interpolant 1.38 to 1.05
# and 1.28 to 1.09).
strata_script_test(rheology/power_law_channel_n1 LABELS "rheology;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/power-law-channel.prm
  --set "Materials/Constants=n = 1" --set "Materials/Stress exponent=1"
  --set "Geometry/Global refinement=2" --set "Output/Write fields=false"
  --check "last['converged'] == 1" "last['u_L2'] < 1e-11" "last['p_L2'] < 1e-10")
foreach(_n 3 5)
  strata_script_test(rheology/power_law_channel_n${_n} LABELS "rheology;fast"
    SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/power-law-channel.prm
    --set "Materials/Constants=n = ${_n}" --set "Materials/Stress exponent=${_n}"
    --refinements 1 2 3 --min-rate u_L2=3 --min-rate p_L2=2
    --max-ratio u_L2/u_L2_interpolant=1.4)
endforeach()
# Dislocation creep with A = 2^-n, E = V = 0 is the power law eta0 (edot /
# edot_ref)^(1/n - 1) with eta0 = 1, edot_ref = 1: the channel flow with
# 'Rheology = dislocation' gives the same errors and iterations (measured:
# identical to 15 digits; the residual at the step's end, 8.8e-6 of the
# first, is Picard's round-off floor here and differs in the 4th digit, so
# it is not compared).
strata_script_test(rheology/dislocation_channel LABELS "rheology;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/benchmarks/power-law-channel.prm
  --set "Geometry/Global refinement=2" --set "Output/Write fields=false"
  --scene-set "Materials/Rheology=dislocation" --scene-set "Materials/Dislocation prefactor=0.125"
  --scene-set "Materials/Dislocation stress exponent=3"
  --close u_L2 p_L2 nonlinear_iterations --tolerance 1e-10)
# The paper's Uzawa scheme (CG on the Schur complement, CG inner solves)
# on SolCx 32^2 reaches the same published errors (measured: 7 outer
# iterations, u_L2 2.0826e-7, p_L2 9.2235e-5).
strata_script_test(stokes/uzawa_solcx LABELS "stokes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
  --set "Stokes solver/Method=Uzawa" --set "Output/Write fields=false"
  --check "last['converged'] == 1" "last['outer_iterations'] <= 12"
          "abs(last['u_L2'] / 2.083e-07 - 1) < 1e-3" "abs(last['p_L2'] / 9.224e-05 - 1) < 1e-3")
# Measured (manufactured 3D Q1-P0, refinements 2-4): u_L2 / interpolant
# 0.44-0.48, p_L2 / projection 1.95-6.98.
strata_script_test(stokes/manufactured_3d_q1_p0_np1 LABELS "stokes;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Discretization/Stokes element=Q1-P0" --set "Stokes solver/Relative tolerance=1e-12"
  --refinements 2 3 4
  --min-rate u_L2=2 --min-rate p_L2=1 --rate-tolerance 0.15
  --max-ratio u_L2/u_L2_interpolant=0.57 --max-ratio p_L2/p_L2_projection=8.4
  --min-ratio p_L2/p_L2_projection=0.999)
# Regression baselines (tests/baseline/README.md): Strata's own earlier
# values of the three runs above, compared at 1e-5 to notice a change; they
# verify nothing. One rank each.
set(STRATA_BASELINE ${CMAKE_CURRENT_SOURCE_DIR}/baseline)
strata_script_test(baseline/solcx_q1_p0 LABELS "baseline;stokes;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
  --set "Discretization/Stokes element=Q1-P0" --set "Stokes solver/Relative tolerance=1e-12"
  --refinements 4 5 6 7 --reference ${STRATA_BASELINE}/solcx-q1-p0.csv --reference-tolerance 1e-5)
strata_script_test(baseline/manufactured_3d_q2_p1disc LABELS "baseline;stokes;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Stokes solver/Relative tolerance=1e-12" --refinements 1 2 3
  --reference ${STRATA_BASELINE}/manufactured-3d-q2-p1disc.csv --reference-tolerance 1e-5)
strata_script_test(baseline/manufactured_3d_q1_p0 LABELS "baseline;stokes;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Discretization/Stokes element=Q1-P0" --set "Stokes solver/Relative tolerance=1e-12"
  --refinements 2 3 4 --reference ${STRATA_BASELINE}/manufactured-3d-q1-p0.csv
  --reference-tolerance 1e-5)
strata_script_test(stokes/solkz_q2_p1disc_np1 LABELS "stokes;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/solkz.prm
  --refinements 5 6 --rate u_L2=3 --rate p_L2=2 --rate-tolerance 0.15
  --reference ${STRATA_REFERENCE}/solkz-q2-p1disc.csv --reference-tolerance 1e-5)
strata_script_test(output/vtk_readback_np2 NP 2 LABELS "output;fast"
  SCRIPT check_output.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --viscoelastic-prm ${STRATA_PRM}/maxwell-buildup.prm)

# Particles as integration points (issue: Lagrangian integration points).
set(_kz ${STRATA_PRM}/benchmarks/solkz.prm)
set(_cx ${STRATA_PRM}/benchmarks/solcx.prm)
set(_random "Particles/Initial layout=random")
# SolKz: smooth coefficients, so only the particle quadrature limits the rates.
# The errors at the finest refinement are asserted at 1.5 times the
# measured (Q2 at refinement 6: bicubic random u_L2 4.54e-9, p_L2 8.69e-5;
# quadratic regular 4.54e-9, 8.67e-5; Q1 at 7: linear 3.31e-8, 1.39e-3;
# bilinear 3.30e-8, 1.26e-3).
# The particles' velocity in time (doc/method.md section 4) on the
# Rayleigh-Taylor scene, uniform Q1-P0 32^2: at Courant number 1 the
# extrapolated velocity's time of the first vrms maximum and its vrms at
# t = 200 differ from those at Courant number 1/8 by at most 0.3 times as
# much as the start-of-step velocity's (measured 0.14 and 0.18).
strata_script_test(particles/advection_velocity_in_time LABELS "particles;fast"
  SCRIPT rayleigh_taylor.py ARGS --prm ${STRATA_PRM}/rayleigh-taylor.prm
  --set "Time/End time=250" --set "Adaptivity/Interval=0"
  --set "Adaptivity/Initial adaptation steps=0" --courant 1 0.125 --ratio 0.3)
strata_script_test(particles/solkz_q2_bicubic_random LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${_kz} --refinements 3 4 5 6
  --set "Particles/Particles per cell=16" --set "Particles/Weights=bicubic" --set ${_random}
  --rate u_L2=3 --rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=6.8e-9@6 --max-error p_L2=1.3e-4@6)
# reduced-bicubic (13 moments; Q2's default before the coefficient
# reconstruction): measured u_L2 4.58e-9, p_L2 8.72e-5 at refinement 6,
# rates 2.96 / 1.98, 20.0 particles per cell.
strata_script_test(particles/solkz_q2_reduced_random LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${_kz} --refinements 3 4 5 6
  --set "Particles/Particles per cell=16" --set "Particles/Weights=reduced-bicubic" --set ${_random}
  --rate u_L2=3 --rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=6.8e-9@6 --max-error p_L2=1.3e-4@6)
# Q2's default, the quadratic coefficient reconstruction (doc/method.md
# section 3.6): the smooth part of the coefficients at Gauss points, the
# rest at 8 random particles per cell with bilinear weights. Measured at
# refinement 6: u_L2 4.527e-9, p_L2 8.677e-5 (Gauss points 4.526e-9,
# 8.677e-5), rates 2.96 / 1.99.
strata_script_test(particles/solkz_q2_reconstructed_random LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${_kz} --refinements 3 4 5 6
  --set "Particles/Particles per cell=8" --set ${_random}
  --rate u_L2=3 --rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=6.8e-9@6 --max-error p_L2=1.3e-4@6)
strata_script_test(particles/solkz_q2_quadratic_regular LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${_kz} --refinements 3 4 5 6
  --set "Particles/Particles per cell=16" --set "Particles/Weights=quadratic"
  --rate u_L2=3 --rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=6.8e-9@6 --max-error p_L2=1.3e-4@6)
foreach(_w linear bilinear)
  if(_w STREQUAL "linear")
    set(_max --max-error u_L2=5.0e-8@7 --max-error p_L2=2.1e-3@7)
  else()
    set(_max --max-error u_L2=4.9e-8@7 --max-error p_L2=1.9e-3@7)
  endif()
  strata_script_test(particles/solkz_q1_${_w}_random LABELS "particles;fast"
    SCRIPT convergence.py ARGS --prm ${_kz} --refinements 4 5 6 7
    --set "Discretization/Stokes element=Q1-P0"
    --set "Particles/Particles per cell=16" --set "Particles/Weights=${_w}" --set ${_random}
    --rate u_L2=2 --rate p_L2=1 --rate-tolerance 0.15 ${_max})
endforeach()
# 3D Q2-P1disc with particles: the manufactured solution (smooth viscosity)
# with 27 particles per cell in the regular layout and quadratic weights
# (10 moments in 3D), refinements 1-3 (8 to 512 cells, 4 s of CPU).
# Measured: last rates 2.76 (u_L2) and 2.72 (p_L2); at refinement 3 u_L2
# 6.29e-4, p_L2 5.82e-2 (Gauss points: 5.18e-4, 3.28e-2); u_L2 / the
# interpolant's error 0.91, 1.01, 1.20. Bounds: 1.5 times the errors at
# refinement 3, 1.2 times the largest ratio.
strata_script_test(particles/manufactured_3d_q2_quadratic LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Stokes solver/Relative tolerance=1e-12" --set "Particles/Particles per cell=27"
  --set "Particles/Weights=quadratic"
  --refinements 1 2 3 --min-rate u_L2=3 --min-rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=9.4e-4@3 --max-error p_L2=8.7e-2@3 --max-ratio u_L2/u_L2_interpolant=1.45)
# The same with bicubic weights (64 monomials in 3D, so 64 per cell; 50 s
# of CPU, hence validation): the errors of Gauss points to 0.1% (measured
# at refinement 3: u_L2 5.186e-4, p_L2 4.01e-2; rates 2.97, 2.71).
strata_script_test(particles/manufactured_3d_q2_bicubic LABELS "particles;validation"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Stokes solver/Relative tolerance=1e-12" --set "Particles/Particles per cell=64"
  --set "Particles/Weights=bicubic"
  --refinements 1 2 3 --min-rate u_L2=3 --min-rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=7.8e-4@3 --max-error p_L2=6.0e-2@3)
# And with reduced-bicubic (51 monomials): measured at
# refinement 3 u_L2 5.181e-4, p_L2 4.371e-2, rates 2.97, 2.73 (regular);
# 5.283e-4, 4.882e-2, rates 2.97, 2.40 with 64 random particles.
strata_script_test(particles/manufactured_3d_q2_reduced LABELS "particles;validation"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Stokes solver/Relative tolerance=1e-12" --set "Particles/Particles per cell=64"
  --set "Particles/Weights=reduced-bicubic"
  --refinements 1 2 3 --min-rate u_L2=3 --min-rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=7.8e-4@3 --max-error p_L2=6.6e-2@3)
# And with Q2's default, 27 random particles per cell, bilinear weights (8
# moments) and the coefficient reconstruction: measured at refinement 3
# u_L2 5.249e-4, p_L2 3.909e-2, last rates 3.04 / 2.93 (4 s of CPU).
strata_script_test(particles/manufactured_3d_q2_reconstructed LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Stokes solver/Relative tolerance=1e-12" --set "Particles/Particles per cell=27"
  --set ${_random}
  --refinements 1 2 3 --min-rate u_L2=3 --min-rate p_L2=2 --rate-tolerance 0.15
  --max-error u_L2=7.9e-4@3 --max-error p_L2=5.9e-2@3)
# SolCx from particles: on cell faces (x = 1/2) the material of every cell
# is pure, so the full rates stay; inside cells (x = 1/3, harmonic
# averaging) the rates drop to about 1 (velocity) and 1/2 (pressure).
strata_script_test(particles/solcx_face_q1_bilinear LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${_cx} --refinements 4 5 6 7
  --set "Discretization/Stokes element=Q1-P0"
  --set "Particles/Particles per cell=16" --set ${_random}
  --rate u_L2=2 --rate p_L2=1 --rate-tolerance 0.15
  --max-error u_L2=1.35e-6@7 --max-error p_L2=1.66e-3@7)
# Measured 9.01e-7 and 1.10e-3 at refinement 7 (bounds 1.5 times).
# Fixed and constant weights (random layout): the velocity converges, the
# pressure does not (measured: p_L2 stays near 2e-2; doc/particles.md).
# The slopes: a pressure jump inside cells limits any discontinuous
# pressure to O(h^1/2) in L2 (the cut cells, a band of area O(h), keep an
# O(1) error), so 0.5 (asserted at least 0.85 times it) is the asymptotic
# rate; at refinements 4-7 the smooth part still dominates and the fitted
# slopes are higher (measured p_L2: linear 0.90, bilinear 0.90, quadratic
# 0.90, gauss 0.86, Q2 bicubic 0.62; u_L2 1.28-1.54 against 1). What pins the
# result is the error at the finest refinement, asserted at 1.5 times the
# measured (refinement 7, u_L2 / p_L2: fixed and constant 1.98e-6 / 2.61e-2,
# linear 1.63e-6 / 1.64e-3, bilinear 1.93e-6 / 1.63e-3, quadratic
# 1.34e-6 / 1.62e-3, gauss 3.10e-6 / 1.62e-3; Q2 bicubic at 6: 4.55e-6 /
# 1.54e-3).
foreach(_w fixed constant linear bilinear quadratic gauss)
  if(_w STREQUAL "fixed" OR _w STREQUAL "constant")
    set(_rates --fit-rate u_L2=1 --max-error u_L2=3.0e-6@7 --max-error p_L2=3.9e-2@7)
  elseif(_w STREQUAL "linear")
    set(_rates --fit-rate u_L2=1 --fit-rate p_L2=0.5 --max-error u_L2=2.45e-6@7
      --max-error p_L2=2.45e-3@7)
  elseif(_w STREQUAL "bilinear")
    set(_rates --fit-rate u_L2=1 --fit-rate p_L2=0.5 --max-error u_L2=2.9e-6@7
      --max-error p_L2=2.45e-3@7)
  elseif(_w STREQUAL "quadratic")
    set(_rates --fit-rate u_L2=1 --fit-rate p_L2=0.5 --max-error u_L2=2.0e-6@7
      --max-error p_L2=2.43e-3@7)
  else()
    set(_rates --fit-rate u_L2=1 --fit-rate p_L2=0.5 --max-error u_L2=4.65e-6@7
      --max-error p_L2=2.43e-3@7)
  endif()
  strata_script_test(particles/solcx_inside_q1_${_w} LABELS "particles;fast"
    SCRIPT convergence.py ARGS --prm ${_cx} --refinements 4 5 6 7
    --set "Discretization/Stokes element=Q1-P0" --set "Benchmark/SolCx/Jump position=0.3333333333333333"
    --set "Materials/Viscosity averaging=harmonic"
    --set "Particles/Particles per cell=16" --set "Particles/Weights=${_w}" --set ${_random}
    ${_rates} --rate-tolerance 0.15)
endforeach()
strata_script_test(particles/solcx_inside_q2 LABELS "particles;fast"
  SCRIPT convergence.py ARGS --prm ${_cx} --refinements 3 4 5 6
  --set "Benchmark/SolCx/Jump position=0.3333333333333333"
  --set "Materials/Viscosity averaging=harmonic"
  --set "Particles/Particles per cell=16" --set ${_random}
  --fit-rate u_L2=1 --fit-rate p_L2=0.5 --rate-tolerance 0.15
  --max-error u_L2=6.8e-6@6 --max-error p_L2=2.3e-3@6)
# Hydrostatic balance: round-off velocity when the weights integrate the
# element's shape functions exactly (Q1: bilinear; Q2: bicubic and
# reduced-bicubic, which both contain Q2).
strata_script_test(particles/hydrostatic_q1 LABELS "particles;fast"
  SCRIPT hydrostatic.py ARGS --prm ${STRATA_PRM}/hydrostatic.prm --element Q1-P0
  --set "Materials/Layout=dense: y < 0.5"
  --exact none bilinear gauss --report fixed constant linear quadratic)
strata_script_test(particles/hydrostatic_q2 LABELS "particles;fast"
  SCRIPT hydrostatic.py ARGS --prm ${STRATA_PRM}/hydrostatic.prm --element Q2-P1disc
  --set "Materials/Layout=dense: y < 0.5"
  --exact none bicubic reduced-bicubic gauss --report fixed linear quadratic)
# With the coefficient reconstruction each cell's constant density is
# integrated at Gauss points: round-off with any weights, 9 per cell.
strata_script_test(particles/hydrostatic_q2_reconstructed LABELS "particles;fast"
  SCRIPT hydrostatic.py ARGS --prm ${STRATA_PRM}/hydrostatic.prm --element Q2-P1disc
  --set "Materials/Layout=dense: y < 0.5" --set "Particles/Particles per cell=9"
  --set "Particles/Coefficient reconstruction=quadratic"
  --exact bilinear constant fixed linear)
# The step inside cells (y < 0.43), 9 random per cell: the mixed cells fit
# the element's moments (measured vrms 5.2e-5; 1.6e-4 with bilinear weights
# there too; the default with 16 per cell 4.5e-5). Bound 1.5 times.
strata_script_test(particles/hydrostatic_q2_reconstructed_inside LABELS "particles;fast"
  SCRIPT hydrostatic.py ARGS --prm ${STRATA_PRM}/hydrostatic.prm --element Q2-P1disc
  --set "Particles/Particles per cell=9"
  --set "Particles/Coefficient reconstruction=quadratic"
  --exact bilinear --tolerance 7.8e-5)
# The paper's driven cavity, shortened: 24 x 24 against 96 x 96, 100 steps.
strata_script_test(particles/driven_cavity_short LABELS "particles;fast"
  SCRIPT ../../contrib/driven_cavity_study.py ARGS --prm ${STRATA_PRM}/driven-cavity.prm
  --cells 24 --steps 100 --ppc 4 --weights fixed linear --jobs 1 --no-plots
  --out ${CMAKE_CURRENT_BINARY_DIR}/work/driven_cavity_short
  --work ${CMAKE_CURRENT_BINARY_DIR}/work/driven_cavity_short/runs --check 1.1)
# Particles leave through an open outlet and are refilled at the inlet; no
# cell ever drops below the minimum (8: the points Q2's default quadratic
# coefficient reconstruction needs, half of the 16 per cell).
strata_script_test(particles/channel_census_np2 NP 2 LABELS "particles;fast"
  SCRIPT check_census.py ARGS --prm ${STRATA_PRM}/channel.prm
  --min-per-cell 8 --expect-lost --expect-added)
# What Q2's automatic integration resolves to, said in the banner: bilinear
# weights with the quadratic coefficient reconstruction under Picard (8 per
# cell at least), reduced-bicubic alone under Newton (13 at least), whose
# tangent is the particles'.
foreach(_scheme picard newton)
  if(_scheme STREQUAL "picard")
    set(_suffix "")
    set(_weights "bilinear weights with the quadratic coefficient reconstruction")
    set(_min 8)
  else()
    set(_suffix "_newton")
    set(_weights "reduced-bicubic weights")
    set(_min 13)
  endif()
  strata_script_test(particles/q2_automatic_integration${_suffix} LABELS "particles;fast"
    SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
    --set "Time/Maximum number of steps=1" --set "Output/Write fields=false"
    --set "Nonlinear solver/Scheme=${_scheme}" --set "Materials/Viscosity averaging=none"
    --expect-output "particles (${_weights}"
    --check "min(col('particles_min_per_cell')) >= ${_min}")
endforeach()
# reduced-bicubic weights alone (Q2's default before the coefficient
# reconstruction) over 200 steps of the sinking block (256 cells, 16 per
# cell): the mean count stays within 1.5 times the initial one (measured
# 23.39 at most; 500 steps at 1024 cells: 23.32 at most, 22.54 at the end).
# With bicubic and the earlier bound 4n it rose to 39 in 52 steps.
strata_script_test(particles/sinking_block_population LABELS "particles;fast"
  SCRIPT check_census.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Time/End time=1e9"
  --set "Time/Maximum number of steps=200" --set "Output/Write fields=false"
  --set "Particles/Weights=reduced-bicubic"
  --min-per-cell 13 --max-mean-per-cell 24)
# The same with Q2's default, bilinear weights and the quadratic coefficient
# reconstruction: measured largest mean 17.25 (fewest 10; 18.45 when mixed
# cells kept up to 4n); bound 21, so that a return to reduced-bicubic's
# growth (22.9) fails.
strata_script_test(particles/sinking_block_population_reconstructed LABELS "particles;fast"
  SCRIPT check_census.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Time/End time=1e9"
  --set "Time/Maximum number of steps=200" --set "Output/Write fields=false"
  --min-per-cell 8 --max-mean-per-cell 21)
# Adaptivity (doc/adaptivity.md): the sinking block on 16 x 16 cells, adapted
# twice before the first solve and then at every step of 103 (1 rank; 100
# of them change the mesh: geometric multigrid's mesh, no two cells at a
# vertex more than a level apart, leaves the marking of 3 without effect)
# or every 5 steps of 30 (2 ranks: repartitioned at
# each adaptation), between levels 3 and 6 by the material interface. Cells
# are refined and coarsened, and every particle is accounted for at every
# step (the count is the last step's plus added and split minus removed and
# lost: none lost or duplicated through the adaptations); no cell below the
# minimum of 8 or above 40 particles (the maximum of mixed cells, 26 = twice
# the 13 moments they fit, gives way where the weights need more: measured
# 27-36 in these runs; with reduced-bicubic everywhere, the earlier
# default, 30).
strata_script_test(adaptivity/sinking_block_census_np1 LABELS "adaptivity;particles;fast"
  SCRIPT check_adaptivity.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Adaptivity/Interval=1"
  --set "Adaptivity/Initial adaptation steps=2"
  --set "Adaptivity/Minimum refinement level=3" --set "Adaptivity/Maximum refinement level=6"
  --set "Time/Maximum number of steps=103" --set "Time/End time=1e9"
  --min-per-cell 8 --max-per-cell 40 --min-adaptations 100)
strata_script_test(adaptivity/sinking_block_census_np2 NP 2 LABELS "adaptivity;particles;fast"
  SCRIPT check_adaptivity.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Adaptivity/Interval=5"
  --set "Adaptivity/Initial adaptation steps=2"
  --set "Adaptivity/Minimum refinement level=3" --set "Adaptivity/Maximum refinement level=6"
  --set "Time/Maximum number of steps=30" --set "Time/End time=1e9"
  --min-per-cell 8 --max-per-cell 40 --min-adaptations 7)
# Each other criterion adapts the mesh (measured: every adaptation changed
# it): Kelly on the temperature in Blankenbach 1a (8 x 8 cells, levels 3 to
# 5, no particles: the mesh adapts at the start of the step; the test of
# this criterion found the estimator restricted to one material id), and the
# strain rate and the viscosity contrast at the particles in the sinking block.
strata_script_test(adaptivity/blankenbach_temperature LABELS "adaptivity;energy;fast"
  SCRIPT check_adaptivity.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm
  --set "Geometry/Global refinement=3" --set "Adaptivity/Interval=5"
  --set "Adaptivity/Initial adaptation steps=2" --set "Adaptivity/Criteria=temperature"
  --set "Adaptivity/Minimum refinement level=3" --set "Adaptivity/Maximum refinement level=5"
  --set "Time/Maximum number of steps=40" --min-adaptations 9)
foreach(_criterion "strain rate" "viscosity" "velocity")
  string(REPLACE " " "_" _name "${_criterion}")
  strata_script_test(adaptivity/sinking_block_${_name} LABELS "adaptivity;particles;fast"
    SCRIPT check_adaptivity.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
    --set "Geometry/Global refinement=4" --set "Adaptivity/Interval=2"
    --set "Adaptivity/Criteria=${_criterion}"
    --set "Adaptivity/Minimum refinement level=3" --set "Adaptivity/Maximum refinement level=6"
    --set "Time/Maximum number of steps=20" --set "Time/End time=1e9"
    --min-per-cell 8 --max-per-cell 40 --min-adaptations 10)
endforeach()
# SolCx with the jump inside cells (x = 1/3, harmonic averaging, 16 random
# particles per cell): two initial adaptations by the material interface
# from 32^2 to level 7 give the errors of the uniform 128^2 mesh (measured:
# u_L2 1.2e-4, p_L2 4.0e-3 apart) with 11.5% of its cells.
strata_script_test(adaptivity/solcx_inside_initial LABELS "adaptivity;particles;fast"
  SCRIPT adaptive_vs_uniform.py ARGS --prm ${_cx}
  --set "Benchmark/SolCx/Jump position=0.3333333333333333"
  --set "Materials/Viscosity averaging=harmonic" --set "Particles/Particles per cell=16"
  --set "Particles/Initial layout=random"
  --uniform "Geometry/Global refinement=7"
  --adaptive "Geometry/Global refinement=5" "Adaptivity/Initial adaptation steps=2"
  "Adaptivity/Minimum refinement level=5" "Adaptivity/Maximum refinement level=7"
  --column u_L2 p_L2 --tolerance 0.01 --max-cell-fraction 0.15 --uniform-cells 16384)
# The folding growth rate (doc/folding.md) with the layer's interfaces
# refined by five initial adaptations (material interface) instead of the
# prm's refinement regions: at five wavelengths within 2% of the thick-plate
# theory (measured -1.17% to +0.30%, the regions' values to 1e-4), the
# wavelength of maximal growth within 2% (measured -0.03%).
strata_script_test(adaptivity/folding_growth_r100 LABELS "adaptivity;folding;particles;fast"
  SCRIPT folding_growth.py ARGS --prm ${STRATA_PRM}/folding-growth.prm --ratio 100
  --tolerance 0.02 --set "Geometry/Refinement regions="
  --set "Adaptivity/Initial adaptation steps=5" --set "Adaptivity/Maximum refinement level=5")
# The isoviscous Rayleigh-Taylor benchmark of van Keken et al. (1997) as
# shipped (Q1-P0, 32^2 refined along the interface to level 7, the particles'
# velocity extrapolated in time): the first maximum of vrms within 1% of the
# published one in value and in time (measured -0.91% and +0.67%).
set(_rt ${STRATA_PRM}/rayleigh-taylor.prm)
strata_script_test(adaptivity/rayleigh_taylor LABELS "adaptivity;particles;fast"
  SCRIPT rayleigh_taylor.py ARGS --prm ${_rt} --set "Time/End time=250"
  --vrms-tolerance 0.01 --time-tolerance 0.01)
# The uniform mesh that reaches the same accuracy, 128^2 (measured -0.04%,
# -0.57%), in 8 times the adaptive run's time.
strata_script_test(adaptivity/rayleigh_taylor_uniform_128 LABELS "adaptivity;particles;validation"
  SCRIPT rayleigh_taylor.py ARGS --prm ${_rt} --set "Time/End time=250"
  --set "Geometry/Global refinement=7" --set "Adaptivity/Interval=0"
  --set "Adaptivity/Initial adaptation steps=0" --set "Adaptivity/Minimum refinement level=7"
  --vrms-tolerance 0.01 --time-tolerance 0.01)
# 3D, Q2-P1disc, the sphere at the Gauss points: one initial adaptation
# of 8^3 at the sphere's surface gives the vrms of the uniform 16^3 mesh
# (measured 3.6129e-5 against 3.6164e-5) with 18% of its cells, in 17% of
# its time.
strata_script_test(adaptivity/sinking_sphere_3d_q2 LABELS "adaptivity;fast"
  SCRIPT adaptive_vs_uniform.py ARGS --prm ${STRATA_PRM}/benchmarks/sinking-sphere-3d.prm
  --uniform "Geometry/Global refinement=4"
  --adaptive "Geometry/Global refinement=3" "Adaptivity/Initial adaptation steps=1"
  "Adaptivity/Minimum refinement level=3" "Adaptivity/Maximum refinement level=4"
  --column vrms --tolerance 0.005 --max-cell-fraction 0.2 --uniform-cells 4096)
# 3D: the sinking sphere (Q1-P0, 4^3 cells, 8 particles per cell), two
# initial adaptations and one per step for 8 steps between levels 2 and 4,
# on 2 ranks: the same accounting.
strata_script_test(adaptivity/sinking_sphere_3d_census NP 2 LABELS "adaptivity;particles;fast"
  SCRIPT check_adaptivity.py ARGS --prm ${STRATA_PRM}/benchmarks/sinking-sphere-3d.prm
  --set "Discretization/Stokes element=Q1-P0" --set "Geometry/Global refinement=2"
  --set "Particles/Particles per cell=8" --set "Adaptivity/Interval=1"
  --set "Adaptivity/Initial adaptation steps=2"
  --set "Adaptivity/Minimum refinement level=2" --set "Adaptivity/Maximum refinement level=4"
  --set "Time/Maximum number of steps=8" --set "Time/End time=1e9"
  --min-per-cell 8 --min-adaptations 3)
strata_script_test(particles/driven_cavity_census LABELS "particles;fast"
  SCRIPT check_census.py ARGS --prm ${STRATA_PRM}/driven-cavity.prm
  --set "Geometry/Cells per direction=24" --set "Time/Maximum number of steps=100"
  --set "Particles/Particles per cell=4" --min-per-cell 3)
# 1 and 2 ranks: the same run. The population control's decisions are
# functions of the positions only, but the positions differ between rank
# counts by the Stokes solve's tolerance, and a feasibility test can flip on
# such a difference (doc/method.md section 3.3: the test declares up to 8 in
# 1000 feasible cells infeasible, depending on round-off). Such a flip adds a
# particle to one cell on one rank count, so the census is compared within a
# bound: measured over these 20 steps, at most 2 particles of about 5960
# apart (at a solver tolerance of 1e-8 and of 1e-12 alike; the first
# flip is at step 15), so the bound of 12 (0.2%) still catches a
# partition-boundary error, which moves hundreds. No particle is lost.
strata_script_test(particles/ranks_agree NP 2 LABELS "particles;fast"
  SCRIPT compare_ranks.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Particles/Particles per cell=16"
  --set "Time/Maximum number of steps=20" --set "Time/End time=0"
  --exact particles_lost particles_split
  --within particles=12 particles_min_per_cell=2 particles_max_per_cell=2
           particles_added=6 particles_removed=6
  --close vrms time --tolerance 1e-6)
# 'Measure floor' (the benchmark aid that times deal.II's plain Euler step
# and sort on a copy of the particles) must not change the run: the same
# census and flow to the last digit, on 2 ranks.
strata_script_test(particles/floor_probe_untouched NP 2 LABELS "particles;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Time/Maximum number of steps=5"
  --set "Time/End time=0" --scene-set "Particles/Measure floor=true"
  --close vrms time particles particles_added particles_removed --tolerance 0)
# The order of the advection schemes: particles in a rigid rotation
# (prm/rigid-rotation.prm, the FE velocity exact) after one revolution in
# N = 64 and 128 steps; the distance from their start is the time
# integration's error alone. Measured: largest distance 1.24e-1 / 5.75e-2 (Euler, order
# 1.11), 3.48e-3 / 8.71e-4 (RK2, 2.00), 1.68e-6 / 1.08e-7 (RK4, 3.97);
# the bounds on the errors at N = 128 are 1.5 times those.
strata_script_test(particles/advection_order_rotation LABELS "particles;fast"
  SCRIPT advection_order.py ARGS --prm ${STRATA_PRM}/rigid-rotation.prm --steps 64 128
  --order Euler=1 RK2=2 RK4=4 --order-tolerance 0.15
  --max-error Euler=8.6e-2 RK2=1.3e-3 RK4=1.6e-7)

# Viscoelasticity with the stress on particles (issue: rheology).
set(_mx ${STRATA_PRM}/maxwell-buildup.prm)
strata_script_test(rheology/maxwell_buildup_exponential LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --scheme exponential --dt 0.05 --max-error 1e-8)
strata_script_test(rheology/maxwell_buildup_paper_order LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --scheme paper --dt 0.05 0.025 0.01 --order 1 --order-tolerance 0.15)
strata_script_test(rheology/maxwell_buildup_yield LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --scheme exponential --dt 0.05 --yield-stress 1e-3 --max-error 1e-8)
strata_script_test(rheology/maxwell_relaxation_exponential LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --mode relax --scheme exponential --dt 0.05 --max-error 1e-8)
strata_script_test(rheology/maxwell_relaxation_paper_order LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --mode relax --scheme paper --dt 0.05 0.025 --order 1 --order-tolerance 0.15)
strata_script_test(rheology/maxwell_buildup_np2 NP 2 LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --scheme exponential --dt 0.05 --max-error 1e-8
  --set "Geometry/Global refinement=3")
# dt < dte (doc/method.md section 5.3, eq. 30; every test above runs
# dt = dte): dte = 0.2 alpha, dt = dte / 4. Each step moves the stored
# stress a quarter of the way to the stress of an elastic step, so the
# build-up follows the scheme's own curve tau_inf (1 - q^n),
# q = 1 - (dt/dte)(1 - exp(-dte/alpha)), in closed form (maxwell.py):
# asserted at every step to 1e-8 (measured 3.1e-10; paper update 4.3e-10), and with it the
# error against the analytic curve, which is the scheme's (measured and
# predicted 7.08e-2 exponential, 1.46e-1 paper, largest at the first
# step). Without eq. 30 (the whole elastic step stored every dt) the
# particles are 3.0 times the stress off that curve (tried: the test fails).
strata_script_test(rheology/maxwell_buildup_dt_quarter_dte LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --scheme exponential --dt 0.05 --dte 0.2
  --scheme-tolerance 1e-8)
strata_script_test(rheology/maxwell_buildup_dt_quarter_dte_paper LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --scheme paper --dt 0.05 --dte 0.2
  --scheme-tolerance 1e-8)
# Viscosity averaging with elastic stress (issue 14): two layers in series
# sheared, the interface inside a row of cells, harmonic averaging: the
# stress of every particle is the analytic one (exact for the exponential
# update at dt = dte).
strata_script_test(rheology/maxwell_layered_harmonic LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${STRATA_PRM}/maxwell-layered-shear.prm --mode layered
  --dt 0.05 --max-error 1e-8)
strata_script_test(rheology/maxwell_layered_harmonic_np2 NP 2 LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${STRATA_PRM}/maxwell-layered-shear.prm --mode layered
  --dt 0.05 --max-error 1e-8)
# The elastic block of the default scene with harmonic averaging changes
# the sinking speed as little as it does without averaging.
strata_script_test(rheology/elastic_block_averaging LABELS "rheology;fast"
  SCRIPT elastic_averaging.py ARGS --prm ${STRATA_PRM}/sinking-block.prm --ratio 1.3)
# The yield flags describe the solve that is written (issue 14), also in a
# run of one solve: the layer of the extension scene with a yield stress
# far below its first elastic stress yields everywhere at the first solve
# (half of the box by volume); it read 0 before.
foreach(_np 1 2)
  strata_script_test(rheology/yield_flags_first_solve_np${_np} NP ${_np} LABELS "rheology;fast"
    SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/extension.prm
    --set "Geometry/Global refinement=3" --set "Time/End time=0"
    --set "Materials/Yield stress=layer: 1e3" --set "Output/Write fields=false"
    --check "abs(last['yielding_fraction'] - 0.5) < 1e-12")
endforeach()
# A heterogeneous plastic case for the nonlinear solver
# (prm/plastic-inclusion.prm): a von Mises matrix compressed around a weak
# inclusion yields in bands from it. The Picard iterations converge to the
# velocity-change tolerance (1e-4) in several iterations, and the yielding
# part of the box and the stress there are as measured: 6 iterations
# (changes 1, 2.8e-3, 1.0e-3, 4.2e-4, 1.9e-4, 9.3e-5; relative residuals
# 1, 4.0e-4, 1.5e-4, 6.3e-5, 3.1e-5, 1.6e-5 and 8.7e-6 at the solution),
# 3.76% of the box yielding. With at most 4 iterations the run stops
# (exit 3), so the test fails.
strata_script_test(rheology/plastic_inclusion LABELS "rheology;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/plastic-inclusion.prm --timeout 120
  --check "last['converged'] == 1" "4 <= last['nonlinear_iterations'] <= 10" "last['nonlinear_change'] < 1e-4"
          "last['nonlinear_residual'] < 2e-5" "falling(last['nonlinear_history'])"
          "last['nonlinear_criterion'] == 'velocity change'"
          "len(series(last['nonlinear_history'])) == last['nonlinear_iterations'] + 1"
          "0.030 < last['yielding_fraction'] < 0.045")
# The residual test alone (issue 15): the residual of the solution, at an
# assembly of its own, falls below 1e-6 of the initial one (measured: 10
# iterations, 8.9e-7; the same on 2 ranks); with at most 8 iterations the
# run stops and names the residual reached.
foreach(_np 1 2)
  strata_script_test(rheology/plastic_inclusion_residual_np${_np} NP ${_np} LABELS "rheology;fast"
    SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/plastic-inclusion.prm --timeout 120
    --set "Nonlinear solver/Tolerance=0" --set "Output/Write fields=false"
    --check "last['converged'] == 1" "8 <= last['nonlinear_iterations'] <= 14"
            "last['nonlinear_residual'] <= 1e-6" "falling(last['nonlinear_history'])"
            "last['nonlinear_criterion'] == 'residual'")
endforeach()
strata_script_test(rheology/plastic_inclusion_residual_limit LABELS "rheology;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/plastic-inclusion.prm --timeout 120
  --set "Nonlinear solver/Tolerance=0" --set "Nonlinear solver/Maximum iterations=8"
  --set "Output/Write fields=false"
  --stop "did not converge after 8 iterations: relative residual" "Residual tolerance 1e-06")
# Newton (issue 15, item 4): Picard until the residual is 1e-2 of the
# first, then Newton with the line search and Eisenstat-Walker forcing, to
# a residual of 1e-8. Measured on the plastic inclusion: 8 iterations (7
# Newton; residuals 1, 4.0e-4, 5.5e-5, 1.0e-5, 9.1e-7, 4.0e-7, 3.7e-8,
# 2.5e-8, 3.5e-9) against Picard's 18; on the sinking block with a power-law
# fluid (n = 3, smooth upper bound 1e3, Gauss points): 6 (3 Newton;
# 4.6e-4, 3.1e-6, 9.3e-9 after the switch) against 9. The limits are the
# measured counts + 30%; the answers agree with Picard's to 1e-6.
set(_newton --set "Nonlinear solver/Tolerance=0" --set "Nonlinear solver/Residual tolerance=1e-8"
  --set "Output/Write fields=false")
set(_power_law --set "Geometry/Global refinement=4" --set "Time/End time=0"
  --set "Materials/Stress exponent=fluid: 3, block: 1" --set "Materials/Maximum viscosity=1e3"
  --set "Materials/Viscosity bounds=smooth" --set "Materials/Viscosity averaging=none"
  --set "Particles/Particles per cell=0")
strata_script_test(rheology/newton_plastic_inclusion LABELS "rheology;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/plastic-inclusion.prm --timeout 120 ${_newton}
  --set "Nonlinear solver/Scheme=picard then newton"
  --check "last['converged'] == 1" "last['nonlinear_iterations'] <= 10"
          "last['newton_iterations'] >= 4" "last['nonlinear_residual'] <= 1e-8"
          "last['nonlinear_criterion'] == 'residual'")
strata_script_test(rheology/newton_plastic_inclusion_agrees LABELS "rheology;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/plastic-inclusion.prm ${_newton}
  --scene-set "Nonlinear solver/Scheme=picard then newton"
  --close vrms max_velocity --tolerance 1e-6)
strata_script_test(rheology/newton_power_law LABELS "rheology;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/sinking-block.prm ${_newton} ${_power_law}
  --set "Nonlinear solver/Scheme=picard then newton"
  --check "last['converged'] == 1" "last['nonlinear_iterations'] <= 7"
          "last['newton_iterations'] >= 2" "last['nonlinear_residual'] <= 1e-8")
# The linear tolerance 1e-10, below the nonlinear one: at the default 1e-8
# the last linear solve's error alone parts the answers by 3.7e-6 in the
# maximum velocity (geometric multigrid; 8.8e-8 at 1e-10).
strata_script_test(rheology/newton_power_law_agrees LABELS "rheology;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/sinking-block.prm ${_newton} ${_power_law}
  --set "Stokes solver/Relative tolerance=1e-10"
  --scene-set "Nonlinear solver/Scheme=picard then newton"
  --close vrms max_velocity --tolerance 1e-6)
# Drucker-Prager with an absolute pressure: 11 solves to 1e-8 with the
# pressure's part of the tangent (24 without it, Picard 15): at most 14.
strata_script_test(rheology/newton_drucker_prager LABELS "rheology;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/drucker-prager-inclusion.prm --timeout 120
  --check "last['converged'] == 1" "last['nonlinear_iterations'] <= 14"
          "last['newton_iterations'] >= 5" "last['nonlinear_residual'] <= 1e-8")
strata_script_test(rheology/newton_drucker_prager_agrees LABELS "rheology;fast"
  SCRIPT compare_scenes.py ARGS --prm ${STRATA_PRM}/drucker-prager-inclusion.prm
  --scene-set "Nonlinear solver/Scheme=picard"
  --close vrms max_velocity --tolerance 1e-6)
# The notch benchmark of Spiegelman et al. (2016) on 32 x 8 cells at
# 12.5 mm/yr: Picard then Newton reached 1e-5 in 27 solves (Picard had not
# after 80): at most 35 (doc/nonlinear.md).
strata_script_test(rheology/newton_wedge LABELS "rheology;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/benchmarks/spiegelman-wedge.prm --timeout 120
  --set "Geometry/Global refinement=3" --set "Materials/Constants=U0=3.9610e-10"
  --set "Nonlinear solver/Scheme=picard then newton" --set "Nonlinear solver/Residual tolerance=1e-5"
  --set "Output/Write fields=false"
  --check "last['nonlinear_iterations'] <= 35" "last['nonlinear_residual'] <= 1e-5"
          "last['newton_iterations'] >= 10" "last['yielding_fraction'] > 0.5")
# Solves that cannot converge stop early and say why (issue 14): a
# viscosity contrast of 1e20 inside cells used to run 5 million inner
# iterations (13 minutes on 770 DoFs) before stopping; with harmonic
# averaging the same scene "converged" to a true residual of 2e-4.
set(_c20 --prm ${STRATA_PRM}/sinking-block.prm --set "Geometry/Global refinement=3"
  --set "Materials/Viscosity=fluid: 1, block: 1e20" --set "Time/Maximum number of steps=1"
  --set "Output/Write fields=false")
# (With AMG, whose inner CG solves use up their budget; geometric
# multigrid's V-cycles stagnate instead, and that stop is the next test's.)
strata_script_test(rheology/contrast_1e20_stops_early LABELS "rheology;extremes;fast"
  SCRIPT extreme.py ARGS ${_c20} --set "Materials/Viscosity averaging=none" --timeout 60
  --set "Stokes solver/Velocity preconditioner=AMG"
  --stop "did not converge" "inner velocity solves used" "More iterations will not help")
strata_script_test(rheology/contrast_1e20_harmonic_no_false_convergence
  LABELS "rheology;extremes;fast" SCRIPT extreme.py ARGS ${_c20} --timeout 60
  --stop "did not converge" "More iterations will not help")
# The same with CG inner solves: the residual stagnates.
strata_script_test(rheology/contrast_1e20_harmonic_cg_stagnates
  LABELS "rheology;extremes;fast" SCRIPT extreme.py ARGS ${_c20} --timeout 60
  --set "Stokes solver/Velocity block solve=CG" --stop "did not converge" "stagnated")
# With 'On nonconvergence = warn', a step whose solve did not converge does
# not choose the next time step from its velocity (the contrast rises to
# 1e20 at t = 1000): the step after it is no longer than the converged
# steps before (it used to jump to the end time); without any converged
# solve the run stops, saying why. The run ends at t = 1700, three
# unconverged steps after the change: what the solver makes of the 1e20 block
# after that depends on round-off (the unconverged solutions are not
# reproducible), up to a NaN that stops the run.
strata_script_test(rheology/warn_keeps_time_step LABELS "rheology;extremes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/sinking-block.prm --timeout 120
  --set "Geometry/Global refinement=3" --set "Materials/Viscosity averaging=none"
  --set "Time/End time=1700" --set "Stokes solver/On nonconvergence=warn"
  --set "Timed changes/Changes=1000: Materials/Viscosity = fluid: 1, block: 1e20"
  --set "Output/Write fields=false"
  --check "min(col('converged')) == 0"
  "(lambda i: rows[i + 1]['dt'] <= max(r['dt'] for r in rows[1:i + 1]))([r['converged'] for r in rows].index(0))")
strata_script_test(rheology/warn_without_converged_solve LABELS "rheology;extremes;fast"
  SCRIPT extreme.py ARGS ${_c20} --set "Materials/Viscosity averaging=none" --timeout 60
  --set "Stokes solver/On nonconvergence=warn" --set "Time/Maximum number of steps=3"
  --stop "no velocity to take the time step from" "Fixed time step")
# A linear-solver failure is a run error, or better does not happen: the
# temperature-dependent convection case (viscosity contrast 1e3, Ra 1e4,
# 32 x 32 Q2) aborted at step 18 with AztecOO's "loss of precision" and a
# backtrace; it runs its 40 steps.
strata_script_test(rheology/temperature_solver_no_precision_abort
  LABELS "rheology;energy;extremes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm --timeout 120
  --set "Materials/Temperature factor=6.907755" --set "Time/Maximum number of steps=40"
  --set "Time/Courant number=1"
  --set "Output/Write fields=false" --check "last['step'] == 40")
# The temperature solve on the unstabilised matrix at cell Peclet numbers
# near 20 (Blankenbach 1b, 32 x 32, no stabilisation): GMRES with AMG
# stagnated at step 2 and the run stopped; it falls back to ILU(1), says so,
# and runs its 5 steps.
strata_script_test(energy/temperature_solve_falls_back_to_ilu
  LABELS "energy;extremes;fast"
  SCRIPT extreme.py ARGS --prm ${STRATA_PRM}/blankenbach-1b.prm --timeout 120
  --set "Temperature/Stabilization=none" --set "Time/Maximum number of steps=5"
  --set "Temperature/Write final temperature=false" --set "Output/Write fields=false"
  --expect-output "use ILU(1)" --check "last['step'] == 5")
# The Jaumann rate: a pre-stressed body in rigid rotation.
strata_script_test(rheology/jaumann_rotation_exponential LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${STRATA_PRM}/jaumann-rotation.prm --mode rotation --alpha 1e6
  --scheme exponential --dt 0.06283185307179587 --max-error 1e-5)
strata_script_test(rheology/jaumann_rotation_paper_order LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${STRATA_PRM}/jaumann-rotation.prm --mode rotation --alpha 1e6
  --scheme paper --dt 0.06283185307179587 0.031415926535897934 --order 1 --order-tolerance 0.2)
# The paper's extension with yield, shortened (48 x 16 cells, to t = 0.11):
# elastic loading at the predicted rate, then saturation at the yield
# stress; no particle lost at the moving face. On 1 and 2 ranks.
set(_ext_short --set "Geometry/Global refinement=4" --set "Time/End time=0.11"
  --set "Particles/Particles per cell=9" --set "Output/Write fields=false")
strata_script_test(rheology/extension_short LABELS "rheology;fast"
  SCRIPT extension.py ARGS --prm ${STRATA_PRM}/extension.prm ${_ext_short})
strata_script_test(rheology/extension_short_np2 NP 2 LABELS "rheology;fast"
  SCRIPT extension.py ARGS --prm ${STRATA_PRM}/extension.prm ${_ext_short})
# The Stokes matrix and its AMG are kept while their inputs do not change
# ('Stokes solver/Reuse unchanged matrix', doc/method.md section 9): the same
# statistics to 1e-10 as assembling everything every step (measured: equal
# to the last digit). Isoviscous convection keeps it on every step after
# the first; the driven cavity on Gauss points, driven by its lid alone,
# exercises the prescribed velocities of a kept matrix (f - A g), on 2
# ranks; a temperature-dependent viscosity and moving
# particles change the matrix every step and must never keep it.
strata_script_test(stokes/matrix_reuse_convection LABELS "stokes;energy;fast"
  SCRIPT matrix_reuse.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm
  --set "Geometry/Global refinement=4" --set "Time/Maximum number of steps=30"
  --close vrms nusselt q1 max_velocity --min-reused 30)
strata_script_test(stokes/matrix_reuse_prescribed_np2 NP 2 LABELS "stokes;fast"
  SCRIPT matrix_reuse.py ARGS --prm ${STRATA_PRM}/driven-cavity.prm
  --set "Particles/Particles per cell=0" --set "Particles/Split stretch=0"
  --set "Particles/Weights=automatic" --set "Geometry/Cells per direction=24"
  --set "Time/Maximum number of steps=5"
  --close vrms max_velocity --min-reused 5)
strata_script_test(stokes/matrix_reuse_variable_viscosity LABELS "stokes;energy;fast"
  SCRIPT matrix_reuse.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm
  --set "Geometry/Global refinement=3" --set "Time/Maximum number of steps=10"
  --set "Materials/Temperature factor=6.907755"
  --close vrms nusselt --min-reused 0 --max-reused 0)
strata_script_test(stokes/matrix_reuse_particles LABELS "stokes;particles;fast"
  SCRIPT matrix_reuse.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
  --set "Geometry/Global refinement=4" --set "Particles/Particles per cell=16"
  --set "Time/Maximum number of steps=5" --set "Time/End time=0"
  --close vrms --min-reused 0 --max-reused 0)
# Blankenbach 1a on 16 x 16 Q2-P1disc to steady state (3 s; BDF2, SUPG,
# the coupling iterated as shipped, one box per step): Nu within 1.25e-5,
# Vrms within 3.84e-5, q1 within 1.14e-4 and q2 within 1.23e-3, the errors
# measured (-1.035e-5,
# -3.19e-5, +9.42e-5, +1.02e-3) + 20%; steady to 1e-4 over the last 10% of
# the run, and the same values on 2 ranks. The test fails on each earlier
# form: Nu -5.4e-3 and Vrms -4.6e-3 when the SUPG residual lacked the
# diffusion; Nu +4.07e-4 when the boundary flux left out the SUPG rows;
# Nu -1.19e-4, Vrms -1.37e-4 with the cell diameter as SUPG length; q1
# +5.1e-2 as a point gradient (q1, q2 now from the consistent flux).
# The temperature in a box that stretches with the material
# (prm/benchmarks/stretching-diffusion.prm): A(t) cos(pi x / L(t)) at every
# node to 6e-3 (measured 4.85e-3 and 2.45e-3 at steps of 0.0125 and 0.00625,
# first order: the step is assembled on the mesh at its start; ignoring the
# mesh's motion: 0.52).
strata_script_test(energy/stretching_diffusion LABELS "energy;fast"
  SCRIPT moving_mesh_temperature.py ARGS --prm ${STRATA_PRM}/benchmarks/stretching-diffusion.prm
  --mode stretching --dt 0.0125 0.00625 --max-error 6e-3 --order 1)
strata_script_test(energy/blankenbach_1a_short NP 2 LABELS "energy;fast"
  SCRIPT blankenbach.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm --case 1a
  --set "Geometry/Global refinement=4" --set "Output/Write fields=false"
  --tolerance nusselt=1.25e-5 vrms=3.84e-5 q1=1.14e-4 q2=1.23e-3 --steady 1e-4 --compare-np 1)
# The same with entropy viscosity (Guermond et al. 2011): Nu within 3.9e-3,
# Vrms within 1.66e-3 (measured +3.23e-3, +1.38e-3, + 20%).
strata_script_test(energy/blankenbach_1a_entropy_viscosity LABELS "energy;fast"
  SCRIPT blankenbach.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm --case 1a
  --set "Geometry/Global refinement=4" --set "Output/Write fields=false"
  --set "Temperature/Stabilization=entropy viscosity"
  --tolerance nusselt=3.9e-3 vrms=1.66e-3 --steady 1e-4)
# Blankenbach 1a as shipped (32 x 32, the coupling iterated: 41 steps, 6 s):
# Nu within 1.43e-6, Vrms within 2.9e-6, q1 within 2.42e-5, q2 within
# 4.84e-5 (measured with one Stokes solve per step -1.19e-6, -2.41e-6,
# +2.01e-5, +4.03e-5, + 20%; iterated -1.18e-6, -2.36e-6, +2.01e-5,
# +4.02e-5), and 1b on 32 x 32: Nu within 9.9e-6, Vrms within 1.0e-6, q1
# within 9.2e-5, q2 within 3.6e-3 (measured +8.26e-6, +8.3e-7, +7.63e-5,
# +2.99e-3, + 20%; iterated +8.29e-6, +8.8e-7, +7.63e-5, +2.99e-3).
strata_script_test(energy/blankenbach_1a_32 LABELS "energy;validation"
  SCRIPT blankenbach.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm --case 1a
  --set "Output/Write fields=false" --tolerance nusselt=1.43e-6 vrms=2.9e-6 q1=2.42e-5
  q2=4.84e-5 --steady 1e-4)
strata_script_test(energy/blankenbach_1b_32 LABELS "energy;validation"
  SCRIPT blankenbach.py ARGS --prm ${STRATA_PRM}/blankenbach-1b.prm --case 1b
  --set "Output/Write fields=false" --tolerance nusselt=9.9e-6 vrms=1.0e-6 q1=9.2e-5
  q2=3.6e-3 --steady 1e-4)
# Blankenbach 1c (Ra 1e6) as shipped, 64 x 64, 3,916 steps to steady state
# at t = 0.16 (18 min on one core): Nu within 2.1e-5, Vrms within 1.2e-5,
# q1 within 3.8e-5, q2 within 8.8e-3 (measured +1.74e-5, +9.9e-6, +3.15e-5,
# +7.37e-3, + 20%; the issue asked for Nu within 0.5%).
strata_script_test(energy/blankenbach_1c_64 LABELS "energy;validation"
  SCRIPT blankenbach.py ARGS --prm ${STRATA_PRM}/blankenbach-1c.prm --case 1c
  --set "Output/Write fields=false" --tolerance nusselt=2.1e-5 vrms=1.2e-5 q1=3.8e-5
  q2=8.8e-3 --steady 1e-4)
# Blankenbach 2a (Ra 1e4, eta = exp(-ln(1000) T)) as shipped, 32 x 32,
# 1,010 steps to steady state at t = 0.68 (98 coupling retries): Nu within
# 1.12e-3, Vrms within 1.4e-4, q1 within 3.2e-3, q2 within 2.1e-3 (measured
# +9.33e-4, -1.16e-4, +2.65e-3, -1.76e-3, + 20%; doc/nonlinear.md).
strata_script_test(energy/blankenbach_2a LABELS "energy;validation"
  SCRIPT blankenbach.py ARGS --prm ${STRATA_PRM}/blankenbach-2a.prm --case 2a
  --set "Output/Write fields=false" --tolerance nusselt=1.12e-3 vrms=1.4e-4 q1=3.2e-3
  q2=2.1e-3 --steady 1e-4)
# The same in 3D (six stored stress components): build-up under pure shear
# in x-y with the z faces fixed, and the rigid rotation about z.
strata_script_test(rheology/maxwell_buildup_3d LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${_mx} --scheme exponential --dt 0.05 --max-error 1e-8
  --set "Dimension=3" --set "Geometry/Box origin=-0.5" --set "Geometry/Box extent=1"
  --set "Geometry/Global refinement=2" --set "Particles/Particles per cell=8")
strata_script_test(rheology/jaumann_rotation_3d LABELS "rheology;fast"
  SCRIPT maxwell.py ARGS --prm ${STRATA_PRM}/jaumann-rotation-3d.prm --mode rotation --alpha 1e6
  --scheme exponential --dt 0.06283185307179587 --max-error 1e-5)
# A NaN in the solution (here from a boundary expression 0/0) stops the run
# naming the step, the field and the cell; on 1 and 2 ranks.
foreach(_np 1 2)
  strata_script_test(output/nan_stops_np${_np} NP ${_np} LABELS "output;fast"
    SCRIPT run_failure.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
    --set "Geometry/Global refinement=3" --set "Boundary conditions/Top=normal velocity"
    --set "Boundary conditions/Top velocity=0/0"
    --expect "step 0" "NaN or Inf value in the velocity" "cell centred at")
endforeach()
# Folding (doc/folding.md): the thick-plate theory checks itself (R = 1
# gives 0, the closed form, the thin-plate limit, walls far away); the
# instantaneous growth rate of a layer whose interface the particles carry
# is within 5% of it at five wavelengths around the dominant one, and the
# wavelength of maximal growth within 5% (measured: errors below 1.2% at
# R = 100 and 2.2% at R = 1000; maximum within 0.1%).
add_test(NAME folding/thick_plate_theory
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/folding_theory.py --check)
set_tests_properties(folding/thick_plate_theory PROPERTIES LABELS "folding;fast")
strata_script_test(folding/growth_rate_r100_np2 NP 2 LABELS "folding;fast"
  SCRIPT folding_growth.py ARGS --prm ${STRATA_PRM}/folding-growth.prm --ratio 100)
strata_script_test(folding/growth_rate_r1000 LABELS "folding;validation"
  SCRIPT folding_growth.py ARGS --prm ${STRATA_PRM}/folding-growth.prm --ratio 1000)
# The folding scene on 2 ranks for its first 5 steps (refinement regions,
# random particles, a moving right side and top, plasticity): every cell
# keeps its 16 particles. The whole run and its figures: doc/folding.md.
strata_script_test(folding/folding_scene_start NP 2 LABELS "folding;fast"
  SCRIPT check_census.py ARGS --prm ${STRATA_PRM}/folding.prm
  --set "Time/End time=0.1" --set "Output/Write fields=false" --min-per-cell 16)
# The 3D folding scene (prm/folding-3d.prm: Q1-P0, 27 random particles per
# cell carrying the layer's elastic stress, moving right side and top) on a
# mesh a quarter as fine per direction, 2 ranks, 3 steps: no cell falls
# below its minimum of 14 particles (half of 27, rounded up), none is lost
# through the closed faces. The full-size run: doc/particles.md, "3D".
strata_script_test(folding/folding_3d_start NP 2 LABELS "folding;particles;fast"
  SCRIPT check_census.py ARGS --prm ${STRATA_PRM}/folding-3d.prm
  --set "Geometry/Cells per direction=16, 4, 5" --set "Time/End time=0.06"
  --set "Output/Write fields=false" --min-per-cell 14)

# Stability at extreme parameters (doc/extremes.md): each case converges to
# the expected answer or stops with a message naming the cause; no NaN in
# the output, no hang, no crash (tests/scripts/extreme.py). Label
# 'extremes' (ctest -L extremes runs all); the cases that take seconds are
# also 'fast' and in the default suite, the others also 'validation'.
function(strata_extreme name)
  cmake_parse_arguments(E "FAST" "NP" "ARGS" ${ARGN})
  set(_labels extremes)
  if(E_FAST)
    list(APPEND _labels fast)
  else()
    list(APPEND _labels validation)
  endif()
  if(NOT E_NP)
    set(E_NP 1)
  endif()
  strata_script_test(extremes/${name} NP ${E_NP} LABELS "${_labels}" SCRIPT extreme.py
    ARGS ${E_ARGS})
endfunction()
# Viscosity contrast 1 to 1e10 (SolCx, Q2-P1disc on 32 x 32, jump on a cell
# face): the iterative solver converges and the relative velocity error
# stays at its discretisation value (measured 7.7e-6 at 1, 1.42e-4 at 1e2,
# 1.65e-4 from 1e4 on).
# Bounds: 1.5 times the measured value at contrast 1 (u 7.70e-6, p_L2
# 7.56e-5); from 1e2 on 2e-4 and 1.2e-4, 1.2-1.4 times the measured
# (u 1.42e-4 at 1e2, 1.65e-4 from 1e4; p_L2 9.15e-5, 9.22e-5).
foreach(_c 1 1e2 1e4 1e6 1e8 1e10)
  if(_c STREQUAL "1" OR _c STREQUAL "1e10")
    set(_fast FAST)
  else()
    set(_fast)
  endif()
  if(_c STREQUAL "1")
    set(_u_max 1.15e-5)
    set(_p_max 1.15e-4)
  else()
    set(_u_max 2e-4)
    set(_p_max 1.2e-4)
  endif()
  strata_extreme(solcx_contrast_${_c} ${_fast} ARGS --prm ${_cx}
    --set "Benchmark/SolCx/Viscosity right=${_c}"
    --check "last['converged'] == 1" "last['u_L2'] / last['vrms'] < ${_u_max}"
            "last['p_L2'] < ${_p_max}")
endforeach()
# The same with the viscosity from particles (Q1-P0, 16 random per cell,
# bilinear weights) at 1e10: error as at 1e6 (measured 1.15e-2).
strata_extreme(solcx_contrast_1e10_particles FAST ARGS --prm ${_cx}
  --set "Benchmark/SolCx/Viscosity right=1e10" --set "Discretization/Stokes element=Q1-P0"
  --set "Particles/Particles per cell=16" --set ${_random}
  --check "last['u_L2'] / last['vrms'] < 0.015")
# Deborah number De = alpha / T from 1e-3 to 1e3 (Maxwell build-up to
# T = 5, relaxation time alpha = eta / mu), with dte = 0.005 and 1: dte/alpha
# from 1e-6 to 200. The exponential update is exact (measured below 5e-10);
# the paper's update is first order, error dte / (2 alpha) for small
# dte/alpha and at most 0.23 (at dte ~ alpha), exact at steady state.
set(_maxwell_error "max(abs(r['stress_xx_mean'] / (2e-3 * (1 - math.exp(-r['time'] / A))) - 1) for r in rows if r['time'] > 0)")
foreach(_de 1e-3 1e3)
  if(_de STREQUAL "1e-3")
    set(_alpha 5e-3)
    set(_mu 200)
  else()
    set(_alpha 5e3)
    set(_mu 2e-4)
  endif()
  foreach(_dte 0.005 1)
    string(REPLACE "A" "${_alpha}" _err "${_maxwell_error}")
    if(_dte STREQUAL "1")
      set(_fast FAST)
    else()
      set(_fast)
    endif()
    strata_extreme(maxwell_deborah_${_de}_dte_${_dte}_exponential ${_fast} ARGS --prm ${_mx}
      --set "Materials/Shear modulus=${_mu}" --set "Materials/Elastic time step=${_dte}"
      --set "Time/Fixed time step=${_dte}" --set "Materials/Stress update=exponential"
      --check "${_err} < 1e-8")
    strata_extreme(maxwell_deborah_${_de}_dte_${_dte}_paper ${_fast} ARGS --prm ${_mx}
      --set "Materials/Shear modulus=${_mu}" --set "Materials/Elastic time step=${_dte}"
      --set "Time/Fixed time step=${_dte}" --set "Materials/Stress update=paper"
      --check "${_err} < min(0.25, 0.6 * ${_dte} / ${_alpha})")
  endforeach()
endforeach()
# 1 and 100 particles per cell (SolCx, Q1-P0, jump on a face). One per cell
# cannot carry the automatic (bilinear) weights: refused, naming the
# parameter. With constant weights one point per cell converges to a
# coarse answer (measured 11.0%, 16 per cell 1.15%); 100 per cell as 16.
strata_extreme(particles_1_per_cell_automatic FAST ARGS --prm ${_cx}
  --set "Discretization/Stokes element=Q1-P0" --set "Particles/Particles per cell=1"
  --set ${_random} --stop "Particles/Particles per cell" "need at least 4")
strata_extreme(particles_1_per_cell_constant FAST ARGS --prm ${_cx}
  --set "Discretization/Stokes element=Q1-P0" --set "Particles/Particles per cell=1"
  --set "Particles/Weights=constant" --set ${_random}
  --check "last['converged'] == 1" "last['u_L2'] / last['vrms'] < 0.12")
strata_extreme(particles_100_per_cell FAST ARGS --prm ${_cx}
  --set "Discretization/Stokes element=Q1-P0" --set "Particles/Particles per cell=100"
  --set ${_random} --check "last['u_L2'] / last['vrms'] < 0.012")
# Strain above 100: the driven cavity (20 x 20, 4 per cell, Courant number
# 1) to t = 100 (nominal shear strain U t / L = 100, 1817 steps): no cell
# below 3 particles, none lost, vrms of the steady flow within 5% (measured
# 2.5%). The fast form stops at t = 10.
foreach(_end 10 100)
  if(_end STREQUAL "10")
    set(_fast FAST)
  else()
    set(_fast)
  endif()
  strata_extreme(driven_cavity_strain_${_end} ${_fast} ARGS --prm ${STRATA_PRM}/driven-cavity.prm
    --set "Geometry/Cells per direction=20" --set "Particles/Particles per cell=4"
    --set "Time/Maximum number of steps=0" --set "Time/End time=${_end}"
    --set "Time/Courant number=1" --set "Output/Write fields=false" --timeout 900
    --check "last['time'] >= ${_end}" "min(col('particles_min_per_cell')) >= 3"
            "sum(col('particles_lost')) == 0" "max(col('vrms')) / min(col('vrms')) < 1.05")
endforeach()
# Yield stress near zero and very large. Maxwell build-up capped at 1e-12
# and at 1e12 (never reached): exact to 1e-8. The extension (shortened as
# in rheology/extension_short): with yield 1e12 the layer loads
# elastically throughout (every check of extension.py); with yield 1e-3
# (3e-9 of the scene's) the layer becomes 1e5 times weaker than its
# surroundings: the solver converges on every step (at most 171 outer
# iterations, measured) and the layer's stress saturates at the yield
# stress; with FGMRES restarting after 50 search directions it stopped at
# step 27, naming the contrast and 'Materials/Minimum viscosity'. With that
# bound (1e-2) it converges.
foreach(_y 1e-12 1e12)
  strata_script_test(extremes/maxwell_yield_${_y} LABELS "extremes;fast"
    SCRIPT maxwell.py ARGS --prm ${_mx} --scheme exponential --dt 0.05 --yield-stress ${_y}
    --max-error 1e-8)
endforeach()
strata_script_test(extremes/extension_yield_1e12 LABELS "extremes;validation"
  SCRIPT extension.py ARGS --prm ${STRATA_PRM}/extension.prm ${_ext_short}
  --set "Materials/Yield stress=layer: 1e12" --yield-stress 1e12)
strata_extreme(extension_yield_1e-3 FAST ARGS --prm ${STRATA_PRM}/extension.prm ${_ext_short}
  --set "Materials/Yield stress=layer: 1e-3"
  --check "last['time'] >= 0.11" "min(col('converged')) == 1"
          "abs(last['stress_II_max'] / 1e-3 - 1) < 1e-3" "sum(col('particles_lost')) == 0")
strata_extreme(extension_yield_1e-3_bounded ARGS --prm ${STRATA_PRM}/extension.prm ${_ext_short}
  --set "Materials/Yield stress=layer: 1e-3" --set "Materials/Minimum viscosity=1e-2"
  --check "last['time'] >= 0.11" "last['stress_II_max'] < 0.05" "sum(col('particles_lost')) == 0")
# Cells of aspect ratio 1:10 and 10:1 (SolCx on 8 x 80 and 80 x 8 cells):
# the solver converges and the error is no worse than on 8 x 8 square cells
# (measured, Q2-P1disc: 1.042e-2 and 3.5e-4 against 1.044e-2; Q1-P0: 0.204
# and 8.9e-3 against 0.205).
foreach(_e Q2-P1disc Q1-P0)
  if(_e STREQUAL "Q2-P1disc")
    set(_tall 0.0105)
    set(_wide 4e-4)
  else()
    set(_tall 0.206)
    set(_wide 0.0095)
  endif()
  strata_extreme(aspect_ratio_1_10_${_e} FAST ARGS --prm ${_cx}
    --set "Discretization/Stokes element=${_e}" --set "Geometry/Global refinement=3"
    --set "Geometry/Cells per direction=1, 10"
    --check "last['converged'] == 1" "last['u_L2'] / last['vrms'] < ${_tall}")
  strata_extreme(aspect_ratio_10_1_${_e} FAST ARGS --prm ${_cx}
    --set "Discretization/Stokes element=${_e}" --set "Geometry/Global refinement=3"
    --set "Geometry/Cells per direction=10, 1"
    --check "last['converged'] == 1" "last['u_L2'] / last['vrms'] < ${_wide}")
endforeach()
# A Courant number far too large. With particles: refused at the start.
# A fixed step 1e6 (the flow crosses a cell in about 145): capped at one
# cell, said so; no particle lost, no cell below the minimum (8, the
# points of Q2's default coefficient reconstruction). Without particles
# (Blankenbach 1a, 16 x 16, Courant number 100): capped at a quarter of the
# box, said so, and the same steady state as the shipped Courant number 8
# (Nu and Vrms within the bounds of energy/blankenbach_1a_short; uncapped,
# Nu was 47% off without any solver failing).
set(_sb ${STRATA_PRM}/sinking-block.prm)
strata_extreme(courant_5_particles FAST ARGS --prm ${_sb} --set "Time/Courant number=5"
  --stop "Time/Courant number" "at most 1")
strata_extreme(fixed_step_1e6_particles FAST ARGS --prm ${_sb}
  --set "Time/Fixed time step=1e6" --set "Time/End time=0" --set "Time/Maximum number of steps=10"
  --set "Output/Write fields=false" --expect-output "steps are capped"
  --check "last['capped_time_steps'] == 10" "min(col('particles_min_per_cell')) >= 8"
          "sum(col('particles_lost')) == 0")
strata_extreme(courant_100_temperature FAST ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm
  --set "Geometry/Global refinement=4" --set "Time/Courant number=100" --set "Time/End time=2"
  --set "Time/Steady state tolerance=1e-5" --set "Output/Write fields=false"
  --set "Temperature/Coupling iterations=1"
  --expect-output "steps are capped" "a quarter is the most" "Steady state"
  --check "abs(last['nusselt'] / 4.884409 - 1) < 1.25e-5" "abs(last['vrms'] / 42.864947 - 1) < 3.84e-5")
# The same with flow and temperature iterated within each step (doc/method.md
# section 7): capped at one box per step, the same steady state in fewer
# steps (measured 41 against 190; bound 50), every step's iterations
# converged within the 10 allowed. And a coupling given too few iterations
# for its tolerance (4 for 1e-5): steps fail (measured 25 times), are
# repeated with half their length, said so, and the run still reaches the
# same steady state (in 124 steps).
set(_coupled_steps 50)
strata_extreme(courant_100_coupled FAST ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm
  --set "Geometry/Global refinement=4" --set "Time/Courant number=100" --set "Time/End time=2"
  --set "Time/Steady state tolerance=1e-5" --set "Output/Write fields=false"
  --set "Temperature/Coupling iterations=10" --set "Temperature/Coupling tolerance=1e-4"
  --expect-output "steps are capped" "with the iterated coupling" "Steady state"
  --check "abs(last['nusselt'] / 4.884409 - 1) < 1.25e-5" "abs(last['vrms'] / 42.864947 - 1) < 3.84e-5"
          "max(col('coupling_iterations')) <= 10" "last['coupling_retries'] == 0"
          "max(col('coupling_change')) <= 1e-4" "last['step'] < ${_coupled_steps}")
strata_extreme(coupling_retry FAST ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm
  --set "Geometry/Global refinement=4" --set "Time/Courant number=32" --set "Time/End time=2"
  --set "Time/Steady state tolerance=1e-5" --set "Output/Write fields=false"
  --set "Temperature/Coupling iterations=4" --set "Temperature/Coupling tolerance=1e-5"
  --expect-output "did not converge; the step is repeated with half its length" "Steady state"
  --check "abs(last['nusselt'] / 4.884409 - 1) < 1.25e-5" "abs(last['vrms'] / 42.864947 - 1) < 3.84e-5"
          "last['coupling_retries'] >= 1" "max(col('coupling_change')) <= 1e-5")
# A NaN or Inf: detected, the run stops naming the step, the field and the
# place (output/nan_stops_np*: a boundary velocity 0/0). A bad initial or
# fixed temperature is caught before the first solve, naming the
# temperature parameters (not the velocity it would poison).
set_tests_properties(output/nan_stops_np1 output/nan_stops_np2 PROPERTIES
  LABELS "output;fast;extremes")
foreach(_case "Initial temperature=sqrt(y - 2)" "Fixed temperature=bottom: 1/0")
  string(REGEX REPLACE "=.*" "" _name "${_case}")
  string(REPLACE " " "_" _name "${_name}")
  strata_script_test(extremes/nan_${_name} LABELS "extremes;fast" SCRIPT run_failure.py
    ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm --set "Geometry/Global refinement=3"
    --set "Temperature/${_case}"
    --expect "initial temperature has a NaN or Inf value" "Temperature/Initial temperature"
             "cell centred at")
endforeach()
# The study runner (contrib/study.py, doc/studies/): sweep, errors, a failed
# run kept with its message, the Pareto front, resume.
strata_script_test(tools/study_runner LABELS "tools;fast" SCRIPT study_runner.py)
# Only what the scene requires (doc/memory.md): a viscous scene's particles
# carry material and weights only and no temperature field exists; a
# Maxwell layer with yield adds the stress and plastic strain; a thermal
# scene adds a temperature field but nothing on the particles.
# And the memory: the peak resident memory of one-step runs with 16 and 64
# particles per cell gives the cost of a particle, at least its stored data
# (8 (2 dim + K) + 8 bytes) and at most 1.5 times the measured (viscous,
# refinement 5: 189 bytes; viscoelastic-plastic, refinement 5: 232; thermal,
# refinement 6: 125); the start-up line's estimate within 15% of the peak
# (measured 1-4%). Refinements at which the particles' memory (15-23 MB)
# stands above the peak's noise of a few MB: at refinement 4 (4 MB) a run
# beside the suite measured 82 bytes, below the 104 stored.
strata_script_test(footprint/viscous LABELS "footprint;fast" SCRIPT footprint.py
  ARGS --prm ${_sb} --set "Geometry/Global refinement=3"
  --properties material reference_weight weight
  --memory-refinement 5 --memory-ppc 16 64 --max-bytes-per-particle 285 --estimate-factor 1.15)
strata_script_test(footprint/viscoelastic_plastic LABELS "footprint;fast" SCRIPT footprint.py
  ARGS --prm ${STRATA_PRM}/extension.prm --set "Geometry/Global refinement=3"
  --properties material reference_weight weight stress_xx stress_yy stress_xy plastic_strain yielding
  --memory-refinement 5 --memory-ppc 16 64 --max-bytes-per-particle 348 --estimate-factor 1.15)
strata_script_test(footprint/thermal LABELS "footprint;fast" SCRIPT footprint.py
  ARGS --prm ${STRATA_PRM}/crystals.prm --set "Geometry/Global refinement=3"
  --set "Temperature/Initial temperature file=" --set "Temperature/Initial temperature=1 - y"
  --properties material reference_weight weight --temperature
  --memory-refinement 6 --memory-ppc 16 64 --max-bytes-per-particle 188 --estimate-factor 1.15)

# Checkpoint and restart (tests/scripts/restart.py, doc/restart.md): the
# extension scene shortened to 24 x 8 cells and 30 steps (viscoelastic-
# plastic stress on particles, yielding from step 16 after a timed change of
# the yield stress at step 5, the right face moving with the mesh, tracers,
# field and particle output every 5 steps), checkpoints every 10 steps. A
# run stopped at step 15, killed with SIGKILL after its first checkpoint,
# stopped by a signal, or with its newest checkpoint truncated, resumes and
# ends with the statistics, tracers and output of the uninterrupted run: bit
# for bit on the same ranks, to 1e-6 when a 1-rank checkpoint is resumed on 2.
set(_restart --prm ${STRATA_PRM}/extension.prm --set "Geometry/Global refinement=3"
  --set "Time/End time=0.03" --set "Particles/Particles per cell=9"
  --set "Timed changes/Changes=0.005: Materials/Yield stress = layer: 5e4"
  --set "Output/Interval=5" --every 10 --stop-at 15)
foreach(_np 1 2)
  strata_script_test(restart/stop_np${_np} NP ${_np} LABELS "restart;fast"
    SCRIPT restart.py ARGS ${_restart} --mode stop)
  strata_script_test(restart/kill_np${_np} NP ${_np} LABELS "restart;fast"
    SCRIPT restart.py ARGS ${_restart} --mode kill)
  strata_script_test(restart/signal_np${_np} NP ${_np} LABELS "restart;fast"
    SCRIPT restart.py ARGS ${_restart} --mode signal)
endforeach()
strata_script_test(restart/np1_to_np2 NP 2 LABELS "restart;fast"
  SCRIPT restart.py ARGS ${_restart} --np 1 --resume-np 2 --mode stop
  --close vrms max_velocity stress_xx_mean stress_yy_mean stress_II_max yielding_fraction
  plastic_strain_max box_upper_x _x _stress_xx _stress_yy _stress_II)
# The same for a temperature scene: BDF2 needs the two temperatures before
# the step and the step between them, the entropy viscosity its largest
# value, the steady-state test its window (Blankenbach 1a, 8 x 8, stopped
# at step 15 of 30 and resumed from the checkpoint of step 10).
foreach(_np 1 2)
  strata_script_test(restart/temperature_np${_np} NP ${_np} LABELS "restart;energy;fast"
    SCRIPT restart.py ARGS --prm ${STRATA_PRM}/blankenbach-1a.prm
    --set "Geometry/Global refinement=3" --set "Time/Maximum number of steps=30"
    --set "Temperature/Stabilization=entropy viscosity" --set "Output/Interval=5"
    --every 10 --stop-at 15 --mode stop)
endforeach()
# An adapted mesh: the sinking block adapted twice at the start and every 4
# steps (levels 3 to 6), checkpoints every 5 steps, stopped at step 12 and
# resumed from step 10 (two adaptations before, two after): the census
# exactly, the flow to 1e-6. Not bit for bit: deal.II numbers the cells of an
# adapted mesh in the order of its history and those of the loaded mesh in
# the order of its tree, so sums over cells run in another order (measured:
# time and the solver's last residual differ from the tenth digit on).
foreach(_np 1 2)
  strata_script_test(restart/adaptivity_np${_np} NP ${_np} LABELS "restart;adaptivity;fast"
    SCRIPT restart.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
    --set "Geometry/Global refinement=4" --set "Adaptivity/Interval=4"
    --set "Adaptivity/Initial adaptation steps=2"
    --set "Adaptivity/Minimum refinement level=3" --set "Adaptivity/Maximum refinement level=6"
    --set "Time/Maximum number of steps=20" --set "Time/End time=1e9" --set "Output/Interval=5"
    --every 5 --stop-at 12 --mode stop --round-off
    --close vrms max_velocity time dt block_volume block_mean_height)
endforeach()
# The particles' velocity extrapolated from the last two solves: the last
# solve's velocity is the checkpoint's solution, so a resumed run
# extrapolates alike, bit for bit (the Rayleigh-Taylor scene, uniform 32^2,
# stopped at step 15 of 30, resumed from step 10).
foreach(_np 1 2)
  strata_script_test(restart/extrapolated_velocity_np${_np} NP ${_np} LABELS "restart;particles;fast"
    SCRIPT restart.py ARGS --prm ${STRATA_PRM}/rayleigh-taylor.prm
    --set "Adaptivity/Interval=0" --set "Adaptivity/Initial adaptation steps=0"
    --set "Time/Maximum number of steps=30" --set "Time/End time=1e9" --set "Output/Interval=5"
    --every 10 --stop-at 15 --mode stop)
endforeach()
strata_script_test(restart/corrupt_np1 LABELS "restart;fast"
  SCRIPT restart.py ARGS ${_restart} --mode corrupt --stop-at 25)
strata_script_test(restart/errors_np2 NP 2 LABELS "restart;fast"
  SCRIPT restart.py ARGS ${_restart} --mode errors)

# The test suite itself (issue 14): every test is labelled 'fast' (the
# default suite) or 'validation' (long runs), so that no long run slips
# into the default suite unlabelled; and contrib/setup.sh refuses a build
# folder configured for another checkout.
add_test(NAME tools/labels_fast_or_validation
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/check_labels.py --build ${CMAKE_BINARY_DIR}
          --ctest ${CMAKE_CTEST_COMMAND})
set_tests_properties(tools/labels_fast_or_validation PROPERTIES LABELS "tools;fast")
strata_script_test(input/setup_foreign_build_dir LABELS "input;fast" SCRIPT setup_build_dir.py)

# Comments and documents cite only what is inside the repository: the method
# as "doc/method.md section N" (with sections the page has), no folder of
# notes beside the repository and no absolute path of one machine
# (tests/scripts/check_citations.py; issue 21). The second test runs the
# checker on a small tree of good and bad examples.
add_test(NAME docs/citations_inside_repository
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/check_citations.py --root ${CMAKE_SOURCE_DIR})
add_test(NAME docs/citations_checker_self_test
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/check_citations.py --self-test)
set_tests_properties(docs/citations_inside_repository docs/citations_checker_self_test
  PROPERTIES LABELS "docs;fast")

# The layers of doc/architecture.md: a module includes only the modules
# listed before it (tests/scripts/check_layers.py reads the order from the
# document; issue 21). The second test runs the checker on examples.
add_test(NAME tools/layers_follow_architecture
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/check_layers.py --root ${CMAKE_SOURCE_DIR})
add_test(NAME tools/layers_checker_self_test
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/check_layers.py --self-test)
set_tests_properties(tools/layers_follow_architecture tools/layers_checker_self_test
  PROPERTIES LABELS "tools;fast")

# Every C++ file is formatted as .clang-format says (clang-format 14; with
# another version the test is skipped; issue 21).
add_test(NAME tools/clang_format_clean
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/check_format.py --root ${CMAKE_SOURCE_DIR})
set_tests_properties(tools/clang_format_clean PROPERTIES LABELS "tools;fast" SKIP_RETURN_CODE 77)

# Right answers or a clear stop (issue 14): output paths, memory, signals,
# checkpoints that belong to a run.
# Every path a run writes is checked before the first solve (a file where
# fields/ or checkpoints/ should be, a folder where statistics.csv should
# be: exit 2 naming 'Output directory' and the path, nothing changed); a
# folder replaced by a file during the run stops it with one message
# (exit 3; before: 'internal error ... filesystem error', once per rank).
# A run too large for the memory is refused at once with the estimate
# (measured before, under a 3 GiB address-space limit: 'Global refinement =
# 12' ended after 41 s in a p4est malloc abort, 'Cells per direction =
# 100000, 100000' without a limit took the machine's memory until it was
# killed after 267 s); the scene as given runs under the limit, its
# estimate within a factor 1.5 of the measured peak.
foreach(_np 1 2)
  strata_script_test(output/paths_np${_np} NP ${_np} LABELS "output;input;fast"
    SCRIPT output_paths.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
    --set "Geometry/Global refinement=4" --set "Time/End time=0"
    --set "Time/Maximum number of steps=200")
  if(_np EQUAL 1)
    # Past the check, under 0.6 GiB, refinement 7 fails in a C++
    # allocation: 'out of memory', exit 3 (before: internal error, exit 4;
    # other limits fail inside ML or p4est, which abort on their own).
    set(_oom --oom-set "Geometry/Global refinement=7" --oom-limit-gb 0.6)
  else()
    set(_oom)
  endif()
  strata_script_test(input/memory_limit_np${_np} NP ${_np} LABELS "input;fast"
    SCRIPT memory_limit.py ARGS --prm ${STRATA_PRM}/sinking-block.prm
    --set "Time/End time=0" --set "Time/Maximum number of steps=1"
    --set "Output/Write fields=false" --limit-gb 3 --max-seconds 5 ${_oom})
endforeach()
# Signals during a long step (the restart scene at refinement 6, a few
# seconds per step): the first SIGINT or SIGTERM is acknowledged within 1 s
# naming the step, a second ends the run within 2 s with 128 + signal and
# no checkpoint (before: nothing was printed and both waited for the step).
foreach(_np 1 2)
  strata_script_test(restart/interrupt_np${_np} NP ${_np} LABELS "restart;fast"
    SCRIPT restart.py ARGS ${_restart} --set "Geometry/Global refinement=6" --mode interrupt)
endforeach()
strata_script_test(restart/interrupt_sigterm_np1 LABELS "restart;fast"
  SCRIPT restart.py ARGS ${_restart} --set "Geometry/Global refinement=6" --mode interrupt
  --signal SIGTERM)
# Checkpoints belong to one run: a new run next to another run's
# checkpoints is refused and changes nothing (before: it ran, pruned by
# counting the old slots and mixed its output with theirs); a resume from
# an older slot whose newer slots are damaged keeps its new checkpoint.
strata_script_test(restart/ownership_np1 LABELS "restart;fast"
  SCRIPT restart.py ARGS ${_restart} --mode ownership)
# The free surface (issue 18, doc/free-surface.md). The relaxation of case
# 1 of Crameri et al. (2012; prm/benchmarks/topography-relaxation.prm): the
# relaxation time of the amplitude over its first three e-foldings against
# the linear solution (contrib/strata_tools/topography_relaxation.py),
# 14.81 kyr. Measured: +0.07% on 25 km cells (as shipped), +0.07% on
# 12.5 km with steps of 0.5 kyr; with particles on 2 ranks repartitioned every 3 steps +0.32%
# (over 20 kyr), adapted by the velocity between 50 and 12.5 km cells
# every 5 steps +0.29% (over 20 kyr; +0.40% over 30), none lost.
set(_relax --prm ${STRATA_PRM}/benchmarks/topography-relaxation.prm)
strata_script_test(free_surface/relaxation_crameri LABELS "free_surface;fast"
  SCRIPT free_surface.py ARGS ${_relax} --mode relaxation --tolerance 2e-3)
strata_script_test(free_surface/relaxation_crameri_12km LABELS "free_surface;validation"
  SCRIPT free_surface.py ARGS ${_relax} --set "Geometry/Global refinement=3"
  --set "Time/Fixed time step=1.57788e10" --mode relaxation --tolerance 1e-3)
strata_script_test(free_surface/relaxation_particles_np2 NP 2 LABELS "free_surface;particles;fast"
  SCRIPT free_surface.py ARGS ${_relax} --set "Geometry/Global refinement=2"
  --set "Time/End time=6.31152e11" --set "Particles/Particles per cell=16"
  --set "Particles/Repartition interval=3" --mode relaxation --tolerance 5e-3 --particles-lost)
strata_script_test(free_surface/relaxation_adaptive_np2 NP 2 LABELS "free_surface;adaptivity;fast"
  SCRIPT free_surface.py ARGS ${_relax} --set "Geometry/Global refinement=2"
  --set "Time/End time=6.31152e11" --set "Particles/Particles per cell=16"
  --set "Adaptivity/Interval=5" --set "Adaptivity/Minimum refinement level=1"
  --set "Adaptivity/Maximum refinement level=3" --set "Adaptivity/Criteria=velocity"
  --mode relaxation --tolerance 6e-3 --particles-lost)
# 3D: cos(k x) cos(k y) over a quarter of the wavelength's square (the free-
# slip sides are its symmetry planes) on a uniform layer, 16 x 16 x 8
# cells: +1.26% over 10 kyr, as over 20 (+5.5% on half the resolution: second order, as the
# piecewise linear surface allows).
set(_relax_3d ${_relax} --set "Dimension=3"
  --set "Geometry/Box origin=0,0,0" --set "Geometry/Box extent=1.4e6,1.4e6,7e5"
  --set "Geometry/Cells per direction=2,2,1" --set "Geometry/Global refinement=3"
  --set "Materials/Viscosity=mantle: 1e21, lid: 1e21" --set "Materials/Layout=lid: z > 6e5"
  --set "Free surface/Initial topography=7000*cos(2*pi*x/2.8e6)*cos(2*pi*y/2.8e6)"
  --mode relaxation --tolerance 2e-2
  --wavenumber 3.173487812970262e-06 --depth 7e5 --viscosity 1e21 --density 3300 --gravity 10)
strata_script_test(free_surface/relaxation_3d LABELS "free_surface;fast"
  SCRIPT free_surface.py ARGS ${_relax_3d} --set "Time/End time=3.15576e11")
# The diffusion of topography (Free surface/Topography diffusivity) on top
# of case 1's relaxation, kappa k^2 = 0.94 / tau: the decay of the cosine
# at 1/tau + ln(1 + dt kappa k^2) / dt, backward Euler's rate, to 0.2%
# (measured +0.03%; against the continuous 1/tau + kappa k^2 +1.53% at
# this step, first order in it). In 3D (validation) over 2D faces, the
# cosine's kappa |k|^2 = 2 kappa k^2.
strata_script_test(free_surface/topography_diffusion LABELS "free_surface;fast"
  SCRIPT free_surface.py ARGS ${_relax} --set "Time/End time=7.8894e11" --mode relaxation
  --tolerance 2e-3 --diffusivity 0.4)
strata_script_test(free_surface/topography_diffusion_3d LABELS "free_surface;validation"
  SCRIPT free_surface.py ARGS ${_relax_3d} --set "Time/End time=6.31152e11" --diffusivity 0.2)
# A surface load (Free surface/Surface load) q0 cos(k x), q0 = rho g h0, on
# case 1 without its topography: the surface sinks towards -h0 cos(k x) with
# case 1's relaxation time (to 0.2%, measured -0.09% over 30 kyr); under
# the same load the topography -h0 cos(k x) carries it and stays
# (measured: 1.3e-4 of h0, the finite amplitude's; with the load's sign
# wrong it would invert).
strata_script_test(free_surface/surface_load LABELS "free_surface;fast"
  SCRIPT free_surface.py ARGS ${_relax} --set "Time/End time=9.46728e11" --mode loading
  --tolerance 2e-3 --agreement 1e-3)
# The flexure of an elastic plate under a surface load
# (prm/benchmarks/plate-flexure.prm): after 100 kyr (the mantle relaxed
# in about 9 kyr) the deflection of the plate over a relaxed fluid, 341.39
# m, to 0.2% (measured -0.03%; the thin-plate solution is 1.3% lower), no
# particle lost.
strata_script_test(free_surface/plate_flexure LABELS "free_surface;particles;fast"
  SCRIPT free_surface.py ARGS --prm ${STRATA_PRM}/benchmarks/plate-flexure.prm --mode flexure
  --tolerance 2e-3 --plate 2.5e4 --shear-modulus 5e11 --depth 5e5 --density 3300 --gravity 10
  --wavelength 5e5 --load 3.3e7)
# The order in time of the surface motion (50 km cells, 30 kyr in steps of
# 7.5, 3.75 and 1.875 kyr, tau = 14.8 kyr) at an amplitude of 7 m, where the
# motion is linear: second order with the stabilisation at theta = 1/2
# (measured 2.06), first without (1.06). At the benchmark's 7 km the slope
# term of the kinematic condition (u_x dh/dx, explicit) adds a first-order
# error of relative size k h0 (doc/free-surface.md).
foreach(_theta 0.5 0)
  if(_theta STREQUAL "0.5")
    set(_order --min-order 1.8 --max-order 2.2)
  else()
    set(_order --min-order 0.9 --max-order 1.2)
  endif()
  strata_script_test(free_surface/time_order_theta_${_theta} LABELS "free_surface;fast"
    SCRIPT free_surface.py ARGS ${_relax} --set "Geometry/Global refinement=1"
    --set "Time/End time=9.46728e11" --set "Free surface/Stabilisation theta=${_theta}"
    --set "Free surface/Initial topography=7 * cos(2 * pi * x / 2.8e6)" --mode time-order --steps 2.36682e11 1.18341e11 5.91705e10 ${_order})
endforeach()
# The "drunken sailor" of Kaus et al. (2010;
# prm/benchmarks/free-surface-rayleigh-taylor.prm, 32 x 32 cells, 3 Myr):
# without stabilisation steps of 5 kyr make the surface slosh, and the run
# stops with exit 3 naming the step (step 36), its statistics kept; with
# theta = 1/2 steps of 50 and 100 kyr (10 and 20 times that) run to the
# end, no particle lost, the topography at the end within 1.9% and 6.9% of
# that of steps of 20 kyr (3.9% and 8.8% of steps of 10 kyr, a reference
# that costs twice as much).
strata_script_test(free_surface/drunken_sailor LABELS "free_surface;particles;fast"
  SCRIPT free_surface.py ARGS --prm ${STRATA_PRM}/benchmarks/free-surface-rayleigh-taylor.prm
  --set "Geometry/Global refinement=5" --set "Time/End time=9.46728e13" --mode stability
  --unstable 1.57788e11 --unstable-set "Free surface/Stabilisation theta=0"
  --stable 1.57788e12 3.15576e12 --reference 6.31152e11 --agreement 0.1)
# The same scene on 2 ranks, repartitioned every 10 steps: no particle
# lost at the free surface, and steps of 50 kyr agree with steps of 20 kyr
# as on one rank (within 5%; measured 2.69%, the same as on one rank).
strata_script_test(free_surface/drunken_sailor_np2 NP 2 LABELS "free_surface;particles;fast"
  SCRIPT free_surface.py ARGS --prm ${STRATA_PRM}/benchmarks/free-surface-rayleigh-taylor.prm
  --set "Geometry/Global refinement=5" --set "Time/End time=9.46728e13" --mode stability
  --stable 1.57788e12 --reference 6.31152e11 --agreement 0.05)
# The surface moving along its normal instead of vertically: the same
# relaxation time on 50 km cells (-0.20% both).
strata_script_test(free_surface/relaxation_normal_motion LABELS "free_surface;fast"
  SCRIPT free_surface.py ARGS ${_relax} --set "Geometry/Global refinement=1"
  --set "Free surface/Surface motion=normal" --mode relaxation --tolerance 5e-3)
# The temperature on a moving mesh advects with the flow's velocity less the
# mesh's. Under case 1's relaxing surface a temperature T = y / H that is
# only advected stays T H = y0 at each tracer (near the surface over crest,
# node and trough, and at 200 km depth): within 1.5% of the largest
# displacement over 10 steps of 1 kyr (measured 0.84%, at depth; 0.91% over
# 20 steps; it halves with the step), where a temperature that ignored the
# mesh's motion is off by 70-102% of it. On 2 ranks with particles and an
# adapting mesh: 0.85%.
strata_script_test(free_surface/temperature_advection LABELS "free_surface;energy;fast"
  SCRIPT moving_mesh_temperature.py ARGS ${_relax} --mode surface
  --set "Time/End time=3.15576e11" --max-error 0.015)
strata_script_test(free_surface/temperature_advection_np2 NP 2
  LABELS "free_surface;energy;adaptivity;fast"
  SCRIPT moving_mesh_temperature.py ARGS ${_relax} --mode surface
  --set "Time/End time=3.15576e11" --set "Particles/Particles per cell=16"
  --set "Adaptivity/Interval=3" --set "Adaptivity/Minimum refinement level=1"
  --set "Adaptivity/Maximum refinement level=3" --set "Adaptivity/Criteria=velocity"
  --max-error 0.015)
# A box stretched under a free surface (prm/benchmarks/free-surface-
# extension.prm): the uniform pure shear and its flat, sinking surface, the
# conductive temperature it carries and the heat flux out of the surface,
# all on the scheme's own recurrence to 1e-9 (measured 6e-12 and below with
# the solver's tolerance 1e-10; at the default 1e-8, 2e-9 with geometric
# multigrid, 2e-10 with AMG), 16 particles per cell, none lost; the same with the
# surface moving along its normal (w_box + ((u - w_box).n) n); in 3D on 2
# ranks with 64 per cell and the solver's tolerance 1e-11, to 1e-10
# (measured 3e-12 and below; at the default tolerance 1e-8: 3.6e-9).
strata_script_test(free_surface/extension LABELS "free_surface;energy;particles;fast"
  SCRIPT free_surface_extension.py ARGS --prm ${STRATA_PRM}/benchmarks/free-surface-extension.prm
  --set "Stokes solver/Relative tolerance=1e-10")
strata_script_test(free_surface/extension_normal_motion LABELS "free_surface;energy;particles;fast"
  SCRIPT free_surface_extension.py ARGS --prm ${STRATA_PRM}/benchmarks/free-surface-extension.prm
  --set "Stokes solver/Relative tolerance=1e-10" --set "Free surface/Surface motion=normal")
strata_script_test(free_surface/extension_3d_np2 NP 2 LABELS "free_surface;energy;particles;fast"
  SCRIPT free_surface_extension.py ARGS --prm ${STRATA_PRM}/benchmarks/free-surface-extension.prm
  --set "Dimension=3" --set "Geometry/Box extent=2, 1, 1"
  --set "Geometry/Cells per direction=2, 1, 1" --set "Geometry/Global refinement=2"
  --set "Postprocess/Tracer names=a" --set "Postprocess/Tracer points=1.5, 0.5, 0.9"
  --set "Time/End time=0.2"
  --set "Particles/Particles per cell=64" --set "Temperature/Initial temperature=z"
  --set "Stokes solver/Relative tolerance=1e-11" --tolerance 1e-10)
# Checkpoints of a free surface keep its vertices: bit for bit on the same
# ranks (particles, repartitioned every 4 steps; stopped at step 12 of 20,
# resumed from step 10).
foreach(_np 1 2)
  strata_script_test(restart/free_surface_np${_np} NP ${_np} LABELS "restart;free_surface;fast"
    SCRIPT restart.py ARGS ${_relax} --set "Geometry/Global refinement=1"
    --set "Particles/Particles per cell=16" --set "Particles/Repartition interval=4"
    --set "Time/End time=6.31152e11" --set "Output/Interval=5" --every 5 --stop-at 12 --mode stop)
endforeach()
# The same with a temperature and a face that moves, whose mesh velocity the
# heat flux of the resumed run's first row computes again
# (prm/benchmarks/free-surface-extension.prm, 2 ranks, particles).
strata_script_test(restart/free_surface_extension_np2 NP 2 LABELS "restart;free_surface;energy;fast"
  SCRIPT restart.py ARGS --prm ${STRATA_PRM}/benchmarks/free-surface-extension.prm
  --set "Particles/Repartition interval=4" --set "Time/End time=0.4" --set "Output/Interval=5"
  --every 5 --stop-at 12 --mode stop)
# On another number of ranks (the vertex positions attached to the cells):
# case 1 from 1 rank to 2 to 1e-6 (measured 2.2e-8), the stretched box from
# 2 to 1 (measured exact).
strata_script_test(restart/free_surface_np1_to_np2 NP 2 LABELS "restart;free_surface;fast"
  SCRIPT restart.py ARGS ${_relax} --set "Geometry/Global refinement=1"
  --set "Particles/Particles per cell=16" --set "Particles/Repartition interval=4"
  --set "Time/End time=6.31152e11" --set "Output/Interval=5" --every 5 --stop-at 12 --mode stop
  --np 1 --resume-np 2 --close vrms max_velocity surface_min surface_max _x _y)
strata_script_test(restart/free_surface_extension_np2_to_np1 NP 2
  LABELS "restart;free_surface;energy;fast"
  SCRIPT restart.py ARGS --prm ${STRATA_PRM}/benchmarks/free-surface-extension.prm
  --set "Particles/Repartition interval=4" --set "Time/End time=0.4" --set "Output/Interval=5"
  --every 5 --stop-at 12 --mode stop --np 2 --resume-np 1
  --close vrms surface_min surface_max heat_flux_top heat_flux_bottom temperature_mean
  _x _y _temperature)
# The extension scene with surroundings of viscosity 1 (doc/extension.md):
# the stored elastic stress of the layer, carried from step to step,
# overshoots; the layer's mid line leaves y = 0.5 alternating in sign with
# a factor of about -2 per step. The run stops at step 54 (the mid line
# then 1.3e-9 off; step 60 with the cell Schur complement, whose round-off
# seeds the growth lower; 64 on 2 ranks) with exit 3 naming the step, where before it ran
# on to velocities 50 times the imposed one, particles lost, exit status 0:
# asserted from step 45 to 80 (t = 0.1 is step 100), with AMG. Geometric
# multigrid's smaller round-off seeds it later still: stopped at step 99
# (1 rank) and 97 (2 ranks), near the end of this run. The shipped scene
# (viscosity 100) runs to its end (checked by hand, 255 steps).
foreach(_np 1 2)
  strata_script_test(rheology/extension_weak_surroundings_stop_np${_np} NP ${_np}
    LABELS "rheology;particles;fast"
    SCRIPT run_failure.py ARGS --prm ${STRATA_PRM}/extension.prm
    --set "Output/Write fields=false" --set "Time/End time=0.1"
    --set "Materials/Viscosity=weak: 1, layer: 1e8"
    --set "Materials/Bulk viscosity=weak: 1, layer: 0"
    --set "Stokes solver/Velocity preconditioner=AMG"
    --expect "reversed direction and grew" "doc/extension.md" --stop-step 45 80)
endforeach()
# The remedy (doc/extension.md): advection steps a quarter of the elastic
# step, so that each step moves the stored stress by a quarter of its
# change (the paper's eq. 30). The same surroundings of viscosity 1 on
# 96 x 32 cells then load elastically at the predicted rate and yield at
# the predicted time (the stored stress then a quarter of the way to the
# yield surface per step), with the mid line on y = 0.5 to 1e-3 before yield
# (issue 18's target; measured 1.6e-9) and no particle lost.
# The default suite runs it to t = 0.075 (past the stops of dt = dte at
# 0.054 and dte/2 at 0.0705), the validation one through yield (dte/3
# stops at yield).
set(_weak --prm ${STRATA_PRM}/extension.prm
  --set "Output/Write fields=false" --set "Time/Fixed time step=2.5e-4"
  --set "Materials/Viscosity=weak: 1, layer: 1e8"
  --set "Materials/Bulk viscosity=weak: 1, layer: 0"
  --dt-over-dte 0.25 --max-midline-departure 1e-3)
strata_script_test(rheology/extension_weak_surroundings_stable LABELS "rheology;particles;fast"
  SCRIPT extension.py ARGS ${_weak} --set "Time/End time=0.075")
strata_script_test(rheology/extension_weak_surroundings_stable_yield
  LABELS "rheology;particles;validation"
  SCRIPT extension.py ARGS ${_weak} --set "Time/End time=0.0995")
# The linear relaxation solution checks itself (closed forms and limits).
add_test(NAME free_surface/relaxation_theory
  COMMAND ${STRATA_PYTHON} ${STRATA_SCRIPTS}/topography_theory.py)
set_tests_properties(free_surface/relaxation_theory PROPERTIES LABELS "free_surface;fast")
