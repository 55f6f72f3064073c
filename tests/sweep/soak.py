#!/usr/bin/env python3
"""Kill soak: a refined sweep of a few hundred short `fast` points with early-stop looks, run
once undisturbed and once under faults, the two compared point by point.

The faults, at random moments (seeded): SIGKILL of the orchestrator (then `amoeba resume`),
SIGKILL of one engine worker (the sweep retries the point from its checkpoint), and one
full-disk episode (the database and runs live on a tmpfs that is shrunk to what is in use
and grown again after the sweep has stopped). The orchestrator is killed while the grid runs,
while refinement's points run and between early-stop looks, wherever the moment falls.

Passes when every point of the undisturbed sweep is in the disturbed one exactly once,
finished, with the same analysis (class, shape, RD pattern, every metric and feature:
bit-identical JSON), and no engine process of the soak is left. Needs root (tmpfs).

    python3 tests/sweep/soak.py --amoeba build/amoeba --out build/soak [--seed 1]

Prints a Markdown summary (results/reliability.md quotes it); exit 0 pass, 1 fail.
"""
import argparse
import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def sweep_file(path, end):
    doc = {
        "name": "soak",
        "description": "kill soak: short fast points with early-stop looks, refined once",
        "base": os.path.join(ROOT, "engine", "scenes", "motile.json"),
        "preset": "fast",
        "set": {"/output/fields": ["phi", "a", "vx", "vy"], "/output/precision": "float32",
                "/output/digits": 4, "/initial/levels": None, "/initial/perturbation": None,
                "/time/end": end, "/output/checkpoint_interval": 10.0},
        "axes": {"profile": ["rotation", "oscillation"],
                 "kC": {"range": [0.0, 0.06, 12]},
                 "k_sigma": {"range": [-0.05, 0.05, 10]}},
        "limits": {"timeout_s": 600, "max_retries": 3},
        "run_length": {"check_interval": 40.0},
    }
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)


def analyses(db):
    con = sqlite3.connect(db)
    rows = con.execute("SELECT point_id, state, analysis_json, attempts FROM points").fetchall()
    con.close()
    return rows


def soak_workers(runs_dir):
    """Engine processes of this soak: `amoeba run` whose command line names its runs folder."""
    pids = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().split(b"\0")
        except OSError:
            continue
        if b"run" in cmd and any(runs_dir.encode() in c for c in cmd):
            pids.append(int(pid))
    return pids


def mount_tmpfs(where, kilobytes, remount=False):
    flags = ["-o", ("remount," if remount else "") + f"size={kilobytes}k"]
    return subprocess.run(["mount", "-t", "tmpfs", *flags, "tmpfs", where]).returncode == 0


def used_kb(where):
    st = os.statvfs(where)
    return (st.f_blocks - st.f_bfree) * st.f_frsize // 1024


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--amoeba", default=os.path.join(ROOT, "build", "amoeba"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--end", type=float, default=100.0, help="simulated seconds a point")
    ap.add_argument("--kill-every", type=float, nargs=2, default=[5.0, 40.0],
                    metavar=("MIN", "MAX"), help="seconds between faults (uniform)")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    amoeba = os.path.abspath(args.amoeba)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    sweep = os.path.join(out, "soak.json")
    sweep_file(sweep, args.end)
    common = ["--workers", str(args.workers), "--quiet", "--refine", "1"]

    # 1. Undisturbed.
    ref_db = os.path.join(out, "ref", "ref.db")
    os.makedirs(os.path.dirname(ref_db), exist_ok=True)
    t0 = time.time()
    r = subprocess.run([amoeba, "sweep", sweep, "--db", ref_db, *common],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    ref_wall = time.time() - t0
    if r.returncode != 0:
        print("undisturbed sweep failed:", r.stderr[-2000:])
        return 1
    ref = {pid: (state, a) for pid, state, a, _ in analyses(ref_db)}

    # 2. Under faults, on a tmpfs four times what the undisturbed sweep wrote.
    disk = os.path.join(out, "disk")
    os.makedirs(disk, exist_ok=True)
    total_kb = sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in
                   os.walk(os.path.dirname(ref_db)) for f in fs) // 1024
    if not mount_tmpfs(disk, 4 * total_kb + 65536):
        print("mounting a tmpfs needs root")
        return 1
    db = os.path.join(disk, "soak.db")
    runs_dir = os.path.join(disk, "soak.runs")
    log = open(os.path.join(out, "soak.log"), "w")
    events = {"orchestrator killed": 0, "worker killed": 0, "disk full": 0, "resumes": 0}
    t0 = time.time()
    proc = subprocess.Popen([amoeba, "sweep", sweep, "--db", db, *common], stdout=log,
                            stderr=log)
    disk_done = False
    idle_failures = 0  # non-zero exits with no fault since: the sweep cannot finish
    while True:
        deadline = time.time() + rng.uniform(*args.kill_every)
        while time.time() < deadline and proc.poll() is None:
            time.sleep(0.2)
        if proc.poll() is not None:
            code = proc.returncode
            print(f"[{time.time() - t0:7.1f} s] orchestrator exited {code}", file=log, flush=True)
            if code == 0:
                break
            idle_failures += 1
            if idle_failures >= 3:
                break
            # Stopped by a full disk (or a failed point): make room and resume.
            mount_tmpfs(disk, 4 * total_kb + 65536, remount=True)
        else:
            idle_failures = 0
            fault = rng.random()
            if not disk_done and fault < 0.15 and time.time() - t0 > 20:
                # The disk fills: shrink the tmpfs to what is in use now, and wait for the sweep
                # to stop by name (or be killed after 120 s).
                mount_tmpfs(disk, used_kb(disk) + 64, remount=True)
                events["disk full"] += 1
                disk_done = True
                print(f"[{time.time() - t0:7.1f} s] disk full", file=log, flush=True)
                try:
                    proc.wait(timeout=120)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
                mount_tmpfs(disk, 4 * total_kb + 65536, remount=True)
            elif fault < 0.55:
                workers = soak_workers(runs_dir)
                if workers:
                    victim = rng.choice(workers)
                    try:
                        os.kill(victim, signal.SIGKILL)
                        events["worker killed"] += 1
                        print(f"[{time.time() - t0:7.1f} s] worker {victim} killed", file=log,
                              flush=True)
                    except ProcessLookupError:
                        pass
                continue
            else:
                proc.send_signal(signal.SIGKILL)
                proc.wait()
                events["orchestrator killed"] += 1
                print(f"[{time.time() - t0:7.1f} s] orchestrator killed", file=log, flush=True)
        events["resumes"] += 1
        proc = subprocess.Popen([amoeba, "resume", "--db", db, *common], stdout=log, stderr=log)
    soak_wall = time.time() - t0
    time.sleep(1)
    left = soak_workers(runs_dir)

    # 3. Compare.
    got_rows = analyses(db)
    ids = [pid for pid, *_ in got_rows]
    got = {pid: (state, a) for pid, state, a, _ in got_rows}
    attempts = {}
    for _, _, _, n in got_rows:
        attempts[n] = attempts.get(n, 0) + 1
    missing = sorted(set(ref) - set(got))
    extra = sorted(set(got) - set(ref))
    unfinished = [p for p, (s, _) in got.items() if s != "finished"]
    differ = [p for p in ref if p in got and json.loads(got[p][1] or "null") !=
              json.loads(ref[p][1] or "null")]
    ok = (not missing and not extra and not unfinished and not differ and not left and
          len(ids) == len(set(ids)))
    classes = {}
    for _, a in ref.values():
        c = json.loads(a or "{}").get("motility_class", "?")
        classes[c] = classes.get(c, 0) + 1
    print(f"| seed | points (grid + refinement) | undisturbed | under faults | orchestrator "
          f"kills | worker kills | disk full | resumes | attempts per point | missing / extra "
          f"/ unfinished / differing | engines left | verdict |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    print(f"| {args.seed} | {len(ref)} | {ref_wall:.0f} s | {soak_wall:.0f} s | "
          f"{events['orchestrator killed']} | {events['worker killed']} | {events['disk full']} | "
          f"{events['resumes']} | {', '.join(f'{k}: {v}' for k, v in sorted(attempts.items()))} | "
          f"{len(missing)} / {len(extra)} / {len(unfinished)} / {len(differ)} | {len(left)} | "
          f"{'pass' if ok else 'FAIL'} |")
    print("classes (undisturbed):", json.dumps(classes, sort_keys=True))
    subprocess.run(["umount", "-l", disk])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
