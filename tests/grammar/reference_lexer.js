// The token boundaries of compiler/frontend/lexer.cpp, with the keywords of token_kinds.def:
// what the grammar's scopes are checked against. Ranges are [start, end) offsets into the text
// (UTF-16 units, as in JavaScript strings and vscode-textmate).
//
// Token kinds: keyword, identifier, int, float, string, doc-comment, line-comment,
// block-comment, punctuation. `errors` holds the ranges the lexer reports as malformed
// spelling; an integer too large for 64 bits is not among them (that is its value, which no
// highlighter reads).
"use strict";

const fs = require("fs");
const path = require("path");
const { ROOT } = require("./textmate");

const KEYWORDS = new Set(
    [...fs.readFileSync(path.join(ROOT, "compiler", "frontend", "token_kinds.def"), "utf8")
        .matchAll(/^KEYWORD\(\w+, "(\w+)"\)/gm)].map((m) => m[1]));

// Longest first, as LexPunctuation reads them.
const PUNCTUATION = ["->", "..", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||",
                     "(", ")", "{", "}", "[", "]", ",", ";", ":", ".", "@", "+", "-", "*", "/",
                     "%", "!", "=", "<", ">"];

const isDigit = (c) => c >= "0" && c <= "9";
const isIdentStart = (c) => (c >= "a" && c <= "z") || (c >= "A" && c <= "Z") || c === "_";
const isIdentChar = (c) => isIdentStart(c) || isDigit(c);
const isSpace = (c) => " \t\n\r\f\v".includes(c);

function lex(text) {
    const tokens = [];
    const errors = [];
    let unterminatedComment = false;
    let pos = 0;
    const at = (ahead = 0) => text[pos + ahead] || "";
    const add = (kind, start, end = pos) => tokens.push({ kind, start, end });
    const toLineEnd = () => {
        while (pos < text.length && text[pos] !== "\n") {
            pos++;
        }
    };

    while (pos < text.length) {
        const start = pos;
        const c = at();
        if (isSpace(c)) {
            pos++;
        } else if (c === "/" && at(1) === "/") {
            // Exactly three slashes make a doc comment; four or more are an ordinary comment.
            const doc = at(2) === "/" && at(3) !== "/";
            toLineEnd();
            add(doc ? "doc-comment" : "line-comment", start);
        } else if (c === "/" && at(1) === "*") {
            const close = text.indexOf("*/", pos + 2);
            unterminatedComment = close < 0;
            pos = close < 0 ? text.length : close + 2;
            add("block-comment", start);
        } else if (isIdentStart(c)) {
            while (isIdentChar(at())) {
                pos++;
            }
            add(KEYWORDS.has(text.slice(start, pos)) ? "keyword" : "identifier", start);
        } else if (isDigit(c)) {
            lexNumber(start);
        } else if (c === '"') {
            lexString(start);
        } else {
            const p = PUNCTUATION.find((s) => text.startsWith(s, pos));
            if (p) {
                pos += p.length;
                add("punctuation", start);
            } else {
                pos += String.fromCodePoint(text.codePointAt(pos)).length;
                errors.push({ start, end: pos });
            }
        }
    }
    return { tokens, errors, unterminatedComment };

    function lexNumber(start) {
        let kind = "int";
        while (isDigit(at())) {
            pos++;
        }
        if (at() === "." && isDigit(at(1))) {
            kind = "float";
            pos++;
            while (isDigit(at())) {
                pos++;
            }
        }
        if (at() === "e" || at() === "E") {
            const sign = at(1) === "+" || at(1) === "-" ? 1 : 0;
            pos += 1 + sign;
            if (!isDigit(at())) {
                errors.push({ start, end: pos });
                return;
            }
            kind = "float";
            while (isDigit(at())) {
                pos++;
            }
        }
        add(kind, start);
        const suffix = pos;
        while (isIdentChar(at())) {
            pos++;
        }
        if (pos > suffix) {
            errors.push({ start: suffix, end: pos });
        }
    }

    function lexString(start) {
        pos++;
        while (pos < text.length && at() !== '"' && at() !== "\n") {
            if (at() === "\\" && !'nt\\"'.includes(at(1) || "x")) {
                errors.push({ start: pos, end: Math.min(pos + 2, text.length) });
                pos++;
            } else {
                pos += at() === "\\" ? 2 : 1;
            }
        }
        if (at() !== '"') {
            errors.push({ start, end: pos });
            return;
        }
        pos++;
        add("string", start);
    }
}

module.exports = { KEYWORDS, lex };
