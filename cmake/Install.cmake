# cmake --install build --prefix P: headers, libraries, the command and its scripts,
# and bpm2dConfig.cmake with exported targets per component (cmake/bpm2dConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(BPM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bpm2d)
set(BPM_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/bpm2d)

install(TARGETS bpm_kernels bpm_engine bpm_specimens EXPORT bpm2dEngineTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT bpm2dEngineTargets NAMESPACE bpm2d:: DESTINATION ${BPM_CMAKE_DIR})
install(DIRECTORY kernels/ DESTINATION ${BPM_INCLUDE_DIR}/kernels FILES_MATCHING PATTERN "*.hpp")
install(FILES ${BPM_PUBLIC_ENGINE_HEADERS} DESTINATION ${BPM_INCLUDE_DIR}/engine)
install(DIRECTORY specimens/ DESTINATION ${BPM_INCLUDE_DIR}/specimens FILES_MATCHING PATTERN "*.hpp"
        PATTERN "scenes" EXCLUDE)

if(BPM_WITH_IO)
  install(TARGETS bpm_io EXPORT bpm2dIoTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT bpm2dIoTargets NAMESPACE bpm2d:: DESTINATION ${BPM_CMAKE_DIR})
  install(FILES ${BPM_PUBLIC_IO_HEADERS} DESTINATION ${BPM_INCLUDE_DIR}/engine/io)
  if(TARGET bpm2d_vdb)  # the OpenVDB module the .vdb export loads (engine/io/vdb_export.cpp)
    install(TARGETS bpm2d_vdb LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/bpm2d)
  endif()
endif()
if(BPM_BUILD_CAPI)
  install(TARGETS bpm2d_c EXPORT bpm2dCapiTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT bpm2dCapiTargets NAMESPACE bpm2d:: DESTINATION ${BPM_CMAKE_DIR})
  install(FILES tools/capi/bpm2d.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  file(RELATIVE_PATH BPM_PC_INCLUDE_REL /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p/${CMAKE_INSTALL_INCLUDEDIR})
  configure_file(cmake/bpm2d.pc.in ${CMAKE_BINARY_DIR}/bpm2d.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/bpm2d.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
if(BPM_BUILD_TOOLS)
  install(TARGETS bpm2d EXPORT bpm2dCommandTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT bpm2dCommandTargets NAMESPACE bpm2d:: DESTINATION ${BPM_CMAKE_DIR})
  install(FILES tools/plot_run.py tools/study_report.py tools/study_stats.py tools/plot_calibration.py tools/make_movie.py DESTINATION ${CMAKE_INSTALL_DATADIR}/bpm2d)
endif()

configure_package_config_file(cmake/bpm2dConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/bpm2dConfig.cmake
                              INSTALL_DESTINATION ${BPM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/bpm2dConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bpm2dConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/bpm2dConfigVersion.cmake
        DESTINATION ${BPM_CMAKE_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
