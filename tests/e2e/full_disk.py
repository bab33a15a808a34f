#!/usr/bin/python3
"""A full disk gives a clear error and no partial file.

  full_disk.py SWARMTRACK

Mounts a 256 kB tmpfs, runs the paper scenario with --out on it (its
trajectories alone need more), and checks: exit 2, "No space left on device"
in the message, and every file that is there is byte-identical to the same
file of a run on a roomy disk (complete or absent; no temporary). Exits 77
(ctest: skipped) with the reason when a tmpfs cannot be mounted here (not
root, or a container without CAP_SYS_ADMIN).
"""
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
PAPER = str(ROOT / "scenarios" / "paper.yaml")
SKIP = 77


def main():
    cli = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="swarmtrack-full-") as scratch:
        scratch = pathlib.Path(scratch)
        small = scratch / "small"
        small.mkdir()
        mount = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(small)], capture_output=True,
                               text=True)
        if mount.returncode != 0:
            print(f"SKIP: cannot mount a small tmpfs here ({mount.stderr.strip() or 'mount failed'}); "
                  "the full-disk test needs root with CAP_SYS_ADMIN")
            return SKIP
        try:
            roomy = scratch / "roomy"
            subprocess.run([cli, "run", PAPER, "--quiet", "--out", str(roomy)], check=True, stdout=subprocess.DEVNULL)
            result = subprocess.run([cli, "run", PAPER, "--quiet", "--out", str(small / "out")], capture_output=True,
                                    text=True)
            problems = []
            if result.returncode != 2:
                problems.append(f"exit {result.returncode}, expected 2")
            if "No space left on device" not in result.stderr:
                problems.append(f"message lacks 'No space left on device': {result.stderr.strip()[:300]}")
            files = sorted(p for p in (small / "out").rglob("*") if p.is_file())
            for path in files:
                reference = roomy / path.relative_to(small / "out")
                if path.name == "timing.json":
                    continue
                if not reference.exists() or path.read_bytes() != reference.read_bytes():
                    problems.append(f"partial or foreign file {path.name} ({path.stat().st_size} bytes)")
            print(f"full disk: exit {result.returncode}; {len(files)} complete files left: "
                  f"{[p.name for p in files]}; message: {result.stderr.strip()[:200]}")
            for problem in problems:
                print("FAIL:", problem)
            return 1 if problems else 0
        finally:
            subprocess.run(["umount", str(small)], check=False)


if __name__ == "__main__":
    sys.exit(main())
