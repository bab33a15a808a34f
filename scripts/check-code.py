#!/usr/bin/python3
"""Structural checks of the sources, run by `make test`.

1. Function length: no function in src/ or experiments/ is longer than 80
   lines, none in src/engine/ longer than 60 (signature to closing brace).
2. Option names: no string comparison against a variant or option name
   outside the config reader. The names are every name a choice of the
   resolved config allows (`swarmtrack config --defaults` lists them) and
   every registered variant (`swarmtrack list`).

  scripts/check-code.py build/release/swarmtrack           # both checks, exit 1 on a finding
  scripts/check-code.py build/release/swarmtrack --lengths # also print every function's length
"""
import argparse
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
LIMITS = [("src/engine/", 60), ("src/", 80), ("experiments/", 80), ("apps/", 80)]
# The config reader is where names are compared (it turns them into values).
READER = {"src/core/archive.cpp", "include/swarmtrack/core/config/archive.hpp",
          "include/swarmtrack/core/registry.hpp"}
SCOPE_KEYWORDS = {"namespace", "class", "struct", "union", "enum", "extern"}
CONTROL = {"if", "for", "while", "switch", "catch", "do", "else", "try"}


def strip(text):
    """Source with comments, string and char literals and preprocessor lines
    blanked (newlines kept, so line numbers stay)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        if c in " \t":
            out.append(c)
            i += 1
            continue
        line_start = c == "\n"
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif c == "R" and i + 1 < n and text[i + 1] == '"' and not (text[i - 1].isalnum() or text[i - 1] == "_"):
            m = re.match(r'R"([^(]*)\(', text[i:])
            close = ")" + m.group(1) + '"'
            end = text.find(close, i) + len(close)
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:end]))
            i = end
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            if c == "'" and j - i > 4:  # a digit separator (1'000), not a char literal
                out.append(c)
                i += 1
                continue
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, length) of every function body at namespace or class scope."""
    text = strip(path.read_text())
    found = []
    stack = []  # kinds of open braces: "scope", "body", "data"
    statement_start = 0
    i = 0
    while i < len(text):
        c = text[i]
        if c == "{":
            head = text[statement_start:i]
            words = re.findall(r"[A-Za-z_]\w*", head)
            if stack and stack[-1] != "scope":
                stack.append("inner")
            elif words and (SCOPE_KEYWORDS & set(words[:3]) or words[0] in SCOPE_KEYWORDS) and "(" not in head:
                stack.append("scope")
            elif "(" in head and "=" not in head.split("(")[0]:
                name = re.findall(r"([~\w:]+)\s*\(", head)
                found.append([name[0] if name else "?", text.count("\n", 0, statement_start + len(head) - len(head.lstrip())) + 1, i])
                stack.append("body")
            else:
                stack.append("data")
            statement_start = i + 1
        elif c == "}":
            kind = stack.pop() if stack else "scope"
            if kind == "body":
                # the innermost open body is the last one without an end
                for entry in reversed(found):
                    if len(entry) == 3:
                        entry.append(text.count("\n", 0, i) + 1)
                        break
            if not stack or stack[-1] == "scope":
                statement_start = i + 1
        elif c == ";" and (not stack or stack[-1] == "scope"):
            statement_start = i + 1
        elif c == ":" and (not stack or stack[-1] == "scope"):
            # access specifiers (public:) end a statement; '::' does not
            if text[i - 1] != ":" and text[i + 1 : i + 2] != ":" and re.search(r"\b(public|private|protected)\s*$", text[statement_start:i]):
                statement_start = i + 1
        i += 1
    return [(name, start, end - start + 1) for name, start, _, end in (e for e in found if len(e) == 4)]


def limit_for(relative):
    for prefix, limit in LIMITS:
        if relative.startswith(prefix):
            return limit
    return None


def check_lengths(show):
    problems = []
    rows = []
    for folder in ("src", "experiments", "apps"):
        for path in sorted((ROOT / folder).rglob("*.[ch]pp")):
            relative = path.relative_to(ROOT).as_posix()
            limit = limit_for(relative)
            for name, line, length in functions(path):
                rows.append((length, f"{relative}:{line}", name))
                if limit is not None and length > limit:
                    problems.append(f"{relative}:{line}: {name} is {length} lines (limit {limit})")
    if show:
        for length, where, name in sorted(rows, reverse=True):
            print(f"{length:5d}  {where}  {name}")
    return problems, rows


def option_names(cli):
    resolved = subprocess.run([cli, "config", "--defaults"], capture_output=True, text=True, check=True).stdout
    names = set()
    for alternatives in re.findall(r"\(([^()]*\|[^()]*)\)\s*$", resolved, re.M):
        names.update(name.strip() for name in alternatives.split("|"))
    listed = subprocess.run([cli, "list"], capture_output=True, text=True, check=True).stdout
    names.update(re.findall(r"^  (\S+)\s", listed, re.M))
    return {name for name in names if name}


def check_string_comparisons(cli):
    names = option_names(cli)
    alternation = "|".join(re.escape(name) for name in sorted(names, key=len, reverse=True))
    pattern = re.compile(
        rf'([!=]=\s*"({alternation})"|"({alternation})"\s*[!=]=|compare\(\s*"({alternation})"\s*\)|'
        rf'starts_with\(\s*"({alternation})"|==\s*std::string(_view)?\("({alternation})"\))')
    problems = []
    for folder in ("src", "include", "experiments", "apps", "python"):
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix not in {".cpp", ".hpp"}:
                continue
            relative = path.relative_to(ROOT).as_posix()
            if relative in READER:
                continue
            for number, line in enumerate(path.read_text().splitlines(), 1):
                code = line.split("//", 1)[0]
                if pattern.search(code):
                    problems.append(f"{relative}:{number}: string comparison with an option name: {line.strip()}")
    return problems, len(names)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cli", help="the swarmtrack binary (lists the option names)")
    parser.add_argument("--lengths", action="store_true", help="print every function's length, longest first")
    args = parser.parse_args()
    length_problems, rows = check_lengths(args.lengths)
    string_problems, name_count = check_string_comparisons(args.cli)
    for problem in length_problems + string_problems:
        print(problem)
    longest = max(rows)[0] if rows else 0
    print(f"check-code: {len(rows)} functions (longest {longest} lines), {len(length_problems)} over the limit; "
          f"{name_count} option names, {len(string_problems)} string comparisons with them outside the config reader")
    return 1 if length_problems or string_problems else 0


if __name__ == "__main__":
    sys.exit(main())
