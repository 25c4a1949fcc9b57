// Loads grammar/aeth.tmLanguage.json into vscode-textmate, the tokenizer VS Code itself uses,
// so the tests see exactly the scopes an editor would show.
"use strict";

const fs = require("fs");
const path = require("path");
const oniguruma = require("vscode-oniguruma");
const textmate = require("vscode-textmate");

const ROOT = path.resolve(__dirname, "..", "..");
const GRAMMAR = path.join(ROOT, "grammar", "aeth.tmLanguage.json");

async function loadGrammar() {
    await oniguruma.loadWASM(fs.readFileSync(
        path.join(__dirname, "node_modules", "vscode-oniguruma", "release", "onig.wasm")));
    const registry = new textmate.Registry({
        onigLib: Promise.resolve({
            createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
            createOnigString: (text) => new oniguruma.OnigString(text),
        }),
        // The ".json" name matters: parseRawGrammar reads any other name as a plist.
        loadGrammar: async (scopeName) => scopeName === "source.aeth"
            ? textmate.parseRawGrammar(fs.readFileSync(GRAMMAR, "utf8"), "aeth.tmLanguage.json")
            : null,
    });
    return registry.loadGrammar("source.aeth");
}

// Tokenizes `lines` as one document, carrying the rule stack from line to line. Returns the
// tokens of each line ({startIndex, endIndex, scopes}, ends clipped to the line) and, when a
// begin/end rule is still open after the last line, the line (1-based) where it was opened.
function tokenizeLines(grammar, lines) {
    let stack = textmate.INITIAL;
    let openedAt = null;
    const tokens = lines.map((line, i) => {
        const result = grammar.tokenizeLine(line, stack);
        stack = result.ruleStack;
        if (stack.depth <= 1) {
            openedAt = null;
        } else if (openedAt === null) {
            openedAt = i + 1;
        }
        return result.tokens
            .map((t) => ({ startIndex: t.startIndex, endIndex: Math.min(t.endIndex, line.length),
                           scopes: t.scopes }))
            .filter((t) => t.startIndex < t.endIndex);
    });
    return { tokens, openAtEnd: openedAt };
}

module.exports = { ROOT, GRAMMAR, loadGrammar, tokenizeLines };
