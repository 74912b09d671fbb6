# The Python module, import bpm2d (pybind11 from Debian, built against /usr/bin/python3).
pybind11_add_module(bpm2d_python MODULE bpm2d_module.cpp)
set_target_properties(bpm2d_python PROPERTIES OUTPUT_NAME bpm2d LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(bpm2d_python PRIVATE bpm_scene bpm_io bpm_specimens bpm_options)
install(TARGETS bpm2d_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
