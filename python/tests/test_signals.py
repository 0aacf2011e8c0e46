"""Ctrl-C during Simulation.run: KeyboardInterrupt within a second, the simulation usable after."""
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import granmovie as gm
from conftest import PAPER

LONG = ["run.warmup=0", "run.duration=100"]  # minutes of wall time to the end: only a signal stops it


def test_sigint_raises_keyboard_interrupt_within_a_second_and_the_run_goes_on():
    sc = gm.Scene.load(PAPER, set=LONG)
    sim = gm.Simulation(sc)
    sent = []

    def interrupt():
        time.sleep(0.5)
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt).start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    latency = time.monotonic() - sent[0]
    print(f"KeyboardInterrupt {latency * 1e3:.0f} ms after SIGINT")
    assert latency < 1.0
    stopped = sim.time
    assert 0 < stopped < 100
    # Left between two events: it goes on to the next frame exactly as a run never stopped.
    next_frame = float(sc.frame_times[np.searchsorted(sc.frame_times, stopped, side="right")])
    sim.run(until=next_frame)
    fresh = gm.Simulation(sc)
    fresh.run(until=next_frame)
    a, b = sim.frame(), fresh.frame()
    assert a.time == b.time == next_frame
    assert np.array_equal(a.position, b.position) and np.array_equal(a.velocity, b.velocity)
    assert sim.collisions == fresh.collisions


CHILD = r"""
import sys, time
import granmovie as gm
sim = gm.Simulation(gm.Scene.load(sys.argv[1], set=["run.warmup=0", "run.duration=100"]))
print("running", flush=True)
try:
    sim.run()
except KeyboardInterrupt:
    print("interrupted", time.monotonic(), sim.time, flush=True)
t = sim.time
sim.run(until=t + 0.01)
print("went on", sim.time > t, flush=True)
"""


def test_ctrl_c_from_outside_the_process():
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(PAPER)], stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "running"
        time.sleep(0.5)
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=30)
    finally:
        child.kill()
    lines = out.splitlines()
    assert lines[0].startswith("interrupted"), out
    latency = float(lines[0].split()[1]) - sent  # CLOCK_MONOTONIC is the machine's, shared by both processes
    print(f"KeyboardInterrupt {latency * 1e3:.0f} ms after SIGINT")
    assert latency < 1.0
    assert lines[1] == "went on True"
    assert child.returncode == 0
