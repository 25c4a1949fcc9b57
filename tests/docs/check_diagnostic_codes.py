"""check_diagnostic_codes.py CODES.def DIAGNOSTICS.md LIT_DIR

Every diagnostic code of compiler/frontend/diagnostic_codes.def must be explained in
docs/diagnostics.md (a "## E0123" heading) and exercised by at least one lit test that checks
its "[E0123]" tag; and the documentation must not describe codes that do not exist.
"""
import os
import re
import sys

from report import report


def main(argv):
    if len(argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    codes_def, doc, lit_dir = argv[1:]
    codes = re.findall(r'^DIAGNOSTIC\(\w+, "(E\d{4})"', open(codes_def).read(), re.MULTILINE)
    documented = set(re.findall(r"^## (E\d{4})\b", open(doc).read(), re.MULTILINE))
    tested = set()
    for dirpath, _, files in os.walk(lit_dir):
        for name in files:
            text = open(os.path.join(dirpath, name), encoding="utf-8", errors="replace").read()
            tested.update(re.findall(r"\[(E\d{4})\]", text))
    problems = []
    problems += ["%s is not documented in %s" % (c, doc) for c in codes if c not in documented]
    problems += ["%s has no lit test checking '[%s]'" % (c, c) for c in codes if c not in tested]
    problems += ["%s documents %s, which does not exist" % (doc, c)
                 for c in sorted(documented - set(codes))]
    return report(problems, "%d diagnostic codes" % len(codes), codes)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
