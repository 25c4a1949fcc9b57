aether_add_library(aether_lower
    SOURCES
        derivation.cpp
        exact_literal.cpp
        strategy_lowering.cpp
    DEPENDS aether_sema aether_symbolic)

aether_add_unit_tests(aether_lower_tests
    SOURCES
        exact_literal_test.cpp
        strategy_lowering_test.cpp
    DEPENDS aether_lower)
