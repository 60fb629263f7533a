uno_add_test(test_vo test_vo.cpp)
