# bpm2d::io: run files and checkpoints (HDF5), XDMF, JSON, VTP, and the OpenVDB export
# when it is enabled.
if(BPM_WITH_VDB)
  set(_vdb vdb_export.cpp)
else()
  set(_vdb vdb_export_none.cpp)
endif()
set(BPM_IO_SOURCES_NO_VDB
  ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_checks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/h5_limits.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/h5_preflight.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/h5_registry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/output_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/packing_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/run_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/summary_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vtp_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vdb_export_none.cpp)
set(BPM_IO_SOURCES_NO_VDB ${BPM_IO_SOURCES_NO_VDB} PARENT_SCOPE)
add_library(bpm_io STATIC
  checkpoint.cpp
  checkpoint_checks.cpp
  h5_limits.cpp
  h5_preflight.cpp
  h5_registry.cpp
  output_file.cpp
  packing_file.cpp
  run_file.cpp
  summary_json.cpp
  vtp_writer.cpp
  ${_vdb})
add_library(bpm::io ALIAS bpm_io)
set_target_properties(bpm_io PROPERTIES OUTPUT_NAME bpm2d_io EXPORT_NAME io)
target_link_libraries(bpm_io PUBLIC bpm_engine PRIVATE hdf5::hdf5_cpp hdf5::hdf5 $<BUILD_INTERFACE:bpm_options>
                     $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_include_directories(bpm_io PRIVATE ${HDF5_INCLUDE_DIRS})
# The .vdb export: OpenVDB in a module loaded only when a run writes a .vdb
# (engine/io/vdb_module_abi.hpp), so no other run loads OpenVDB and its log4cplus.
if(BPM_WITH_VDB)
  add_library(bpm2d_vdb MODULE vdb_module.cpp)
  target_link_libraries(bpm2d_vdb PRIVATE OpenVDB::openvdb $<BUILD_INTERFACE:bpm_options>)
  target_include_directories(bpm2d_vdb PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(bpm2d_vdb PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/bpm2d)
  # OpenVDB registers attribute types across its shared library by RTTI: the translation
  # unit that instantiates its templates must keep default visibility (hidden: a crash).
  set_source_files_properties(vdb_module.cpp PROPERTIES COMPILE_OPTIONS "-fvisibility=default;${BPM_COLD_CODE_OPTIONS}")
  add_dependencies(bpm_io bpm2d_vdb)
  target_compile_definitions(bpm_io PRIVATE BPM_VDB_MODULE_BUILT="$<TARGET_FILE:bpm2d_vdb>"
                             BPM_VDB_MODULE_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/bpm2d/libbpm2d_vdb.so")
  target_link_libraries(bpm_io PRIVATE ${CMAKE_DL_LIBS})
endif()
