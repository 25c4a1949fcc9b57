// The lexer: turns one source file into tokens, reporting malformed input (stray characters,
// unterminated comments and strings, bad numbers, NUL bytes, invalid UTF-8) as diagnostics and
// skipping past it, so that one bad byte never hides the rest of the file's errors.
#pragma once

#include "frontend/diagnostics.h"
#include "frontend/source_manager.h"
#include "frontend/token.h"

#include <vector>

namespace aether::frontend {

// All tokens of `file`, ending with one EndOfFile token. Comments are dropped, except doc
// comments ("///"), which become DocComment tokens for the parser to attach.
std::vector<Token> Lex(const SourceFile& file, DiagnosticEngine& diags);

} // namespace aether::frontend
