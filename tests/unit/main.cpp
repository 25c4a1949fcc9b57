// The entry point of every unit-test binary; the test cases sit beside the code they test.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
