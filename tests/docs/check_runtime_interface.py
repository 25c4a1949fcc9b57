"""check_runtime_interface.py RUNTIME_INTERFACE.def LANGUAGE.md

Every field and method of compiler/language/runtime_interface.def is in the table of the
runtime's interface in docs/language.md's section "7.1 Vertex strategies" (a row whose first
cell names `x.member`), and the table names no member the interface lacks.
"""
import re
import sys

from report import report


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    table, doc = argv[1:]
    text = open(table).read()
    members = set(re.findall(r"^AETHER_RUNTIME_(?:FIELD|METHOD)\(\w+, (\w+),", text, re.MULTILINE))
    # The table's first cells: `v.p`, `hit.ng`, `hit.frame`, `scene.intersect(o, d)`.
    section = re.search(r"^### 7\.1 Vertex strategies$(.*?)^##", open(doc, encoding="utf-8").read(),
                        re.MULTILINE | re.DOTALL)
    rows = re.findall(r"^\| (`[^|]*`) \|", section.group(1) if section else "", re.MULTILINE)
    documented = set()
    for cell in rows:
        documented.update(re.findall(r"`\w+\.(\w+)(?:\([^`]*\))?`", cell))
    problems = ["%s is not in %s's table of the runtime's interface" % (m, doc)
                for m in sorted(members - documented)]
    problems += ["%s documents '%s', which the runtime's interface does not have" % (doc, m)
                 for m in sorted(documented - members)]
    return report(problems, "%d members of the runtime's interface" % len(members), members)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
