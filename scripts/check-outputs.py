#!/usr/bin/python3
"""Checks that a change meant to keep behaviour keeps every output byte-identical.

Runs `swarmtrack run` for seeds 1-5 of every scenarios/*.yaml and compares the
SHA-256 of steps.csv, slots.csv, summary.json and trajectories.csv with the
manifest tests/golden/outputs.sha256 (written by --update from a trusted build).

With --legacy-planning every scenario runs with `--set planning.X` for each
of LEGACY_PLANNING (no safety layer, hold: stay, the escape's slide order and
end as SPEC §4 has them) against tests/golden/legacy-planning.sha256, the
outputs of the build before those became the defaults: the paper-literal
planner stays reproducible byte for byte.

The hot kernels are compiled as clones per instruction set (avx512f, avx2,
baseline; docs/model.md, Hot loop) and their sums round differently on each,
so the outputs are byte-identical for one binary on one kind of CPU, not across
kinds. Each manifest therefore has one file per clone: `outputs.sha256` for
CPUs with AVX-512 (where the digests were first made), `outputs.avx2.sha256`
for CPUs with AVX2 and no AVX-512. The clone is the one GCC's resolver picks,
read from /proc/cpuinfo the same way; on a CPU with neither the check skips.

  scripts/check-outputs.py build/release/swarmtrack            # compare, exit 1 on any difference
  scripts/check-outputs.py build/release/swarmtrack --update   # rewrite the manifest
  scripts/check-outputs.py build/release/swarmtrack --legacy-planning
"""
import argparse
import hashlib
import pathlib
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = pathlib.Path(__file__).resolve().parent.parent
MANIFEST = ROOT / "tests" / "golden" / "outputs.sha256"
LEGACY_MANIFEST = ROOT / "tests" / "golden" / "legacy-planning.sha256"
LEGACY_PLANNING = ("safety=none", "hold=stay", "slide_order=as_found", "escape_leave=steps")
FILES = ("steps.csv", "slots.csv", "summary.json", "trajectories.csv")
SEEDS = range(1, 6)
SKIP = 77  # ctest's SKIP_RETURN_CODE for this test


def vector_clone():
    """The target_clones variant this CPU runs: 'avx512f', 'avx2' or 'default'."""
    try:
        text = pathlib.Path("/proc/cpuinfo").read_text()
    except OSError:
        return "default"
    flags = next((line.split(":", 1)[1].split() for line in text.splitlines() if line.startswith("flags")), [])
    return next((isa for isa in ("avx512f", "avx2") if isa in flags), "default")


def manifest_for(base, clone):
    """tests/golden/<name>.sha256 for AVX-512, <name>.<clone>.sha256 otherwise."""
    return base if clone == "avx512f" else base.with_name(f"{base.stem}.{clone}{base.suffix}")

SKIPPED = {"town"}


def run_one(cli, scenario, seed, out, legacy):
    folder = out / f"{scenario.stem}-seed-{seed}"
    command = [cli, "run", str(scenario), "--seed", str(seed), "--out", str(folder), "--quiet"]
    if legacy:
        command += [arg for line in LEGACY_PLANNING for arg in ("--set", f"planning.{line}")]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"check-outputs: {' '.join(command)} exited {done.returncode}:\n{done.stderr}")
    lines = []
    for name in FILES:
        digest = hashlib.sha256((folder / name).read_bytes()).hexdigest()
        lines.append(f"{digest}  {scenario.stem}/seed-{seed}/{name}")
    return lines


def compute(cli, jobs, legacy):
    # The large-N benchmark scenarios (`repro scale`) take minutes per run: not in the manifest.
    # The town is not in the manifest either: its 20-seed acceptance runs are
    # reported in docs/model.md ("Buildings of any shape").
    scenarios = sorted(s for s in (ROOT / "scenarios").glob("*.yaml")
                       if not s.stem.startswith("large-") and s.stem not in SKIPPED)
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(jobs) as pool:
        futures = [pool.submit(run_one, cli, s, seed, pathlib.Path(tmp), legacy) for s in scenarios for seed in SEEDS]
        return [line for future in futures for line in future.result()]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cli", help="the swarmtrack binary")
    parser.add_argument("--update", action="store_true", help="rewrite the manifest instead of comparing")
    parser.add_argument("--legacy-planning", action="store_true",
                        help="run with LEGACY_PLANNING against tests/golden/legacy-planning.sha256")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    clone = vector_clone()
    manifest = manifest_for(LEGACY_MANIFEST if args.legacy_planning else MANIFEST, clone)
    if not args.update and not manifest.exists():
        print(f"check-outputs: skipped: no manifest for this CPU's '{clone}' kernels ({manifest.relative_to(ROOT)})")
        return SKIP
    lines = compute(args.cli, args.jobs, args.legacy_planning)
    if args.update:
        manifest.write_text("\n".join(lines) + "\n")
        print(f"check-outputs: wrote {len(lines)} digests to {manifest.relative_to(ROOT)}")
        return 0
    expected = manifest.read_text().splitlines()
    differing = sorted(set(expected) ^ set(lines))
    names = sorted({line.split("  ", 1)[1] for line in differing})
    if names:
        print(f"check-outputs: {len(names)} of {len(expected)} outputs differ from {manifest.relative_to(ROOT)}:")
        for name in names:
            print(f"  {name}")
        return 1
    print(f"check-outputs: all {len(lines)} outputs byte-identical to the manifest")
    return 0


if __name__ == "__main__":
    sys.exit(main())
