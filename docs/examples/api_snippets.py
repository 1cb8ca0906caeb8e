#!/usr/bin/env python3
"""Keeps the code blocks of docs/api.md and README.md identical to the example programs here.

A region of an example is the lines between two `// [name]` marker lines. In those files, a line
`<!-- example: name -->` must be followed by a ```cpp block holding exactly that region
(dedented). `--update` rewrites those blocks from the files; `--check` (the ctest
`example-snippets`) fails when a block differs, a marker names no region, a region is quoted
nowhere, or a public header in libterrain/include/terrain is not mentioned in api.md or not
included by terrain.hpp.
"""
import pathlib
import re
import sys
import textwrap

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
API_MD = ROOT / "docs" / "api.md"
README_MD = ROOT / "README.md"
HEADERS = ROOT / "libterrain" / "include" / "terrain"

MARKER = re.compile(r"^\s*// \[([a-z0-9-]+)\]\s*$")
QUOTE = re.compile(r"^<!-- example: ([a-z0-9-]+) -->$")


def regions():
    """name -> (file name, dedented text) of every marked region in the examples."""
    found = {}
    for path in sorted(HERE.glob("*.cpp")):
        open_name, start = None, 0
        lines = path.read_text().splitlines()
        for number, line in enumerate(lines):
            match = MARKER.match(line)
            if not match:
                continue
            name = match.group(1)
            if open_name is None:
                if name in found:
                    sys.exit(f"{path.name}:{number + 1}: region '{name}' is defined twice")
                open_name, start = name, number + 1
            elif name == open_name:
                body = textwrap.dedent("\n".join(lines[start:number])).strip("\n")
                found[name] = (path.name, body)
                open_name = None
            else:
                sys.exit(f"{path.name}:{number + 1}: region '{name}' starts inside '{open_name}'")
        if open_name is not None:
            sys.exit(f"{path.name}: region '{open_name}' is not closed")
    return found


def render(markdown, found):
    """api.md with every quoted block replaced by its region; also the names quoted."""
    lines = markdown.split("\n")
    out, quoted, problems = [], [], []
    i = 0
    while i < len(lines):
        out.append(lines[i])
        match = QUOTE.match(lines[i])
        i += 1
        if not match:
            continue
        name = match.group(1)
        quoted.append(name)
        if name not in found:
            problems.append(f"quotes '{name}', which no example defines")
            continue
        if i >= len(lines) or lines[i] != "```cpp":
            problems.append(f"the quote of '{name}' must be followed by a ```cpp block")
            continue
        end = i + 1
        while end < len(lines) and lines[end] != "```":
            end += 1
        out.append("```cpp")
        out.extend(found[name][1].split("\n"))
        out.append("```")
        i = end + 1
    return "\n".join(out), quoted, problems


def main(argv):
    if argv not in (["--check"], ["--update"]):
        sys.exit("usage: api_snippets.py --check | --update")
    found = regions()
    quoted, problems, stale = [], [], []
    for path in (API_MD, README_MD):
        markdown = path.read_text()
        expected, names, issues = render(markdown, found)
        quoted += names
        problems += [f"{path.name}: {issue}" for issue in issues]
        if argv == ["--update"] and expected != markdown:
            path.write_text(expected)
        elif expected != markdown:
            old, new = markdown.split("\n"), expected.split("\n")
            line = next((n for n, (a, b) in enumerate(zip(old, new)) if a != b),
                        min(len(old), len(new)))
            stale.append(f"{path.name}:{line + 1}")
    for name in sorted(set(found) - set(quoted)):
        problems.append(f"region '{name}' ({found[name][0]}) is quoted nowhere")
    api = API_MD.read_text()
    umbrella = (HEADERS / "terrain.hpp").read_text()
    for header in sorted(HEADERS.glob("*.hpp")):
        if header.name != "terrain.hpp" and f"`{header.name}`" not in api:
            problems.append(f"public header {header.name} is not described in docs/api.md: add "
                            f"a paragraph naming `{header.name}` and an example region")
        if header.name != "terrain.hpp" and f"<terrain/{header.name}>" not in umbrella:
            problems.append(f"public header {header.name} is not included by terrain.hpp, "
                            "which promises every public header")
    for where in stale:
        problems.append(f"{where}: a code block differs from its example; run "
                        "docs/examples/api_snippets.py --update")
    for problem in problems:
        print(problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
