# The Python module: build/python/ocp_group/ is the package (the compiled _ocp_group beside the pure-
# Python __init__.py), importable with PYTHONPATH=build/python; scripts/install_python.sh installs it.
pybind11_add_module(ocp_group_python MODULE module.cpp)
set_target_properties(ocp_group_python PROPERTIES
  OUTPUT_NAME _ocp_group
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ocp_group)
target_compile_options(ocp_group_python PRIVATE ${OCP_WARNINGS})
target_link_libraries(ocp_group_python PRIVATE ocp_group_lib yaml-cpp)
target_compile_definitions(ocp_group_python PRIVATE OCP_GROUP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
configure_file(ocp_group/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/ocp_group/__init__.py COPYONLY)
