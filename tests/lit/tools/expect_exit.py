"""expect_exit.py CODE COMMAND [ARGS...]

Runs COMMAND with its stdout and stderr passed through and succeeds only if it exits with
CODE. lit's `not` only tells zero from non-zero; aethc's contract distinguishes user errors (1),
usage errors (2) and internal errors (3).
"""
import subprocess
import sys


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    expected = int(argv[1])
    sys.stdout.flush()
    actual = subprocess.call(argv[2:])
    if actual != expected:
        sys.stderr.write("expect_exit: %s exited with %d, expected %d\n"
                         % (argv[2], actual, expected))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
