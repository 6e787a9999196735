# Benchmarks (option STRATA_BENCHMARKS): EXCLUDE_FROM_ALL, so that even with
# the option on they are built only by name, e.g.
#   cmake --build build --target bench_shape_evaluation
foreach(_name shape_evaluation dense_solve weight_fitting)
  add_executable(bench_${_name} EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cc)
  target_link_libraries(bench_${_name} strata_lib)
  deal_ii_setup_target(bench_${_name})
endforeach()
