#!/usr/bin/python3
"""Phrases with expression changes, rendered and heard (docs/dynamics.md, "Why it is still off by default").

Writes two phrases (eight notes G3-B5 held 5.4 s through CC11 0.2 -> 1 -> 0.2, vibrato on every
other one; thirteen legato notes through a crescendo and diminuendo, ten detached notes at
expression 0.05-0.7, a fast crescendo on C4 and a diminuendo on F#5), each at four vibrato rates
and velocity offsets, renders each with `arco render --score --stems --meters` at every
expression_bow given, and prints per variant: the control steps in Helmholtz motion away from bow
changes (0.4 s before to 0.1 s after), the raucous and multiple steps, the periodic share of the
note's 40 ms frames in its stem (YIN's cumulative normalised difference at the note's period under
0.2) and the least periodic note; then per expression_bow the totals over the four variants.

usage: scripts/expression-phrases.py --arco build/Standalone/arco --out DIR [--bow 0 --bow 0.4 ...] [--notes]
"""
import argparse, collections, csv, json, os, subprocess, sys, wave

import numpy as np

NAMES = {'C': 0, 'D': 2, 'E': 4, 'F': 5, 'G': 7, 'A': 9, 'B': 11}


def midi(name):
    v, i = NAMES[name[0]], 1
    if name[i] in '#b':
        v += 1 if name[i] == '#' else -1
        i += 1
    return v + 12 * (int(name[i:]) + 1)


def string_of(m):
    return 'G' if m < 62 else 'D' if m < 69 else 'A' if m < 76 else 'E'


def swells():
    notes, controls, t = [], [], 0.0
    for i, n in enumerate(["G3", "Bb3", "D4", "F4", "A4", "C#5", "E5", "B5"]):
        notes.append({"time": t, "duration": 5.4, "note": n, "velocity": 0.6})
        controls += [{"time": t, "cc": 11, "value": 0.2, "to": 1.0, "duration": 3.0},
                     {"time": t + 3.2, "cc": 11, "value": 1.0, "to": 0.2, "duration": 2.0},
                     {"time": t, "cc": 1, "value": 0.3 if i % 2 else 0.0}]
        t += 6.0
    return notes, controls, t


def melody():
    line = [("D4", .7), ("E4", .5), ("F#4", .5), ("G4", .5), ("A4", .7), ("B4", .5), ("C#5", .5), ("D5", 1.2),
            ("C#5", .5), ("B4", .5), ("A4", .5), ("G4", .5), ("F#4", 1.2)]
    notes, t = [], 0.0
    for n, d in line:
        notes.append({"time": t, "duration": d + 0.05, "note": n, "velocity": 0.65})
        t += d
    controls = [{"time": 0, "cc": 11, "value": 0.15, "to": 1.0, "duration": 4.5},
                {"time": 4.5, "cc": 11, "value": 1.0, "to": 0.1, "duration": 3.0}, {"time": 0, "cc": 1, "value": 0.25}]
    t += 0.5
    for n, e, v in [("G3", 0.1, 0.5), ("A3", 0.35, 0.8), ("D4", 0.05, 0.4), ("G4", 0.6, 0.9), ("A4", 0.2, 0.5),
                    ("D5", 0.45, 0.7), ("E5", 0.15, 0.6), ("G5", 0.7, 0.5), ("B3", 0.5, 0.3), ("F4", 0.25, 1.0)]:
        controls.append({"time": t - 0.05, "cc": 11, "value": e})
        notes.append({"time": t, "duration": 1.2, "note": n, "velocity": v})
        t += 1.5
    controls.append({"time": t, "cc": 11, "value": 0.0, "to": 1.0, "duration": 1.5})
    notes.append({"time": t, "duration": 2.5, "note": "C4", "velocity": 0.5})
    t += 3.0
    controls.append({"time": t, "cc": 11, "value": 1.0, "to": 0.0, "duration": 2.0})
    notes.append({"time": t, "duration": 3.0, "note": "F#5", "velocity": 0.8})
    return notes, controls, t + 3.5


VARIANTS = [(5.5, 0.0), (5.3, 0.03), (5.8, -0.04), (5.1, 0.06)]  # vibrato rate, velocity offset


def read_wav(path):
    with wave.open(path) as w:
        rate, channels, width, data = w.getframerate(), w.getnchannels(), w.getsampwidth(), w.readframes(w.getnframes())
    if width != 3:
        sys.exit(f"{path}: expected 24-bit PCM")
    a = np.frombuffer(data, np.uint8).reshape(-1, 3).astype(np.int32)
    x = ((a[:, 0] | (a[:, 1] << 8) | (a[:, 2] << 16)) << 8 >> 8) / 8388608.0
    return x.reshape(-1, channels).mean(1), rate


def aperiodicity(frame, rate, f0):
    """YIN's cumulative mean normalised difference, its minimum within 3 % of the note's period."""
    tmax = int(rate / f0 * 1.6)
    n = len(frame) - tmax
    d = np.array([np.sum((frame[:n] - frame[t:t + n]) ** 2) for t in range(1, tmax)])
    c = d * np.arange(1, tmax) / np.maximum(np.cumsum(d), 1e-30)
    lo, hi = int(rate / f0 / 1.03) - 1, int(rate / f0 * 1.03)
    return c[lo:hi].min()


def judge(score, stems, meters, show):
    rows = list(csv.DictReader(open(meters)))
    result = []
    for note in score['notes']:
        m, t0 = midi(note['note']), note['time']
        t1, s = t0 + note['duration'], string_of(m)
        steps = [r for r in rows if int(r['note']) == m and r['string'] == s and t0 <= float(r['time_s']) <= t1 + 0.02]
        changes = [float(steps[i]['time_s']) for i in range(1, len(steps)) if steps[i]['direction'] != steps[i - 1]['direction']]
        away = [r for r in steps if float(r['time_s']) > t0 + 0.15
                and not any(c - 0.4 <= float(r['time_s']) <= c + 0.1 for c in changes)]
        regimes = collections.Counter(r['regime'] for r in away)
        x, rate = read_wav(os.path.join(stems, s + '.wav'))
        f0, length = 440 * 2 ** ((m - 69) / 12), int(0.04 * rate)
        periodic = [aperiodicity(x[int(a * rate):int(a * rate) + length], rate, f0) < 0.2
                    for a in np.arange(t0 + 0.15, t1 - 0.05, 0.05) if int(a * rate) + length <= len(x)]
        r = dict(away=len(away), helmholtz=regimes['helmholtz'], raucous=regimes['raucous'],
                 multiple=regimes['multiple'], periodic=float(np.mean(periodic)))
        result.append(r)
        if show:
            print("  %-4s %5.1f s  Helmholtz %3d/%3d  raucous %2d  multiple %2d  periodic %.2f" % (
                note['note'], t0, r['helmholtz'], r['away'], r['raucous'], r['multiple'], r['periodic']))
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--arco', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('--bow', type=float, action='append', help='expression_bow (repeatable; default 0 and 0.4)')
    ap.add_argument('--notes', action='store_true', help='print every note')
    a = ap.parse_args()
    for bow in a.bow or [0.0, 0.4]:
        for name, phrase in [("swells", swells), ("phrase", melody)]:
            notes, controls, end = phrase()
            total = collections.Counter()
            periodic, least = [], 1.0
            for k, (rate, dv) in enumerate(VARIANTS):
                score = {"format": "arco-score", "version": 1, "title": f"{name} {k}",
                         "parameters": {"controller": "gru", "vibrato_rate": rate, "expression_bow": bow},
                         "notes": [dict(n, velocity=round(min(1.0, n["velocity"] + dv), 3)) for n in notes],
                         "controls": sorted(controls, key=lambda c: c["time"]), "end": end}
                d = os.path.join(a.out, f"bow{bow:g}", f"{name}{k}")
                os.makedirs(d, exist_ok=True)
                with open(os.path.join(d, 'score.json'), 'w') as f:
                    json.dump(score, f)
                subprocess.run([a.arco, 'render', '--score', os.path.join(d, 'score.json'), '-o', os.path.join(d, 'mix.wav'),
                                '--stems', d, '--meters', os.path.join(d, 'meters.csv'), '--tail', '0.5'],
                               check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                if a.notes:
                    print(f"expression_bow {bow:g}, {name} {k}:")
                for r in judge(score, d, os.path.join(d, 'meters.csv'), a.notes):
                    total.update({key: r[key] for key in ('away', 'helmholtz', 'raucous', 'multiple')})
                    periodic.append(r['periodic'])
                    least = min(least, r['periodic'])
            print("expression_bow %-4g %-7s Helmholtz away %.3f  raucous %4d  multiple %4d  periodic %.3f  least %.2f" % (
                bow, name, total['helmholtz'] / total['away'], total['raucous'], total['multiple'], np.mean(periodic), least))


if __name__ == '__main__':
    main()
