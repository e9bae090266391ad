"""Fault test of run folders: `metricfields run` killed at random moments (SIGINT and SIGTERM)
while it rewrites a folder. After every kill the folder must hold one complete run, the previous
one or the new one: manifest.json present, its files and only those under final names, each with
the size and BLAKE2b-256 the manifest records, no temporaries left.

Two runs alternate so that every rewrite changes every file: different random starts, and one with
--no-intermediates (its commit must also delete the other run's coefficients.vti).

Environment: METRICFIELDS (the program), MF_DATA (Testing/Data), MF_WORK (scratch folder);
MF_FAULT_KILLS (default 30) and MF_FAULT_SEED (default 1) for longer or other runs.
"""
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import time
import unittest

PROGRAM = os.environ["METRICFIELDS"]
DATA = os.environ["MF_DATA"]
WORK = os.path.join(os.environ["MF_WORK"], "run-folder-faults")
KILLS = int(os.environ.get("MF_FAULT_KILLS", "30"))
SEED = int(os.environ.get("MF_FAULT_SEED", "1"))

MESH = os.path.join(DATA, "sphere_r0.17.mesh")
COMMON = ["run", MESH, "--preset", "constant", "--depth", "3", "--quiet"]
CONFIGS = [COMMON + ["--random-start", "1"],
           COMMON + ["--random-start", "2", "--no-intermediates"]]


def blake(path):
    with open(path, "rb") as f:
        return hashlib.blake2b(f.read(), digest_size=32).hexdigest()


def state(folder):
    """The run the folder holds (its --random-start seed), after checking it is complete."""
    names = set(os.listdir(folder))
    leftovers = [n for n in names if ".mftmp-" in n]
    assert not leftovers, "temporaries left: %s" % leftovers
    assert "manifest.json" in names, "no manifest.json: %s" % sorted(names)
    with open(os.path.join(folder, "manifest.json")) as f:
        manifest = json.load(f)
    listed = {entry["name"]: entry for entry in manifest["files"]}
    visible = {n for n in names if not n.startswith(".")} - {"manifest.json"}
    assert visible == set(listed), "files %s, manifest lists %s" % (sorted(visible),
                                                                    sorted(listed))
    for name, entry in listed.items():
        path = os.path.join(folder, name)
        assert os.path.getsize(path) == entry["bytes"], "%s: size differs" % name
        assert blake(path) == entry["blake2b-256"], "%s: hash differs from the manifest" % name
    return manifest["parameters"]["--random-start"][0]


class RunFolderFaults(unittest.TestCase):
    def test_killed_runs_leave_a_complete_run(self):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        folder = os.path.join(WORK, "out")
        start = time.monotonic()
        first = subprocess.run([PROGRAM, *CONFIGS[0], "-o", folder], capture_output=True,
                               text=True, timeout=120)
        duration = time.monotonic() - start
        self.assertEqual(first.returncode, 0, first.stderr)
        current = state(folder)
        self.assertEqual(current, "1")

        rng = random.Random(SEED)
        outcomes = {"killed": 0, "finished": 0}
        seeds = [c[c.index("--random-start") + 1] for c in CONFIGS]
        for k in range(KILLS):
            new = seeds[1 - seeds.index(current)]
            config = CONFIGS[seeds.index(new)]
            sig = signal.SIGINT if k % 2 == 0 else signal.SIGTERM
            delay = rng.uniform(0.0, duration * 1.1)
            process = subprocess.Popen([PROGRAM, *config, "-o", folder], stdout=subprocess.PIPE,
                                       stderr=subprocess.PIPE, text=True)
            time.sleep(delay)
            process.send_signal(sig)
            _, err = process.communicate(timeout=120)
            what = "kill %d (%s after %.3f s)" % (k, sig.name, delay)
            self.assertIn(process.returncode, (0, -sig), "%s: exit %d\n%s" % (what,
                                                                           process.returncode,
                                                                           err))
            self.assertNotIn("Segmentation", err, what)
            try:
                now = state(folder)
            except AssertionError as e:
                self.fail("%s: %s" % (what, e))
            self.assertIn(now, (current, new), what)
            outcomes["finished" if now == new else "killed"] += 1
            current = now
        print("%d kills on a %.2f s run: %s" % (KILLS, duration, outcomes))
        # The delays cover the whole run: some runs must have been cut and some finished.
        self.assertGreater(outcomes["killed"], 0)

    def test_killed_run_into_a_new_folder_leaves_no_folder(self):
        # As a failed run does: a run stopped before its commit removes the folder it created
        # (it used to leave the folder with only its .metricfields.lock in it).
        work = os.path.join(WORK, "new-folders")
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        killed = 0
        for k, sig in enumerate((signal.SIGINT, signal.SIGTERM) * 2):
            folder = os.path.join(work, "new%d" % k)
            process = subprocess.Popen([PROGRAM, *CONFIGS[0], "-o", folder],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            deadline = time.monotonic() + 60
            while not os.path.exists(folder) and process.poll() is None:
                self.assertLess(time.monotonic(), deadline, "the run never created its folder")
                time.sleep(0.01)
            process.send_signal(sig)
            _, err = process.communicate(timeout=120)
            if process.returncode == 0:
                state(folder)  # it finished first: a complete run
                continue
            self.assertEqual(process.returncode, -sig, err)
            if os.path.exists(folder):
                self.fail("%s left %s" % (sig.name, os.listdir(folder)))
            killed += 1
        self.assertGreater(killed, 0)


if __name__ == "__main__":
    unittest.main()
