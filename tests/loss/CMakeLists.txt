uno_add_test(test_loss test_loss.cpp LABELS unit)
