#!/usr/bin/env python3
"""The web build's UI fonts without their TrueType hinting instructions.

egui's Ubuntu-Light and Hack carry hinting programs (Ubuntu's were made by
ttfautohint) that are most of their size: about 0.17 MB of the 0.32 MB (gzip)
every first visit fetches before the first frame. Without them egui's
rasteriser (skrifa) hints with its automatic hinter, which follows the same
method, so the text looks the same to a reader. Every glyph, the character
map and the layout tables are kept.

Licences: both are Modified Versions.
  - Ubuntu Font Licence 1.0, section 2(c): a Modified Version that is not
    Substantially Changed keeps the original name with "derivative X"
    appended, so the family becomes "Ubuntu Light derivative Texel Lab".
  - Hack (MIT, with the Bitstream Vera licence for Vera's glyphs): a modified
    font must not be named "Bitstream" or "Vera"; "Hack" is neither, so its
    names are kept.
The licence texts stay beside the fonts (assets/fonts/UFL.txt, Hack-Regular.txt).

Called by `cargo xtask assets` on the files it copied from egui:
    ui_fonts_unhinted.py FONT_DIR
Deterministic: the same input gives the same bytes.
"""

import pathlib
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

UBUNTU_NAMES = {
    1: "Ubuntu Light derivative Texel Lab",
    3: "Ubuntu Light derivative Texel Lab: unhinted for Texel Lab",
    4: "Ubuntu Light derivative Texel Lab",
    6: "UbuntuLight-derivative-TexelLab",
    16: "Ubuntu derivative Texel Lab",
    17: "Light",
}
DESCRIPTION = "Ubuntu Light without its hinting instructions, for Texel Lab's web build (UFL 1.0, section 2(c))."


def rename_ubuntu(font):
    name = font["name"]
    for record in name.names:
        if record.nameID in UBUNTU_NAMES:
            record.string = UBUNTU_NAMES[record.nameID]
    for platform, encoding, language in sorted({(r.platformID, r.platEncID, r.langID) for r in name.names}):
        name.setName(DESCRIPTION, 10, platform, encoding, language)


def unhint(path, rename):
    options = subset.Options()
    options.hinting = False
    options.glyph_names = False
    options.name_IDs = ["*"]
    options.name_languages = ["*"]
    options.layout_features = ["*"]
    options.notdef_outline = True
    options.recalc_timestamp = False
    options.drop_tables += ["TTFA", "DSIG"]
    before = path.stat().st_size
    font = subset.load_font(str(path), options)
    glyphs = font.getGlyphOrder()
    subsetter = subset.Subsetter(options)
    subsetter.populate(glyphs=glyphs, unicodes=font.getBestCmap().keys())
    subsetter.subset(font)
    if rename:
        rename_ubuntu(font)
    subset.save_font(font, str(path), options)
    font.close()
    kept = TTFont(str(path))
    if len(kept.getGlyphOrder()) != len(glyphs) or "fpgm" in kept or "prep" in kept:
        sys.exit(f"ui_fonts_unhinted: {path.name} lost glyphs or kept its hinting")
    print(f"ui_fonts_unhinted: {path.name}: {before} -> {path.stat().st_size} bytes, {len(glyphs)} glyphs", flush=True)


def main():
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "assets/fonts")
    unhint(folder / "Ubuntu-Light.ttf", rename=True)
    unhint(folder / "Hack-Regular.ttf", rename=False)


if __name__ == "__main__":
    main()
