add_subdirectory(unit)
add_subdirectory(lit)

# Every C++ file is formatted with the checked-in .clang-format (scripts/format fixes them).
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)
set_tests_properties(format PROPERTIES ENVIRONMENT "CLANG_FORMAT=${AETHER_CLANG_FORMAT}")

# A missing dependency must stop configuration with the Debian package that provides it.
add_test(NAME cmake.missing_dependency
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/missing_dependency.sh
            ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/missing_dependency)

# Every aeth example in the documentation is accepted by `aethc check`.
add_test(NAME docs.examples
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_examples.py $<TARGET_FILE:aethc>
            ${PROJECT_SOURCE_DIR}/docs/language.md ${PROJECT_SOURCE_DIR}/README.md)

# docs/guide.md's commands run and print what it shows (its files are written to a temp dir).
add_test(NAME docs.guide
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_guide.py $<TARGET_FILE:aethc>
            ${PROJECT_SOURCE_DIR})

# Every diagnostic code is documented and has a lit test.
add_test(NAME docs.diagnostic_codes
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_diagnostic_codes.py
            ${PROJECT_SOURCE_DIR}/compiler/frontend/diagnostic_codes.def
            ${PROJECT_SOURCE_DIR}/docs/diagnostics.md ${CMAKE_CURRENT_SOURCE_DIR}/lit)

# The runtime's interface (fields and methods of Vertex, Hit, Scene) is documented, as it is.
add_test(NAME docs.runtime_interface
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_runtime_interface.py
            ${PROJECT_SOURCE_DIR}/compiler/language/runtime_interface.def
            ${PROJECT_SOURCE_DIR}/docs/language.md)

# The standard library checks cleanly (no errors, no warnings).
file(GLOB_RECURSE aether_stdlib_modules CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/stdlib/*.aeth)
add_test(NAME stdlib.check COMMAND aethc check ${aether_stdlib_modules})
set_tests_properties(stdlib.check PROPERTIES FAIL_REGULAR_EXPRESSION "warning:")
add_subdirectory(bsdf)
add_subdirectory(endpoints)
add_subdirectory(symbolic)
add_subdirectory(stats)
add_subdirectory(render_host)
add_subdirectory(lsp)
add_subdirectory(render)
add_subdirectory(grammar)

# aeth_add_library in a project of its own: builds, no-op rebuild, an edited import rebuilds.
add_test(NAME cmake.aeth_add_library
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/aeth_add_library.sh ${CMAKE_COMMAND}
            $<TARGET_FILE:aethc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/aeth_add_library)

# An installed Aether serves a project of its own: find_package(Aether), aeth_add_library, run.
add_test(NAME cmake.find_package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/find_package.sh ${CMAKE_COMMAND}
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/find_package)

# The generated C++ of the whole standard library compiles warning-free with g++ and clang.
find_program(AETHER_TEST_GXX NAMES g++-12 g++ REQUIRED)
find_program(AETHER_TEST_CLANGXX NAMES clang++-19 clang++ REQUIRED)
add_test(NAME codegen.generated_code_compiles
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generated_code_compiles.sh $<TARGET_FILE:aethc>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated_code
            ${AETHER_TEST_GXX} ${AETHER_TEST_CLANGXX})
