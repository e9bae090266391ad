"""Data safety of the metricfields CLI: a failed write (full disk) leaves the old files byte for
byte and no temporaries, and no command overwrites one of its inputs.

Run by ctest (cli.data-safety) with METRICFIELDS = the program, MF_DATA = Testing/Data and
MF_WORK = a scratch folder. A full disk is injected with RLIMIT_FSIZE (write() fails with EFBIG,
as it fails with ENOSPC); as root a real 64 KiB tmpfs is tried too.
"""
import hashlib
import os
import resource
import shutil
import signal
import subprocess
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
    """Every file of the folder (temporaries included) with its hash."""
    return {name: digest(os.path.join(folder, name)) for name in sorted(os.listdir(folder))
            if os.path.isfile(os.path.join(folder, name))}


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

    def test_full_disk_run_fails_cleanly(self):
        # Each limit makes a different file the first that does not fit.
        for limit in (8 * 1024, 64 * 1024, 200 * 1024):
            os.makedirs(os.path.join(WORK, "full"), exist_ok=True)
            r = run("run", "--box", "0", "0", "0", "1", "1", "1", "--max-volume", "0.001",
                    "--preset", "layers2d", "--depth", "3", "-o", "full", fsize=limit)
            self.assertNoCrash(r)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertRegex(r.stderr, r"cannot write '.*full/[a-z]+\.vt[iup]': .*File too large")
            self.assertEqual(temporaries(os.path.join(WORK, "full")), [])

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
            self.assertEqual(temporaries(os.path.join(mount, "run")), [])
        finally:
            subprocess.run(["umount", mount])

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
