aether_add_library(aether_driver
    SOURCES
        driver.cpp
        internal_error.cpp
        module_search_path.cpp
        terminal.cpp
        not_implemented.cpp
        check_command.cpp
        compile_command.cpp
        strategy_derivation.cpp
        output_file.cpp
        explain_command.cpp
        render_command.cpp
    DEPENDS
        aether_frontend
        aether_sema
        aether_lower
        aether_codegen_cpp
        aether_codegen_integrator
        aether_codegen_llvm
        aether_version
        CLI11::CLI11)

target_compile_definitions(aether_driver PRIVATE
    AETHER_STDLIB_PARENT_DIR="${PROJECT_SOURCE_DIR}")

add_executable(aethc main.cpp)
target_link_libraries(aethc PRIVATE aether_driver aether_warnings)

aether_add_unit_tests(aether_driver_tests
    SOURCES
        driver_test.cpp
        internal_error_test.cpp
    DEPENDS aether_driver)
