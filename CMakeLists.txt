cmake_minimum_required(VERSION 3.22)
project(magsph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MAGSPH_WERROR "Treat compiler warnings as errors" OFF)
option(MAGSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MAGSPH_BUILD_TESTS "Build the tests" ON)
option(MAGSPH_BUILD_BENCH "Build the Google Benchmark cases" ON)

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# FindHDF5 probes the C library with a C test program, so C must be enabled.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(magsph_warnings INTERFACE)
target_compile_options(magsph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)
# GCC 12 reports -Wrestrict false positives inside std::string at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(magsph_warnings INTERFACE -Wno-restrict)
endif()
# With the sanitizers GCC reports -Wmaybe-uninitialized false positives inside libstdc++
# (std::regex, std::function); the sanitizers check the real thing at run time.
if(MAGSPH_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(magsph_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
if(MAGSPH_WERROR)
  target_compile_options(magsph_warnings INTERFACE -Werror)
endif()
# No contraction of a * b + c into a fused multiply-add anywhere. The pair passes compute a pair
# in the vector body or the scalar remainder of a loop, or in AVX-512 lanes, depending on its
# place in the row, which depends on the skin pairs a list holds; without contraction every path
# rounds alike, so a run resumed with a freshly built list repeats the uninterrupted one bit for
# bit (docs/PERFORMANCE.md). It must hold in every translation unit: the pair terms and gathers
# are inline functions that tests include too, and the linker keeps one copy of each.
add_compile_options(-ffp-contract=off)
if(MAGSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The git commit is recorded in every run directory.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE MAGSPH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT MAGSPH_GIT_COMMIT)
  set(MAGSPH_GIT_COMMIT "unknown")
endif()

add_subdirectory(src)
add_subdirectory(app)
if(MAGSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MAGSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
