// Checks the scopes of the hand-written fixtures/*.aeth against their annotations.
//
// A fixture starts with `// SYNTAX TEST "source.aeth"`. An annotation line is a comment whose
// first mark is a run of carets under characters of the source line above it, or `<` and
// dashes for as many characters from column 1 (where `//` hides them), then scopes:
//
//     strategy disk() -> vec2 {
//     // <-------- keyword.declaration.strategy.aeth
//     //       ^^^^ entity.name.function.strategy.aeth - keyword
//
// Each marked character's token must have every scope listed before a `-` and none listed
// after it; a listed name also matches the scopes under it (`keyword` matches
// keyword.control.loop.aeth). Annotation lines are left out of the text that is tokenized.
"use strict";

const fs = require("fs");
const path = require("path");
const { ROOT, loadGrammar, tokenizeLines } = require("./textmate");

const HEADER = /^\/\/ SYNTAX TEST "source\.aeth"/;
const ANNOTATION = /^(\s*\/\/\s*)(<-+|\^+)\s+(.*)$/;

const matches = (scopes, name) => scopes.some((s) => s === name || s.startsWith(name + "."));

function parseFixture(text) {
    const source = [];
    const assertions = [];
    text.replace(/\n$/, "").split("\n").forEach((line, i) => {
        const m = ANNOTATION.exec(line);
        if (!m) {
            source.push({ text: line, lineNo: i + 1 });
            return;
        }
        const [want, unwanted = ""] = m[3].split(/\s+-\s+|^-\s+/);
        const first = m[2][0] === "<" ? 0 : m[1].length;
        const count = m[2][0] === "<" ? m[2].length - 1 : m[2].length;
        assertions.push({
            lineNo: i + 1,
            sourceIndex: source.length - 1,
            first,
            count,
            want: want.split(/\s+/).filter(Boolean),
            unwanted: unwanted.split(/\s+/).filter(Boolean),
        });
    });
    return { source, assertions };
}

function checkFixture(grammar, file, failures) {
    const name = path.relative(ROOT, file);
    const text = fs.readFileSync(file, "utf8");
    if (!HEADER.test(text)) {
        failures.push(`${name}:1: a fixture starts with // SYNTAX TEST "source.aeth"`);
        return { lines: 0, assertions: 0 };
    }
    const { source, assertions } = parseFixture(text);
    const { tokens } = tokenizeLines(grammar, source.map((s) => s.text));
    for (const a of assertions) {
        const line = source[a.sourceIndex];
        if (a.sourceIndex < 0 || a.first + a.count > line.text.length) {
            failures.push(`${name}:${a.lineNo}: the annotation marks no characters of a line`);
            continue;
        }
        for (let col = a.first; col < a.first + a.count; col++) {
            const token = tokens[a.sourceIndex]
                .find((t) => t.startIndex <= col && col < t.endIndex);
            const scopes = token ? token.scopes : [];
            const missing = a.want.filter((w) => !matches(scopes, w));
            const present = a.unwanted.filter((u) => matches(scopes, u));
            if (missing.length || present.length) {
                const spelling = token ? line.text.slice(token.startIndex, token.endIndex) : "";
                failures.push(`${name}:${line.lineNo}: column ${col + 1} `
                              + `(${JSON.stringify(spelling)}): `
                              + (missing.length ? `lacks ${missing.join(" ")}` : "")
                              + (missing.length && present.length ? "; " : "")
                              + (present.length ? `has ${present.join(" ")}` : "")
                              + ` (scopes: ${scopes.join(" ")})`);
                break;
            }
        }
    }
    return { lines: source.length, assertions: assertions.length };
}

async function main() {
    const grammar = await loadGrammar();
    const dir = path.join(__dirname, "fixtures");
    const files = fs.readdirSync(dir).filter((f) => f.endsWith(".aeth")).sort();
    const failures = [];
    let lines = 0;
    let assertions = 0;
    for (const f of files) {
        const r = checkFixture(grammar, path.join(dir, f), failures);
        lines += r.lines;
        assertions += r.assertions;
    }
    for (const f of failures) {
        console.log(f);
    }
    console.log(`grammar.fixtures: ${files.length} fixtures, ${lines} lines, ${assertions} `
                + `assertions, ${failures.length} failures`);
    return files.length && assertions && !failures.length ? 0 : 1;
}

main().then((code) => process.exit(code), (e) => {
    console.error(e);
    process.exit(2);
});
