#!/usr/bin/python3
"""Makes the small font programs of sinew's Type 42 and CFF tests from fonts installed on the system
(fonts-dejavu-core, tex-gyre), with the producers people use: matplotlib writes the Type 42 font
(ps.fonttype 42); fontTools subsets the CFF, which is wrapped as a FontSet resource the way
Adobe's Technical Note 5176 describes (FontSetInit ProcSet, StartData with the binary CFF).
The incremental Type 42 variant (GlyphDirectory, no glyf/loca in sfnts) is made from the same
subset. It also writes the render goldens that show these fonts (testsuite/render/golden/
type42_text.ps, cff_text.ps, with the fonts inline as golden pages are self-contained) and a
page that cairo writes itself (cairo_type42.ps). Run from anywhere:
  /usr/bin/python3 testsuite/fonts/make_test_fonts.py
"""
import io
import os
import re
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TEXT = "Type 42 Hého sphinx quartz: αβγ 0123456789"
DEJAVU = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
BONUM = "/usr/share/texmf/fonts/opentype/public/tex-gyre/texgyrebonum-regular.otf"


def matplotlib_type42():
    """The font resource of a matplotlib PostScript file with ps.fonttype 42."""
    import matplotlib
    matplotlib.use("ps")
    matplotlib.rcParams["ps.fonttype"] = 42
    matplotlib.rcParams["font.family"] = "DejaVu Sans"
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(3, 1))
    fig.text(0.05, 0.5, TEXT, fontsize=12)
    out = io.BytesIO()
    fig.savefig(out, format="ps")
    ps = out.getvalue().decode("latin-1")
    start = ps.index("%!PS-TrueTypeFont") if "%!PS-TrueTypeFont" in ps else ps.index("%%BeginResource: font")
    # The font ends with its definefont.
    end = ps.index("definefont", start)
    end = ps.index("\n", end) + 1
    return ps[start:end]


def sfnt_tables(data):
    count = struct.unpack(">H", data[4:6])[0]
    tables = {}
    for i in range(count):
        tag, _, offset, length = struct.unpack(">4sIII", data[12 + 16 * i: 28 + 16 * i])
        tables[tag.decode()] = data[offset: offset + length]
    return struct.unpack(">I", data[:4])[0], tables


def write_sfnt(version, tables):
    tags = sorted(tables)
    out = bytearray(struct.pack(">IHHHH", version, len(tags), 0, 0, 0))
    offset = 12 + 16 * len(tags)
    body = bytearray()
    for tag in tags:
        out += struct.pack(">4sIII", tag.encode(), 0, offset + len(body), len(tables[tag]))
        body += tables[tag] + b"\0" * (-len(tables[tag]) % 4)
    return bytes(out + body)


def hex_strings(data, chunk=4000):
    """<...> strings of even length, split anywhere inside a table as fonts are often split."""
    lines = []
    for i in range(0, len(data), chunk):
        piece = data[i:i + chunk].hex()
        lines.append("<" + "\n".join(piece[j:j + 72] for j in range(0, len(piece), 72)) + ">")
    return lines


def incremental_variant(type42_resource):
    """The same font with glyf and loca moved into a GlyphDirectory array."""
    hexdata = re.search(r"/sfnts\s*\[(.*?)\]\s*def", type42_resource, re.S).group(1)
    strings = re.findall(r"<([0-9A-Fa-f\s]*)>", hexdata)
    data = b"".join(bytes.fromhex(re.sub(r"\s", "", s))[: len(bytes.fromhex(re.sub(r"\s", "", s))) & ~1] for s in strings)
    version, tables = sfnt_tables(data)
    long_loca = struct.unpack(">h", tables["head"][50:52])[0] == 1
    loca = tables.pop("loca")
    glyf = tables.pop("glyf")
    if long_loca:
        offsets = struct.unpack(">%dI" % (len(loca) // 4), loca)
    else:
        offsets = [2 * o for o in struct.unpack(">%dH" % (len(loca) // 2), loca)]
    glyphs = [glyf[offsets[i]:offsets[i + 1]] for i in range(len(offsets) - 1)]
    entries = "\n".join("<%s>" % g.hex() if g else "null" for g in glyphs)
    sfnts = "/sfnts [\n" + "\n".join(hex_strings(write_sfnt(version, tables))) + "\n] def\n"
    resource = re.sub(r"/sfnts\s*\[.*?\]\s*def", lambda _: sfnts + "/GlyphDirectory [\n" + entries + "\n] def", type42_resource, flags=re.S)
    return resource.replace("/DejaVuSans", "/DejaVuSans-Incremental")


def cff_fontset():
    from fontTools import subset
    from fontTools.ttLib import TTFont
    font = TTFont(BONUM)
    options = subset.Options()
    options.notdef_outline = True
    subsetter = subset.Subsetter(options)
    subsetter.populate(text="CFF Bonum héllo sphinx quartz 0123456789")
    subsetter.subset(font)
    out = io.BytesIO()
    font["CFF "].cff.compile(out, font)
    cff = out.getvalue()
    name = font["CFF "].cff.fontNames[0]
    return ("%%!PS-Adobe-3.0 Resource-FontSet\n%%%%BeginResource: FontSet (%s)\n"
            "/FontSetInit /ProcSet findresource begin\n%%%%BeginData: %d Binary Bytes\n"
            "/%s %d StartData " % (name, len(cff), name, len(cff))).encode() + cff + \
        b"\n%%EndData\n%%EndResource\n", name


TYPE42_PAGE = """
/DejaVuSans findfont 14 scalefont setfont
10 120 moveto (Type 42 sphinx quartz) show
/DejaVuSans-Incremental findfont 14 scalefont setfont
10 95 moveto (Type 42 sphinx quartz) show
10 70 moveto /H glyphshow /eacute glyphshow /alpha glyphshow /beta glyphshow /gamma glyphshow
/DejaVuSans findfont [9 0 3 9 0 0] makefont setfont
10 45 moveto (0123456789 slanted) show
/DejaVuSans findfont 7 scalefont setfont
10 25 moveto (tiny Type 42 text: sphinx quartz) show
/DejaVuSans findfont 40 scalefont setfont
160 80 moveto 30 rotate (Hy) show
showpage
"""

CFF_PAGE = """
/TeXGyreBonum-Regular findfont 20 scalefont setfont
10 100 moveto (CFF Bonum hello) show
/TeXGyreBonum-Regular findfont 11 scalefont setfont
10 60 moveto (sphinx quartz 0123456789) show
/TeXGyreBonum-Regular findfont [12 0 4 12 0 0] makefont setfont
10 30 moveto (slanted quartz) show
showpage
"""


def cairo_page():
    import cairo
    out = io.BytesIO()
    surface = cairo.PSSurface(out, 216, 108)
    context = cairo.Context(surface)
    context.select_font_face("DejaVu Sans")
    context.set_font_size(20)
    context.move_to(10, 40)
    context.show_text("Cairo Type 42 é")
    context.set_font_size(12)
    context.move_to(10, 80)
    context.show_text("ΑΒΓ small text")
    surface.finish()
    return out.getvalue()


def main():
    type42 = matplotlib_type42()
    with open(os.path.join(HERE, "dejavu-sans-type42.ps"), "w", encoding="latin-1") as f:
        f.write(type42)
    with open(os.path.join(HERE, "dejavu-sans-glyphdirectory.ps"), "w", encoding="latin-1") as f:
        f.write(incremental_variant(type42))
    data, name = cff_fontset()
    with open(os.path.join(HERE, "bonum-cff-fontset.ps"), "wb") as f:
        f.write(data)
    golden = os.path.join(HERE, "..", "render", "golden")
    with open(os.path.join(golden, "type42_text.ps"), "w", encoding="latin-1") as f:
        f.write("%!PS\n% Made by testsuite/fonts/make_test_fonts.py: Type 42 fonts written by matplotlib.\n")
        f.write(type42 + incremental_variant(type42) + TYPE42_PAGE)
    with open(os.path.join(golden, "cff_text.ps"), "wb") as f:
        f.write(b"%!PS\n% Made by testsuite/fonts/make_test_fonts.py: a CFF FontSet.\n" + data + CFF_PAGE.encode())
    with open(os.path.join(golden, "cairo_type42.ps"), "wb") as f:
        f.write(cairo_page())


if __name__ == "__main__":
    sys.exit(main())
