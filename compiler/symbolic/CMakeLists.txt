# The symbolic engine: expression DAG, simplifier rule tables, derivatives, densities, inverter.
# Depends on nothing else in compiler/.
aether_add_library(aether_symbolic
    SOURCES
        rational.cpp
        context.cpp
        canonical_order.cpp
        ops.cpp
        printer.cpp
        print_layout.cpp
        latex_printer.cpp
        mutator.cpp
        substitute.cpp
        evaluate.cpp
        derivative.cpp
        range.cpp
        pattern.cpp
        simplify.cpp
        trace.cpp
        simplify_add.cpp
        simplify_mul.cpp
        simplify_pow.cpp
        simplify_exp_log.cpp
        simplify_trig.cpp
        simplify_piecewise.cpp
        simplify_logic.cpp
        simplify_vector.cpp
        simplify_accuracy.cpp
        cost.cpp
        rational_function.cpp
        jacobian.cpp
        density.cpp
        invert_scalar.cpp
        invert_patterns.cpp
        invert_vector.cpp
        invert.cpp
        pdf.cpp)

add_subdirectory(catalog)

aether_add_unit_tests(aether_symbolic_tests
    SOURCES
        rational_test.cpp
        expr_test.cpp
        evaluate_test.cpp
        derivative_test.cpp
        simplify_test.cpp
        simplify_accuracy_test.cpp
        simplify_fuzz_test.cpp
        density_test.cpp
        invert_test.cpp
        rational_function_test.cpp
        analysis_test.cpp
        catalog/strategies_test.cpp
        latex_printer_test.cpp
    DEPENDS aether_symbolic aether_symbolic_catalog)
