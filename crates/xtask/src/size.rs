//! `cargo xtask size`: what a first visit downloads.

use crate::install::{self, run};
use anyhow::Context;
use std::io::Write;
use std::process::Command;

pub struct SiteSize {
    pub wasm_raw: usize,
    pub wasm_gzip: usize,
    pub wasm_brotli: usize,
    /// wasm + js + html, gzip: the first-visit download budget (2.5 MB).
    pub app_gzip: usize,
    /// The fonts an English visit fetches before its first frame, gzip.
    pub fonts_gzip: usize,
    /// The fonts a Korean visit fetches before its first frame, gzip.
    pub korean_fonts_gzip: usize,
    /// The monospace font, fetched after the first frame, gzip.
    pub later_fonts_gzip: usize,
    /// The full Hangul subset, fetched after a Korean first frame, gzip.
    pub korean_font_gzip: usize,
}

/// The font files and when each visit fetches them: the same files and
/// order as `texel_app::fonts` (`WEB_FONTS`, `KOREAN_FIRST_FONTS`,
/// `MONOSPACE_FONT`, `KOREAN_FONT`; texel-app's font tests check those).
const FONTS: [(&str, When, When); 5] = [
    ("Ubuntu-Light.ttf", When::First, When::Later),
    ("egui-icons.ttf", When::First, When::First),
    ("Hack-Regular.ttf", When::Later, When::Later),
    ("TexelHangul-UI.ttf", When::Never, When::First),
    ("TexelHangul.ttf", When::Never, When::Later),
];

/// When an English (first) or a Korean (second) visit fetches a font.
#[derive(Clone, Copy, PartialEq)]
enum When {
    First,
    Later,
    Never,
}

fn gzip(bytes: &[u8]) -> anyhow::Result<usize> {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(bytes)?;
    Ok(encoder.finish()?.len())
}

fn brotli(bytes: &[u8]) -> anyhow::Result<usize> {
    let mut out = Vec::new();
    let params = brotli::enc::BrotliEncoderParams { quality: 11, lgwin: 24, ..Default::default() };
    brotli::BrotliCompress(&mut &bytes[..], &mut out, &params)?;
    Ok(out.len())
}

pub fn build_release_site() -> anyhow::Result<()> {
    install::web_tools()?;
    run(Command::new("trunk").args(["build", "--release", "--offline"]).current_dir(install::root()))
}

pub fn measure() -> anyhow::Result<SiteSize> {
    let dist = install::root().join("dist");
    let mut size = SiteSize {
        wasm_raw: 0,
        wasm_gzip: 0,
        wasm_brotli: 0,
        app_gzip: 0,
        fonts_gzip: 0,
        korean_fonts_gzip: 0,
        later_fonts_gzip: 0,
        korean_font_gzip: 0,
    };
    for (file, english, korean) in FONTS {
        let path = dist.join("assets/fonts").join(file);
        let zipped = gzip(&std::fs::read(&path).with_context(|| format!("reading {}", path.display()))?)?;
        if english == When::First {
            size.fonts_gzip += zipped;
        }
        if korean == When::First {
            size.korean_fonts_gzip += zipped;
        }
        if english == When::Later {
            size.later_fonts_gzip += zipped;
        }
        if english == When::Never && korean == When::Later {
            size.korean_font_gzip += zipped;
        }
    }
    for (extension, bytes, zipped) in app_files(&dist)? {
        size.app_gzip += zipped;
        if extension == "wasm" {
            size.wasm_raw += bytes.len();
            size.wasm_gzip += zipped;
            size.wasm_brotli += brotli(&bytes)?;
        }
    }
    Ok(size)
}

/// The files a first visit downloads from a built site's folder (wasm, js,
/// html): extension, bytes and gzip size of each.
fn app_files(dist: &std::path::Path) -> anyhow::Result<Vec<(String, Vec<u8>, usize)>> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dist).with_context(|| format!("reading {}", dist.display()))? {
        let path = entry?.path();
        let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_owned();
        if !matches!(extension.as_str(), "wasm" | "js" | "html") {
            continue;
        }
        let bytes = std::fs::read(&path)?;
        let zipped = gzip(&bytes)?;
        files.push((extension, bytes, zipped));
    }
    Ok(files)
}

/// wasm + js + html of a built site, gzip.
pub fn app_gzip(dist: &std::path::Path) -> anyhow::Result<usize> {
    Ok(app_files(dist)?.iter().map(|(_, _, zipped)| zipped).sum())
}

pub fn print(size: &SiteSize) {
    let mb = |bytes: usize| bytes as f64 / 1_000_000.0;
    println!(
        "size: wasm {:.2} MB raw, {:.2} MB gzip, {:.2} MB brotli; first visit (wasm + js + html) {:.2} MB gzip (budget 2.5 MB)",
        mb(size.wasm_raw),
        mb(size.wasm_gzip),
        mb(size.wasm_brotli),
        mb(size.app_gzip)
    );
    println!(
        "size: fonts before the first frame: English {:.2} MB, Korean {:.2} MB gzip (after it: Hack {:.2} MB, the full Hangul subset {:.2} MB); first visit with fonts: English {:.2} MB, Korean {:.2} MB gzip",
        mb(size.fonts_gzip),
        mb(size.korean_fonts_gzip),
        mb(size.later_fonts_gzip),
        mb(size.korean_font_gzip),
        mb(size.app_gzip + size.fonts_gzip),
        mb(size.app_gzip + size.korean_fonts_gzip),
    );
}

pub fn report() -> anyhow::Result<SiteSize> {
    build_release_site()?;
    let size = measure()?;
    print(&size);
    Ok(size)
}
