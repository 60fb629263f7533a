# The offline training tool's library (libtorch). Built only with
# -DUNO_BUILD_TRAINING=ON; the estimator and the CLI never link it.
add_library(uno_train STATIC torch_losses.cpp)
target_include_directories(uno_train PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uno_train PUBLIC ${TORCH_LIBRARIES} uno_build_flags)
