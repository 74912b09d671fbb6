# bpm2d::bpm2d_c: the C API as a shared library; only the bpm_* functions are visible.
add_library(bpm2d_c SHARED bpm2d_c.cpp)
target_link_libraries(bpm2d_c PRIVATE bpm_specimens bpm_io $<BUILD_INTERFACE:bpm_options>)
target_include_directories(bpm2d_c INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(bpm2d_c PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
