# The library magsph::core. Sources are picked up by folder (one physics concern per folder).
file(GLOB_RECURSE MAGSPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/magsph/*.cpp)
string(TOUPPER "${CMAKE_BUILD_TYPE}" MAGSPH_BUILD_TYPE_UPPER)
set(MAGSPH_FLAGS_STRING "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${MAGSPH_BUILD_TYPE_UPPER}}")
string(STRIP "${MAGSPH_FLAGS_STRING}" MAGSPH_FLAGS_STRING)
add_library(magsph_core ${MAGSPH_SOURCES})
add_library(magsph::core ALIAS magsph_core)
target_include_directories(magsph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# sqrt without the errno branch; results are unchanged (no fast-math).
target_compile_options(magsph_core PRIVATE -fno-math-errno)
target_link_libraries(magsph_core PUBLIC OpenMP::OpenMP_CXX fmt::fmt Eigen3::Eigen
                                  PRIVATE tomlplusplus::tomlplusplus hdf5::hdf5 magsph_warnings)
# Only version.cpp sees the build identity, so a new commit recompiles one file.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/magsph/version.cpp PROPERTIES
  COMPILE_DEFINITIONS "MAGSPH_VERSION=\"${PROJECT_VERSION}\";MAGSPH_GIT_COMMIT=\"${MAGSPH_GIT_COMMIT}\";MAGSPH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";MAGSPH_COMPILER_FLAGS=\"${MAGSPH_FLAGS_STRING}\"")
