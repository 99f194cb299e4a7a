#!/usr/bin/python3
"""Checks that the documentation names only things that exist.

Reads README.md and every page under docs/ and reports, as
"file:line: kind: message", each

  case       a case id that is not a built-in case (testcases/ID.yaml): the
             first word after `tetherbench check|run|validate|converge|show`,
             the value of `case=ID`, and backticked ids in the first column
             of a table whose first header cell is "id" (docs/cases.md);
             an id is a word like [a-z0-9]+(-[a-z0-9.]+)+, a file name
             (ending .yaml, .yml, .csv or .json) is not one;
  link       a relative Markdown link whose file does not exist, or whose
             #anchor is not a heading of the page it points to (GitHub's
             anchors: lower case, punctuation dropped, spaces to '-');
  path       a repository path cited in the text (simulator/run.c,
             tests/fuzz/run-fuzzers, testcases/X.yaml, docs/) that does not
             exist; paths start with one of the repository's top-level
             directories; a component written in capitals (ID, NAME, FILE)
             is a placeholder, not a file;
  file       a backticked file name without a directory (`run.c`,
             `tb_verify.h`) that is nowhere in the repository (NAME.in, the
             template CMake configures it from, counts);
  encoding   a page that is not UTF-8 text.

Links are not looked for inside code blocks or code spans; commands and
paths are (they are what a reader copies). Only the standard library is used.

usage: check_docs.py [--root DIR]    exit 0: nothing found; 1: findings; 2: usage
       check_docs.py --self-test     the checker's own test: small pages with
                                     one defect of each kind must be reported,
                                     correct ones must not
"""
import os
import re
import sys
import tempfile

ID_RE = re.compile(r"[a-z0-9]+(?:-[a-z0-9.]+)+")
FILE_SUFFIXES = (".yaml", ".yml", ".csv", ".json")
COMMAND_RE = re.compile(r"\btetherbench\s+(?:check|run|validate|converge|show)\s+([^\s`'\")\]|]+)")
CASE_ARG_RE = re.compile(r"(?<![\w-])case=([^\s`'\")\]|,]+)")
LINK_RE = re.compile(r"!?\[((?:[^\[\]]|\[[^\]]*\])*)\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
FENCE_RE = re.compile(r"^\s*(```|~~~)")
HEADING_RE = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
# A backticked bare file name of a kind the repository holds.
BARE_FILE_RE = re.compile(r"`([A-Za-z0-9_][A-Za-z0-9_.+-]*\.(?:c|h|cmake|py|sh))`")
# Directories never walked for file names (build trees, git's own).
SKIP_DIRS = {".git"}
# All-capital names that are real files, not placeholders.
REAL_CAPITALS = {"README", "LICENSE", "COPYING", "CHANGELOG", "NEWS", "AUTHORS", "CMakeLists"}


def rel(root, path):
    return os.path.relpath(path, root)


def pages(root):
    """README.md and docs/**/*.md, sorted."""
    out = []
    readme = os.path.join(root, "README.md")
    if os.path.isfile(readme):
        out.append(readme)
    docs = os.path.join(root, "docs")
    for d, subdirs, files in os.walk(docs):
        subdirs.sort()
        for f in sorted(files):
            if f.endswith(".md"):
                out.append(os.path.join(d, f))
    return out


def top_dirs(root):
    """The repository's top-level source directories (not build trees)."""
    names = []
    for n in sorted(os.listdir(root)):
        if n.startswith(".") or n.startswith("build") or not os.path.isdir(os.path.join(root, n)):
            continue
        names.append(n)
    return names


def file_names(root):
    """Every file name in the repository outside build trees."""
    names = set()
    for d, subdirs, files in os.walk(root):
        subdirs[:] = [s for s in subdirs if s not in SKIP_DIRS and not (d == root and s.startswith("build"))]
        names.update(files)
    return names


def case_ids(root):
    d = os.path.join(root, "testcases")
    if not os.path.isdir(d):
        return set()
    return {f[:-5] for f in os.listdir(d) if f.endswith(".yaml")}


def slug(text):
    """GitHub's anchor for a heading's text."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)  # links: their text
    text = text.replace("`", "").replace("*", "")
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors_of(path, cache):
    if path not in cache:
        found = set()
        counts = {}
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                lines = f.read().split("\n")
        except OSError:
            lines = []
        in_code = False
        for line in lines:
            if FENCE_RE.match(line):
                in_code = not in_code
                continue
            m = None if in_code else HEADING_RE.match(line)
            if m:
                s = slug(m.group(2))
                k = counts.get(s, 0)
                counts[s] = k + 1
                found.add(s if k == 0 else "%s-%d" % (s, k))
        cache[path] = found
    return cache[path]


def line_of(text, offset):
    return text.count("\n", 0, offset) + 1


def is_case_id(word):
    return bool(ID_RE.fullmatch(word)) and not word.endswith(FILE_SUFFIXES)


def strip_code_spans(line):
    """The line with `code spans` blanked (same length, so columns stay)."""
    return re.sub(r"`[^`]*`", lambda m: " " * len(m.group(0)), line)


def check_page(root, path, ids, tops, names, anchor_cache):
    """Findings (line, kind, message) of one page."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except UnicodeDecodeError as e:
        return [(1, "encoding", "not UTF-8 text (%s)" % e.reason)]
    lines = text.split("\n")
    found = []

    # -- case ids after commands and in case=ID (code included)
    for m in COMMAND_RE.finditer(text):
        word = m.group(1).rstrip(".,;:")
        if word.startswith("-") or not is_case_id(word):
            continue
        if word not in ids:
            found.append((line_of(text, m.start(1)), "case",
                          "'%s' is not a built-in case (no testcases/%s.yaml)" % (word, word)))
    for m in CASE_ARG_RE.finditer(text):
        word = m.group(1).rstrip(".,;:")
        if is_case_id(word) and word not in ids:
            found.append((line_of(text, m.start(1)), "case",
                          "case=%s: not a built-in case (no testcases/%s.yaml)" % (word, word)))

    # -- tables whose first column is "id"; links (outside code)
    in_code = False
    table_first = None  # the first header cell of the table we are in, or None
    header_row = False
    for n, line in enumerate(lines, 1):
        if FENCE_RE.match(line):
            in_code = not in_code
            table_first = None
            continue
        if in_code:
            continue
        stripped = line.strip()
        if stripped.startswith("|"):
            cells = [c.strip() for c in stripped.strip("|").split("|")]
            if table_first is None:
                table_first = cells[0].strip("`* ").lower() if cells else ""
                header_row = True
            elif header_row and set(stripped) <= set("|-: "):
                header_row = False  # the delimiter row
            elif table_first == "id" and cells:
                for word in re.findall(r"`([^`]+)`", cells[0]):
                    if is_case_id(word) and word not in ids:
                        found.append((n, "case", "'%s' in the id column is not a built-in case "
                                      "(no testcases/%s.yaml)" % (word, word)))
        else:
            table_first = None
        for m in LINK_RE.finditer(strip_code_spans(line)):
            target = m.group(2)
            if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target):  # http:, mailto:, ...
                continue
            file_part, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(dest):
                found.append((n, "link", "'%s': no such file (%s)" % (target, rel(root, dest))))
                continue
            if anchor and dest.endswith(".md") and os.path.isfile(dest):
                if anchor not in anchors_of(dest, anchor_cache):
                    found.append((n, "link", "'%s': %s has no heading with the anchor '#%s'"
                                  % (target, rel(root, dest), anchor)))

    # -- repository paths (code included, link targets excluded)
    if tops:
        path_re = re.compile(r"(?<![\w./$~-])((?:%s)/[A-Za-z0-9_.+\-/]*)" % "|".join(map(re.escape, tops)))
        for n, line in enumerate(lines, 1):
            scan = LINK_RE.sub(lambda m: "[" + m.group(1) + "]", line)
            for m in path_re.finditer(scan):
                p = m.group(1).rstrip(".,;:-")
                after = scan[m.end():m.end() + 1]
                if after in ("*", "{", "<", "$"):
                    continue  # a pattern, not a path
                if os.path.exists(os.path.join(root, p)):
                    continue
                parts = [os.path.splitext(c)[0] for c in p.split("/") if c]
                if any(re.fullmatch(r"[A-Z][A-Z0-9_]*", c) and c not in REAL_CAPITALS for c in parts):
                    continue  # testcases/ID.yaml, docs/analytic/NAME.md
                found.append((n, "path", "'%s' is not in the repository" % p))
            for m in BARE_FILE_RE.finditer(line):
                name = m.group(1)
                if name not in names and name + ".in" not in names:
                    found.append((n, "file", "'%s' is nowhere in the repository" % name))
    return sorted(set(found))


def run(root):
    ids = case_ids(root)
    tops = top_dirs(root)
    names = file_names(root)
    cache = {}
    findings = []
    for page in pages(root):
        for line, kind, message in check_page(root, page, ids, tops, names, cache):
            findings.append("%s:%d: %s: %s" % (rel(root, page), line, kind, message))
    return findings


# ---- the self-test ----

SELF_TEST_FILES = {
    "testcases/good-case.yaml": "id: good-case\n",
    "testcases/other-case.yaml": "id: other-case\n",
    "simulator/run.c": "",
    "cmake/tb_version.h.in": "",
    "tests/fuzz/run-fuzzers": "",
    "README.md": (
        "# Title\n"                                                # 1
        "See [the guide](docs/guide.md) and [gone](docs/gone.md).\n"  # 2: link
        "```sh\n"                                                 # 3
        "tetherbench check good-case\n"                           # 4
        "tetherbench validate missing-case out.csv\n"             # 5: case
        "tests/fuzz/run-fuzzers build-fuzz 60\n"                  # 6
        "```\n"                                                   # 7
    ),
    "docs/guide.md": (
        "# Guide\n"                                               # 1
        "## Case files\n"                                         # 2
        "Run `tetherbench check\nother-case` or `tetherbench show no-such-case --json`.\n"  # 3-4: case (4)
        "`tetherbench run my-case.yaml -o -` and `tetherbench check --json` are fine.\n"    # 5
        "tetherbench analytic bead-model-modes case=good-case, case=bad-case, case=CASE\n"  # 6: case
        "| id | system |\n"                                       # 7
        "|---|---|\n"                                             # 8
        "| `good-case` | fine |\n"                                # 9
        "| `gone-case` | not a case |\n"                          # 10: case
        "\n"                                                      # 11
        "| measure | reads |\n"                                   # 12
        "|---|---|\n"                                             # 13
        "| `max-deviation` | a measure, not a case |\n"           # 14
        "\n"                                                      # 15
        "[here](#case-files), [there](other.md#a-heading), [not](other.md#no-heading).\n"  # 16: link
        "[up](../README.md), [code](../simulator/run.c), [dir](../simulator/).\n"          # 17
        "`[not a link](nowhere.md)`\n"                            # 18
        "```\n"                                                   # 19
        "[in a block](nowhere.md)\n"                              # 20
        "```\n"                                                   # 21
        "Read simulator/run.c and `simulator/gone.c`; testcases/ID.yaml is a placeholder.\n"  # 22: path
        "The cases are testcases/*.yaml; build/simulator/x is a build output.\n"            # 23
        "`run.c`, `tb_version.h` (configured) and `nowhere.h`.\n"  # 24: file
        "[web](https://example.org/x.md)\n"                       # 25
    ),
    "docs/other.md": "# Other\n## A heading\nSee [the guide](guide.md#case-files).\n",
    "docs/latin1.md": b"# Caf\xe9\n",                         # 1: encoding
}

SELF_TEST_EXPECTED = [
    ("README.md", 2, "link"),
    ("README.md", 5, "case"),
    ("docs/guide.md", 4, "case"),
    ("docs/guide.md", 6, "case"),
    ("docs/guide.md", 10, "case"),
    ("docs/guide.md", 16, "link"),
    ("docs/guide.md", 22, "path"),
    ("docs/guide.md", 24, "file"),
    ("docs/latin1.md", 1, "encoding"),
]


def self_test():
    with tempfile.TemporaryDirectory(prefix="check_docs.") as root:
        for name, content in SELF_TEST_FILES.items():
            path = os.path.join(root, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            if isinstance(content, bytes):
                with open(path, "wb") as f:
                    f.write(content)
            else:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(content)
        findings = run(root)
    got = []
    for f in findings:
        m = re.match(r"^(.*?):(\d+): (\w+): ", f)
        got.append((m.group(1), int(m.group(2)), m.group(3)) if m else (f, 0, "?"))
    ok = sorted(got) == sorted(SELF_TEST_EXPECTED)
    for f in findings:
        print("  found: " + f)
    if not ok:
        missing = sorted(set(SELF_TEST_EXPECTED) - set(got))
        extra = sorted(set(got) - set(SELF_TEST_EXPECTED))
        for m in missing:
            print("self-test: not reported: %s:%d: %s" % m, file=sys.stderr)
        for e in extra:
            print("self-test: reported wrongly: %s:%d: %s" % e, file=sys.stderr)
        return 1
    print("self-test: %d defects reported, no false reports" % len(SELF_TEST_EXPECTED))
    return 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    if len(argv) == 2 and argv[0] == "--root":
        root = argv[1]
    elif argv:
        print("usage: check_docs.py [--root DIR] | --self-test", file=sys.stderr)
        return 2
    if not os.path.isdir(os.path.join(root, "docs")):
        print("check_docs.py: %s has no docs/" % root, file=sys.stderr)
        return 2
    findings = run(root)
    for f in findings:
        print(f)
    n = len(pages(root))
    if findings:
        print("check_docs.py: %d finding%s in %d pages" % (len(findings), "" if len(findings) == 1 else "s", n),
              file=sys.stderr)
        return 1
    print("check_docs.py: %d pages, every case id, link and path exists" % n)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
