# The lit suite runs from the build tree, where lit.site.cfg.py records the tools' locations.
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py @ONLY)

add_test(NAME lit
    COMMAND ${AETHER_LIT} -sv --order=lexical ${CMAKE_CURRENT_BINARY_DIR})
# In a sanitizer build, LeakSanitizer runs without thread-local storage as a root, as in the
# image tests: the suite's `aethc render` runs load the renderer with dlopen too
# (tests/sanitizers/lsan.supp says why). Elsewhere the variable is not read.
set_tests_properties(lit PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=use_tls=0:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")
