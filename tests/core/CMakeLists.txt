uno_add_test(test_core
  det_math_test.cpp
  se3_test.cpp
  median_test.cpp
  prng_test.cpp
  result_test.cpp
  seconds_text_test.cpp LABELS unit cross)
