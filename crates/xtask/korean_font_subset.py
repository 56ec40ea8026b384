#!/usr/bin/env python3
"""The Korean UI font, "Texel Hangul": a subset of NanumGothic (SIL OFL 1.1)
with what the Korean UI can show, and nothing else. Called by `cargo xtask
korean-font` (and `cargo xtask assets`); see crates/xtask/src/korean_font.rs.

What the subset keeps:
  - ASCII printable, Latin-1 punctuation and symbols, General Punctuation
    U+2010-U+2027 and a few more, the arrows and maths signs the UI uses,
    basic Greek (theta, phi, ...), CJK brackets;
  - Hangul Compatibility Jamo U+3131-U+318E;
  - the 2,350 Hangul syllables of KS X 1001 (the EUC-KR rows 0xB0-0xC8),
    which are also written to --ks-list for texel-app's font test;
  - every non-ASCII character of the Korean catalogue sources given with
    --catalogue (a missing source is skipped, with a note).

With --ui-output it also writes "TexelHangul-UI.ttf": the same font cut to
BASE and the catalogues' characters (no other syllables), which is all the
Korean UI shows: the web build fetches it before a Korean first frame and the
full subset after it (for text a user brings: file names, paths).

egui maps characters to glyphs one by one (no shaping), so precomposed
syllables are all the Korean text needs; the default layout features are
kept and hinting is dropped (egui does not hint).

The subset is a Modified Version under the OFL, and OFL section 3 forbids it
the Reserved Font Names (Nanum, Naver Nanum, NanumGothic, ...): the name
table is rewritten to "Texel Hangul" (see rename()), keeping the copyright,
trademark and licence records, and the script fails if any other record
still names Nanum.

Deterministic: the same font and catalogues give the same bytes.
"""

import argparse
import os
import re
import sys


def ks_x_1001_hangul():
    """The 2,350 Hangul syllables of KS X 1001, in code (and Unicode) order."""
    syllables = []
    for hi in range(0xB0, 0xC8 + 1):
        for lo in range(0xA1, 0xFE + 1):
            syllables.append(bytes([hi, lo]).decode("euc-kr"))
    assert len(syllables) == 2350, len(syllables)
    assert all(0xAC00 <= ord(s) <= 0xD7A3 for s in syllables)
    return "".join(syllables)


def ranges(*pairs):
    return "".join(chr(c) for lo, hi in pairs for c in range(lo, hi + 1))


# Everything but the syllables and the catalogues' own characters.
BASE = (
    ranges(
        (0x0020, 0x007E),  # ASCII printable
        (0x00A0, 0x00BF),  # Latin-1 punctuation and symbols (° · ± ² ¹ ³ µ ...)
        (0x2010, 0x2027),  # General Punctuation: dashes, quotes, bullets, ellipsis
        (0x2030, 0x2033),  # per mille, primes
        (0x0391, 0x03A9),  # Greek capitals
        (0x03B1, 0x03C9),  # Greek small letters (θ φ λ μ π σ ...)
        (0x2190, 0x2195),  # ← ↑ → ↓ ↔ ↕
        (0x3000, 0x3003),  # ideographic space, 、 。 〃
        (0x3008, 0x3011),  # 〈 〉 《 》 「 」 『 』 【 】
        (0x3131, 0x318E),  # Hangul Compatibility Jamo
    )
    + "×÷−∓√∞∑∏∫∂∆∇≈≠≡≤≥∈∙⋅⇐⇒⇔′″˚※"
)


# The subset's names (OFL section 3: no Reserved Font Name in a Modified Version).
FAMILY = "Texel Hangul"
SUBFAMILY = "Regular"
FULL_NAME = "Texel Hangul Regular"
POSTSCRIPT_NAME = "TexelHangul-Regular"
UNIQUE_ID = "Texel Hangul Regular (subset of a Naver font, OFL 1.1)"
DESCRIPTION = (
    "Texel Hangul is a subset of NanumGothic by Naver (NHN Corporation), designed by "
    "Sandoll Communications, with only the characters Texel Lab's Korean UI shows. It is a "
    "Modified Version under the SIL Open Font License 1.1 and, as section 3 of the licence "
    "requires, renamed: it uses none of the Reserved Font Names."
)

# Name IDs rewritten in every record (all platforms, encodings and languages):
# family, unique ID, full name, PostScript name, typographic family and
# subfamily, WWS family and subfamily.
NEW_NAMES = {
    1: FAMILY,
    3: UNIQUE_ID,
    4: FULL_NAME,
    6: POSTSCRIPT_NAME,
    16: FAMILY,
    17: SUBFAMILY,
    21: FAMILY,
    22: SUBFAMILY,
}
# Name IDs dropped: the PostScript CID findfont name and the variations
# PostScript name prefix, both built from the old name.
DROPPED_NAMES = {20, 25}
# Records that may still say "Nanum": copyright, trademark, the description
# (which credits the original) and the licence.
ATTRIBUTION_NAMES = {0, 7, 10, 13, 14}
RESERVED = re.compile(r"nanum|나눔", re.IGNORECASE)


def rename(font):
    """Gives `font` the Texel Hangul names; fails if a Reserved Font Name is left."""
    name = font["name"]
    name.names = [r for r in name.names if r.nameID not in DROPPED_NAMES]
    for record in name.names:
        if record.nameID in NEW_NAMES:
            record.string = NEW_NAMES[record.nameID]
    # Windows English records of the names every font needs, and the description
    # beside each (platform, encoding, language) that has names.
    for name_id in (1, 2, 3, 4, 6):
        if name.getName(name_id, 3, 1, 0x409) is None:
            name.setName(SUBFAMILY if name_id == 2 else NEW_NAMES[name_id], name_id, 3, 1, 0x409)
    for platform, encoding, language in sorted({(r.platformID, r.platEncID, r.langID) for r in name.names}):
        name.setName(DESCRIPTION, 10, platform, encoding, language)
    left = [
        f"name ID {r.nameID} ({r.platformID}, {r.platEncID}, 0x{r.langID:X}): {r.toUnicode()!r}"
        for r in name.names
        if r.nameID not in ATTRIBUTION_NAMES and RESERVED.search(r.toUnicode())
    ]
    if left:
        sys.exit("korean_font_subset: a Reserved Font Name is left in the name table:\n  " + "\n  ".join(left))


def catalogue_characters(paths):
    """Every non-ASCII character in the sources that exist."""
    found = set()
    for path in paths:
        if not os.path.exists(path):
            print(f"korean_font_subset: {path} does not exist yet; skipped", flush=True)
            continue
        with open(path, encoding="utf-8") as source:
            text = source.read()
        chars = {c for c in text if ord(c) > 0x7E}
        print(f"korean_font_subset: {path}: {len(chars)} distinct non-ASCII characters", flush=True)
        found |= chars
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--font", required=True, help="NanumGothic.ttf")
    parser.add_argument("--output", required=True, help="the subset to write (TexelHangul.ttf)")
    parser.add_argument("--ks-list", required=True, help="where to write the 2,350 KS X 1001 syllables (one line)")
    parser.add_argument("--catalogue", action="append", default=[], help="a Korean catalogue source (repeatable)")
    parser.add_argument(
        "--ui-output",
        help="also write the first frame's subset (TexelHangul-UI.ttf): BASE and the catalogues' characters only",
    )
    args = parser.parse_args()

    syllables = ks_x_1001_hangul()
    os.makedirs(os.path.dirname(os.path.abspath(args.ks_list)), exist_ok=True)
    with open(args.ks_list, "w", encoding="utf-8", newline="\n") as out:
        out.write(syllables + "\n")

    catalogues = catalogue_characters(args.catalogue)
    wanted = set(BASE) | set(syllables) | catalogues
    # Controls have no glyph to keep (a catalogue's newlines and tabs).
    wanted = {c for c in wanted if ord(c) >= 0x20 and not 0x7F <= ord(c) <= 0x9F}
    text = "".join(sorted(wanted))

    from fontTools.ttLib import TTFont

    cmap = TTFont(args.font).getBestCmap()
    absent = [c for c in text if ord(c) not in cmap and ord(c) not in ALIASES]
    if absent:
        # Fine for a sign egui's other fonts draw (they come first); the test checks the whole chain.
        print(f"korean_font_subset: not in the font, left to the other fonts: {''.join(absent)}", flush=True)
    hangul = set(syllables) | set(ranges((0x3131, 0x318E)))
    lacking = [c for c in absent if c in hangul or 0xAC00 <= ord(c) <= 0xD7A3]
    if lacking:
        shown = " ".join(f"{c} U+{ord(c):04X}" for c in lacking)
        sys.exit(f"korean_font_subset: the font lacks Hangul the Korean UI needs: {shown}")

    write_subset(args.font, text, args.output)
    if args.ui_output:
        # What the Korean UI itself shows (ASCII included, so it draws the
        # Latin too until Ubuntu-Light arrives); the syllables only user text
        # needs come with the full subset after the first frame.
        # The loose jamo are for typed text, not the UI (a catalogue that uses one keeps it).
        jamo = set(ranges((0x3131, 0x318E)))
        ui = {c for c in (set(BASE) - jamo) | catalogues if ord(c) >= 0x20 and not 0x7F <= ord(c) <= 0x9F}
        write_subset(args.font, "".join(sorted(ui)), args.ui_output)


# Signs NanumGothic lacks, drawn with a glyph it has (U+2212 MINUS SIGN as
# its en dash, which has a minus's length and height): so a Korean first
# frame, which has only this font until Ubuntu-Light arrives, draws the
# catalogues' formulas (1 − x², −1..1) without a box.
ALIASES = {0x2212: 0x2013}


def add_aliases(font):
    """Maps each missing sign of ALIASES to its stand-in's glyph, in every Unicode cmap."""
    for table in font["cmap"].tables:
        if not table.isUnicode():
            continue
        for sign, stand_in in ALIASES.items():
            if sign not in table.cmap and stand_in in table.cmap:
                table.cmap[sign] = table.cmap[stand_in]


def write_subset(source, text, output):
    """Writes the renamed, unhinted subset of `source` with the characters of `text`."""
    from fontTools import subset
    from fontTools.ttLib import TTFont

    options = subset.Options()
    options.hinting = False
    options.desubroutinize = True
    options.drop_tables += ["DSIG"]
    options.name_IDs = ["*"]
    options.notdef_outline = True
    # The same bytes every run: no modification time in `head`.
    options.recalc_timestamp = False
    font = subset.load_font(source, options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(text=text)
    subsetter.subset(font)
    add_aliases(font)
    rename(font)
    subset.save_font(font, output, options)
    font.close()

    font = TTFont(output)
    kept = font.getBestCmap()
    print(
        f"korean_font_subset: {output}: {len(kept)} characters, {font['maxp'].numGlyphs} glyphs, "
        f"{os.path.getsize(output)} bytes",
        flush=True,
    )


if __name__ == "__main__":
    main()
