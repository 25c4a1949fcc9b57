aether_add_library(aether_sema
    SOURCES
        body_checker.cpp
        builtin_calls.cpp
        check.cpp
        check_calls.cpp
        check_expressions.cpp
        check_statements.cpp
        check_types.cpp
        declarations.cpp
        module_loader.cpp
        name_lookup.cpp
        symbol_index.cpp
        type.cpp
    DEPENDS aether_frontend aether_language)

aether_add_unit_tests(aether_sema_tests
    SOURCES
        builtin_calls_test.cpp
        type_test.cpp
    DEPENDS aether_sema)
