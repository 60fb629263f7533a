# The offline training tool (libtorch). Built only with -DUNO_BUILD_TRAINING=ON;
# the estimator and the CLI never link it.
add_library(uno_train STATIC torch_losses.cpp spec_module.cpp torch_camera.cpp view_synthesis.cpp
            self_supervised_loss.cpp trainer.cpp)
target_include_directories(uno_train PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uno_train PUBLIC ${TORCH_LIBRARIES} uno uno_nn_networks uno_build_flags)
