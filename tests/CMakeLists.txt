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
set(STRATA_TEST_ENVIRONMENT
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1)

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
  strata_script_test(stokes/solcx_q1_p0_np${_np} NP ${_np} LABELS "stokes;fast"
    SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/solcx.prm
    --set "Discretization/Stokes element=Q1-P0" --refinements 4 5 6 7
    --rate u_L1=2 --rate u_L2=2 --rate p_L1=1 --rate p_L2=1 --rate-tolerance 0.15
    --reference ${STRATA_REFERENCE}/solcx-q1-p0.csv --reference-tolerance 1e-5)
  strata_script_test(stokes/manufactured_3d_q2_p1disc_np${_np} NP ${_np} LABELS "stokes;fast"
    SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
    --refinements 1 2 3 --min-rate u_L2=3 --min-rate p_L2=2 --rate-tolerance 0.15
    --reference ${STRATA_REFERENCE}/manufactured-3d-q2-p1disc.csv --reference-tolerance 1e-5)
  strata_script_test(input/bad_input_np${_np} NP ${_np} LABELS "input;fast"
    SCRIPT bad_input.py)
endforeach()
strata_script_test(stokes/manufactured_3d_q1_p0_np1 LABELS "stokes;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/manufactured-3d.prm
  --set "Discretization/Stokes element=Q1-P0" --refinements 2 3 4
  --min-rate u_L2=2 --min-rate p_L2=1 --rate-tolerance 0.15
  --reference ${STRATA_REFERENCE}/manufactured-3d-q1-p0.csv --reference-tolerance 1e-5)
strata_script_test(stokes/solkz_q2_p1disc_np1 LABELS "stokes;fast"
  SCRIPT convergence.py ARGS --prm ${STRATA_PRM}/benchmarks/solkz.prm
  --refinements 5 6 --rate u_L2=3 --rate p_L2=2 --rate-tolerance 0.15
  --reference ${STRATA_REFERENCE}/solkz-q2-p1disc.csv --reference-tolerance 1e-5)
strata_script_test(output/vtk_readback_np2 NP 2 LABELS "output;fast"
  SCRIPT check_output.py ARGS --prm ${STRATA_PRM}/sinking-block.prm)
