"""Shared helpers of the module's tests: the `arco` executable the module is compared with, a
scratch directory, and a reader for the 32-bit float WAVs `arco render --bit-depth 32f` writes."""

import json
import os
import struct
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def arco_cli():
    path = os.environ.get("ARCO")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("ARCO must name the arco executable (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def scores():
    return os.environ.get("ARCO_SCORES", os.path.join(os.path.dirname(__file__), "..", "..", "Resources", "scores"))


def run_json(cli, *args, cwd):
    done = subprocess.run([cli, *args, "--json"], cwd=cwd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def read_float_wav(path):
    """The samples of a mono IEEE-float WAV, exactly as stored (the wave module reads PCM only)."""
    data = open(path, "rb").read()
    assert data[:4] == b"RIFF" and data[8:12] == b"WAVE", path
    at, fmt, samples = 12, None, None
    while at + 8 <= len(data):
        tag, size = data[at:at + 4], struct.unpack("<I", data[at + 4:at + 8])[0]
        body = data[at + 8:at + 8 + size]
        if tag == b"fmt ":
            fmt = struct.unpack("<HHIIHH", body[:16])
        elif tag == b"data":
            samples = np.frombuffer(body, dtype="<f4")
        at += 8 + size + (size & 1)
    assert fmt is not None and samples is not None, path
    code, channels, rate = fmt[0], fmt[1], fmt[2]
    if code == 0xFFFE:  # WAVE_FORMAT_EXTENSIBLE: the sub-format's first two bytes are the code
        code = struct.unpack("<H", data[data.index(b"fmt ") + 8 + 24:][:2])[0]
    assert code == 3 and channels == 1, f"{path}: not mono float (format {code}, {channels} channels)"
    return samples, rate
