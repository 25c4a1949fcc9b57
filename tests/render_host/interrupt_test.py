"""interrupt_test.py WORK_DIR (--ready-marker TEXT | --ready-after SECONDS) -- COMMAND...

SIGINT during a render (`aethc render ...`, or render-plugin with a slow plugin): COMMAND,
with `-o IMAGE` appended, is started and sent SIGINT once it renders (when TEXT appears on its
stderr, or SECONDS after it started). It must exit within 1 s with code 130, writing no image
(nor any temporary file) without --save-partial, and the partial image with it: some pixels
rendered, those without samples black.
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

parser = argparse.ArgumentParser()
parser.add_argument("work")
parser.add_argument("--ready-marker")
parser.add_argument("--ready-after", type=float)
split = sys.argv.index("--")
args = parser.parse_args(sys.argv[1:split])
command = sys.argv[split + 1:]


def fail(message, stderr=""):
    print("FAIL:", message)
    if stderr:
        print("stderr:\n" + stderr)
    sys.exit(1)


def interrupted_render(output, *extra):
    process = subprocess.Popen(command + ["-o", output, *extra], stderr=subprocess.PIPE,
                               text=True)
    lines = []
    ready = threading.Event()

    def read():
        for line in process.stderr:
            lines.append(line)
            if args.ready_marker and args.ready_marker in line:
                ready.set()

    reader = threading.Thread(target=read)
    reader.start()
    if args.ready_marker:
        if not ready.wait(120):
            process.kill()
            fail("the render never started", "".join(lines))
    else:
        time.sleep(args.ready_after)
    if process.poll() is not None:
        reader.join()
        fail("the render ended before it was interrupted", "".join(lines))
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    try:
        code = process.wait(timeout=10)
    except subprocess.TimeoutExpired:
        process.kill()
        fail("still running 10 s after SIGINT")
    elapsed = time.monotonic() - sent
    reader.join()
    stderr = "".join(lines)
    if elapsed > 1.0:
        fail(f"took {elapsed:.2f} s to stop after SIGINT", stderr)
    if code != 130:
        fail(f"exit code {code}, expected 130", stderr)
    if "interrupted" not in stderr:
        fail("no message saying the render was interrupted", stderr)
    return stderr


def read_pfm(path):
    with open(path, "rb") as f:
        if f.readline() != b"PF\n":
            fail(f"{path} is not a colour PFM")
        width, height = map(int, f.readline().split())
        f.readline()
        import numpy as np
        return np.frombuffer(f.read(), dtype="<f4").reshape(height, width, 3)


def main():
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)

    none = os.path.join(args.work, "none.pfm")
    interrupted_render(none)
    if os.listdir(args.work):
        fail(f"files left without --save-partial: {os.listdir(args.work)}")

    partial = os.path.join(args.work, "partial.pfm")
    stderr = interrupted_render(partial, "--save-partial")
    if not os.path.exists(partial):
        fail("no partial image with --save-partial", stderr)
    pixels = read_pfm(partial)
    rendered = (pixels != 0).any(axis=2)
    if not rendered.any():
        fail("the partial image is black", stderr)
    if rendered.all():
        fail("the partial image is complete: the render was not interrupted", stderr)
    print("interrupted renders: ok")


main()
