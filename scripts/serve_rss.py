#!/usr/bin/python3
"""The resident memory of `i2a serve` under a loopback load, run after run.

Starts `i2a serve` on a free loopback port, opens --sessions sessions that each run episodes one
after another (the offline writer, scale 1, visual_manipulation L1, a new seed each run) until
--runs have finished in all, and prints the server's RSS (VmRSS of /proc/PID/status) every
--every runs. Then it lets the sessions end (--idle-seconds without a request), opens one new
session (which ends the idle ones) and prints the RSS once they are gone. Nothing leaves the
machine: the server listens on 127.0.0.1 only.

    /usr/bin/python3 scripts/serve_rss.py --binary build/i2a --runs 1000 --every 100
"""

import argparse
import http.client
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time


def rss_mb(pid, field="VmRSS"):
    """VmRSS, or its parts RssAnon (the heaps, stacks) and RssFile (the libraries' pages)"""
    with open(f"/proc/{pid}/status") as f:
        kb = int(re.search(field + r":\s+(\d+) kB", f.read()).group(1))
    return kb / 1024


def threads(pid):
    return len(os.listdir(f"/proc/{pid}/task"))


class Api:
    def __init__(self, port):
        self.http = http.client.HTTPConnection("127.0.0.1", port, timeout=300)

    def call(self, method, path, body=None):
        data = None if body is None else json.dumps(body)
        self.http.request(method, path, data, {"Content-Type": "application/json"})
        r = self.http.getresponse()
        return r.status, json.loads(r.read())


class Load:
    """sessions running episodes until `runs` have finished, sampling RSS every `every`"""

    def __init__(self, pid, port, runs, every):
        self.pid, self.port, self.runs, self.every = pid, port, runs, every
        self.lock = threading.Lock()
        self.started = self.finished = self.failed = 0
        self.samples = []  # (runs finished, RSS MB, of it anonymous MB, threads)
        self.errors = []

    def next_seed(self):
        with self.lock:
            if self.started >= self.runs:
                return None
            self.started += 1
            return self.started

    def done_one(self, success):
        with self.lock:
            self.finished += 1
            self.failed += not success
            if self.finished % self.every == 0:
                self.samples.append((self.finished, rss_mb(self.pid), rss_mb(self.pid, "RssAnon"),
                                     threads(self.pid)))

    def session(self):
        api = Api(self.port)
        status, body = api.call("POST", "/api/sessions", {})
        if status != 200:
            self.errors.append(f"no session: {body}")
            return
        sid = body["session"]
        while (seed := self.next_seed()) is not None:
            episode = {"session": sid, "task": "visual_manipulation", "level": "L1", "seed": seed}
            status, body = api.call("POST", "/api/run", episode)
            if status != 200:
                self.errors.append(f"run refused: {body}")
                return
            run, start = body["run"], 0
            while True:
                status, page = api.call("GET", f"/api/events?session={sid}&from={start}")
                if status != 200 or page["run"] != run:
                    self.errors.append(f"lost run {run}: {page}")
                    return
                finished = [e for e in page["events"] if e["type"] == "finished"]
                if finished:
                    self.done_one(finished[0]["success"])
                    break
                start = page["next"]
                time.sleep(0.05)


def serve(binary, trace_dir, idle):
    proc = subprocess.Popen(
        [binary, "serve", "--port", "0", "--scale", "1", "--trace-dir", trace_dir,
         "--max-traces", "100", "--idle-seconds", str(idle)],
        stdout=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    port = int(re.search(r"127\.0\.0\.1:(\d+)", line).group(1))
    return proc, port


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--binary", default="build/i2a")
    p.add_argument("--runs", type=int, default=1000)
    p.add_argument("--every", type=int, default=100)
    p.add_argument("--sessions", type=int, default=8)
    p.add_argument("--idle-seconds", type=float, default=30)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as traces:
        proc, port = serve(a.binary, traces, a.idle_seconds)
        try:
            start = time.time()
            print(f"i2a serve pid {proc.pid}, port {port}; RSS at start {rss_mb(proc.pid):.0f} MB "
                  f"({rss_mb(proc.pid, 'RssAnon'):.0f} MB anonymous)")
            load = Load(proc.pid, port, a.runs, a.every)
            workers = [threading.Thread(target=load.session) for _ in range(a.sessions)]
            for w in workers:
                w.start()
            for w in workers:
                w.join()
            seconds = time.time() - start
            print(f"{load.finished} runs ({load.failed} failed as episodes) in {seconds:.0f} s")
            print("runs  RSS MB  anon MB  threads")
            for n, mb, anon, t in load.samples:
                print(f"{n:4d}  {mb:6.0f}  {anon:7.0f}  {t:7d}")
            idle_rss = rss_mb(proc.pid)
            time.sleep(a.idle_seconds + 1)
            Api(port).call("POST", "/api/sessions", {})  # ends the idle sessions
            time.sleep(1)
            print(f"idle with {a.sessions} sessions: {idle_rss:.0f} MB; after they ended: "
                  f"{rss_mb(proc.pid):.0f} MB")
            if len(load.samples) >= 2:
                base = [mb for n, mb, _, _ in load.samples if n >= 100]
                if base:
                    print(f"from run {a.every if a.every >= 100 else 100} on: {min(base):.0f}-"
                          f"{max(base):.0f} MB (spread {100 * (max(base) - min(base)) / min(base):.0f}%)")
            for e in load.errors:
                print("error:", e, file=sys.stderr)
            return 1 if load.errors else 0
        finally:
            proc.terminate()
            proc.wait()


if __name__ == "__main__":
    sys.exit(main())
