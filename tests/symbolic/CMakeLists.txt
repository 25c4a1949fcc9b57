# The symbolic engine's densities against sympy's derivation and the closed forms. The check
# runs in the project venv (tests/requirements.txt); without sympy it fails, never skips.
add_test(NAME symbolic.sympy_check
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sympy_check.py
            $<TARGET_FILE:aether-symbolic-pdf>)

# Bits of error of densities and inverses at extreme inputs, in double and float, against
# the same expressions evaluated exactly (mpmath).
add_test(NAME symbolic.accuracy_check
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/accuracy_check.py
            $<TARGET_FILE:aether-symbolic-pdf>)
