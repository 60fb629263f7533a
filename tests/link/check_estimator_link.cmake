# cmake -DMAP=<link map> -DARCHIVE=<libuno.a> -DNM=<nm> -P check_estimator_link.cmake
# Fails when the estimator's link pulls in libpng, libjpeg or OpenCV: as a
# linker input of a program that links uno alone (its link map), or as a
# symbol libuno.a's objects leave undefined (a call the CMake graph would
# not show until someone links it without them).
foreach(var MAP ARCHIVE NM)
  if(NOT ${var})
    message(FATAL_ERROR "check_estimator_link: ${var} not given")
  endif()
endforeach()

set(forbidden_inputs "libpng|libjpeg|libturbojpeg|libopencv")
file(STRINGS "${MAP}" map_lines REGEX "(${forbidden_inputs})")
if(map_lines)
  list(JOIN map_lines "\n  " shown)
  message(FATAL_ERROR "the estimator's link map names a tools library:\n  ${shown}")
endif()
file(STRINGS "${MAP}" loads REGEX "^LOAD ")
list(LENGTH loads load_count)
if(load_count EQUAL 0)
  message(FATAL_ERROR "${MAP} lists no linker inputs (LOAD lines): not a GNU ld map?")
endif()

execute_process(COMMAND "${NM}" -C -u "${ARCHIVE}" OUTPUT_VARIABLE undefined RESULT_VARIABLE nm_result)
if(NOT nm_result EQUAL 0)
  message(FATAL_ERROR "${NM} -C -u ${ARCHIVE} failed (${nm_result})")
endif()
string(REGEX MATCHALL "[^\n]*U (png_|jpeg_|tj[A-Z]|cv::)[^\n]*" tool_symbols "${undefined}")
if(tool_symbols)
  list(JOIN tool_symbols "\n  " shown)
  message(FATAL_ERROR "libuno.a calls into a tools library:\n  ${shown}")
endif()
message(STATUS "estimator link: ${load_count} linker inputs, none of libpng, libjpeg, OpenCV")
