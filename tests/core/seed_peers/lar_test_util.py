"""Shared by the seed-peer tests: a preset with every port moved by one offset (so that runs in
parallel, and other programs, do not meet), and a child process whose output is collected."""

import json
import os
import random
import socket
import subprocess
import tempfile
import threading

PORT_KEYS = ("report_port", "report_source_port", "command_port", "command_source_port",
             "debug_port", "debug_robot_port")


def ports_of(config):
    return [r[k] for r in config["robots"] for k in PORT_KEYS if r.get(k)]


def free_offset(config, rng=None):
    """An offset (a multiple of 100) that leaves every port of `config` free on 127.0.0.1."""
    rng = rng or random.Random(os.getpid())
    for _ in range(200):
        offset = 100 * rng.randint(5, 300)
        held = []
        try:
            for p in ports_of(config):
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                held.append(s)
                s.bind(("127.0.0.1", p + offset))
            return offset
        except OSError:
            continue
        finally:
            for s in held:
                s.close()
    raise RuntimeError("no free port offset found")


def shifted_preset(path, directory):
    """The preset at `path` with every port moved: (file, offset, config)."""
    with open(path) as f:
        config = json.load(f)
    offset = free_offset(config)
    for r in config["robots"]:
        for k in PORT_KEYS:
            if r.get(k):
                r[k] += offset
    out = os.path.join(directory, "lar-sim+%d.json" % offset)
    with open(out, "w") as f:
        json.dump(config, f, indent=2)
    return out, offset, config


class Child:
    """A process whose stdout lines and stderr are kept."""

    def __init__(self, argv):
        self.proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True)
        self.lines = []
        self.stderr = ""
        self.first_line = threading.Event()
        self.t_out = threading.Thread(target=self._out, daemon=True)
        self.t_err = threading.Thread(target=self._err, daemon=True)
        self.t_out.start()
        self.t_err.start()

    def _out(self):
        for line in self.proc.stdout:
            self.lines.append(line)
            self.first_line.set()
        self.first_line.set()

    def _err(self):
        self.stderr = self.proc.stderr.read()

    def wait(self, timeout):
        code = self.proc.wait(timeout=timeout)
        self.t_out.join()
        self.t_err.join()
        return code


def temp_dir():
    return tempfile.mkdtemp(prefix="pbs-seed-peers-")
