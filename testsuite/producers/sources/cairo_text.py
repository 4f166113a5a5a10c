"""cairo's PostScript: text in several fonts and sizes, accents and Greek, a gradient.

Usage: /usr/bin/python3 cairo_text.py OUTPUT.ps
"""
import sys

import cairo

WIDTH, HEIGHT = 595, 842
LINES = [
    ("DejaVu Serif", cairo.FONT_SLANT_NORMAL, cairo.FONT_WEIGHT_NORMAL, 28, "Heading in DejaVu Serif"),
    ("DejaVu Sans", cairo.FONT_SLANT_NORMAL, cairo.FONT_WEIGHT_BOLD, 18, "Bold sans: café, naïve, Übersetzung"),
    ("DejaVu Sans", cairo.FONT_SLANT_ITALIC, cairo.FONT_WEIGHT_NORMAL, 14, "Italic: façade, señor, Straße"),
    ("DejaVu Sans Mono", cairo.FONT_SLANT_NORMAL, cairo.FONT_WEIGHT_NORMAL, 12, "Mono: for (i = 0; i < n; ++i)"),
    ("DejaVu Serif", cairo.FONT_SLANT_NORMAL, cairo.FONT_WEIGHT_NORMAL, 16, "Greek: αβγδε ΔΣΩ — λόγος"),
    ("DejaVu Sans", cairo.FONT_SLANT_NORMAL, cairo.FONT_WEIGHT_NORMAL, 9, "Nine point body text, a long line of it."),
]


def main(path):
    surface = cairo.PSSurface(path, WIDTH, HEIGHT)
    context = cairo.Context(surface)
    y = 80
    for family, slant, weight, size, text in LINES:
        context.select_font_face(family, slant, weight)
        context.set_font_size(size)
        context.move_to(60, y)
        context.show_text(text)
        y += size * 2
    gradient = cairo.LinearGradient(60, 0, 535, 0)
    gradient.add_color_stop_rgb(0, 0.1, 0.3, 0.8)
    gradient.add_color_stop_rgb(1, 0.9, 0.6, 0.1)
    context.rectangle(60, y, 475, 60)
    context.set_source(gradient)
    context.fill()
    context.show_page()
    context.select_font_face("DejaVu Sans")
    context.set_font_size(20)
    context.set_source_rgb(0, 0, 0)
    context.move_to(60, 100)
    context.show_text("Second page: ÀÉÎÕÜ àéîõü")
    surface.finish()


if __name__ == "__main__":
    main(sys.argv[1])
