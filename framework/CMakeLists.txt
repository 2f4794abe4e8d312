# The host: types, plugin ABI, registry, experiment loading, runner, results, CLI.
# It names no plugin. Sources are globbed (src/<concern>/*.cpp) so a new file needs no edit here.
find_package(Qhull REQUIRED)  # convex hulls (world/hull.cpp); clouds are read and written by framework/src/io
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)  # header-only kd-tree (neighbours.cpp)

file(GLOB_RECURSE framework_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(graspbench SHARED ${framework_sources})
add_library(graspbench::graspbench ALIAS graspbench)
target_include_directories(graspbench PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(graspbench
  PUBLIC Eigen3::Eigen yaml-cpp Boost::filesystem Threads::Threads nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  PRIVATE PNG::PNG PkgConfig::CAIRO
  PRIVATE Qhull::qhull_r)
target_include_directories(graspbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(graspbench SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR}
  $<TARGET_PROPERTY:assimp::assimp,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(graspbench PRIVATE ${GRASPBENCH_WARNINGS})
# assimp is opened on the first mesh (world/mesh.cpp), not linked: it would load at every start.
target_compile_definitions(graspbench PRIVATE
  GRASPBENCH_ASSIMP_SONAME="$<TARGET_SONAME_FILE_NAME:assimp::assimp>"
  GRASPBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASPBENCH_VERSION="${PROJECT_VERSION}"
)
set_target_properties(graspbench PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME graspbench)

# The command-line tool: one file per command under cli/, each registering itself.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(graspbench_cli ${cli_sources})
set_target_properties(graspbench_cli PROPERTIES OUTPUT_NAME graspbench
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(graspbench_cli PRIVATE graspbench)
target_compile_options(graspbench_cli PRIVATE ${GRASPBENCH_WARNINGS})

install(TARGETS graspbench EXPORT graspbenchTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS graspbench_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/graspbench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(GRASPBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
