find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: fast, run under the sanitizers too. Physics tests: analytic validation cases,
# each a few minutes at most on one core (the free sphere in shear, about 9 minutes, is the
# longest: docs/VALIDATION.md).
#
# ctest runs as many tests at once as there are cores (scripts/test.sh), so each test gets one
# OpenMP thread unless it asks for more: two tests of two threads each on two cores had every
# team barrier spin against the other test's threads, and made the physics tests 4-5 times
# slower (a Couette test took 123 s instead of 23 on a 2-core machine).
set(MAGSPH_TEST_ENVIRONMENT OMP_NUM_THREADS=1)
file(GLOB_RECURSE MAGSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
file(GLOB_RECURSE MAGSPH_PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp)

add_executable(magsph_unit_tests ${MAGSPH_UNIT_TESTS})
target_include_directories(magsph_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magsph_unit_tests PRIVATE magsph::core magsph_warnings GTest::gtest_main)
target_compile_definitions(magsph_unit_tests PRIVATE
  MAGSPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MAGSPH_CLI_PATH="$<TARGET_FILE:magsph>")
add_dependencies(magsph_unit_tests magsph)
gtest_discover_tests(magsph_unit_tests PROPERTIES LABELS unit ENVIRONMENT ${MAGSPH_TEST_ENVIRONMENT}
                     DISCOVERY_TIMEOUT 60)

add_executable(magsph_physics_tests ${MAGSPH_PHYSICS_TESTS})
target_include_directories(magsph_physics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magsph_physics_tests PRIVATE magsph::core magsph_warnings GTest::gtest_main)
target_compile_definitions(magsph_physics_tests PRIVATE MAGSPH_CLI_PATH="$<TARGET_FILE:magsph>")
add_dependencies(magsph_physics_tests magsph)
gtest_discover_tests(magsph_physics_tests PROPERTIES LABELS physics TIMEOUT 1200
                     ENVIRONMENT ${MAGSPH_TEST_ENVIRONMENT} DISCOVERY_TIMEOUT 60)
# The longest tests start first (ctest runs tests by decreasing COST), so that they are not
# left running alone at the end of the suite.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake)

# The plot scripts (scripts/*.py) on fabricated runs with known answers.
add_test(NAME PlotScripts COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_plot_scripts.py)
set_tests_properties(PlotScripts PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT ${MAGSPH_TEST_ENVIRONMENT})

# Every example configuration and sweep file validates.
add_test(NAME ExamplesValidate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_examples.sh $<TARGET_FILE:magsph>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(ExamplesValidate PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT ${MAGSPH_TEST_ENVIRONMENT})
