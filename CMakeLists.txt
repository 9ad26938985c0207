cmake_minimum_required(VERSION 3.16)
project(railvbi VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Ceres REQUIRED)
# PLplot's own CMake package wants Tcl parts Debian does not ship with libplplot-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

file(GLOB_RECURSE RAILVBI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cc)
add_library(railvbi STATIC ${RAILVBI_SOURCES})
target_include_directories(railvbi PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(railvbi PUBLIC Eigen3::Eigen glog::glog yaml-cpp Ceres::ceres
                      PRIVATE PkgConfig::PLPLOT)

file(GLOB RAILVBI_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cc)
# `railvbi --version`: the version and the checkout's commit, looked up at every build.
set(RAILVBI_VERSION_SOURCE ${CMAKE_BINARY_DIR}/generated/version.cc)
add_custom_target(railvbi_version
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                          -DVERSION=${PROJECT_VERSION} -DOUT=${RAILVBI_VERSION_SOURCE}
                          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
                  BYPRODUCTS ${RAILVBI_VERSION_SOURCE}
                  COMMENT "railvbi's version and commit")
add_executable(railvbi_app ${RAILVBI_APP_SOURCES} ${RAILVBI_VERSION_SOURCE})
add_dependencies(railvbi_app railvbi_version)
target_include_directories(railvbi_app PRIVATE ${CMAKE_SOURCE_DIR}/apps)
set_target_properties(railvbi_app PROPERTIES OUTPUT_NAME railvbi)
target_link_libraries(railvbi_app PRIVATE railvbi gflags)
# `run` falls back on the source tree's configs/default.yaml.
target_compile_definitions(railvbi_app PRIVATE RAILVBI_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

option(RAILVBI_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
if(RAILVBI_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

option(RAILVBI_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(RAILVBI_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAILVBI_BUILD_FUZZERS needs clang (libFuzzer), found "
                        "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer and the sanitizers in the library; whatever links it (the fuzzers,
  # the app) links the sanitizers' runtimes.
  target_compile_options(railvbi PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -g)
  target_link_options(railvbi INTERFACE -fsanitize=address,undefined)
  add_subdirectory(fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
