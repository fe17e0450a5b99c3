"""Ctrl-C stops footfall.run_suite within a second, as KeyboardInterrupt."""

import json
import os
import signal
import subprocess
import sys
import time

RUNNER = r"""
import sys, footfall
suite = footfall.Suite.load(sys.argv[1])
last = [0]
def progress(done, total):
    last[0] = done
    if done == 5:
        print("five runs done", flush=True)
try:
    footfall.run_suite(suite, threads=1, pictures=False, progress=progress)
except KeyboardInterrupt:
    print("KeyboardInterrupt after", last[0], "of", suite.run_count, "runs", flush=True)
    sys.exit(42)
print("all runs done", flush=True)
"""


def test_ctrl_c_stops_run_suite_with_keyboard_interrupt(tmp_path):
    # 2 kinds x 100 pairs x 2 scorers: several seconds on one thread.
    suite = tmp_path / "long.json"
    suite.write_text(json.dumps({
        "format": "footfall.suite", "version": 1, "name": "long",
        "budget": {"max_steps": 300, "max_time_s": 60},
        "scorers": ["hand", "zero"],
        "terrains": [{"generate": {"kinds": ["flat", "stairs_up"], "difficulty": 0.3},
                      "pairs": {"random": 100, "seed": 1, "start_box": [0.4, -0.25, 0.5, 0.25],
                                "goal_box": [5.55, -0.5, 5.65, 0.5]}}]}))
    p = subprocess.Popen([sys.executable, "-c", RUNNER, str(suite)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        line = p.stdout.readline()
        assert line == "five runs done\n", (line, p.stderr.read() if p.poll() is not None else "")
        t0 = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        seconds = time.monotonic() - t0
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert p.returncode == 42, (p.returncode, out, err)
    words = out.split()
    assert words[:2] == ["KeyboardInterrupt", "after"] and words[4] == "400", out
    assert int(words[2]) < 200, out  # it stopped, not after every run
    assert seconds < 3, seconds
