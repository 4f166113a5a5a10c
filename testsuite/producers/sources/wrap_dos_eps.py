"""wrap_dos_eps.py EPS TIFF OUT: writes OUT, a DOS-binary EPS file (Adobe TN 5002, section 5):
the 30-byte header (C5D0D3C6, then the offset and length of the PostScript section, of a
Metafile section (none), of a TIFF preview, and a checksum of FFFF, meaning none), the
PostScript of EPS, then the TIFF of TIFF."""
import struct
import sys

eps_path, tiff_path, out_path = sys.argv[1:4]
with open(eps_path, "rb") as f:
    postscript = f.read()
with open(tiff_path, "rb") as f:
    tiff = f.read()
header_size = 30
header = struct.pack("<4sIIIIIIH", b"\xc5\xd0\xd3\xc6", header_size, len(postscript), 0, 0,
                     header_size + len(postscript), len(tiff), 0xFFFF)
with open(out_path, "wb") as f:
    f.write(header + postscript + tiff)
