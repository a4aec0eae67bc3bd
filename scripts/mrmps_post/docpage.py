"""Generated blocks of a markdown page (docs/validation.md, `scripts/validate --report`).

A table that the report regenerates stands between two HTML comments, each on its own line:

    <!-- table: NAME -->
    | a | b |
    |---|---|
    | 1 | 2 |
    <!-- end table -->

`replace_tables(text, tables)` puts tables[NAME] between the markers of NAME and leaves every
other line as it is. A summary table whose rows come from several results stands between

    <!-- summary: NAME -->
    ...a markdown table...
    <!-- end summary -->

and `replace_rows(text, NAME, rows)` replaces the cells of the rows it has a new version of.
A row is known by the text of its first two cells (case, compared with), `row_key`; rows[key]
maps column headers to new cell text, and the row's other cells stay. Rows without a new
version keep their text and are returned as not rerun. Markers are HTML comments, so the page
renders the same with them.
"""
import re
from dataclasses import dataclass, field

TABLE_START = re.compile(r"^<!--\s*table:\s*([\w.-]+)\s*-->\s*$")
TABLE_END = re.compile(r"^<!--\s*end table\s*-->\s*$")
SUMMARY_START = re.compile(r"^<!--\s*summary:\s*([\w.-]+)\s*-->\s*$")
SUMMARY_END = re.compile(r"^<!--\s*end summary\s*-->\s*$")


class MarkerError(ValueError):
    """A marker without its end, an end without a start, or a name used twice."""


@dataclass
class Block:
    kind: str   # "table" or "summary"
    name: str
    start: int  # index of the start marker's line
    end: int    # index of the end marker's line


@dataclass
class Result:
    text: str
    replaced: list = field(default_factory=list)   # names (or row keys) put in
    unknown: list = field(default_factory=list)    # markers (or rows) of the page without a new version
    unused: list = field(default_factory=list)     # new versions without a marker (or row) in the page
    changed: dict = field(default_factory=dict)    # name (or row key) -> (old text, new text), where they differ
    before: dict = field(default_factory=dict)     # name -> the page's text from the block's heading to it


def blocks(text):
    """The marked blocks of `text`, in page order; MarkerError for broken or repeated markers."""
    lines = text.split("\n")
    out, open_block, seen = [], None, set()
    for i, line in enumerate(lines):
        for kind, start, end in (("table", TABLE_START, TABLE_END), ("summary", SUMMARY_START, SUMMARY_END)):
            m = start.match(line)
            if m:
                if open_block:
                    raise MarkerError(f"line {i + 1}: '{line.strip()}' inside the block '{open_block.name}' "
                                      f"opened on line {open_block.start + 1}")
                if (kind, m.group(1)) in seen:
                    raise MarkerError(f"line {i + 1}: the {kind} marker '{m.group(1)}' is used twice")
                seen.add((kind, m.group(1)))
                open_block = Block(kind, m.group(1), i, -1)
            elif end.match(line):
                if not open_block or open_block.kind != kind:
                    raise MarkerError(f"line {i + 1}: '{line.strip()}' without its start marker")
                open_block.end = i
                out.append(open_block)
                open_block = None
    if open_block:
        raise MarkerError(f"line {open_block.start + 1}: the {open_block.kind} marker '{open_block.name}' "
                          "has no end marker")
    return out


def replace_tables(text, tables):
    """Put tables[NAME] (markdown text) between the markers of table NAME. Returns a Result:
    the names replaced, the page's table markers that `tables` lacks (their blocks stay as they
    are), and the names of `tables` that the page has no marker for."""
    lines = text.split("\n")
    res = Result(text)
    marked = [b for b in blocks(text) if b.kind == "table"]
    for b in reversed(marked):
        if b.name not in tables:
            res.unknown.insert(0, b.name)
            continue
        new = tables[b.name].rstrip("\n").split("\n")
        if lines[b.start + 1:b.end] != new:
            res.changed[b.name] = ("\n".join(lines[b.start + 1:b.end]), "\n".join(new))
        k = b.start  # the block's section: from its heading
        while k > 0 and not lines[k - 1].startswith("#"):
            k -= 1
        res.before[b.name] = "\n".join(lines[max(k - 1, 0):b.start]).strip()
        lines[b.start + 1:b.end] = new
        res.replaced.insert(0, b.name)
    names = {b.name for b in marked}
    res.unused = [n for n in tables if n not in names]
    res.text = "\n".join(lines)
    return res


def cells(line):
    """The cells of a markdown table row (text between the pipes, stripped); None for another line."""
    s = line.strip()
    if not (s.startswith("|") and s.endswith("|")) or len(s) < 2:
        return None
    parts, cur, code = [], "", False
    for ch in s[1:-1]:  # a pipe inside `code` or escaped as \| is cell text
        if ch == "`":
            code = not code
        if ch == "|" and not code and not cur.endswith("\\"):
            parts.append(cur.strip())
            cur = ""
        else:
            cur += ch
    parts.append(cur.strip())
    return parts


def row_key(row_cells):
    """The key of a summary row: its first two cells."""
    return " | ".join(row_cells[:2])


def replace_rows(text, name, rows):
    """Replace cells of the rows of summary block NAME. rows: {row_key: {header: new cell}}.
    Returns a Result: keys replaced, keys of the page's rows that `rows` lacks (kept as they
    are), keys of `rows` not found in the block. MarkerError when the block is missing, its
    table has no header, or a header named in `rows` is not one of the table's."""
    lines = text.split("\n")
    found = [b for b in blocks(text) if b.kind == "summary" and b.name == name]
    if not found:
        raise MarkerError(f"no summary block '{name}'")
    b = found[0]
    res = Result(text)
    header = None
    seen = set()
    for i in range(b.start + 1, b.end):
        c = cells(lines[i])
        if c is None:
            continue
        if header is None:
            header = c
            continue
        if all(re.fullmatch(r":?-+:?", x) for x in c):  # the delimiter row
            continue
        key = row_key(c)
        seen.add(key)
        if key not in rows:
            res.unknown.append(key)
            continue
        for h, value in rows[key].items():
            if h not in header:
                raise MarkerError(f"summary '{name}': no column '{h}' (has: {', '.join(header)})")
            k = header.index(h)
            while len(c) <= k:
                c.append("")
            if c[k] != value:
                res.changed[f"{key}: {h}"] = (c[k], value)
            c[k] = value
        lines[i] = "| " + " | ".join(c) + " |"
        res.replaced.append(key)
    if header is None:
        raise MarkerError(f"summary '{name}': no table between its markers")
    res.unused = [k for k in rows if k not in seen]
    res.text = "\n".join(lines)
    return res


def table_lines(markdown):
    """The lines of the first markdown table in `markdown` (rows that start and end with a pipe)."""
    out, started = [], False
    for line in markdown.split("\n"):
        if cells(line) is not None:
            out.append(line.rstrip())
            started = True
        elif started:
            break
    return "\n".join(out)


def page_minus(s):
    """ASCII minus signs of numbers as the page writes them (U+2212): '-4.1%' -> '−4.1%', not in 1e-12."""
    return re.sub(r"(?<![\w.\-])-(?=\.?\d)", "\u2212", s)
