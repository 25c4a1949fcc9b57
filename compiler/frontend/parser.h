// The parser: recursive descent for items and statements, precedence climbing (Pratt) for
// expressions, following grammar/aeth.ebnf. Syntax errors are reported with the place and
// what was expected; the parser then resynchronises at the next statement or item, so that
// one run reports many errors (up to the diagnostic engine's error limit).
#pragma once

#include "frontend/ast.h"
#include "frontend/diagnostics.h"
#include "frontend/source_manager.h"
#include "frontend/token.h"

#include <vector>

namespace aether::frontend {

struct ParserLimits {
    // Nested constructs (parentheses, blocks, unary operators, calls) deeper than this are
    // a diagnostic rather than a stack overflow.
    uint32_t maxNesting = 256;
    // Expression trees taller than this (long left-associative chains included) likewise.
    uint32_t maxExpressionDepth = 1024;
};

// Parses the tokens of `file` (from Lex, ending with EndOfFile) into a module. The result is
// always a module: what could not be parsed is left out and was diagnosed.
Module Parse(const SourceFile& file, const std::vector<Token>& tokens, DiagnosticEngine& diags,
             ParserLimits limits = {});

} // namespace aether::frontend
