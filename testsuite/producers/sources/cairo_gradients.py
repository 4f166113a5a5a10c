#!/usr/bin/python3
"""cairo_gradients.py ps|pdf OUTPUT: a page of cairo gradients. As level-3 PostScript (ps): linear
and radial gradients with several stops, extended and repeated, filling shapes and text. As PDF
(pdf, for poppler's pdftocairo -ps and pdftops -level3): the same, and mesh gradients (Coons
patches; cairo writes ShadingType 6 or 7)."""
import sys

import cairo


def linear(ctx):
    g = cairo.LinearGradient(40, 40, 260, 200)
    g.add_color_stop_rgb(0, 0.9, 0.1, 0.1)
    g.add_color_stop_rgb(0.5, 1, 0.9, 0.2)
    g.add_color_stop_rgb(1, 0.1, 0.3, 0.9)
    ctx.rectangle(40, 40, 220, 160)
    ctx.set_source(g)
    ctx.fill()
    g = cairo.LinearGradient(300, 0, 340, 0)
    g.add_color_stop_rgb(0, 0.2, 0.6, 0.2)
    g.add_color_stop_rgb(1, 0.9, 0.9, 0.9)
    g.set_extend(cairo.EXTEND_REFLECT)
    ctx.rectangle(300, 40, 260, 160)
    ctx.set_source(g)
    ctx.fill()


def radial(ctx):
    g = cairo.RadialGradient(150, 330, 10, 160, 320, 100)
    g.add_color_stop_rgb(0, 1, 1, 1)
    g.add_color_stop_rgb(0.6, 0.3, 0.5, 0.9)
    g.add_color_stop_rgb(1, 0.1, 0.1, 0.3)
    ctx.arc(160, 320, 100, 0, 6.2832)
    ctx.set_source(g)
    ctx.fill()
    g = cairo.RadialGradient(430, 320, 0, 430, 320, 40)
    g.add_color_stop_rgb(0, 0.9, 0.4, 0.1)
    g.add_color_stop_rgb(1, 0.2, 0.1, 0.5)
    g.set_extend(cairo.EXTEND_PAD)
    ctx.rectangle(320, 220, 220, 200)
    ctx.set_source(g)
    ctx.fill()
    ctx.select_font_face("DejaVu Sans", cairo.FONT_SLANT_NORMAL, cairo.FONT_WEIGHT_BOLD)
    ctx.set_font_size(54)
    g = cairo.LinearGradient(40, 460, 540, 520)
    g.add_color_stop_rgb(0, 0.1, 0.2, 0.7)
    g.add_color_stop_rgb(1, 0.8, 0.1, 0.3)
    ctx.set_source(g)
    ctx.move_to(40, 510)
    ctx.show_text("Gradient text")


def meshes(ctx):
    m = cairo.MeshPattern()
    m.begin_patch()
    m.move_to(60, 560)
    m.curve_to(120, 530, 180, 590, 260, 560)
    m.line_to(250, 760)
    m.curve_to(180, 730, 120, 790, 50, 760)
    m.set_corner_color_rgb(0, 1, 0, 0)
    m.set_corner_color_rgb(1, 0, 1, 0)
    m.set_corner_color_rgb(2, 0, 0, 1)
    m.set_corner_color_rgb(3, 1, 1, 0)
    m.end_patch()
    m.begin_patch()
    m.move_to(320, 560)
    m.line_to(540, 560)
    m.line_to(540, 760)
    m.line_to(320, 760)
    m.set_control_point(0, 380, 620)
    m.set_control_point(2, 480, 700)
    m.set_corner_color_rgb(0, 0.2, 0.2, 0.8)
    m.set_corner_color_rgb(1, 0.9, 0.9, 0.9)
    m.set_corner_color_rgb(2, 0.8, 0.2, 0.2)
    m.set_corner_color_rgb(3, 0.2, 0.8, 0.2)
    m.end_patch()
    ctx.set_source(m)
    ctx.paint()


def main():
    kind, output = sys.argv[1], sys.argv[2]
    if kind == "ps":
        surface = cairo.PSSurface(output, 595, 842)
        surface.restrict_to_level(cairo.PS_LEVEL_3)
    else:
        surface = cairo.PDFSurface(output, 595, 842)
    ctx = cairo.Context(surface)
    linear(ctx)
    radial(ctx)
    if kind == "pdf":
        meshes(ctx)
    ctx.show_page()
    surface.finish()


main()
