# The object set's generator. The generated meshes and object.yaml files are committed; rerun
#   cmake --build <build> --target graspbench_make_objects && <build>/bin/graspbench_make_objects objects
# after editing objects/generator/make_objects.cpp (see docs/objects.md).
add_executable(graspbench_make_objects generator/make_objects.cpp)
target_link_libraries(graspbench_make_objects PRIVATE graspbench)  # the framework's hull (Qhull)
target_compile_options(graspbench_make_objects PRIVATE ${GRASPBENCH_WARNINGS})
