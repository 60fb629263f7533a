# uno_moe: the mixture of experts on the device: the model (uno::Model), the
# per-frame encodings, the MoE pose expert, the expert-usage histogram.
include(${PROJECT_SOURCE_DIR}/cmake/uno_embed.cmake)
uno_area(moe)
# The default model: embedded when the repository has one at this path
# (else the binary carries none and `uno run` without --model is geometric).
set(UNO_DEFAULT_MODEL ${CMAKE_CURRENT_SOURCE_DIR}/../nn/models/default.unomodel)
uno_embed_file(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/default_model.cpp FUNCTION default_model
               INPUT ${UNO_DEFAULT_MODEL})
# A model added (or removed) later is seen at the next configure.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../nn/models)  # the folder's time changes
target_sources(uno_moe PRIVATE
  ${CMAKE_CURRENT_BINARY_DIR}/default_model.cpp
  model.cpp)
target_link_libraries(uno_moe PUBLIC uno_core uno_experts uno_geometry uno_nn_networks)
target_sources(uno_moe PRIVATE expert_usage.cpp frame_encodings.cpp learned_depth_prior.cpp moe_expert.cpp)
