#!/usr/bin/env python3
"""The manual pages, checked against the installed programs.

Installs into a temporary prefix (cmake --install BUILD --prefix P), then:
  - every program in P/bin has P/share/man/man1/NAME.1 and every page a program;
  - each page renders without warnings (groff -man -ww -z, man --warnings -l);
  - each page has the sections NAME, SYNOPSIS, DESCRIPTION, OPTIONS, EXAMPLES
    and SEE ALSO, and its NAME line names the program;
  - each page's OPTIONS section mentions every option the program itself
    lists: its -defaults table when it has one (the renderers, gensky,
    gendaylit), otherwise the options of its usage message (-defaults or
    --help), so a new option without a manual entry fails here;
  - `man -M P/share/man capict` finds the installed page.
Usage: man_pages_test.py CMAKE BUILD_DIR
"""
import os
import re
import subprocess
import sys
import tempfile

SECTIONS = ["NAME", "SYNOPSIS", "DESCRIPTION", "OPTIONS", "EXAMPLES", "SEE ALSO"]
OPTION = re.compile(r"(?:^|(?<=[\s\[|(]))([-+][A-Za-z][A-Za-z0-9]*)")


def run(args, env, **kw):
    return subprocess.run(args, env=env, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          timeout=60, **kw)


def defaults_table(text):
    """The options of a -defaults table ("-ab 0   # ambient bounces"), or None."""
    lines = [l for l in text.splitlines() if l.strip()]
    if not lines or not all(re.match(r"[-+][A-Za-z]", l) and "#" in l for l in lines):
        return None
    names = set()
    for l in lines:
        word = l.split()[0]
        if len(word) > 2 and word[-1] in "+-":  # -w+, -ao+: a switch
            word = word[:-1]
        names.add(word)
    return names


def usage_options(text):
    """The options of a usage message: those of its usage lines (and their
    bracketed continuation lines) and the leading options of its option list
    lines ("  -e exp   what it does"). Prose mentioning other programs'
    options is left out."""
    names = set()
    in_usage = False
    for line in text.splitlines():
        if re.search(r"usage:|^\s*or:", line, re.IGNORECASE):
            in_usage = True
        elif in_usage and line.startswith(" ") and "[" in line:
            pass
        else:
            in_usage = False
            head = re.match(r"\s+([-+][A-Za-z].*?)(?:\s{2,}|$)", line)
            if head:
                names.update(OPTION.findall(head.group(1)))
            continue
        names.update(OPTION.findall(line.split(":", 1)[-1] if ":" in line else line))
    return names


def program_options(program, env):
    d = run([program, "-defaults"], env)
    table = defaults_table(d.stdout) if d.returncode == 0 else None
    if table:
        return table, "-defaults"
    for args, label in (([program, "-defaults"], "-defaults"), ([program, "--help"], "--help")):
        r = run(args, env)
        text = r.stdout + r.stderr
        if re.search("usage", text, re.IGNORECASE):
            return usage_options(text), label + " usage"
    return None, "no -defaults table and no usage message"


def rendered(page, env):
    r = run(["groff", "-man", "-Tascii", "-P-c", "-P-b", "-P-u", "-P-o", "-rHY=0", "-rLL=200n", page], env)
    return r.stdout


def sections(text):
    found = {}
    current = None
    for line in text.splitlines():
        if re.fullmatch(r"[A-Z][A-Z ]+", line):
            current = line
            found[current] = []
        elif current:
            found[current].append(line)
    return {k: "\n".join(v) for k, v in found.items()}


def main():
    cmake, build = sys.argv[1], sys.argv[2]
    failures = []
    with tempfile.TemporaryDirectory(prefix="capict-man.") as tmp:
        prefix = os.path.join(tmp, "prefix")
        r = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stdout + r.stderr)
            return 1
        env = {"PATH": os.path.join(prefix, "bin") + ":/usr/bin:/bin", "HOME": tmp, "LC_ALL": "C"}
        bindir, mandir = os.path.join(prefix, "bin"), os.path.join(prefix, "share", "man", "man1")
        programs = sorted(os.listdir(bindir))
        pages = sorted(p[:-2] for p in os.listdir(mandir) if p.endswith(".1")) if os.path.isdir(mandir) else []
        for p in sorted(set(programs) - set(pages)):
            failures.append(f"{p}: installed without a manual page")
        for p in sorted(set(pages) - set(programs)):
            failures.append(f"{p}.1: a manual page for no installed program")
        for name in sorted(set(programs) & set(pages)):
            page = os.path.join(mandir, name + ".1")
            w = run(["groff", "-man", "-ww", "-z", page], env)
            if w.stdout or w.stderr or w.returncode:
                failures.append(f"{name}.1: groff warnings: {w.stdout}{w.stderr}")
            m = run(["man", "--warnings", "-l", page], dict(env, MANWIDTH="80", MANPAGER="cat", PAGER="cat"))
            if m.stderr or m.returncode:
                failures.append(f"{name}.1: man warnings: {m.stderr}")
            parts = sections(rendered(page, env))
            for s in SECTIONS:
                if s not in parts:
                    failures.append(f"{name}.1: no {s} section")
            if not re.match(rf"\s*{re.escape(name)} - ", parts.get("NAME", "")):
                failures.append(f"{name}.1: its NAME line does not name {name}")
            options, source = program_options(os.path.join(bindir, name), env)
            if options is None:
                failures.append(f"{name}: {source}, so its options cannot be checked")
                continue
            text = parts.get("OPTIONS", "")
            missing = sorted(o for o in options
                             if not re.search(rf"(?<![A-Za-z0-9-]){re.escape(o)}(?![A-Za-z0-9])", text))
            if missing:
                failures.append(f"{name}.1: OPTIONS does not mention {' '.join(missing)} (from {name} {source})")
            print(f"{name}: {len(options)} options from {source}, all in its page" if not missing else f"{name}: missing")
        m = run(["man", "-M", os.path.join(prefix, "share", "man"), "capict"],
                dict(env, MANWIDTH="80", MANPAGER="cat", PAGER="cat"))
        if m.returncode or "component-based adaptive sampling" not in m.stdout:
            failures.append(f"man -M PREFIX/share/man capict: {m.returncode} {m.stderr}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
