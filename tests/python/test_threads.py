"""Episodes run without the GIL: Python threads run them at once, each getting the record it
gets alone, and Python code runs while they do."""

import threading

import instruct2act as i2a
import instruct2act.vima as vima
from test_cli_equality import without_timings

EPISODES = [dict(task="visual_manipulation", seed=s) for s in range(3)] + \
           [dict(task="rotate", seed=s, level="L2") for s in range(3)]


def run_all(jobs):
    return [without_timings(i2a.run_episode(**kw)) for kw in jobs]


def test_two_threads_get_the_records_they_get_alone():
    alone = [run_all(EPISODES[0::2]), run_all(EPISODES[1::2])]
    together = [None, None]

    def worker(i):
        together[i] = run_all(EPISODES[i::2])

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert together == alone


def test_python_runs_while_an_episode_does():
    done = threading.Event()
    t = threading.Thread(target=lambda: (run_all(EPISODES), done.set()))
    spins = 0
    t.start()
    while not done.is_set():
        spins += 1
    t.join()
    # with the GIL held through each episode this thread would wait for their ends
    assert spins > 10_000


def test_environments_in_two_threads():
    def observe(seed, out):
        env = vima.make("rotate", seed=seed)
        obs = env.reset()
        out[seed] = (env.prompt, obs["segm"]["top"].copy())

    alone, together = {}, {}
    for s in (0, 1):
        observe(s, alone)
    threads = [threading.Thread(target=observe, args=(s, together)) for s in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in (0, 1):
        assert alone[s][0] == together[s][0] and (alone[s][1] == together[s][1]).all()
