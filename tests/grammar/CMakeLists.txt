# The editor grammar (grammar/aeth.tmLanguage.json), tokenized under Node.js by vscode-textmate,
# the tokenizer of VS Code, which scripts/install-deps installs here from package-lock.json.
find_program(AETHER_NODE node)
if(NOT AETHER_NODE)
    message(FATAL_ERROR "Node.js was not found (the editor grammar's tests run under it).\n"
        "On Debian 12 install it with:  sudo apt-get install nodejs npm\n"
        "(or run scripts/install-deps, which installs every dependency).")
endif()
foreach(package vscode-textmate vscode-oniguruma)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/${package})
        message(FATAL_ERROR "The grammar tests' npm package ${package} was not found.\n"
            "Run scripts/install-deps (it runs `npm ci` in tests/grammar).")
    endif()
endforeach()

# Every .aeth file and Markdown example against the lexer; keywords and built-ins both ways.
add_test(NAME grammar.tokenize COMMAND ${AETHER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tokenize_test.js)
# The annotated scopes of fixtures/*.aeth.
add_test(NAME grammar.fixtures COMMAND ${AETHER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures_test.js)
