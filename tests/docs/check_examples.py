"""check_examples.py AETHC DOC.md...

Every ```aeth code block of the given Markdown files must be accepted by `aethc check`: the
documentation shows only programs that the compiler takes. Each block is checked on its own.
"""
import os
import re
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```aeth\s*$(.*?)^```\s*$", re.MULTILINE | re.DOTALL)


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    aethc, docs = argv[1], argv[2:]
    failures = checked = 0
    with tempfile.TemporaryDirectory() as tmp:
        for doc in docs:
            text = open(doc, encoding="utf-8").read()
            for n, match in enumerate(FENCE.finditer(text), 1):
                line = text.count("\n", 0, match.start()) + 1
                path = os.path.join(tmp, "%s-%d.aeth" % (os.path.basename(doc), n))
                with open(path, "w", encoding="utf-8") as f:
                    f.write(match.group(1).lstrip("\n"))
                result = subprocess.run([aethc, "check", path], capture_output=True, text=True)
                checked += 1
                if result.returncode != 0 or result.stderr:
                    failures += 1
                    print("%s:%d: example %d is not accepted by aethc check:\n%s"
                          % (doc, line, n, result.stderr))
    if checked == 0:
        print("no aeth examples found in %s" % ", ".join(docs))
        return 1
    print("%d examples checked, %d rejected" % (checked, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
