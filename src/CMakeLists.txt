# Two libraries, one target per area, the dependency graph stated below with
# target_link_libraries:
#   uno        the estimator (libuno.a): Eigen and threads only, what a board
#              links. Its API is include/uno/ (without tools/).
#   uno_tools  the tools (libuno_tools.a): image and calibration files, YAML,
#              datasets, evaluation, synthetic sequences; libpng and libjpeg.
#              It uses the estimator, never the other way.
# Each area is an OBJECT library whose headers are found as "AREA/x.hpp" only
# by the targets that link it: its include root is a folder of the build tree
# holding nothing but the link AREA -> src/AREA, so an include the graph does
# not allow fails to compile. The facade (include/uno, for uno_core) and the
# tools' API (include/uno/tools, for the tool areas) get roots the same way.
set(UNO_INCLUDE_ROOTS ${PROJECT_BINARY_DIR}/include_roots)

# uno_include_root(NAME LINK TARGET): NAME's root, the link LINK -> TARGET in it.
function(uno_include_root name link target)
  get_filename_component(dir ${UNO_INCLUDE_ROOTS}/${name}/${link} DIRECTORY)
  file(MAKE_DIRECTORY ${dir})
  file(CREATE_LINK ${target} ${UNO_INCLUDE_ROOTS}/${name}/${link} SYMBOLIC)
endfunction()

# uno_area(AREA): the OBJECT library uno_AREA for src/AREA with its include root.
function(uno_area area)
  uno_include_root(${area} ${area} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/${area})
  add_library(uno_${area} OBJECT)
  target_include_directories(uno_${area} PUBLIC $<BUILD_INTERFACE:${UNO_INCLUDE_ROOTS}/${area}>)
  target_link_libraries(uno_${area} PUBLIC Eigen3::Eigen uno_build_flags)
endfunction()

# The facade: every entry of include/uno but tools/, linked one by one.
file(REMOVE_RECURSE ${UNO_INCLUDE_ROOTS}/uno_api ${UNO_INCLUDE_ROOTS}/uno_tools_api)
file(GLOB uno_api_entries CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/include/uno
     ${PROJECT_SOURCE_DIR}/include/uno/*)
list(REMOVE_ITEM uno_api_entries tools)
foreach(entry ${uno_api_entries})
  uno_include_root(uno_api uno/${entry} ${PROJECT_SOURCE_DIR}/include/uno/${entry})
endforeach()
uno_include_root(uno_tools_api uno/tools ${PROJECT_SOURCE_DIR}/include/uno/tools)
add_library(uno_tools_api INTERFACE)
target_include_directories(uno_tools_api INTERFACE $<BUILD_INTERFACE:${UNO_INCLUDE_ROOTS}/uno_tools_api>)

# ---- the estimator: area -> the areas it may include ---------------------------
#   core      -> (Eigen)              the facade's value types, det_math, prng
#   camera    -> core
#   frontend  -> core
#   experts   -> core                 (the PoseExpert seam: hypothesis, status)
#   geometry  -> core experts         (the geometric expert is a PoseExpert)
#   pose      -> core geometry        (RANSAC)
#   backend   -> core pose loss       (robust loss, reprojection Jacobian; the shared losses)
#   pipeline  -> core (threads)
#   loss      -> (header-only)        the losses shared with training (src/loss/README.md)
#   nn        -> (standard library)   the int8 engine; its networks/ (uno_nn_networks) -> nn core
#   moe       -> core experts geometry nn_networks   the model, the frame encodings, the MoE expert
#   vo        -> core camera frontend experts geometry pose backend pipeline moe nn
#                                     (pipeline: the stage worker, clocks, capacities;
#                                     nn: the networks' runners, e.g. the graph scorer)
set(uno_estimator_areas core camera frontend experts geometry pose loss backend pipeline nn moe vo)
foreach(area ${uno_estimator_areas})
  add_subdirectory(${area})
endforeach()
target_include_directories(uno_core PUBLIC $<BUILD_INTERFACE:${UNO_INCLUDE_ROOTS}/uno_api>)

# libuno.a: the areas' objects. In the build tree it passes the areas' include
# roots on (tests and benchmarks use the internals); installed, only include/.
add_library(uno STATIC)
add_library(uno::uno ALIAS uno)
target_include_directories(uno PUBLIC $<INSTALL_INTERFACE:include>)
target_link_libraries(uno PUBLIC Eigen3::Eigen uno_build_flags Threads::Threads)
foreach(area ${uno_estimator_areas} nn_networks)
  target_link_libraries(uno PUBLIC $<BUILD_INTERFACE:uno_${area}>)
endforeach()

# ---- the tools: area -> the areas it may include -------------------------------
#   io        -> core camera pipeline (+ libpng, libjpeg; pipeline: the slot mailbox of the MCAP frame copies)
#   eval      -> core camera frontend pose   (focal consistency: KLT, triangulation)
#   dataset   -> core camera io eval  (ground truth through the trajectory reader)
#   synthetic -> core camera io
#   mavlink   -> core                 (bytes only; the links are platform/mavlink_link's)
set(uno_tool_areas io eval dataset synthetic mavlink)
foreach(area ${uno_tool_areas})
  add_subdirectory(${area})
  target_link_libraries(uno_${area} PUBLIC uno_tools_api)
endforeach()

add_library(uno_tools STATIC)
add_library(uno::uno_tools ALIAS uno_tools)
target_link_libraries(uno_tools PUBLIC uno PRIVATE PNG::PNG JPEG::JPEG)
foreach(area ${uno_tool_areas})
  target_link_libraries(uno_tools PUBLIC $<BUILD_INTERFACE:uno_${area}>)
endforeach()

# The CLI: both libraries and the platform adapters.
uno_include_root(cli cli ${CMAKE_CURRENT_SOURCE_DIR}/cli)
add_subdirectory(cli)

# The offline training tool (Debian's libtorch-dev): -DUNO_BUILD_TRAINING=ON.
# It links the estimator, the tools and the CLI's source factory; nothing
# links it.
if(UNO_BUILD_TRAINING)
  add_subdirectory(train)
endif()
