add_subdirectory(unit)
add_subdirectory(lit)

# Every C++ file is formatted with the checked-in .clang-format (scripts/format fixes them).
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)
set_tests_properties(format PROPERTIES ENVIRONMENT "CLANG_FORMAT=${AETHER_CLANG_FORMAT}")

# A missing dependency must stop configuration with the Debian package that provides it.
add_test(NAME cmake.missing_dependency
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/missing_dependency.sh
            ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/missing_dependency)
