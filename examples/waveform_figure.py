#!/usr/bin/env python3
"""The paper's Fig. "waveform" from Python: bow-string relative velocity (top) and bow-point
displacement (bottom) of the A string under the implicit friction solve (Helmholtz motion: v_rel held
at zero through each stick, one slip per period, a sawtooth displacement) and under an explicitly
lagged friction force (periodic, and never gripping).

    PYTHONPATH=build/Python python3 examples/waveform_figure.py waveform.png

It prints each scheme's stick fraction, slip frequency and regime, the numbers `arco simulate --json`
prints, and draws the figure when matplotlib is installed (apt-get install python3-matplotlib).
"""

import sys

import numpy as np

import arco

out = sys.argv[1] if len(sys.argv) > 1 else "waveform.png"
schemes = {name: arco.simulate(force=1.5, speed=0.3, seconds=2.0, contact=name) for name in ("explicit", "implicit")}
for name, s in schemes.items():
    print(f"{name:9s} stick fraction {s.stick_fraction:.4f}  slip frequency {s.slip_frequency:.2f} Hz  "
          f"regime {s.regime}  ({len(s.bridge_force)} samples at {s.sample_rate:.0f} Hz)")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("matplotlib is not installed: the numbers above are the figure's; apt-get install python3-matplotlib to draw it")

fig, axes = plt.subplots(2, 2, figsize=(9, 5), sharex=True)
for column, (name, s) in enumerate(schemes.items()):
    last = int(5 * s.sample_rate / s.f0)  # the last five periods
    t = 1e3 * np.arange(last) / s.sample_rate
    axes[0, column].plot(t, s.relative_velocity[-last:])
    axes[0, column].set_title(f"{name} contact: stick fraction {s.stick_fraction:.2f}, {s.regime}")
    axes[1, column].plot(t, 1e6 * s.bow_displacement[-last:])
    axes[1, column].set_xlabel("time (ms)")
axes[0, 0].set_ylabel("v_rel (m/s)")
axes[1, 0].set_ylabel("bow-point displacement (µm)")
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
