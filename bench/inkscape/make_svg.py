#!/usr/bin/env python3
"""Writes the skeletal benchmark's work as Inkscape SVG: the 50,000-vertex wavy band of
skeletal_bench.cpp as the pattern of a Pattern Along Path effect (single, stretched) on the same
cubic. With --plain, the same file without the effect (the cubic only), to subtract start-up,
parsing and export costs."""
import math
import sys

VERTICES = 50_000
half = VERTICES // 2
top = [(1000.0 * i / (half - 1), 8 + 2 * math.sin(1000.0 * i / (half - 1) * 0.7)) for i in range(half)]
bottom = [(1000.0 * i / (half - 1), -8 - 2 * math.cos(1000.0 * i / (half - 1) * 0.5))
          for i in reversed(range(half))]
pattern = "M " + " L ".join(f"{x:.4f},{y:.4f}" for x, y in top + bottom) + " Z"
skeleton = "M 100,540 C 600,1060 1300,20 1820,540"
plain = "--plain" in sys.argv

effect = "" if plain else f'''<defs><inkscape:path-effect effect="skeletal" id="pap" is_visible="true"
 pattern="{pattern}" copytype="single_stretched" prop_scale="3" scale_y_rel="false"
 spacing="0" normal_offset="0" tang_offset="0" prop_units="false" vertical_pattern="false"
 fuse_tolerance="0"/></defs>'''
link = "" if plain else f'inkscape:path-effect="#pap" inkscape:original-d="{skeleton}"'
print(f'''<svg xmlns="http://www.w3.org/2000/svg"
 xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
 width="1920" height="1080" viewBox="0 0 1920 1080">
{effect}
<path style="fill:#334d99;stroke:none" {link} d="{skeleton}"/>
</svg>''')
