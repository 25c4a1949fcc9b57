// Tokenizes every .aeth file of the repository and every ```aeth block of its Markdown files
// with the grammar, and checks each token of the reference lexer against the scopes it got:
// keywords are keywords, comments comments, literals literals, names nothing of the sort,
// `invalid.*` exactly where the compiler's lexer reports malformed spelling, and no begin/end
// rule left open at the end of a file unless the lexer finds an unterminated block comment.
// Then the keywords of token_kinds.def and the built-ins of compiler/language/builtins.def are
// checked one by one, both ways: the grammar knows each of them and invents none.
"use strict";

const fs = require("fs");
const path = require("path");
const { ROOT, GRAMMAR, loadGrammar, tokenizeLines } = require("./textmate");
const { KEYWORDS, lex } = require("./reference_lexer");

const SKIPPED_DIRS = new Set([".git", ".venv", ".cache", "build", "node_modules"]);
const FENCE = /^```aeth[ \t]*\n([\s\S]*?)^```[ \t]*$/gm;

const has = (scopes, prefix) => scopes.some((s) => s === prefix || s.startsWith(prefix + "."));
const hasAny = (scopes, prefixes) => prefixes.some((p) => has(scopes, p));
const NOT_CODE = ["comment", "string", "invalid"];

// What the scopes of each character of a reference token must satisfy.
const EXPECTED = {
    "keyword": (s, text) => (text === "true" || text === "false"
        ? has(s, "constant.language.boolean") : has(s, "keyword")) && !hasAny(s, NOT_CODE),
    "identifier": (s) => !hasAny(s, ["keyword", "constant", "punctuation", ...NOT_CODE]),
    "int": (s) => has(s, "constant.numeric.integer") && !hasAny(s, NOT_CODE),
    "float": (s) => has(s, "constant.numeric.float") && !hasAny(s, NOT_CODE),
    "string": (s) => has(s, "string.quoted.double") && !has(s, "invalid"),
    "doc-comment": (s) => has(s, "comment.line.documentation") && !has(s, "invalid"),
    "line-comment": (s) => has(s, "comment.line.double-slash") && !has(s, "invalid"),
    "block-comment": (s) => has(s, "comment.block") && !has(s, "invalid"),
    "punctuation": (s) => hasAny(s, ["keyword.operator", "punctuation"]) && !hasAny(s, NOT_CODE),
};
const DESCRIPTION = {
    "keyword": "a keyword scope", "identifier": "no keyword, literal or comment scope",
    "int": "constant.numeric.integer", "float": "constant.numeric.float",
    "string": "string.quoted.double", "doc-comment": "comment.line.documentation",
    "line-comment": "comment.line.double-slash", "block-comment": "comment.block",
    "punctuation": "keyword.operator.* or punctuation.*",
};

let checks = 0;
const failures = [];
const fail = (where, message) => failures.push(`${where}: ${message}`);

// Checks one document (a file, or a block of a Markdown file starting at line `firstLine`).
function checkDocument(grammar, name, text, firstLine = 1) {
    const lines = text.split("\n").map((l) => l.replace(/\r$/, ""));
    const { tokens, openAtEnd } = tokenizeLines(grammar, lines);
    const lineStarts = [0];
    for (const line of text.split("\n")) {
        lineStarts.push(lineStarts[lineStarts.length - 1] + line.length + 1);
    }
    const scopesAt = (line, col) => {
        const t = tokens[line].find((t) => t.startIndex <= col && col < t.endIndex);
        return t ? t.scopes : [];
    };
    // Calls visit(line, col) for each character of [start, end) that is on a line (not a
    // newline or a stripped carriage return).
    const eachChar = (start, end, visit) => {
        let line = lineStarts.findIndex((s) => s > start) - 1;
        for (let p = start; p < end; p++) {
            while (p >= lineStarts[line + 1]) {
                line++;
            }
            const col = p - lineStarts[line];
            if (col < lines[line].length && visit(line, col) === false) {
                return;
            }
        }
    };
    const where = (line) => `${name}:${line + firstLine}`;
    const quote = (start, end) => JSON.stringify(text.slice(start, end).split("\n")[0]);

    const ref = lex(text);
    const inError = new Set();
    for (const e of ref.errors) {
        for (let p = e.start; p < e.end; p++) {
            inError.add(p);
        }
        checks++;
        eachChar(e.start, e.end, (line, col) => {
            const scopes = scopesAt(line, col);
            if (has(scopes, "invalid")) {
                return true;
            }
            fail(where(line), `${quote(e.start, e.end)} is malformed for the lexer but has no `
                              + `invalid.* scope (${scopes.join(" ")})`);
            return false;
        });
    }
    const covered = new Set(inError);
    for (const t of ref.tokens) {
        const spelling = text.slice(t.start, t.end);
        checks++;
        eachChar(t.start, t.end, (line, col) => {
            covered.add(lineStarts[line] + col);
            if (inError.has(lineStarts[line] + col)) {
                return true;
            }
            const scopes = scopesAt(line, col);
            if (EXPECTED[t.kind](scopes, spelling)) {
                return true;
            }
            fail(where(line), `${t.kind} ${quote(t.start, t.end)} at column ${col + 1} should `
                              + `have ${DESCRIPTION[t.kind]}, has: ${scopes.join(" ")}`);
            return false;
        });
    }
    // Nor is whitespace marked invalid (what is inside a token was checked above).
    tokens.forEach((lineTokens, line) => {
        for (const t of lineTokens) {
            if (has(t.scopes, "invalid") && !covered.has(lineStarts[line] + t.startIndex)) {
                fail(where(line), `${JSON.stringify(lines[line].slice(t.startIndex, t.endIndex))} `
                                  + `is marked invalid but the lexer accepts it`);
            }
        }
    });
    checks++;
    if (openAtEnd !== null && !ref.unterminatedComment) {
        fail(where(openAtEnd - 1), `a begin/end rule opened here is still open at the end `
                                   + `(${tokens[openAtEnd - 1].at(-1)?.scopes.join(" ")})`);
    } else if (openAtEnd === null && ref.unterminatedComment) {
        fail(where(lines.length - 1), "the lexer finds an unterminated block comment; the grammar "
                                      + "closes it");
    }
    return text.endsWith("\n") ? lines.length - 1 : lines.length;
}

function findFiles(dir, ext, found = []) {
    for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
        const full = path.join(dir, entry.name);
        if (entry.isDirectory() && !SKIPPED_DIRS.has(entry.name)) {
            findFiles(full, ext, found);
        } else if (entry.isFile() && entry.name.endsWith(ext)) {
            found.push(full);
        }
    }
    return found.sort();
}

// The token the grammar gives to `word` inside `line` (its first occurrence).
function scopesOf(grammar, line, word) {
    const col = line.indexOf(word);
    const t = tokenizeLines(grammar, [line]).tokens[0]
        .find((t) => t.startIndex <= col && col < t.endIndex);
    return t ? t.scopes : [];
}

// The alternatives of the `match` regexes of a repository entry of the grammar, by scope.
function grammarNames(rule) {
    const names = new Map();
    for (const p of rule.patterns) {
        const alternatives = p.match.replace(/\\b/g, "").replace(/^\(\?:(.*)\)$/, "$1");
        for (const n of alternatives.split("|")) {
            names.set(n, p.name);
        }
    }
    return names;
}

function checkLists(grammar) {
    const table = fs.readFileSync(path.join(ROOT, "compiler", "language", "builtins.def"), "utf8");
    const builtins = fs.readFileSync(path.join(ROOT, "compiler", "language", "builtins.cpp"), "utf8");
    const byKind = { Type: [], Function: [], Constant: [], Global: [] };
    for (const m of table.matchAll(/^AETHER_BUILTIN\(\w+, "(\w+)", (\w+),/gm)) {
        byKind[m[2]].push(m[1]);
    }
    const heuristicBody = builtins.match(/bool IsHeuristic[^}]*\}/)[0];
    const heuristics = [...heuristicBody.matchAll(/name == "(\w+)"/g)].map((m) => m[1]);
    if (!KEYWORDS.size || !heuristics.length
        || Object.values(byKind).some((names) => !names.length)) {
        fail("tests/grammar/tokenize_test.js", "found no keywords or no built-ins of some kind: "
                                               + "has the format of their definitions changed?");
    }
    const expect = (what, line, word, prefix) => {
        checks++;
        const scopes = scopesOf(grammar, line, word);
        if (!has(scopes, prefix)) {
            fail(what, `${JSON.stringify(word)} in ${JSON.stringify(line)} should have ${prefix}, `
                       + `has: ${scopes.join(" ")}`);
        }
    };
    const defs = "compiler/frontend/token_kinds.def";
    for (const k of KEYWORDS) {
        const prefix = k === "true" || k === "false" ? "constant.language.boolean" : "keyword";
        expect(defs, k, k, prefix);
        // A keyword inside a longer name is no keyword.
        checks++;
        for (const name of [`${k}_x`, `x${k}`, `${k}2`]) {
            if (has(scopesOf(grammar, name, name), prefix)) {
                fail(defs, `${JSON.stringify(name)} is a name, but has a ${prefix} scope`);
            }
        }
    }
    const sema = "compiler/language/builtins.def";
    byKind.Type.forEach((n) => expect(sema, `x: ${n}`, n, "support.type"));
    byKind.Type.forEach((n) => expect(sema, `${n}(x)`, n, "support.type"));
    byKind.Function.forEach((n) => expect(sema, `${n}(x)`, n, "support.function"));
    byKind.Constant.forEach((n) => expect(sema, n, n, "support.constant"));
    byKind.Global.forEach((n) => expect(sema, n, n, "support.variable"));
    heuristics.forEach((n) => expect(sema, `combine<${n}>(a)`, n, "support.constant.heuristic"));

    // The other way round: every name the grammar lists as built in is one.
    const repository = JSON.parse(fs.readFileSync(GRAMMAR, "utf8")).repository;
    const listed = [
        [repository["builtin-types"], byKind.Type],
        [repository["builtin-functions"], byKind.Function],
        [repository["heuristics"], heuristics],
        [{ patterns: repository.builtins.patterns.filter((p) => p.match) },
         [...byKind.Constant, ...byKind.Global]],
    ];
    for (const [rule, known] of listed) {
        for (const [n, scope] of grammarNames(rule)) {
            checks++;
            if (!known.includes(n)) {
                fail("grammar/aeth.tmLanguage.json", `${scope} lists ${JSON.stringify(n)}, which `
                                                     + `${sema} does not define`);
            }
        }
    }
}

async function main() {
    const grammar = await loadGrammar();
    let files = 0;
    let lines = 0;
    for (const file of findFiles(ROOT, ".aeth")) {
        files++;
        lines += checkDocument(grammar, path.relative(ROOT, file), fs.readFileSync(file, "utf8"));
    }
    let blocks = 0;
    for (const file of findFiles(ROOT, ".md")) {
        const text = fs.readFileSync(file, "utf8");
        for (const m of text.matchAll(FENCE)) {
            blocks++;
            const firstLine = text.slice(0, m.index).split("\n").length + 1;
            lines += checkDocument(grammar, path.relative(ROOT, file), m[1], firstLine);
        }
    }
    checkLists(grammar);
    for (const f of failures) {
        console.log(f);
    }
    console.log(`grammar.tokenize: ${files} .aeth files and ${blocks} Markdown examples, `
                + `${lines} lines, ${checks} checks, ${failures.length} failures`);
    if (files === 0 || blocks === 0) {
        console.log("no .aeth files or aeth examples found under " + ROOT);
        return 1;
    }
    return failures.length ? 1 : 0;
}

main().then((code) => process.exit(code), (e) => {
    console.error(e);
    process.exit(2);
});
