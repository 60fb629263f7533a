# The embedding mechanism (cmake/uno_embed.cmake) on a model generated at
# build time by make_test_model, so it cannot rot while no default model exists.
include(${PROJECT_SOURCE_DIR}/cmake/uno_embed.cmake)
add_executable(make_test_model make_test_model.cpp)
target_link_libraries(make_test_model PRIVATE uno uno_test_support)
set(uno_test_model ${CMAKE_CURRENT_BINARY_DIR}/test.unomodel)
add_custom_command(OUTPUT ${uno_test_model} COMMAND make_test_model ${uno_test_model} DEPENDS make_test_model
                   COMMENT "Writing the constructed test model" VERBATIM)
uno_embed_file(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_test_model.cpp FUNCTION test_model
               INPUT ${uno_test_model} GENERATED)
uno_add_test(test_moe test_moe_expert.cpp test_moe_vo.cpp test_moe_cli.cpp test_learned_depth_prior.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_test_model.cpp
             LABELS unit)
target_link_libraries(test_moe PRIVATE uno_tools uno_cli_commands uno_allocation_counter)
