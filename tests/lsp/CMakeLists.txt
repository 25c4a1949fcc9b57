# The language server, driven as an editor drives it: `aethc lsp` as a process, spoken to over
# stdio (pygls's client; raw bytes for the malformed messages).
foreach(test diagnostics hover definition symbols)
    add_test(NAME lsp.${test}
        COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.py $<TARGET_FILE:aethc>
                ${CMAKE_CURRENT_BINARY_DIR}/${test})
endforeach()
add_test(NAME lsp.robustness
    COMMAND ${AETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/robustness_test.py $<TARGET_FILE:aethc>)
