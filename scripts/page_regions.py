"""Generated regions of a Markdown page: the study's scripts write their tables into docs/ between markers

    <!-- TAG NAME -->
    ...
    <!-- end TAG -->

so a page says what the runs say and a rerun rewrites exactly those regions, nothing else.
"""
import os
import re


def slug(text):
    """A region name from a case name: "rectangle, fixed users" -> "rectangle-fixed-users"."""
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def fill_regions(page_path, tag, blocks, owns=lambda name: True):
    """Replaces every region TAG NAME of page_path with blocks[NAME] (a string or a function returning one),
    for the names this writer owns. Raises ValueError when the page asks for an owned name it does not
    have, before anything is written; the page is replaced atomically. Returns the number of regions."""
    with open(page_path) as f:
        page = f.read()
    pattern = re.compile(r"(<!-- " + re.escape(tag) + r" (\S+) -->\n).*?(<!-- end " + re.escape(tag) + r" -->)", re.S)
    asked = [m.group(2) for m in pattern.finditer(page) if owns(m.group(2))]
    missing = [name for name in asked if name not in blocks]
    if missing:
        raise ValueError(f"{page_path} asks for {tag} regions {missing} that are not made here "
                         f"(made here: {sorted(blocks)})")

    def replace(m):
        if not owns(m.group(2)):
            return m.group(0)
        block = blocks[m.group(2)]
        text = block() if callable(block) else block
        return m.group(1) + text.rstrip("\n") + "\n" + m.group(3)

    page = pattern.sub(replace, page)
    partial = page_path + ".partial"
    with open(partial, "w") as f:
        f.write(page)
    os.replace(partial, page_path)
    return len(asked)
