"""arco.simulate against `arco simulate --json`: the same numbers, to the last digit."""

import csv
import math

import numpy as np

import arco
from conftest import run_json


def test_default_call_is_the_issue_example():
    s = arco.simulate()
    assert 0.0 <= s.stick_fraction <= 1.0
    assert s.bridge_force.dtype == np.float64
    assert s.bridge_force.shape == (round(0.5 * s.sample_rate),)


def test_agrees_with_the_cli_to_the_last_digit(arco_cli, tmp_path):
    cases = [
        dict(string="A", force=1.5, speed=0.3, beta=0.1, seconds=0.5),
        dict(string="G", force=0.8, speed=0.15, beta=0.13, seconds=0.3, note="B3", window=0.2),
        dict(string="E", force=3.9, speed=0.05, beta=0.08, seconds=0.25, window=0.1),  # far from Helmholtz
    ]
    for i, case in enumerate(cases):
        args = ["simulate", "--out", f"s{i}.wav", "--csv", f"s{i}.csv"]
        for key, value in case.items():
            args += ["--" + key, str(value)]
        cli = run_json(arco_cli, *args, cwd=tmp_path)
        py = arco.simulate(**case)
        assert py.sample_rate == cli["sample_rate_hz"]
        assert py.f0 == cli["f0_hz"]
        assert py.stick_fraction == cli["stick_fraction"]
        assert py.slip_onsets == cli["slip_onsets"]
        assert py.slips_per_period == cli["slips_per_period"]
        assert py.displacement_pp == cli["displacement_pp_m"]
        assert py.regime == cli["regime"]
        assert py.tolerance == cli["tolerance_m_per_s"]
        for name, key in (("slip_frequency", "slip_frequency_hz"), ("jitter", "jitter")):
            value = getattr(py, name)
            assert (cli[key] is None and math.isnan(value)) or value == cli[key], name
        # The trace, sample by sample: the CSV's numbers are printed with 17 significant digits.
        with open(tmp_path / f"s{i}.csv") as f:
            rows = list(csv.DictReader(f))
        assert len(rows) == len(py.bridge_force)
        np.testing.assert_array_equal(py.bridge_force, np.array([float(r["bridge_force_N"]) for r in rows]))
        np.testing.assert_array_equal(py.relative_velocity, np.array([float(r["v_rel_m_per_s"]) for r in rows]))


def test_frog_force_and_periods_window(arco_cli, tmp_path):
    cli = run_json(arco_cli, "simulate", "--out", "f.wav", "--frog-force", "2", "--alpha-tip", "0.4",
                   "--seconds", "0.4", "--window", "20", "--window-unit", "periods", cwd=tmp_path)
    py = arco.simulate(frog_force=2.0, alpha_tip=0.4, seconds=0.4, window=20, window_unit="periods")
    assert py.stick_fraction == cli["stick_fraction"]
    assert py.window_seconds == cli["window_seconds"]
