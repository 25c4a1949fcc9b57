aether_add_library(aether_frontend
    SOURCES
        ast.cpp
        ast_dump.cpp
        diagnostic_printer.cpp
        diagnostics.cpp
        json_writer.cpp
        lexer.cpp
        parse_expressions.cpp
        parse_items.cpp
        parse_statements.cpp
        parse_types.cpp
        parser.cpp
        source_manager.cpp
        source_reader.cpp
        token.cpp)

aether_add_unit_tests(aether_frontend_tests
    SOURCES
        diagnostics_test.cpp
        lexer_test.cpp
        parser_test.cpp
        source_manager_test.cpp
    DEPENDS aether_frontend)
