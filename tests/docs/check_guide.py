"""check_guide.py AETHC REPO_ROOT

Runs docs/guide.md as a user would, from top to bottom, and checks what it says:

- a fenced block whose info string has `file=NAME` (```aeth file=my_strategies.aeth) is written
  to NAME, at the point where the guide shows it (a later block of the same name replaces it);
- every line of a ```sh block is a command (a line ending in `\\` continues on the next). It
  must exit with 0, or with N where the line ends in the comment `# exit code N`;
- a ```text block right after a ```sh block (nothing but blank lines between) is the output of
  that block's commands, stdout and stderr together. It must match exactly, except that a line
  `...` stands for any number of lines and that times, sample rates and thread counts
  (`2 threads in 0.590 s (0.44 M samples/s`) may differ.

The commands run in a fresh temporary directory that stands for the repository root: it holds
symbolic links to the repository's read-only folders the guide uses (examples/, stdlib/,
runtime/, ...), so what the commands write stays there and nothing is left in the source tree.
`aethc` is AETHC, put first on PATH; the guide's `export PATH=...` line, which does that for a
user, is skipped, and so are `./scripts/demo` and `./scripts/test`, the README's commands that
install and build everything (minutes; the test suite itself is what runs this). Integrators are
compiled into a cache inside the temporary directory.
"""
import difflib
import os
import re
import subprocess
import sys
import tempfile

LINKED = ["examples", "stdlib", "runtime", "grammar", "cmake"]
SKIPPED = [re.compile(r"^\./scripts/(demo|test)\b"), re.compile(r"^export PATH=")]
OPEN = re.compile(r"^```(\S*)(.*)$")
CLOSE = re.compile(r"^```\s*$")
EXIT = re.compile(r"#\s*exit code (\d+)\s*$")
NORMALIZE = [
    (re.compile(r"\b\d+ threads?\b"), "<N> threads"),
    (re.compile(r"\bin \d+(\.\d+)? s\b"), "in <T> s"),
    (re.compile(r"\b\d+(\.\d+)? ([kMG] )?samples/s\b"), "<R> samples/s"),
]


def blocks(text):
    """(line, language, attributes, body, adjacent) of every fenced block, in order; adjacent:
    only blank lines separate it from the block before."""
    lines = text.split("\n")
    result = []
    i = 0
    last_end = -1
    while i < len(lines):
        m = OPEN.match(lines[i])
        if not m:
            i += 1
            continue
        start = i
        attrs = dict(a.split("=", 1) for a in m.group(2).split() if "=" in a)
        body = []
        i += 1
        while i < len(lines) and not CLOSE.match(lines[i]):
            body.append(lines[i])
            i += 1
        if i == len(lines):
            raise SystemExit("docs/guide.md:%d: unterminated code block" % (start + 1))
        adjacent = last_end >= 0 and all(not l.strip() for l in lines[last_end + 1:start])
        result.append((start + 1, m.group(1), attrs, body, adjacent))
        last_end = i
        i += 1
    return result


def commands(body):
    """The commands of a sh block: (command, expected exit code)."""
    result = []
    pending = ""
    for line in body:
        if line.rstrip().endswith("\\"):
            pending += line.rstrip()[:-1] + " "
            continue
        command = (pending + line).strip()
        pending = ""
        if not command or command.startswith("#"):
            continue
        if any(p.match(command) for p in SKIPPED):
            continue
        m = EXIT.search(command)
        result.append((command, int(m.group(1)) if m else 0))
    return result


def normalize(line):
    line = line.rstrip()
    for pattern, replacement in NORMALIZE:
        line = pattern.sub(replacement, line)
    return line


def matches(expected, actual):
    """Whether the lines match, `...` in expected standing for any number of actual lines."""
    if not expected:
        return not actual
    if expected[0].strip() == "...":
        return any(matches(expected[1:], actual[k:]) for k in range(len(actual) + 1))
    return bool(actual) and expected[0] == actual[0] and matches(expected[1:], actual[1:])


def trim(lines):
    lines = [normalize(l) for l in lines]
    while lines and not lines[-1]:
        lines.pop()
    return lines


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    aethc, root = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    guide = os.path.join(root, "docs", "guide.md")
    found = blocks(open(guide, encoding="utf-8").read())
    failures = run = compared = written = 0
    with tempfile.TemporaryDirectory(prefix="aether-guide-") as tmp:
        work = os.path.join(tmp, "root")
        bin_dir = os.path.join(tmp, "bin")
        os.makedirs(work)
        os.makedirs(bin_dir)
        os.symlink(aethc, os.path.join(bin_dir, "aethc"))
        for name in LINKED:
            os.symlink(os.path.join(root, name), os.path.join(work, name))
        env = dict(os.environ)
        env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
        env["XDG_CACHE_HOME"] = os.path.join(tmp, "cache")
        env["NO_COLOR"] = "1"
        output = None  # the output of the last sh block, while a text block may follow it
        for line, language, attrs, body, adjacent in found:
            if "file" in attrs:
                name = os.path.normpath(attrs["file"])
                if os.path.isabs(name) or name.startswith("..") or name.split(os.sep)[0] in LINKED:
                    print("docs/guide.md:%d: file=%s is not a new file of the root" % (line, name))
                    failures += 1
                    continue
                path = os.path.join(work, name)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w", encoding="utf-8") as f:
                    f.write("\n".join(body) + "\n")
                written += 1
                output = None
            elif language == "sh":
                output = []
                for command, expected_code in commands(body):
                    result = subprocess.run(command, shell=True, executable="/bin/bash", cwd=work,
                                            env=env, stdout=subprocess.PIPE,
                                            stderr=subprocess.STDOUT, text=True, timeout=600)
                    run += 1
                    output += result.stdout.splitlines()
                    if result.returncode != expected_code:
                        failures += 1
                        print("docs/guide.md:%d: `%s` exited with %d, the guide says %d:\n%s"
                              % (line, command, result.returncode, expected_code, result.stdout))
            elif language == "text" and adjacent and output is not None:
                expected, actual = trim(body), trim(output)
                compared += 1
                if not matches(expected, actual):
                    failures += 1
                    diff = difflib.unified_diff(expected, actual, "docs/guide.md:%d" % line,
                                                "actual output", lineterm="")
                    print("docs/guide.md:%d: the output differs from the guide's:\n%s"
                          % (line, "\n".join(diff)))
                output = None
            else:
                output = None
    if run == 0:
        print("no commands found in %s" % guide)
        return 1
    print("%d commands run, %d outputs compared, %d files written: %d failures"
          % (run, compared, written, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
