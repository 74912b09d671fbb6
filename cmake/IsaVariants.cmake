# bpm_isa_variant(LEVEL FLAGS...): the step loop's files compiled with FLAGS, linked into
# one object whose only global symbol is bpm_step_isa_LEVEL, added to bpm_engine.
#
# Why the partial link: the files instantiate inline functions and templates (the
# kernels, std::vector, the stores' accessors) that other files instantiate too. The
# linker keeps one copy of each such COMDAT symbol, any copy; were it this level's, base
# code on an older CPU would call AVX-512 instructions. `ld -r` joins the files,
# objcopy drops the COMDAT groups and makes every symbol local but the entry, so this
# object's copies serve only itself (tests/repro/isa_levels.sh checks that).
find_program(BPM_OBJCOPY NAMES objcopy ${CMAKE_OBJCOPY} REQUIRED)
set(BPM_ISA_VARIANT_SOURCES stepper.cpp stepper_periodic.cpp neighbor_search.cpp)

function(bpm_isa_variant level)
  set(objs bpm_isa_${level})
  add_library(${objs} OBJECT ${BPM_ISA_VARIANT_SOURCES})
  target_link_libraries(${objs} PRIVATE bpm_kernels Threads::Threads Eigen3::Eigen $<BUILD_INTERFACE:bpm_options>)
  # -fno-gnu-unique: function-local statics (the backend's thread_local partial sums)
  # become weak symbols objcopy can make local, not GNU unique ones it leaves global.
  target_compile_options(${objs} PRIVATE ${ARGN} -fno-gnu-unique)
  add_dependencies(${objs} bpm_git_sha)
  set(joined ${CMAKE_CURRENT_BINARY_DIR}/isa_${level}_joined.o)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/isa_${level}.o)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_LINKER} -r $<TARGET_OBJECTS:${objs}> -o ${joined}
    COMMAND ${BPM_OBJCOPY} --remove-section=.group --redefine-sym bpm_step_on_this_isa=bpm_step_isa_${level}
            ${joined} ${joined}
    COMMAND ${BPM_OBJCOPY} --keep-global-symbol=bpm_step_isa_${level} ${joined} ${out}
    DEPENDS $<TARGET_OBJECTS:${objs}>
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Step loop for ${level}: one object, one global symbol")
  target_sources(bpm_engine PRIVATE ${out})
  set_source_files_properties(${out} PROPERTIES EXTERNAL_OBJECT ON GENERATED ON)
endfunction()
