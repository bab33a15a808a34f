#!/usr/bin/python3
"""Runs every case of tests/bad_inputs/cases.txt through the CLI.

Usage: run_catalogue.py SWARMTRACK [--only NAME]...

Each case runs in a fresh scratch folder (its working directory, holding its
--out): the exit code must be the one given, stderr must hold the message
substring, and the scratch folder must be exactly as it was (no file or
folder made, changed or removed). The unreadable-file case runs as `nobody`
when this runs as root (root reads any file), from a copy of the CLI in the
scratch folder, so it does not depend on where the build lives (CI clones
under /root, mode 0700).
"""
import os
import pwd
import shlex
import shutil
import stat
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))


def read_cases(path):
    cases = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            parts = (line + " ").split(" :: ")
            if len(parts) != 4:
                sys.exit(f"cases.txt:{number}: expected 'name :: exit :: substring :: arguments'")
            name, code, substring, arguments = (p.strip() for p in parts)
            cases.append((name, int(code), "" if substring == "-" else substring, arguments))
    return cases


def generate(kind, scratch):
    """Makes the input {gen:KIND} in the scratch folder; returns its path."""
    path = os.path.join(scratch, "gen-" + kind)
    if kind == "huge_file":
        with open(path + ".yaml", "w") as f:
            f.write("name: huge\n# " + "x" * (2 << 20) + "\n")
        return path + ".yaml"
    if kind == "huge_name":
        with open(path + ".yaml", "w") as f:
            f.write("name: " + "a" * 500000 + "\n")
        return path + ".yaml"
    if kind == "huge_text":  # one argument: below the kernel's 128 KiB per argument
        return "a" * 100000
    if kind == "unreadable":
        shutil.copy(os.path.join(SOURCE, "scenarios", "paper.yaml"), path + ".yaml")
        os.chmod(path + ".yaml", 0)
        return path + ".yaml"
    if kind == "directory":
        os.makedirs(path + ".yaml")
        return path + ".yaml"
    if kind == "regular_file":
        with open(path, "w") as f:
            f.write("not a folder\n")
        return path
    if kind == "fifo":
        os.mkfifo(path + ".yaml")
        return path + ".yaml"
    sys.exit(f"unknown generated input {kind}")


def snapshot(root):
    """Every path under root with its type, size and modification time."""
    seen = {}
    for folder, dirs, files in os.walk(root):
        for name in dirs + files:
            full = os.path.join(folder, name)
            info = os.lstat(full)
            seen[os.path.relpath(full, root)] = (stat.S_IFMT(info.st_mode), info.st_size, info.st_mtime_ns)
    return seen


def expand(text, scratch, generated):
    text = text.replace("{files}", os.path.join(HERE, "files"))
    text = text.replace("{paper}", os.path.join(SOURCE, "scenarios", "paper.yaml"))
    text = text.replace("{out}", os.path.join(scratch, "out"))
    text = text.replace("{scratch}", scratch)
    for kind, path in generated.items():
        text = text.replace("{gen:" + kind + "}", path)
    return text


def as_nobody():
    """preexec_fn dropping root to nobody, or None when not root."""
    if os.geteuid() != 0:
        return None
    user = pwd.getpwnam("nobody")

    def drop():
        os.setgroups([])
        os.setgid(user.pw_gid)
        os.setuid(user.pw_uid)

    return drop


def run_case(cli, case):
    name, code, substring, arguments = case
    scratch = tempfile.mkdtemp(prefix="swarmtrack-bad-")
    try:
        os.chmod(scratch, 0o755)
        os.makedirs(os.path.join(scratch, "a", "b"))
        generated = {}
        for kind in ("huge_file", "huge_name", "huge_text", "unreadable", "directory", "regular_file", "fifo"):
            if "{gen:" + kind + "}" in arguments or "{gen:" + kind + "}" in substring:
                generated[kind] = generate(kind, scratch)
        argv = [expand(a, scratch, generated) for a in shlex.split(arguments)]
        expected = expand(substring, scratch, generated)
        preexec = None
        program = cli
        if "unreadable" in generated:
            preexec = as_nobody()
            if preexec is not None:  # root reads anything: run a copy as nobody
                program = os.path.join(scratch, "swarmtrack-copy")
                shutil.copy(cli, program)
                os.chmod(program, 0o755)
        before = snapshot(scratch)
        env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0")  # CLI11 exits via exceptions
        result = subprocess.run([program] + argv, cwd=scratch, capture_output=True, timeout=120, env=env,
                                preexec_fn=preexec)
        after = snapshot(scratch)
        stderr = result.stderr.decode("utf-8", "replace")
        problems = []
        if result.returncode != code:
            problems.append(f"exit {result.returncode}, expected {code}")
        if expected and expected not in stderr:
            problems.append(f"stderr lacks {expected!r}")
        if code != 0 and before != after:
            changed = sorted(set(before.items()) ^ set(after.items()))
            problems.append(f"the scratch folder changed: {changed[:5]}")
        if "sanitizer" in stderr.lower() or "runtime error" in stderr:
            problems.append("a sanitizer report")
        return problems, stderr
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    cli = os.path.abspath(sys.argv[1])
    only = [sys.argv[i + 1] for i, a in enumerate(sys.argv) if a == "--only"]
    cases = read_cases(os.path.join(HERE, "cases.txt"))
    names = [c[0] for c in cases]
    duplicates = {n for n in names if names.count(n) > 1}
    if duplicates:
        sys.exit(f"duplicate case names: {sorted(duplicates)}")
    failed = 0
    for case in cases:
        if only and case[0] not in only:
            continue
        problems, stderr = run_case(cli, case)
        if problems:
            failed += 1
            print(f"FAIL {case[0]}: {'; '.join(problems)}\n  stderr: {stderr.strip()[:400]}")
    bad = sum(1 for c in cases if c[1] != 0)
    print(f"{len(cases)} cases ({bad} bad inputs, {len(cases) - bad} that must work), {failed} failed")
    if bad < 60:
        print("the catalogue must hold at least 60 bad inputs")
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
