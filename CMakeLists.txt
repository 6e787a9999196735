cmake_minimum_required(VERSION 3.13.4)

# Release by default: the physics is checked by tests, not by debug asserts.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

find_package(deal.II 9.4 QUIET HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT ${deal.II_FOUND})
  message(FATAL_ERROR
    "\nStrata needs deal.II 9.4 or newer, which was not found.\n"
    "On Debian 12: apt-get install libdeal.ii-dev (contrib/setup.sh does it),\n"
    "or pass -DDEAL_II_DIR=/path/to/deal.II.\n")
endif()
foreach(_feature MPI P4EST TRILINOS MUPARSER)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR
      "\nThe deal.II found at ${DEAL_II_PATH} was configured without "
      "${_feature}, which Strata needs (MPI and p4est for the distributed "
      "mesh, Trilinos for the solvers, muparser for expressions in prm "
      "files). Debian's libdeal.ii-dev has all of them.\n")
  endif()
endforeach()

deal_ii_initialize_cached_variables()
project(strata LANGUAGES CXX)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

file(GLOB_RECURSE STRATA_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM STRATA_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

add_library(strata_lib SHARED ${STRATA_SOURCES})
target_include_directories(strata_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(strata_lib)
set_target_properties(strata_lib PROPERTIES OUTPUT_NAME strata)

add_executable(strata ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(strata strata_lib)
deal_ii_setup_target(strata)

enable_testing()
add_subdirectory(tests)

# Benchmarks of our code against deal.II's (contrib/bench, doc/architecture.md
# "Choices and why"): not built unless asked for, and then only by name.
option(STRATA_BENCHMARKS "Add the contrib/bench targets (built by name only)" OFF)
if(STRATA_BENCHMARKS)
  add_subdirectory(contrib/bench)
endif()
