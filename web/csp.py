#!/usr/bin/env python3
"""Trunk's post-build hook: gives the built page a Content-Security-Policy.

Only the site's own files may load (scripts, the wasm, fonts, textures); the
page connects nowhere else, so files a user opens never leave the machine.
Trunk writes the page's start-up script inline, so the policy allows exactly
that script by its SHA-256 hash (no 'unsafe-inline' for scripts), and
'wasm-unsafe-eval' lets the WebAssembly module compile.
"""

import base64
import hashlib
import os
import pathlib
import re
import sys

MARKER = "<!-- texel:csp -->"


def policy(script_hashes):
    scripts = " ".join(f"'sha256-{h}'" for h in script_hashes)
    return "; ".join(
        [
            "default-src 'self'",
            f"script-src 'self' 'wasm-unsafe-eval' {scripts}".strip(),
            # egui's text agent and the page's own <style> set inline styles.
            "style-src 'self' 'unsafe-inline'",
            "img-src 'self' data: blob:",
            "font-src 'self'",
            "connect-src 'self'",
            "worker-src 'none'",
            "object-src 'none'",
            "base-uri 'none'",
            "form-action 'none'",
        ]
    )


def main():
    folder = pathlib.Path(os.environ.get("TRUNK_STAGING_DIR") or (sys.argv[1] if len(sys.argv) > 1 else "dist"))
    page = folder / "index.html"
    html = page.read_text(encoding="utf-8")
    if MARKER not in html:
        sys.exit(f"{page} has no {MARKER} where the policy goes")
    inline = re.findall(r"<script(?![^>]*\bsrc=)[^>]*>(.*?)</script>", html, flags=re.S)
    hashes = [base64.b64encode(hashlib.sha256(body.encode("utf-8")).digest()).decode() for body in inline]
    meta = f'<meta http-equiv="Content-Security-Policy" content="{policy(hashes)}">'
    page.write_text(html.replace(MARKER, meta), encoding="utf-8")
    print(f"csp.py: {page}: {len(hashes)} inline script(s) allowed by hash")


if __name__ == "__main__":
    main()
