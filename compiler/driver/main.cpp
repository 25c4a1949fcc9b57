#include "driver/driver.h"
#include "driver/internal_error.h"

#include <iostream>

int main(int argc, char** argv) {
    return aether::driver::RunGuarded(
        [&] { return aether::driver::RunDriver(argc, argv, std::cout, std::cerr); }, std::cerr);
}
