"""Data safety of the metricfields CLI: a failed write (full disk) leaves the old files byte for
byte and no temporaries, no command overwrites one of its inputs, a run folder is locked while a
run writes it, and stages refuse files computed from another mesh.

Run by ctest (cli.data-safety) with METRICFIELDS = the program, MF_DATA = Testing/Data and
MF_WORK = a scratch folder. A full disk is injected with RLIMIT_FSIZE (write() fails with EFBIG,
as it fails with ENOSPC); as root a real 64 KiB tmpfs is tried too.
"""
import fcntl
import hashlib
import json
import os
import resource
import shutil
import signal
import subprocess
import time
import unittest

PROGRAM = os.environ["METRICFIELDS"]
DATA = os.environ["MF_DATA"]
WORK = os.path.join(os.environ["MF_WORK"], "data-safety")


def run(*args, fsize=None, cwd=None):
    def limit():
        if fsize is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # ignored across exec: EFBIG instead
            resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, resource.RLIM_INFINITY))

    return subprocess.run([PROGRAM, *args, "--quiet"], cwd=cwd or WORK, capture_output=True,
                          text=True, preexec_fn=limit, timeout=120)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.blake2b(f.read(), digest_size=32).hexdigest()


def snapshot(folder):
    """Every file of the folder (temporaries included) with its hash; not the lock file, which
    holds the pid of the last run."""
    return {name: digest(os.path.join(folder, name)) for name in sorted(os.listdir(folder))
            if os.path.isfile(os.path.join(folder, name)) and name != ".metricfields.lock"}


def temporaries(folder):
    return [n for n in os.listdir(folder) if ".mftmp-" in n]


class DataSafety(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", "0.01", "--preset",
                "layers2d", "--depth", "2", "-o", "base")
        assert r.returncode == 0, r.stderr
        r = run("export", "base/frames.vti", "base/mesh.vtu", "--perm", "-o", "base.fra")
        assert r.returncode == 0, r.stderr

    def assertNoCrash(self, r):
        self.assertGreaterEqual(r.returncode, 0, "killed by signal %d: %s" % (-r.returncode,
                                                                              r.stderr))
        self.assertNotIn("Segmentation", r.stderr)

    def test_full_disk_export_keeps_the_old_files(self):
        before = snapshot(WORK)
        r = run("export", "base/frames.vti", "base/mesh.vtu", "--perm", "-o", "base.fra",
                fsize=4096)
        self.assertNoCrash(r)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertRegex(r.stderr, r"cannot write '.*base\.(fra|mesh|perm)': .*File too large")
        self.assertEqual(snapshot(WORK), before)

    def test_full_disk_rerun_keeps_the_previous_run(self):
        # Each limit makes a different file the first that does not fit; the folder keeps the
        # previous run (files and manifest) byte for byte.
        before = snapshot(os.path.join(WORK, "base"))
        for limit in (8 * 1024, 64 * 1024, 200 * 1024):
            r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", "0.001",
                    "--preset", "layers2d", "--depth", "3", "-o", "base", fsize=limit)
            self.assertNoCrash(r)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertRegex(r.stderr, r"cannot write '.*base/[a-z]+\.vt[iup]': .*File too large")
            self.assertEqual(snapshot(os.path.join(WORK, "base")), before)

    def test_background_writes(self):
        # run writes coefficients.vti and frames.vti on a worker thread: the file is byte for
        # byte what the stage command writes on its own thread from the same mesh.
        r = run("coefficients", "base/mesh.vtu", "--depth", "2", "-o", "staged-coefficients.vti")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(digest(os.path.join(WORK, "staged-coefficients.vti")),
                         digest(os.path.join(WORK, "base", "coefficients.vti")))
        # A background write that fails (a file size limit below the larger background file
        # only) fails the run with its file named, and leaves the previous run as it was.
        sizes = {n: os.path.getsize(os.path.join(WORK, "base", n))
                 for n in ("mesh.vtu", "coefficients.vti", "frames.vti", "singularities.vtp")}
        largest = max(("coefficients.vti", "frames.vti"), key=sizes.get)
        others = max(size for name, size in sizes.items() if name != largest)
        self.assertGreater(sizes[largest], others + 1024)
        before = snapshot(os.path.join(WORK, "base"))
        r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", "0.01", "--preset",
                "layers2d", "--depth", "2", "-o", "base", fsize=(sizes[largest] + others) // 2)
        self.assertNoCrash(r)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertRegex(r.stderr, r"run: error: cannot write 'base/%s': .*File too large"
                         % largest.replace(".", r"\."))
        self.assertEqual(snapshot(os.path.join(WORK, "base")), before)

    def test_failed_run_leaves_no_new_folder(self):
        r = run("run", "nonexistent.mesh", "--preset", "constant", "--depth", "1", "-o", "never")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertFalse(os.path.exists(os.path.join(WORK, "never")))

    def test_locked_folder_is_refused_with_the_pid(self):
        before = snapshot(os.path.join(WORK, "base"))
        with open(os.path.join(WORK, "base", ".metricfields.lock"), "r+") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            lock.truncate(0)
            lock.write("%d\n" % os.getpid())
            lock.flush()
            r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--preset", "constant",
                    "--depth", "1", "-o", "base")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("the output folder 'base' is in use by pid %d" % os.getpid(), r.stderr)
        self.assertEqual(snapshot(os.path.join(WORK, "base")), before)

    def test_stages_refuse_a_locked_run_folder(self):
        # A stage writing into a run folder takes the lock `run` takes: while another process
        # holds it, each refuses before it writes anything.
        before = snapshot(os.path.join(WORK, "base"))
        stages = [("coefficients", "base/mesh.vtu", "--depth", "1", "-o", "base/coefficients.vti"),
                  ("frames", "base/coefficients.vti", "--mesh", "base/mesh.vtu", "--steps", "1",
                   "-o", "base/frames.vti"),
                  ("singularities", "base/frames.vti", "--coefficients", "base/coefficients.vti",
                   "-o", "base/singularities.vtp"),
                  ("export", "base/frames.vti", "base/mesh.vtu", "-o", "base/base.fra"),
                  ("metric", "base/mesh.vtu", "--preset", "constant", "-o", "base/metric.vtu")]
        with open(os.path.join(WORK, "base", ".metricfields.lock"), "r+") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            lock.truncate(0)
            lock.write("%d\n" % os.getpid())
            lock.flush()
            for args in stages:
                r = run(*args)
                self.assertEqual(r.returncode, 1, "%s: %s" % (args, r.stderr))
                self.assertIn("metricfields %s: error: the output folder 'base' is in use by pid "
                              "%d (another metricfields command is writing it)"
                              % (args[0], os.getpid()), r.stderr)
        self.assertEqual(snapshot(os.path.join(WORK, "base")), before)
        # Unlocked, the same stage writes into the folder (and leaves the lock file's pid its own).
        r = run("singularities", "base/frames.vti", "--coefficients", "base/coefficients.vti",
                "-o", "base/staged.vtp")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(WORK, "base", "staged.vtp")))
        os.remove(os.path.join(WORK, "base", "staged.vtp"))

    def test_concurrent_runs_do_not_mix(self):
        args = [PROGRAM, "run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", "0.0005",
                "--preset", "layers2d", "--depth", "3", "--quiet", "-o", "both"]
        first = subprocess.Popen(args, cwd=WORK, stderr=subprocess.PIPE, text=True)
        lock = os.path.join(WORK, "both", ".metricfields.lock")
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if os.path.exists(lock) and open(lock).read().strip() == str(first.pid):
                break
            time.sleep(0.01)
        second = subprocess.run(args, cwd=WORK, capture_output=True, text=True, timeout=120)
        _, err = first.communicate(timeout=120)
        self.assertEqual(first.returncode, 0, err)
        self.assertEqual(second.returncode, 1, second.stderr)
        self.assertIn("is in use by pid %d" % first.pid, second.stderr)
        with open(os.path.join(WORK, "both", "manifest.json")) as f:
            files = json.load(f)["files"]
        for entry in files:
            self.assertEqual(digest(os.path.join(WORK, "both", entry["name"])),
                             entry["blake2b-256"], entry["name"])

    def test_stages_refuse_files_of_another_mesh(self):
        # Other tets (another max volume), and the same tets with another metric.
        for folder, preset, volume in (("other-tets", "layers2d", "0.02"),
                                       ("other-metric", "radial", "0.01")):
            r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", volume,
                    "--preset", preset, "--depth", "1", "-o", folder)
            self.assertEqual(r.returncode, 0, r.stderr)
        cases = [
            (("frames", "base/coefficients.vti", "--mesh", "other-tets/mesh.vtu", "-o", "x.vti"),
             "'base/coefficients.vti' was computed from another mesh than 'other-tets/mesh.vtu'"),
            (("export", "base/frames.vti", "other-tets/mesh.vtu", "-o", "x.fra"),
             "'base/frames.vti' was computed from another mesh than 'other-tets/mesh.vtu'"),
            (("frames", "base/coefficients.vti", "--mesh", "other-metric/mesh.vtu", "-o",
              "x.vti"), "with another MetricSqrt"),
            (("export", "base/frames.vti", "other-metric/mesh.vtu", "-o", "x.fra"),
             "with another MetricSqrt"),
        ]
        for args, message in cases:
            r = run(*args)
            self.assertEqual(r.returncode, 1, "%s: %s" % (args, r.stderr))
            self.assertIn(message, r.stderr)
            self.assertFalse(os.path.exists(os.path.join(WORK, args[-1])), args)
        # The stamp survives the stage commands: singularities of frames of the coefficients.
        self.assertEqual(run("frames", "base/coefficients.vti", "--mesh", "base/mesh.vtu",
                             "--steps", "5", "-o", "staged.vti").returncode, 0)
        r = run("export", "staged.vti", "other-tets/mesh.vtu", "-o", "x.fra")
        self.assertIn("was computed from another mesh", r.stderr)
        self.assertEqual(run("export", "staged.vti", "base/mesh.vtu", "-o",
                             "staged.fra").returncode, 0)

    def test_real_full_disk(self):
        if os.geteuid() != 0:
            self.skipTest("mounting a small tmpfs needs root")
        mount = os.path.join(WORK, "tmpfs")
        os.makedirs(mount, exist_ok=True)
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mount],
                          capture_output=True).returncode != 0:
            self.skipTest("cannot mount a tmpfs here")
        try:
            r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", "0.001",
                    "--preset", "layers2d", "--depth", "3", "-o", os.path.join(mount, "run"))
            self.assertNoCrash(r)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("No space left on device", r.stderr)
            self.assertEqual(os.listdir(mount), [])  # the folder the run created is gone
        finally:
            subprocess.run(["umount", mount])

    def test_full_disk_export_keeps_the_whole_previous_export(self):
        # export writes X.fra, X.mesh and X.perm, which a hex mesher pairs by name. The disk fills
        # up while X.mesh is written: X.fra must not be the new one beside the old X.mesh and
        # X.perm (it was, when each file was renamed into place as soon as it was written).
        if os.geteuid() != 0:
            self.skipTest("mounting a small tmpfs needs root")
        for name, volume, depth in (("tiny", "0.1", "1"), ("fine", "0.001", "2")):
            r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", volume,
                    "--preset", "layers2d", "--depth", depth, "-o", name)
            self.assertEqual(r.returncode, 0, r.stderr)
            r = run("export", name + "/frames.vti", name + "/mesh.vtu", "--perm", "-o",
                    name + ".fra")
            self.assertEqual(r.returncode, 0, r.stderr)
        pages = lambda name: (os.path.getsize(os.path.join(WORK, name)) + 4095) // 4096 * 4096
        old = [pages("tiny." + e) for e in ("fra", "mesh", "perm")]
        new = [pages("fine." + e) for e in ("fra", "mesh", "perm")]
        # Room for the old export and the new X.fra, not for the new X.mesh on top; it would fit
        # once the old X.fra is replaced, which is the case that mixed the files.
        size = sum(old) + new[0] + new[1] // 2
        self.assertLess(size, old[1] + old[2] + new[0] + new[1])
        mount = os.path.join(WORK, "tmpfs-export")
        os.makedirs(mount, exist_ok=True)
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%d" % size, "tmpfs", mount],
                          capture_output=True).returncode != 0:
            self.skipTest("cannot mount a tmpfs here")
        try:
            target = os.path.join(mount, "x.fra")
            r = run("export", "tiny/frames.vti", "tiny/mesh.vtu", "--perm", "-o", target)
            self.assertEqual(r.returncode, 0, r.stderr)
            before = snapshot(mount)
            r = run("export", "fine/frames.vti", "fine/mesh.vtu", "--perm", "-o", target)
            self.assertNoCrash(r)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("No space left on device", r.stderr)
            self.assertEqual(snapshot(mount), before)
        finally:
            subprocess.run(["umount", mount])

    def test_export_without_perm_removes_an_earlier_perm(self):
        # An earlier export's X.perm would pair with the new X.fra without matching it.
        r = run("export", "base/frames.vti", "base/mesh.vtu", "--perm", "-o", "again.fra")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(WORK, "again.perm")))
        r = subprocess.run([PROGRAM, "export", "base/frames.vti", "base/mesh.vtu", "-o",
                            "again.fra"], cwd=WORK, capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("removed the earlier export's again.perm, which would not match", r.stdout)
        self.assertFalse(os.path.exists(os.path.join(WORK, "again.perm")))
        self.assertEqual(temporaries(WORK), [])

    def test_export_never_overwrites_its_mesh(self):
        # export -o X.fra writes X.mesh beside it: here X.mesh is the input mesh.
        before = snapshot(WORK)
        r = run("export", "base/frames.vti", "base.mesh", "-o", "base.fra")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("refusing to write 'base.mesh': it is the input 'base.mesh'", r.stderr)
        self.assertEqual(snapshot(WORK), before)  # base.fra untouched as well

    def test_outputs_never_overwrite_inputs(self):
        os.symlink("base/coefficients.vti", os.path.join(WORK, "link.vti"))
        before = snapshot(os.path.join(WORK, "base"))
        for args in (("frames", "base/coefficients.vti", "-o", "base/coefficients.vti"),
                     ("frames", "base/coefficients.vti", "-o", "link.vti"),  # same inode
                     ("frames", "base/coefficients.vti", "--mesh", "base/mesh.vtu", "--steps",
                      "1", "-o", "base/mesh.vtu"),
                     ("singularities", "base/frames.vti", "-o", "base/frames.vti")):
            r = run(*args)
            self.assertEqual(r.returncode, 1, "%s: %s" % (args, r.stderr))
            self.assertIn("refusing to write", r.stderr)
        self.assertEqual(snapshot(os.path.join(WORK, "base")), before)


if __name__ == "__main__":
    unittest.main()
