"""interrupt_test.py WORK_DIR (--ready-marker TEXT | --ready-after SECONDS)
                         [--warm-up] [--long ARGS] -- COMMAND...

SIGINT during a render (`aethc render ...`, or render-plugin with a slow plugin): COMMAND,
with `-o IMAGE` appended, is started and sent SIGINT once it renders (when TEXT appears on its
stderr, or SECONDS after it started). It must exit within 1 s with code 130, writing no image
(nor any temporary file) without --save-partial, and the partial image with it: some pixels
rendered, those without samples black.

--long ARGS (one string, split like a shell) are appended to the interrupted runs only;
--warm-up first renders COMMAND at 4x4 pixels and 1 spp, so that the integrator is compiled
(and cached) before them. SIGINT before the render has begun ends the process the default way;
with --ready-after, a run that ended so is tried again, waiting longer.
"""
import argparse
import os
import shlex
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
parser.add_argument("--warm-up", action="store_true")
parser.add_argument("--long", default="")
split = sys.argv.index("--")
args = parser.parse_args(sys.argv[1:split])
command = sys.argv[split + 1:]


def fail(message, stderr=""):
    print("FAIL:", message)
    if stderr:
        print("stderr:\n" + stderr)
    sys.exit(1)


def interrupted_render(output, *extra):
    delay = args.ready_after
    for attempt in range(3):
        result = attempt_interrupted_render(output, delay, *extra)
        if result is not None:
            return result
        delay *= 2
    fail("SIGINT arrived before the render began three times")


def attempt_interrupted_render(output, delay, *extra):
    process = subprocess.Popen(command + shlex.split(args.long) + ["-o", output, *extra],
                               stderr=subprocess.PIPE, text=True)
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
        time.sleep(delay)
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
    if code == -signal.SIGINT and not args.ready_marker:
        return None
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
    if args.warm_up:
        warm = os.path.join(args.work, "warm-up")
        os.makedirs(warm)
        result = subprocess.run(command + ["-o", os.path.join(warm, "w.pfm"), "--spp", "1",
                                           "--resolution", "4x4"], capture_output=True, text=True)
        if result.returncode != 0:
            fail("the warm-up render failed", result.stderr)
        shutil.rmtree(warm)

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
