# The lit suite runs from the build tree, where lit.site.cfg.py records the tools' locations.
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py @ONLY)

add_test(NAME lit
    COMMAND ${AETHER_LIT} -sv --order=lexical ${CMAKE_CURRENT_BINARY_DIR})
