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
