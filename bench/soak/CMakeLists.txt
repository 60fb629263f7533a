# uno_soak (soak_main.cpp): not a Google Benchmark program, a long run that
# judges itself. The bounded run below is CI's soak (release stage, label
# soak); bench/soak/README.md gives the full 20,000-frame command.
add_executable(uno_soak soak_main.cpp soak_checks.cpp process_sampler.cpp)
target_link_libraries(uno_soak PRIVATE uno_tools)
# With blackouts (20 black frames every 500): each is bridged by the motion
# model, then tracking is re-initialised; five are judged in 3000 frames.
add_test(NAME soak_bounded COMMAND uno_soak --frames 3000 --sample-every 250 --blackout-every 500
                                   --blackout-frames 20)
set_tests_properties(soak_bounded PROPERTIES LABELS soak TIMEOUT 600)
