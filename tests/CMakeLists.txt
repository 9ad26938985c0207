find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per unit: tests/<layer>/<unit>_test.cc -> <layer>_<unit>_test.
file(GLOB_RECURSE RAILVBI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# railvbi_tests: the program and every test (scripts/test.sh builds it, not the benchmarks).
add_custom_target(railvbi_tests)
add_dependencies(railvbi_tests railvbi_app)
# The headers nearly every test includes, precompiled once and reused by every test (the same
# flags and definitions): a third of the tests' build time.
set(pch_owner "")
foreach(test_source ${RAILVBI_TEST_SOURCES})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${test_source})
  string(REPLACE "/" "_" name ${rel})
  string(REPLACE ".cc" "" name ${name})
  add_executable(${name} ${test_source})
  target_link_libraries(${name} PRIVATE railvbi GTest::gmock GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RAILVBI_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    RAILVBI_VERSION="${PROJECT_VERSION}"
    RAILVBI_BINARY="$<TARGET_FILE:railvbi_app>")
  add_dependencies(${name} railvbi_app)
  add_dependencies(railvbi_tests ${name})
  if(pch_owner STREQUAL "")
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core>
                              <Eigen/Dense> <Eigen/SparseCore> <cmath> <filesystem> <functional>
                              <memory> <random> <string> <vector>)
    set(pch_owner ${name})
  else()
    target_precompile_headers(${name} REUSE_FROM ${pch_owner})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
