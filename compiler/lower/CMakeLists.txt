aether_add_library(aether_lower
    SOURCES
        derivation.cpp
        exact_literal.cpp
        strategy_lowering.cpp
        strategy_records.cpp
        strategy_calls.cpp
        runtime_strategies.cpp
        path_form.cpp
        integrator_ir.cpp
        integrator_ir_printer.cpp
        integrator_mutator.cpp
        integrator_analysis.cpp
        integrator_lowering.cpp
        integrator_expressions.cpp
        fuse_contributions.cpp
        slice_views.cpp
        pair_candidates.cpp
        bound_loops.cpp
        pipeline.cpp
        strategy_derivation.cpp
    DEPENDS aether_language aether_sema aether_symbolic)

aether_add_unit_tests(aether_lower_tests
    SOURCES
        exact_literal_test.cpp
        path_form_test.cpp
        strategy_lowering_test.cpp
    DEPENDS aether_lower)
