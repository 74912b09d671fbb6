# Run at every build (target bpm_git_sha): writes version.cpp with the current commit,
# touching it only when the commit changed, so outputs and bench results always name
# the commit the binary was built from (a configure-time sha goes stale).
find_package(Git QUIET)
set(BPM_GIT_SHA "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE BPM_GIT_SHA OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE BPM_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(BPM_GIT_DIRTY)
    set(BPM_GIT_SHA "${BPM_GIT_SHA}-dirty")
  endif()
endif()
configure_file(${SRC}/engine/version.cpp.in ${OUT} @ONLY)
