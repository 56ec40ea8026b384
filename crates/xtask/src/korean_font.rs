//! `assets/fonts/TexelHangul.ttf`: the Korean UI's font, "Texel Hangul", a
//! subset of NanumGothic (SIL OFL 1.1) from Debian's `fonts-nanum`, made by
//! `crates/xtask/korean_font_subset.py` with fontTools' subsetter. The
//! subset is a Modified Version, which OFL section 3 forbids the Reserved
//! Font Names (Nanum, NanumGothic, ...), so the script renames it in the
//! font's name table, and its licence file says so. The web build fetches
//! it only when Korean is shown; natively it is built in (see texel-app's
//! fonts.rs). `cargo xtask korean-font` remakes just this font.

use crate::install::{root, run};
use anyhow::{Context, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

pub const FONT_FILE: &str = "TexelHangul.ttf";
/// The same font cut to what the Korean UI shows (the web's first frame in Korean).
pub const UI_FONT_FILE: &str = "TexelHangul-UI.ttf";
pub const LICENCE_FILE: &str = "TexelHangul-OFL.txt";

/// Where Debian's package puts the font and its licence.
const INSTALLED_FONT: &str = "/usr/share/fonts/truetype/nanum/NanumGothic.ttf";
const COPYRIGHT: &str = "usr/share/doc/fonts-nanum/copyright";

/// The Korean catalogues besides the topics' words (one file lists them,
/// which texel-app's `tests/korean_font.rs` reads too): every non-ASCII
/// character in them goes into the subset.
const CATALOGUES: &str = include_str!("../korean_catalogues.txt");

/// The paths of [`CATALOGUES`].
fn catalogues() -> impl Iterator<Item = &'static str> {
    CATALOGUES.lines().map(str::trim).filter(|line| !line.is_empty() && !line.starts_with('#'))
}

/// The 2,350 KS X 1001 syllables, one line, for texel-app's font test.
const KS_LIST: &str = "crates/texel-app/tests/data/ks_x_1001_hangul.txt";

/// NanumGothic.ttf, its Debian copyright file and the package version.
struct Source {
    font: PathBuf,
    copyright: PathBuf,
    version: String,
    /// A temporary folder to remove afterwards, when the .deb was unpacked.
    unpacked: Option<PathBuf>,
}

fn output_text(command: &mut Command) -> Option<String> {
    let output = command.output().ok()?;
    output.status.success().then(|| String::from_utf8_lossy(&output.stdout).trim().to_owned())
}

/// The installed package if there is one, else its .deb, unpacked in a temporary folder.
fn source() -> anyhow::Result<Source> {
    if Path::new(INSTALLED_FONT).exists() {
        let version = output_text(Command::new("dpkg-query").args(["-W", "-f=${Version}", "fonts-nanum"]))
            .unwrap_or_else(|| "installed".to_owned());
        return Ok(Source {
            font: INSTALLED_FONT.into(),
            copyright: Path::new("/").join(COPYRIGHT),
            version,
            unpacked: None,
        });
    }
    let dir = std::env::temp_dir().join(format!("texel-fonts-nanum-{}", std::process::id()));
    if dir.exists() {
        std::fs::remove_dir_all(&dir)?;
    }
    std::fs::create_dir_all(&dir)?;
    let download = || run(Command::new("apt-get").args(["download", "fonts-nanum"]).current_dir(&dir));
    if download().is_err() {
        // A fresh machine may have no package lists yet.
        run(Command::new("apt-get").arg("update"))?;
        download()?;
    }
    let deb = std::fs::read_dir(&dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.extension().is_some_and(|e| e == "deb"))
        .context("apt-get download fonts-nanum left no .deb")?;
    let version = output_text(Command::new("dpkg-deb").arg("-f").arg(&deb).arg("Version"))
        .context("reading the .deb's version")?;
    let tree = dir.join("root");
    run(Command::new("dpkg-deb").arg("-x").arg(&deb).arg(&tree))?;
    Ok(Source {
        font: tree.join(INSTALLED_FONT.trim_start_matches('/')),
        copyright: tree.join(COPYRIGHT),
        version,
        unpacked: Some(dir),
    })
}

pub fn font_tools() -> anyhow::Result<()> {
    let present = |module: &str| {
        Command::new("python3").args(["-c", &format!("import {module}")]).output().is_ok_and(|o| o.status.success())
    };
    if present("fontTools.subset") {
        return Ok(());
    }
    run(Command::new("python3").args(["-m", "pip", "install", "fonttools"]))?;
    if !present("fontTools.subset") {
        bail!("fontTools is still missing after `python3 -m pip install fonttools`");
    }
    Ok(())
}

/// The OFL paragraph of a Debian (DEP-5) copyright file as plain text:
/// the `License: OFL-1.1` field's continuation lines, unindented, with
/// DEP-5's `.` lines as blank lines.
fn ofl_from_copyright(copyright: &str) -> Option<String> {
    let mut lines = copyright.lines().skip_while(|l| l.trim() != "License: OFL-1.1").skip(1);
    let mut text = String::new();
    for line in lines.by_ref() {
        let Some(body) = line.strip_prefix(' ') else { break };
        let body = body.trim_end();
        text.push_str(if body == "." { "" } else { body });
        text.push('\n');
    }
    (text.contains("SIL OPEN FONT LICENSE") && text.contains("Copyright")).then_some(text)
}

/// Makes `assets/fonts/TexelHangul.ttf`, its licence, and the test's syllable list.
/// The font with only the Korean language name, and that name.
pub const NAME_FONT_FILE: &str = "TexelHangul-Name.ttf";
const NAME_TEXT: &str = "한국어";

pub fn korean_font() -> anyhow::Result<()> {
    font_tools()?;
    let source = source()?;
    let result = make(&source);
    if let Some(dir) = &source.unpacked {
        std::fs::remove_dir_all(dir).ok();
    }
    result
}

fn make(source: &Source) -> anyhow::Result<()> {
    let root = root();
    let fonts = root.join("assets/fonts");
    std::fs::create_dir_all(&fonts)?;
    let mut subset = Command::new("python3");
    subset
        .arg(root.join("crates/xtask/korean_font_subset.py"))
        .arg("--font")
        .arg(&source.font)
        .arg("--output")
        .arg(fonts.join(FONT_FILE))
        .arg("--ks-list")
        .arg(root.join(KS_LIST))
        .arg("--ui-output")
        .arg(fonts.join(UI_FONT_FILE));
    for catalogue in catalogues() {
        subset.arg("--catalogue").arg(root.join(catalogue));
    }
    // Each topic's words (`crates/texel-topics/src/<chapter>/<topic>/words.rs`).
    for chapter in std::fs::read_dir(root.join("crates/texel-topics/src"))?.flatten() {
        for topic in std::fs::read_dir(chapter.path()).into_iter().flatten().flatten() {
            let words = topic.path().join("words.rs");
            if words.is_file() {
                subset.arg("--catalogue").arg(words);
            }
        }
    }
    run(subset.current_dir(&root))?;
    println!("xtask: assets/fonts/{FONT_FILE}, assets/fonts/{UI_FONT_FILE}");
    // The language picker's "한국어", built into the wasm so an English page
    // can offer Korean without fetching the Hangul font.
    run(Command::new("python3")
        .args(["-m", "fontTools.subset"])
        .arg(fonts.join(FONT_FILE))
        .arg(format!("--text={NAME_TEXT}"))
        .arg(format!("--output-file={}", fonts.join(NAME_FONT_FILE).display()))
        .args(["--no-hinting", "--desubroutinize", "--name-IDs=*", "--notdef-outline"])
        .current_dir(&root))?;
    println!("xtask: assets/fonts/{NAME_FONT_FILE}");

    let copyright = std::fs::read_to_string(&source.copyright)
        .with_context(|| format!("reading {}", source.copyright.display()))?;
    let ofl = ofl_from_copyright(&copyright).context("the fonts-nanum copyright file has no OFL-1.1 licence text")?;
    let licence = format!(
        "{FONT_FILE}, {UI_FONT_FILE} and {NAME_FONT_FILE} (font family \"Texel Hangul\",\n\
         PostScript name TexelHangul-Regular) are Modified Versions, in the sense of\n\
         the licence below, of NanumGothic.ttf from Debian's fonts-nanum {}: subsets\n\
         with only the characters Texel Lab's Korean UI shows (the first also the\n\
         2,350 KS X 1001 syllables), hinting removed, made by\n\
         crates/xtask/korean_font_subset.py. As section 3 of the licence requires,\n\
         they are renamed: none of the Reserved Font Names below is used for them.\n\
         Like the original it is under the SIL Open Font License 1.1:\n\n{ofl}",
        source.version
    );
    std::fs::write(fonts.join(LICENCE_FILE), licence)?;
    println!("xtask: assets/fonts/{LICENCE_FILE}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_ofl_out_of_a_dep5_file() {
        let copyright = "Files: *\nCopyright: 2010, NAVER\nLicense: OFL-1.1\n Copyright (c) 2010, NAVER,\n .\n \
                         SIL OPEN FONT LICENSE\n\nFiles: debian/*\nLicense: GPL-3+\n";
        assert_eq!(
            ofl_from_copyright(copyright).as_deref(),
            Some("Copyright (c) 2010, NAVER,\n\nSIL OPEN FONT LICENSE\n")
        );
        assert_eq!(ofl_from_copyright("License: GPL-3+\n text\n"), None);
    }
}
