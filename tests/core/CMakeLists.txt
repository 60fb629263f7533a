uno_add_test(test_core
  se3_test.cpp
  prng_test.cpp
  result_test.cpp
  seconds_text_test.cpp)
