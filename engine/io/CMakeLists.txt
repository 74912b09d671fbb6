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
if(BPM_WITH_VDB)
  target_link_libraries(bpm_io PRIVATE OpenVDB::openvdb)
endif()
# OpenVDB registers attribute types across its shared library by RTTI: the translation
# unit that instantiates its templates must keep default visibility (hidden: a crash).
if(BPM_WITH_VDB)
  set_source_files_properties(vdb_export.cpp PROPERTIES COMPILE_OPTIONS "-fvisibility=default;${BPM_COLD_CODE_OPTIONS}")
endif()
