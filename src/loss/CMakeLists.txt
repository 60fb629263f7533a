# Header-only: the loss definitions shared by the back-end and the training
# tool (README.md in this folder).
uno_include_root(loss loss ${CMAKE_CURRENT_SOURCE_DIR})
add_library(uno_loss INTERFACE)
target_include_directories(uno_loss INTERFACE $<BUILD_INTERFACE:${UNO_INCLUDE_ROOTS}/loss>)
