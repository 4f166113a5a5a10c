#!/usr/bin/env python3
"""Writes the man page sinew.1 from the Markdown of docs/command-line.md and docs/testing.md, so
that the page says what the documentation says.  Understands what those files use: # headings,
paragraphs, - lists (nested by indentation), ``` blocks, | tables, `code`, **bold**, [links](x).
Usage: md2man.py OUT.1 VERSION FILE.md ...   (the first # heading of each file is dropped)"""
import re
import sys


def inline(text):
    text = text.replace("\\", "\\e")
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"`([^`]*)`", lambda m: "\\fB" + m[1].replace("\\e|", "|") + "\\fR", text)
    text = re.sub(r"\*\*([^*]*)\*\*", r"\\fI\1\\fR", text)
    text = text.replace("\\e|", "|")
    return text


def line_start(text):
    """roff treats a line starting with . or ' as a request."""
    return "\\&" + text if text[:1] in (".", "'") else text


def table(rows, out):
    """Each row as a tagged paragraph: first cell the tag, the others the text (with its header)."""
    header = [c.strip() for c in rows[0].strip("|").split("|")]
    for row in rows[2:]:
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", row.strip()[1:-1])]
        out.append(".TP")
        out.append(line_start(inline(cells[0])))
        rest = [inline(c) for c in cells[1:] if c]
        if len(cells) > 2 and cells[2]:
            rest[-1] = "(" + header[2] + ": " + rest[-1] + ")"
        out.append(line_start(" ".join(rest)))


def convert(markdown, out):
    lines = markdown.splitlines()
    i, skipped_title = 0, False
    while i < len(lines):
        line = lines[i]
        if line.startswith("# ") and not skipped_title:
            skipped_title = True
            if len(out) < 12:
                out.append(".SH DESCRIPTION")
        elif line.startswith("## ") or line.startswith("### "):
            title = inline(line.lstrip("#").strip())
            out.append((".SH " if line.startswith("## ") else ".SS ") + '"' + title.upper() * line.startswith("## ")
                       + title * line.startswith("### ") + '"')
        elif line.startswith("```"):
            out.append(".PP\n.nf\n.RS 4")
            i += 1
            while i < len(lines) and not lines[i].startswith("```"):
                out.append(line_start(lines[i].replace("\\", "\\e")))
                i += 1
            out.append(".RE\n.fi")
        elif line.startswith("|"):
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(lines[i])
                i += 1
            table(rows, out)
            continue
        elif re.match(r"^ *- ", line):
            depth = (len(line) - len(line.lstrip())) // 2
            item = [line.strip()[2:]]
            while i + 1 < len(lines) and lines[i + 1].strip() and not re.match(r"^ *- ", lines[i + 1]):
                i += 1
                item.append(lines[i].strip())
            out.append(".RS %d\n.IP \\(bu 2\n" % (2 * depth) + line_start(inline(" ".join(item))) + "\n.RE")
        elif line.strip():
            para = [line.strip()]
            while i + 1 < len(lines) and lines[i + 1].strip() and not re.match(r"^( *- |#|\||```)", lines[i + 1]):
                i += 1
                para.append(lines[i].strip())
            out.append(".PP\n" + line_start(inline(" ".join(para))))
        i += 1


def main():
    target, version, sources = sys.argv[1], sys.argv[2], sys.argv[3:]
    out = ['.TH SINEW 1 "" "sinew %s" "User Commands"' % version, ".SH NAME",
           "sinew \\- PostScript interpreter with skeletal strokes, and a test runner for PostScript",
           ".SH SYNOPSIS", "\\fBsinew\\fR [\\fIoptions\\fR] [\\fIFILE\\fR ...]", ".br",
           "\\fBsinew test\\fR [\\fIoptions\\fR] \\fIFILES\\fR|\\fIDIRS\\fR"]
    for source in sources:
        with open(source, encoding="utf-8") as f:
            convert(f.read(), out)
    out += [".SH FILES", ".TP", "\\fI/usr/share/sinew/harness.ps\\fR",
            "the test harness \\fBsinew test\\fR runs before each test file", ".TP",
            "\\fI/usr/share/sinew/strokes/\\fR",
            "the stroke library; \\fB(strokes/basic.ps) run\\fR finds it from any folder, under SAFER too",
            ".SH SEE ALSO", "\\fBgs\\fR(1); the documentation in \\fI/usr/share/doc/sinew/\\fR"]
    with open(target, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


main()
