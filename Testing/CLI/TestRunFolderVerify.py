"""`metricfields verify FOLDER`: a run folder as `run` left it verifies (exit 0); a modified,
missing or extra file, files of another mesh, a missing manifest or a folder being written are
reported by name (exit 1).

Run by ctest (cli.verify) with METRICFIELDS = the program and MF_WORK = a scratch folder.
"""
import fcntl
import hashlib
import json
import os
import shutil
import subprocess
import unittest

PROGRAM = os.environ["METRICFIELDS"]
WORK = os.path.join(os.environ["MF_WORK"], "verify")
FILES = ["mesh.vtu", "coefficients.vti", "frames.vti", "features.vtp", "singularities.vtp"]


def run(*args):
    return subprocess.run([PROGRAM, *args], cwd=WORK, capture_output=True, text=True,
                          timeout=120)


def blake(path):
    with open(path, "rb") as f:
        return hashlib.blake2b(f.read(), digest_size=32).hexdigest()


def verdicts(stdout):
    """{file name: its first verdict} from verify's report lines ("  NAME   VERDICT"); a file's
    provenance verdict, if any, follows on a line of its own."""
    out = {}
    for line in stdout.splitlines():
        if line.startswith("  "):
            name, _, verdict = line.strip().partition(" ")
            out.setdefault(name, verdict.strip())
    return out


class Verify(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        for folder, volume in (("run", "0.01"), ("other", "0.02")):
            r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", volume,
                    "--preset", "layers2d", "--depth", "2", "--quiet", "-o", folder)
            assert r.returncode == 0, r.stderr

    def copy(self, name):
        """A fresh copy of the clean run folder, for one test to damage."""
        shutil.copytree(os.path.join(WORK, "run"), os.path.join(WORK, name))
        return name

    def assertFails(self, r, *messages):
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("does not hold the run its manifest.json describes", r.stderr)
        for m in messages:
            self.assertIn(m, r.stderr)

    def test_clean_folder(self):
        r = run("verify", "run")
        self.assertEqual(r.returncode, 0, r.stderr)
        v = verdicts(r.stdout)
        for name in FILES:
            self.assertEqual(v[name], "OK", r.stdout)
        self.assertIn("coefficients.vti, frames.vti, features.vtp, singularities.vtp computed "
                      "from mesh.vtu",
                      v["provenance"])
        self.assertIn("'run' holds one consistent run: 5 files", r.stdout)

    def test_one_byte_changed_is_modified(self):
        folder = self.copy("tampered")
        path = os.path.join(WORK, folder, "frames.vti")
        with open(path, "r+b") as f:
            f.seek(os.path.getsize(path) // 2)
            byte = f.read(1)
            f.seek(-1, os.SEEK_CUR)
            f.write(bytes([byte[0] ^ 0x01]))
        r = run("verify", folder)
        self.assertFails(r, "frames.vti modified")
        v = verdicts(r.stdout)
        self.assertEqual(v["frames.vti"], "modified (same size, another BLAKE2b-256)")
        for name in ("mesh.vtu", "coefficients.vti", "singularities.vtp"):
            self.assertEqual(v[name], "OK", r.stdout)

    def test_missing_and_extra(self):
        folder = self.copy("missing")
        os.remove(os.path.join(WORK, folder, "singularities.vtp"))
        with open(os.path.join(WORK, folder, "notes.txt"), "w") as f:
            f.write("not a run's file\n")
        r = run("verify", folder)
        self.assertFails(r, "singularities.vtp missing", "notes.txt extra")
        v = verdicts(r.stdout)
        self.assertEqual(v["singularities.vtp"], "missing")
        self.assertEqual(v["notes.txt"], "extra (not in manifest.json)")
        self.assertEqual(v["frames.vti"], "OK")

    def test_files_of_another_mesh(self):
        # frames.vti of another run, its manifest entry rewritten to match: the hashes agree,
        # the provenance stamp does not.
        folder = self.copy("mixed")
        shutil.copy(os.path.join(WORK, "other", "frames.vti"),
                    os.path.join(WORK, folder, "frames.vti"))
        manifest_path = os.path.join(WORK, folder, "manifest.json")
        with open(manifest_path) as f:
            manifest = json.load(f)
        for entry in manifest["files"]:
            if entry["name"] == "frames.vti":
                path = os.path.join(WORK, folder, "frames.vti")
                entry["bytes"] = os.path.getsize(path)
                entry["blake2b-256"] = blake(path)
        with open(manifest_path, "w") as f:
            json.dump(manifest, f)
        r = run("verify", folder)
        self.assertFails(r, "frames.vti provenance: computed from another mesh than mesh.vtu")
        v = verdicts(r.stdout)
        self.assertEqual(v["frames.vti"], "OK")  # as listed: only the stamp tells
        self.assertIn("coefficients.vti, features.vtp, singularities.vtp computed from mesh.vtu",
                      v["provenance"])

    def test_rerun_replaces_stale_features(self):
        # features.vtp of another mesh planted in the folder: a rerun replaces it, lists the new
        # one in manifest.json, and verify passes it.
        folder = self.copy("stale-features")
        path = os.path.join(WORK, folder, "features.vtp")
        shutil.copy(os.path.join(WORK, "other", "features.vtp"), path)
        stale = blake(path)
        r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", "0.01",
                "--preset", "layers2d", "--depth", "2", "--quiet", "-o", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(blake(path), blake(os.path.join(WORK, "run", "features.vtp")))
        self.assertNotEqual(blake(path), stale)
        with open(os.path.join(WORK, folder, "manifest.json")) as f:
            listed = {e["name"]: e for e in json.load(f)["files"]}
        self.assertEqual(sorted(listed), sorted(FILES))
        self.assertEqual(listed["features.vtp"]["blake2b-256"], blake(path))
        self.assertEqual(listed["features.vtp"]["bytes"], os.path.getsize(path))
        r = run("verify", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(verdicts(r.stdout)["features.vtp"], "OK", r.stdout)

    def test_no_manifest(self):
        folder = self.copy("no-manifest")
        os.remove(os.path.join(WORK, folder, "manifest.json"))
        r = run("verify", folder)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("'no-manifest/manifest.json' is missing: no run was committed", r.stderr)

    def test_not_a_folder(self):
        r = run("verify", "run/frames.vti")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("'run/frames.vti' is not a folder", r.stderr)

    def test_folder_being_written(self):
        with open(os.path.join(WORK, "run", ".metricfields.lock"), "r+") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            lock.truncate(0)
            lock.write("%d\n" % os.getpid())
            lock.flush()
            r = run("verify", "run")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("'run' is being written by pid %d now" % os.getpid(), r.stderr)


if __name__ == "__main__":
    unittest.main()
