#!/usr/bin/env python3
"""Moves the header line references (L123, L45-67) of ffi-tests/PROMISES.md to where those
lines are after a change of include/transmomo.h.

    git show HEAD:include/transmomo.h > /tmp/old.h   # before regenerating the header
    bash tools/gen_header.sh
    python3 tools/renumber_promises.py /tmp/old.h

Lines kept are followed exactly (difflib); a changed line maps into the block replacing it.
"""
import difflib
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def mapping(old, new):
    sm = difflib.SequenceMatcher(None, old, new, autojunk=False)
    mp = {}
    for tag, i1, i2, j1, j2 in sm.get_opcodes():
        for k in range(i1, i2):
            if tag == "equal":
                mp[k + 1] = j1 + k - i1 + 1
            else:
                mp[k + 1] = j1 + 1 + min(k - i1, max(j2 - j1 - 1, 0))
    mp[len(old) + 1] = len(new) + 1
    return mp


def main():
    old = Path(sys.argv[1]).read_text().splitlines()
    new = (ROOT / "include/transmomo.h").read_text().splitlines()
    mp = mapping(old, new)
    p = ROOT / "ffi-tests/PROMISES.md"
    text = p.read_text()
    moved = 0

    def sub(mo):
        nonlocal moved
        a, b = int(mo.group(1)), mo.group(2)
        r = "L%d" % mp.get(a, a)
        if b:
            r += "-%d" % mp.get(int(b), int(b))
        moved += r != mo.group(0)
        return r

    text = re.sub(r"\bL(\d+)(?:-(\d+))?\b", sub, text)
    # Section headings: "(header lines 1-73, 236-279)".
    def lines(mo):
        return mo.group(1) + re.sub(r"\d+", lambda n: str(mp.get(int(n.group(0)), int(n.group(0)))), mo.group(2))

    text = re.sub(r"(header lines )([\d, \-]+)", lines, text)
    p.write_text(text)
    print(f"{moved} references moved")


if __name__ == "__main__":
    main()
