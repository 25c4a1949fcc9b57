"""What the documentation checks share: print each problem, then a summary line; the exit code
fails the check on any problem, or when it found nothing to check (a broken pattern)."""


def report(problems, summary, checked):
    for p in problems:
        print(p)
    print("%s, %d problems" % (summary, len(problems)))
    return 1 if problems or not checked else 0
