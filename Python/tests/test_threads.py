"""The GIL is released while the engine computes: two Python threads' calls run at the same time.

Each result carries the interval its computation ran in, taken inside the module after the GIL was
let go. If the module held the GIL, the second call could not start before the first had finished;
so the test asserts that both started before either finished. No timing threshold is involved: on
one core, two threads without the GIL still interleave."""

import threading

import arco


def run_in_two_threads(call):
    results = [None, None]
    barrier = threading.Barrier(2)

    def worker(k):
        barrier.wait()
        results[k] = call()

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def overlap(a, b):
    (a0, a1), (b0, b1) = a.compute_interval if hasattr(a, "compute_interval") else a["compute_interval"], \
        b.compute_interval if hasattr(b, "compute_interval") else b["compute_interval"]
    assert a0 < a1 and b0 < b1
    return max(a0, b0) < min(a1, b1)


def test_two_simulations_overlap():
    a, b = run_in_two_threads(lambda: arco.simulate(seconds=3.0))
    assert overlap(a, b), (a.compute_interval, b.compute_interval)
    assert a.stick_fraction == b.stick_fraction  # and neither disturbed the other


def test_two_renders_overlap():
    events = [{"time": 0.0, "duration": 0.8, "note": "D5"}]
    a, b = run_in_two_threads(lambda: arco.render(events=events, tail=0.2))
    assert overlap(a, b), (a.compute_interval, b.compute_interval)
    assert (a.audio == b.audio).all()


def test_two_episodes_overlap():
    a, b = run_in_two_threads(lambda: arco.episode(max_steps=40))
    assert overlap(a, b), (a["compute_interval"], b["compute_interval"])
