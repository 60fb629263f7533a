# uno_embed_file(OUTPUT cpp FUNCTION name [INPUT file [GENERATED]]): generates `cpp`
# defining `std::span<const std::uint8_t> uno::embedded::<name>()`, the bytes
# of INPUT, regenerated when INPUT changes. Without INPUT (or when it does
# not exist, and is not GENERATED: made at build time by a custom command of
# the same directory) the span is empty. How the default model gets into the binary
# (a flashed board needs no model file), and how the tests embed theirs.
set(UNO_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/uno_embed_file_script.cmake)

function(uno_embed_file)
  cmake_parse_arguments(ARG "GENERATED" "OUTPUT;FUNCTION;INPUT" "" ${ARGN})
  if(ARG_INPUT AND (EXISTS ${ARG_INPUT} OR ARG_GENERATED))
    add_custom_command(OUTPUT ${ARG_OUTPUT}
      COMMAND ${CMAKE_COMMAND} -DINPUT=${ARG_INPUT} -DOUTPUT=${ARG_OUTPUT} -DFUNCTION=${ARG_FUNCTION}
              -P ${UNO_EMBED_SCRIPT}
      DEPENDS ${ARG_INPUT} ${UNO_EMBED_SCRIPT}
      COMMENT "Embedding ${ARG_INPUT}" VERBATIM)
  else()
    execute_process(COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_OUTPUT} -DFUNCTION=${ARG_FUNCTION}
                            -P ${UNO_EMBED_SCRIPT})
  endif()
endfunction()
