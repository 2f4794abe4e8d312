# Dependencies of the framework's public interface. Shared by the build and by
# graspbenchConfig.cmake, so an out-of-tree plugin sees exactly what the framework saw.
include(CMakeFindDependencyMacro)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Threads REQUIRED)
# json_io.hpp hands plugins the framework's JSON type (header-only).
find_package(nlohmann_json 3 REQUIRED)
