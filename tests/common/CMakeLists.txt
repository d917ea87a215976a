sg_add_test(test_common SOURCES atomic_file_test.cpp error_test.cpp LIBS sphereguard::common)
