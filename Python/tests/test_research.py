"""arco.episode and arco.playability_map against `arco episode` and the map files."""

import csv
import math
import os

import numpy as np

import arco
from conftest import run_json

MAPS = os.path.join(os.path.dirname(__file__), "..", "..", "Resources", "maps")


def test_episode_agrees_with_the_cli(arco_cli, tmp_path):
    cli = run_json(arco_cli, "episode", "--string", "D", "--start", "cold", "--max-steps", "60",
                   "--csv", "steps.csv", cwd=tmp_path)
    py = arco.episode(string="D", start="cold", max_steps=60)
    assert py["score"] == cli
    with open(tmp_path / "steps.csv") as f:
        rows = list(csv.DictReader(f))
    steps = py["steps"]
    assert len(rows) == len(steps["step"]) == cli["steps"]
    for column in ("s", "frog_force_n", "contact_force_n", "bow_speed_m_per_s", "stick_fraction", "amplitude_m"):
        np.testing.assert_array_equal(steps[column], [float(r[column]) for r in rows], err_msg=column)
    assert list(steps["regime"]) == [r["regime"] for r in rows]
    assert list(steps["overridden"]) == [r["overridden"] == "1" for r in rows]


def test_read_map_has_the_papers_grid():
    m = arco.read_map(os.path.join(MAPS, "A-seconds.csv"))
    assert m["string"] == "A" and m["window"] == "seconds"
    assert m["force"].shape == (33,) and m["speed"].shape == (33,)
    assert m["force"][0] == 0.05 and m["force"][-1] == 4.0
    assert m["speed"][0] == 0.02 and m["speed"][-1] == 0.42
    for key in ("regime", "stick_fraction", "slip_frequency", "jitter", "slips_per_period"):
        assert m[key].shape == (33, 33), key
    assert "helmholtz" in set(m["regime"].ravel())


def test_generated_map_is_the_shipped_one():
    """The shipped map was made by `arco map --window seconds`; generating it again gives it cell for cell."""
    shipped = arco.read_map(os.path.join(MAPS, "E-seconds.csv"))
    made = arco.playability_map(string="E", window="seconds")
    assert (made["regime"] == shipped["regime"]).all()
    # The file keeps the numbers to its own precision; the regimes, exactly.
    np.testing.assert_allclose(made["stick_fraction"], shipped["stick_fraction"], rtol=0, atol=1e-9)
